#!/usr/bin/env bash
# `xquad render`'s own command-line behaviour, and `xquad run --render`'s: render_cli.sh CHECK XQUAD WORKDIR [ARGS]
set -u
check=$1 xquad=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL ($check): $*" >&2; exit 1; }
# Leaves a run folder as `xquad run` writes it, or fails the check.
run() { "$xquad" run "$@" -q || fail "run $* failed"; }
# The render exits `want` with a message matching `pattern`, and leaves no video in $work/a.
expect_exit() {
  local want=$1 pattern=$2 rc
  shift 2
  "$xquad" render "$@" 2>"$work/err"; rc=$?
  [ $rc -eq "$want" ] || fail "exit $rc, want $want: $(cat "$work/err")"
  grep -q -- "$pattern" "$work/err" || fail "message: $(cat "$work/err")"
  [ ! -e "$work/a/video.mp4" ] || fail "a video was left behind"
}

case "$check" in
  ghost_bad_input_exits_2)
    run --set duration_s=0.5 --out "$work/a"
    run --set duration_s=0.3 --out "$work/short"
    run "$(dirname "$0")/../scenarios/airframes/hex6_sine.yaml" --set duration_s=0.5 --out "$work/hex6"
    expect_exit 2 "^error: --ghost: $work/none/timeseries.csv: cannot read" "$work/a" --ghost "$work/none" --fps 5
    expect_exit 2 "^error: --ghost: $work/short/timeseries.csv: logs t = 0 .. 0.3 s, but $work/a/timeseries.csv logs 0 .. 0.5 s" \
      "$work/a" --ghost "$work/short" --fps 5
    expect_exit 2 "^error: --ghost: $work/hex6/summary.json: 6 rotors, but $work/a/summary.json has 4" \
      "$work/a" --ghost "$work/hex6" --fps 5
    ;;
  bad_camera_exits_2)
    run --set duration_s=0.2 --out "$work/a"
    expect_exit 2 "--camera: orbit not in {chase,fixed,top,side}" "$work/a" --camera orbit
    ;;
  missing_font_exits_74)
    run --set duration_s=0.2 --out "$work/a"
    XQUAD_FONT=/nonexistent/DejaVuSans.ttf expect_exit 74 "^error: font: /nonexistent/DejaVuSans.ttf: FreeType cannot read it" \
      "$work/a" --fps 5 --width 64 --height 48
    # Without the HUD no font is needed.
    XQUAD_FONT=/nonexistent/DejaVuSans.ttf "$xquad" render "$work/a" --fps 5 --width 64 --height 48 --no-hud 2>"$work/err" \
      || fail "--no-hud needed the font: $(cat "$work/err")"
    ;;
  run_render_checks_font_and_ffmpeg_first)
    # `xquad run --render` without the HUD's font or without ffmpeg: exit 74 naming it, before the run (no folder);
    # after the scenario's own errors.
    XQUAD_FONT=/nonexistent/DejaVuSans.ttf "$xquad" run --render --set duration_s=0.2 --out "$work/r" -q 2>"$work/err"; rc=$?
    [ $rc -eq 74 ] || fail "no font: exit $rc, want 74: $(cat "$work/err")"
    grep -q "^error: font: /nonexistent/DejaVuSans.ttf: FreeType cannot read it" "$work/err" || fail "message: $(cat "$work/err")"
    [ ! -e "$work/r" ] || fail "no font: the run was written: $(ls "$work/r")"
    PATH=/nonexistent "$xquad" run --render --set duration_s=0.2 --out "$work/r" -q 2>"$work/err"; rc=$?
    [ $rc -eq 74 ] || fail "no ffmpeg: exit $rc, want 74: $(cat "$work/err")"
    grep -q "^error: ffmpeg: not found on PATH" "$work/err" || fail "message: $(cat "$work/err")"
    [ ! -e "$work/r" ] || fail "no ffmpeg: the run was written: $(ls "$work/r")"
    # A bad scenario as well: the user's input is named first (exit 2), then what to install.
    PATH=/nonexistent "$xquad" run --render --set bogus_key=1 --out "$work/r" -q 2>"$work/err"; rc=$?
    [ $rc -eq 2 ] || fail "bad scenario, no ffmpeg: exit $rc, want 2: $(cat "$work/err")"
    grep -q "^error: .*bogus_key" "$work/err" || fail "message: $(cat "$work/err")"
    [ ! -e "$work/r" ] || fail "bad scenario: the run was written: $(ls "$work/r")"
    ;;
  progress_and_interrupt)
    run --set duration_s=1 --out "$work/a"
    "$xquad" render "$work/a" --fps 10 --width 64 --height 48 2>"$work/err" || fail "exit $?: $(cat "$work/err")"
    grep -q "11/11 frames done" "$work/err" || fail "no final progress line: $(cat "$work/err")"
    rm -rf "$work/a/video.mp4" "$work/a/frames"
    run --set duration_s=60 --set output.log_every=100 --out "$work/b"
    "$xquad" render "$work/b" --fps 60 2>"$work/err" & pid=$!
    sleep 2; kill -s INT $pid; wait $pid; rc=$?
    [ $rc -eq 130 ] || fail "exit $rc, want 130: $(cat "$work/err")"
    grep -q "^render: stopped after [0-9]* of 3601 frames; $work/b is as it was" "$work/err" || fail "message: $(cat "$work/err")"
    [ ! -e "$work/b/video.mp4" ] && [ ! -e "$work/b/frames" ] || fail "a partial render was left behind"
    ;;
  module_missing_or_foreign_exits_74)
    # The binary opens the render module only to draw. A copy of it with no module beside it: other commands and
    # --help still work; `render`, `run --render` and `bench` exit 74 naming where it looked. Then a library without
    # the entry point ($4) and a module of another version ($5) in its place ($6: the library folder's name): 74, naming the file.
    run --set duration_s=0.2 --out "$work/a"
    libdir=$6
    mkdir -p "$work/bin" && cp "$xquad" "$work/bin/xquad" && xquad="$work/bin/xquad"
    export XQUAD_DATA_DIR="$(dirname "$0")/.."  # the copy has no data beside it
    looked="$work/bin/$libdir/xquad/xquad_render.so or $work/$libdir/xquad/xquad_render.so"
    "$xquad" render --help >/dev/null || fail "render --help needed the module"
    "$xquad" run --set duration_s=0.1 --out "$work/b" -q || fail "a run needed the module"
    expect_exit 74 "^error: render module: no xquad_render.so at $looked (" "$work/a" --fps 5
    "$xquad" run --render --set duration_s=0.1 --out "$work/r" -q 2>"$work/err"; rc=$?
    [ $rc -eq 74 ] && [ ! -e "$work/r" ] || fail "run --render: exit $rc, want 74 and no folder: $(cat "$work/err")"
    grep -q "^error: render module: no xquad_render.so at $looked" "$work/err" || fail "message: $(cat "$work/err")"
    "$xquad" bench --min-time-s 0.01 --repetitions 1 >/dev/null 2>"$work/err"; rc=$?
    [ $rc -eq 74 ] || fail "bench: exit $rc, want 74: $(cat "$work/err")"
    mkdir -p "$work/$libdir/xquad" && cp "$4" "$work/$libdir/xquad/xquad_render.so"
    expect_exit 74 "^error: render module: $work/$libdir/xquad/xquad_render.so: not xquad's render module (no xquad_render_module entry point)" \
      "$work/a" --fps 5
    cp "$5" "$work/$libdir/xquad/xquad_render.so"
    expect_exit 74 "^error: render module: $work/$libdir/xquad/xquad_render.so: version [0-9]*, this xquad's is [0-9]*: it comes from another build" \
      "$work/a" --fps 5
    ;;
  *) fail "unknown check" ;;
esac
echo "ok: $check"
