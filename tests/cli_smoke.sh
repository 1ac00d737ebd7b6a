#!/usr/bin/env bash
# CLI behaviour tests of the xquad binary: cli_smoke.sh CHECK XQUAD WORKDIR
set -u
check=$1 xquad=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL ($check): $*" >&2; exit 1; }

case "$check" in
  bad_input_writes_nothing)
    "$xquad" run --set controller.rol.kp=1 --out "$work/out" 2>"$work/err"; rc=$?
    [ $rc -eq 2 ] || fail "exit $rc, want 2"
    grep -q "^error: --set: controller.rol: unknown key (did you mean 'roll'?)" "$work/err" || fail "message: $(cat "$work/err")"
    [ ! -e "$work/out" ] || fail "bad input created the result folder"
    ;;
  failed_run_keeps_previous_results)
    "$xquad" run --set duration_s=0.2 --out "$work/out" -q || fail "first run failed"
    cp "$work/out/summary.json" "$work/before.json"
    "$xquad" run --set physics.dt_s=-1 --out "$work/out" 2>/dev/null; [ $? -eq 2 ] || fail "want exit 2"
    cmp -s "$work/out/summary.json" "$work/before.json" || fail "previous summary.json changed"
    [ -z "$(ls -A "$work/out" | grep -v -e summary.json -e timeseries.csv)" ] || fail "left-overs: $(ls -A "$work/out")"
    ;;
  same_bytes_twice)
    "$xquad" run --set duration_s=2 --out "$work/a" -q && "$xquad" run --set duration_s=2 --out "$work/b" -q || fail "run failed"
    cmp "$work/a/timeseries.csv" "$work/b/timeseries.csv" || fail "timeseries.csv differs between identical runs"
    ;;
  diverged_exits_3)
    "$xquad" run --set controller.roll.kd=-1 --out "$work/out" 2>"$work/err"; rc=$?
    [ $rc -eq 3 ] || fail "exit $rc, want 3"
    grep -q '"status": "diverged"' "$work/out/summary.json" || fail "summary status"
    grep -q "^error: diverged at t = " "$work/err" || fail "message: $(cat "$work/err")"
    [ "$(wc -l < "$work/out/timeseries.csv")" -gt 10 ] || fail "time series not kept"
    ;;
  interrupt_exits_130|terminate_exits_143)
    sig=INT want=130; [ "$check" = terminate_exits_143 ] && sig=TERM want=143
    "$xquad" run --set duration_s=10000 --set output.log_every=1000 --out "$work/out" -q & pid=$!
    sleep 1; kill -s "$sig" $pid; wait $pid; rc=$?
    [ $rc -eq $want ] || fail "exit $rc, want $want"
    grep -q '"status": "interrupted"' "$work/out/summary.json" || fail "summary status"
    ;;
  *) fail "unknown check" ;;
esac
echo "ok: $check"
