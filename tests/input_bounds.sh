#!/usr/bin/env bash
# The input limits from outside: input_bounds.sh CHECK XQUAD WORKDIR. Each over-limit input exits 2 with an
# error naming the limit and writes nothing.
set -u
check=$1 xquad=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL ($check): $*" >&2; exit 1; }
# Runs xquad with "$@", wants exit 2, the message `$want` and no result folder.
refused() {
  local want=$1
  shift
  "$xquad" "$@" --out "$work/out" 2>"$work/err" >/dev/null; rc=$?
  [ $rc -eq 2 ] || fail "exit $rc, want 2: $(cat "$work/err")"
  grep -qF -- "$want" "$work/err" || fail "message: $(cat "$work/err")"
  [ ! -e "$work/out" ] || fail "bad input created the result folder"
}
# Nine levels of ten aliases each: 10^9 values once expanded.
laughs() {
  echo "l0: &l0 [a, a, a, a, a, a, a, a, a, a]"
  for i in 1 2 3 4 5 6 7 8 9; do
    p=$((i - 1))
    echo "l$i: &l$i [*l$p, *l$p, *l$p, *l$p, *l$p, *l$p, *l$p, *l$p, *l$p, *l$p]"
  done
}

case "$check" in
  file_too_large)
    { echo "name: big"; head -c 1100000 /dev/zero | tr '\0' '#'; echo; } > "$work/big.yaml"
    refused "big.yaml: 1100011 bytes, more than the limit of 1048576 bytes (1 MiB) for a YAML file" run "$work/big.yaml"
    ;;
  nesting_too_deep)
    { printf 'reference: '; head -c 5000 /dev/zero | tr '\0' '['; echo; } > "$work/deep.yaml"
    refused "deep.yaml:1:75: nested more than 64 levels deep (the limit for YAML input)" run "$work/deep.yaml"
    refused "error: --set: reference: nested more than 64 levels deep" run --set "reference=$(head -c 100 /dev/zero | tr '\0' '{')"
    ;;
  billion_laughs)
    laughs > "$work/laughs.yaml"
    refused "laughs.yaml: more than 100000 values once its aliases are expanded (the limit for YAML input)" \
      run "$work/laughs.yaml"
    ;;
  sweep_billion_laughs)
    laughs > "$work/laughs_sweep.yaml"
    refused "laughs_sweep.yaml: more than 100000 values once its aliases are expanded" sweep "$work/laughs_sweep.yaml"
    ;;
  name_too_long)
    # A path component past NAME_MAX (255 bytes on Linux): the file system refuses the name itself (ENAMETOOLONG),
    # which is still the user's input, told at its key (a fuzzer found it escaping as an uncaught exception).
    long=$(head -c 300 /dev/zero | tr '\0' 'm')
    refused "model: no model file '$long.yaml' (File name too long)" run --set "model=$long.yaml"
    printf 'base: %s.yaml\ngrid:\n  duration_s: [0.1]\n' "$long" > "$work/long_base.yaml"
    refused "long_base.yaml:1:7: base: no file" sweep "$work/long_base.yaml"
    ;;
  *) fail "unknown check" ;;
esac
