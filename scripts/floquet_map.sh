#!/bin/sh
# The Floquet stability map of the paper's sine case: compiles scripts/floquet_map.cpp with
# src/analysis/floquet.cpp (Eigen only) and prints CSV and the thresholds.
# Usage: scripts/floquet_map.sh [OUT.csv]    or    scripts/floquet_map.sh --rate   (the paper case's rate, 1/s)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${TMPDIR:-/tmp}/xquad_floquet_map.$$
trap 'rm -f "$bin"' EXIT
c++ -std=c++17 -O2 -I"$root/src" -I"$root/build/generated" $(pkg-config --cflags eigen3) \
  "$root/scripts/floquet_map.cpp" "$root/src/analysis/floquet.cpp" -o "$bin"
case "${1:-}" in
  --rate) "$bin" --rate ;;
  "") "$bin" ;;
  *) "$bin" | tee "$1" ;;
esac
