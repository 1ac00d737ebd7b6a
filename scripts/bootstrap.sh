#!/usr/bin/env bash
# Set-up from nothing on Debian 12 (as root, or with sudo): install what is missing, build, then
#   bootstrap.sh run [xquad run args...]   build the xquad binary only, run a scenario (default: the embedded
#                                          paper sine case)
#   bootstrap.sh test                      build everything, run the whole test suite (ctest), then the same
#                                          suite under ASan + UBSan and the fuzzers (XQUAD_HARDENING=0: not these)
#   bootstrap.sh build                     only install and build everything
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-run}
[ $# -gt 0 ] && shift
case "$mode" in
  build | run | test) ;;
  *) echo "usage: $0 [build|run|test] [args...]" >&2; exit 2 ;;
esac

packages=(g++ cmake make pkg-config libbullet-dev libeigen3-dev libyaml-cpp-dev libcli11-dev
          nlohmann-json3-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox
          libosmesa6-dev libpng-dev ffmpeg)
# Slurm and munge: the test of scripts/slurm/ starts a one-node cluster of its own.
packages+=(slurm-wlm munge)
packages+=(libfreetype-dev libfontconfig-dev fonts-dejavu-core)  # the render HUD: FreeType, fontconfig, DejaVu Sans

# ---- Hardening (sanitizer and fuzz stages of `test`): clang++ with its compiler-rt for libFuzzer. ----
packages+=(clang libclang-rt-14-dev)
# ---- end hardening ----

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "bootstrap: installing ${missing[*]}" >&2
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir=${XQUAD_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
# A run needs only the binary; build and test build everything (the test programs, the plug-in examples).
case "$mode" in
  run) cmake --build "$build_dir" -j"$(nproc)" --target xquad ;;
  *) cmake --build "$build_dir" -j"$(nproc)" ;;
esac

# ---- Hardening stages, run by `test` after the normal suite (README: "Sanitizers and fuzzing"). ----
# 1. The whole suite again, built with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan).
# 2. The libFuzzer targets built with clang++ (build-fuzz): every seed and past finding replayed, then each
#    target fuzzed for 30 s from seed 1.
# XQUAD_HARDENING=0 skips both (a quicker local check; CI runs them).
stage_start=0
stage() { echo "bootstrap: $1 ($(date -u +%H:%M:%S))" >&2; stage_start=$SECONDS; }
stage_done() { echo "bootstrap: $1 took $((SECONDS - stage_start)) s" >&2; }
hardening_stages() {
  [ "${XQUAD_HARDENING:-1}" = 1 ] || { echo "bootstrap: hardening stages skipped (XQUAD_HARDENING=0)" >&2; return 0; }
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  local asan_dir=${XQUAD_ASAN_BUILD_DIR:-build-asan} fuzz_dir=${XQUAD_FUZZ_BUILD_DIR:-build-fuzz}
  stage "sanitizer build ($asan_dir)"
  cmake -S . -B "$asan_dir" -DCMAKE_BUILD_TYPE=Release -DXQUAD_SANITIZE=ON "${launcher[@]}" >/dev/null
  cmake --build "$asan_dir" -j"$(nproc)"
  stage_done "sanitizer build"
  stage "sanitizer suite"
  (cd "$asan_dir" && ctest --output-on-failure -j"$(nproc)")
  stage_done "sanitizer suite"
  stage "fuzz build ($fuzz_dir)"
  cmake -S . -B "$fuzz_dir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DXQUAD_FUZZ=ON \
        -DXQUAD_BUILD_TESTS=OFF "${launcher[@]}" >/dev/null
  cmake --build "$fuzz_dir" -j"$(nproc)" --target fuzz_all
  stage_done "fuzz build"
  stage "fuzz replay and runs"
  (cd "$fuzz_dir" && ctest --output-on-failure -L fuzz_replay && ctest --output-on-failure -j"$(nproc)" -L fuzz_run)
  stage_done "fuzz replay and runs"
}
# ---- end hardening stages ----

case "$mode" in
  build) ;;
  run) exec "$build_dir/xquad" run "$@" ;;
  test)
    stage "test suite ($build_dir)"
    (cd "$build_dir" && ctest --output-on-failure -j"$(nproc)" "$@")
    stage_done "test suite"
    hardening_stages
    ;;
esac
