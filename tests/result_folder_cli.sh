#!/usr/bin/env bash
# Result folders from outside: swapped whole, never mixed by a kill, users' folders refused, sweeps resumed.
# result_folder_cli.sh CHECK XQUAD WORKDIR. Exit 77: skipped.
set -u
check=$1 xquad=$2 work=$3
SCENARIOS="$(cd "$(dirname "$0")/../scenarios" && pwd)"
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL ($check): $*" >&2; exit 1; }

# A folder's contents as one line per file: path and hash (summary.json without its wall time, which no two
# runs share), so that "the same run" compares equal.
snap() {
  (cd "$1" && find . -type f | LC_ALL=C sort | while read -r f; do
    if [ "${f##*/}" = summary.json ]; then h=$(grep -v '"wall_time_s"' "$f" | sha256sum); else h=$(sha256sum < "$f"); fi
    echo "$f ${h%% *}"
  done)
}
# After a kill: the folder is exactly the old run or exactly the new one.
old_or_new() {  # DIR OLD_SNAP NEW_SNAP WHAT
  local now; now=$(snap "$1")
  [ "$now" = "$2" ] && { echo old; return; }
  [ "$now" = "$3" ] && { echo new; return; }
  fail "$4: the folder is neither the old run nor the new one:"$'\n'"$now"
}
no_staging_left() {  # PARENT
  [ -z "$(ls -A "$1" | grep -e '\.staging-' -e '\.sweep-staging')" ] || fail "staging left behind: $(ls -A "$1")"
}
# A sweep of 4 short cases (or longer ones: SECONDS per case).
sweep_file() {  # PATH [SECONDS]
  printf '%s\n' "base: $SCENARIOS/paper/constant.yaml" \
    "set: {controller.type: pd_afc, controller.afc.form: paper, duration_s: ${2:-0.3}}" \
    'grid:' '  disturbance.waveform: [constant, sine]' '  controller.afc.csens: [0, 0.18]' \
    'plot: {x: controller.afc.csens, series: disturbance.waveform, y: [roll_rms_error_rad]}' > "$1"
}
OLD=(run --set duration_s=0.2 -q)  # two different runs
NEW=(run --set duration_s=0.5 --set disturbance.waveform=square -q)

case "$check" in
  kill_points_leave_old_or_new)
    "$xquad" "${NEW[@]}" --out "$work/ref" || fail "reference run"
    new=$(snap "$work/ref")
    for point in commit exchange exchanged removing; do
      rm -rf "$work/p" && mkdir -p "$work/p"
      "$xquad" "${OLD[@]}" --out "$work/p/out" || fail "old run"
      mkdir -p "$work/p/out/frames" && : > "$work/p/out/video.mp4" && : > "$work/p/out/frames/frame_00000.png"
      old=$(snap "$work/p/out")
      XQUAD_TEST_KILL_AT=$point "$xquad" "${NEW[@]}" --out "$work/p/out"; rc=$?
      [ $rc -eq 137 ] || fail "$point: exit $rc, want 137 (SIGKILL)"
      got=$(old_or_new "$work/p/out" "$old" "$new" "$point")
      want=old; case $point in exchanged|removing) want=new ;; esac
      [ "$got" = $want ] || fail "$point: the folder holds the $got run, want the $want one"
      "$xquad" "${NEW[@]}" --out "$work/p/out" || fail "$point: the run after the kill"
      [ "$(snap "$work/p/out")" = "$new" ] || fail "$point: the next run did not give the new run alone"
      no_staging_left "$work/p"
      echo "ok: $point -> $got"
    done
    ;;
  kill_points_without_exchange_leave_old_or_new)
    # A file system without RENAME_EXCHANGE (forced): the old folder is moved aside, then the new one in.
    # Killed between the two, no folder is in place; the next command moves the old one back first.
    export XQUAD_TEST_NO_EXCHANGE=1
    "$xquad" "${NEW[@]}" --out "$work/ref" || fail "reference run"
    new=$(snap "$work/ref")
    for point in commit exchange aside exchanged removing; do
      rm -rf "$work/p" && mkdir -p "$work/p"
      "$xquad" "${OLD[@]}" --out "$work/p/out" || fail "old run"
      old=$(snap "$work/p/out")
      XQUAD_TEST_KILL_AT=$point "$xquad" "${NEW[@]}" --out "$work/p/out"; rc=$?
      [ $rc -eq 137 ] || fail "$point: exit $rc, want 137 (SIGKILL)"
      if [ $point = aside ]; then
        [ ! -e "$work/p/out" ] && [ "$(snap "$work/p/.out.previous")" = "$old" ] || fail "aside: $(ls -A "$work/p")"
        # A command killed before its Commit: the old run is back in place, whole.
        XQUAD_TEST_KILL_AT=commit "$xquad" "${NEW[@]}" --out "$work/p/out" 2>/dev/null; [ $? -eq 137 ] || fail "aside: kill"
        got=$(old_or_new "$work/p/out" "$old" "$new" "$point")
        [ "$got" = old ] || fail "aside: the $got run came back"
      else
        got=$(old_or_new "$work/p/out" "$old" "$new" "$point")
        want=old; case $point in exchanged|removing) want=new ;; esac
        [ "$got" = $want ] || fail "$point: the folder holds the $got run, want the $want one"
      fi
      "$xquad" "${NEW[@]}" --out "$work/p/out" || fail "$point: the run after the kill"
      [ "$(snap "$work/p/out")" = "$new" ] || fail "$point: the next run did not give the new run alone"
      [ "$(ls -A "$work/p")" = out ] || fail "$point: left beside it: $(ls -A "$work/p")"
      echo "ok: $point -> $got"
    done
    ;;
  random_kills_leave_old_or_new)
    # SIGKILL at 12 moments spread over a run's life (seeded, so the same moments every time).
    "$xquad" "${NEW[@]}" --out "$work/ref" || fail "reference run"
    new=$(snap "$work/ref")
    start=$(date +%s%N); "$xquad" "${NEW[@]}" --out "$work/timed" || fail "timed run"; span_ms=$((($(date +%s%N) - start) / 1000000))
    mkdir -p "$work/p" && "$xquad" "${OLD[@]}" --out "$work/p/out" || fail "old run"
    old=$(snap "$work/p/out")
    seen_old=0 seen_new=0
    for delay in $(awk -v n=12 -v span="$span_ms" 'BEGIN { srand(12); for (i = 0; i < n; ++i) printf "%.3f\n", rand() * span * 1.2 / 1000 }'); do
      "$xquad" "${NEW[@]}" --out "$work/p/out" & pid=$!
      sleep "$delay"; kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null
      got=$(old_or_new "$work/p/out" "$old" "$new" "kill after ${delay}s")
      [ "$got" = old ] && seen_old=$((seen_old + 1)) || seen_new=$((seen_new + 1))
      if [ "$got" = new ]; then rm -rf "$work/p/out" && "$xquad" "${OLD[@]}" --out "$work/p/out" || fail "old run"; fi
    done
    echo "ok: 12 kills over ${span_ms} ms: $seen_old left the old run, $seen_new the new one"
    "$xquad" "${OLD[@]}" --out "$work/p/out" && no_staging_left "$work/p"
    ;;
  render_kill_points_leave_old_or_new)
    command -v ffmpeg > /dev/null || { echo "skipped: no ffmpeg"; exit 77; }
    R=(--fps 5 --width 64 --height 48)
    "$xquad" "${OLD[@]}" --out "$work/ref" && "$xquad" render "$work/ref" "${R[@]}" 2>/dev/null || fail "reference"
    new=$(snap "$work/ref")
    for point in commit exchange exchanged; do
      rm -rf "$work/p" && mkdir -p "$work/p"
      "$xquad" "${OLD[@]}" --out "$work/p/out" || fail "run"
      "$xquad" render "$work/p/out" --fps 2 --png-every 1 --width 32 --height 16 2>/dev/null || fail "first render"
      old=$(snap "$work/p/out")
      XQUAD_TEST_KILL_AT=$point "$xquad" render "$work/p/out" "${R[@]}" 2>/dev/null; rc=$?
      [ $rc -eq 137 ] || fail "$point: exit $rc, want 137"
      got=$(old_or_new "$work/p/out" "$old" "$new" "render $point")
      want=old; [ $point = exchanged ] && want=new
      [ "$got" = $want ] || fail "render $point: the folder holds the $got rendering, want the $want one"
      echo "ok: render $point -> $got"
    done
    ;;
  users_folder_is_refused)
    mkdir -p "$work/mine" && echo "my notes" > "$work/mine/notes.txt"
    "$xquad" "${OLD[@]}" --out "$work/mine" 2>"$work/err"; rc=$?
    [ $rc -eq 74 ] || fail "exit $rc, want 74"
    grep -q "^error: --out: $work/mine: holds files that xquad did not write (notes.txt)" "$work/err" || fail "message: $(cat "$work/err")"
    [ "$(ls -A "$work/mine")" = notes.txt ] || fail "the folder was touched: $(ls -A "$work/mine")"
    no_staging_left "$work"
    # A folder of result files only (an earlier version's, without the marker) is replaced.
    mkdir -p "$work/legacy" && echo old > "$work/legacy/summary.json" && echo old > "$work/legacy/timeseries.csv"
    "$xquad" "${OLD[@]}" --out "$work/legacy" || fail "a legacy result folder was refused"
    [ -e "$work/legacy/.xquad-result" ] || fail "no marker"
    # A file added to a result folder (marked) is the user's: the next run refuses and leaves it.
    echo "my notes" > "$work/legacy/notes.txt"
    "$xquad" "${OLD[@]}" --out "$work/legacy" 2>"$work/err"; rc=$?
    [ $rc -eq 74 ] || fail "a marked folder with notes.txt: exit $rc, want 74"
    grep -q "^error: --out: $work/legacy: holds files that xquad did not write (notes.txt) not listed in its" "$work/err" || fail "message: $(cat "$work/err")"
    [ "$(cat "$work/legacy/notes.txt")" = "my notes" ] || fail "notes.txt lost"
    ;;
  enotdir_exits_74)
    echo "a file" > "$work/file"
    "$xquad" "${OLD[@]}" --out "$work/file/out" 2>"$work/err"; rc=$?
    [ $rc -eq 74 ] || fail "exit $rc, want 74"
    grep -q "^error: --out: $work/file/out: cannot make the folders above it: Not a directory" "$work/err" || fail "message: $(cat "$work/err")"
    "$xquad" "${OLD[@]}" --out "$work/file" 2>"$work/err"; rc=$?
    [ $rc -eq 74 ] || fail "a file as the folder: exit $rc, want 74"
    grep -q "^error: --out: $work/file: exists and is not a folder" "$work/err" || fail "message: $(cat "$work/err")"
    [ "$(cat "$work/file")" = "a file" ] || fail "the file changed"
    ;;
  read_only_folder_exits_74)
    [ "$(id -u)" -eq 0 ] && { echo "skipped: root writes into read-only folders"; exit 77; }
    mkdir -p "$work/ro" && chmod a-w "$work/ro"
    "$xquad" "${OLD[@]}" --out "$work/ro/out" 2>"$work/err"; rc=$?
    chmod u+w "$work/ro"
    [ $rc -eq 74 ] || fail "exit $rc, want 74"
    grep -q "^error: --out: $work/ro/out: cannot write there: Permission denied" "$work/err" || fail "message: $(cat "$work/err")"
    [ -z "$(ls -A "$work/ro")" ] || fail "left: $(ls -A "$work/ro")"
    ;;
  sweep_resume_is_byte_identical)
    # Killed after its 2nd finished case (the shard's 1st of 2; deterministic), resumed: the same bytes as an uninterrupted sweep,
    # serial, with -j 2, and for a shard.
    sweep_file "$work/s.yaml"
    for mode in serial j2 shard; do
      opts=() k=2; [ $mode = j2 ] && opts=(-j 2); [ $mode = shard ] && opts=(--shard 1/2) k=1
      "$xquad" sweep "$work/s.yaml" "${opts[@]}" --out "$work/$mode/ref" 2>/dev/null || fail "$mode: reference sweep"
      "$xquad" "${OLD[@]}" --out "$work/$mode/out" || fail "old run"
      old=$(snap "$work/$mode/out")
      XQUAD_TEST_KILL_AT=journaled:$k "$xquad" sweep "$work/s.yaml" "${opts[@]}" --out "$work/$mode/out" 2>/dev/null; rc=$?
      [ $rc -eq 137 ] || fail "$mode: exit $rc, want 137"
      [ "$(snap "$work/$mode/out")" = "$old" ] || fail "$mode: the killed sweep changed the folder"
      [ -s "$work/$mode/.out.sweep-staging/sweep-journal.jsonl" ] || fail "$mode: no journal: $(ls -A "$work/$mode")"
      "$xquad" "${OLD[@]}" --out "$work/$mode/other" || fail "a run beside it"  # must not clean the journal away
      "$xquad" sweep "$work/s.yaml" "${opts[@]}" --out "$work/$mode/out" --resume 2>"$work/err" || fail "$mode: resume: $(cat "$work/err")"
      grep -q "$k cases finished before" "$work/err" || fail "$mode: $(cat "$work/err")"
      for f in results.csv sweep.json; do
        cmp "$work/$mode/ref/$f" "$work/$mode/out/$f" || fail "$mode: resumed $f differs"
      done
      [ "$(ls -A "$work/$mode/out" | LC_ALL=C sort | tr '\n' ' ')" = "$(ls -A "$work/$mode/ref" | LC_ALL=C sort | tr '\n' ' ')" ] ||
        fail "$mode: other files: $(ls -A "$work/$mode/out")"
      no_staging_left "$work/$mode"
      echo "ok: $mode"
    done
    ;;
  sweep_killed_at_the_swap_resumes)
    # Killed with every case finished, just before the swap: the journal is still there, and --resume ends
    # the sweep from it alone.
    sweep_file "$work/s.yaml"
    "$xquad" "${OLD[@]}" --out "$work/out" || fail "old run"
    XQUAD_TEST_KILL_AT=exchange "$xquad" sweep "$work/s.yaml" --out "$work/out" 2>/dev/null; rc=$?
    [ $rc -eq 137 ] || fail "exit $rc, want 137"
    [ -s "$work/.out.sweep-staging/sweep-journal.jsonl" ] || fail "the journal was dropped before the swap"
    "$xquad" sweep "$work/s.yaml" --out "$work/out" --resume 2>"$work/err" || fail "resume: $(cat "$work/err")"
    grep -q "4 cases finished before" "$work/err" || fail "$(cat "$work/err")"
    [ ! -e "$work/out/sweep-journal.jsonl" ] || fail "the journal is in the results"
    no_staging_left "$work"
    ;;
  sweep_resume_from_another_folder_and_build)
    # The base named relatively, through a link: run from $work, resumed from / with the sweep's full path.
    ln -s "$SCENARIOS/paper" "$work/paper" && sweep_file "$work/s.yaml" && sed -i "s|^base: .*|base: paper/constant.yaml|" "$work/s.yaml"
    (cd "$work" && XQUAD_TEST_KILL_AT=journaled:1 "$xquad" sweep s.yaml --out out 2>/dev/null); [ $? -eq 137 ] || fail "kill"
    # The build is named by the linker's build IDs of the executable and of libxquad, read from the loaded objects.
    journal="$work/.out.sweep-staging/sweep-journal.jsonl"
    lib=$(ldd "$xquad" | awk '/libxquad/ {print $3}')
    for object in "$xquad" "$lib"; do
      id=$(readelf -n "$object" | awk '/Build ID:/ {print $3}')
      [ -n "$id" ] && grep -q "\"version\":\"[^\"]*$id" "$journal" ||
        fail "the journal does not name $object's build ID '$id': $(head -c 300 "$journal")"
    done
    # Another build refuses to resume it: the same program under another build ID (what a relink writes), and one
    # with no ID at all, which is known by its file's hash instead.
    cp "$xquad" "$work/xquad2" && cp "$xquad" "$work/xquad3"
    printf '\004\000\000\000\024\000\000\000\003\000\000\000GNU\000xxxxxxxxxxxxxxxxxxxx' >"$work/id"  # 20 bytes of 'x'
    objcopy --update-section .note.gnu.build-id="$work/id" "$work/xquad2" || fail "objcopy: another build ID"
    objcopy --remove-section .note.gnu.build-id "$work/xquad3" || fail "objcopy: no build ID"
    for other in xquad2 xquad3; do
      (cd / && XQUAD_DATA_DIR="$SCENARIOS/.." "$work/$other" sweep "$work/s.yaml" --out "$work/out" --resume 2>"$work/err"); rc=$?
      [ $rc -eq 2 ] || fail "$other: exit $rc, want 2: $(cat "$work/err")"
      grep -q "^error: --resume: $work/out: the sweep changed since its interrupted run (another xquad build ran it" "$work/err" ||
        fail "$other: message: $(cat "$work/err")"
    done
    (cd / && "$xquad" sweep "$work/s.yaml" --out "$work/out" --resume 2>"$work/err") || fail "resume from /: $(cat "$work/err")"
    grep -q "1 cases finished before" "$work/err" || fail "$(cat "$work/err")"
    # Without a build ID the file's hash tells builds apart: an identical copy resumes, a copy one byte longer does not.
    cp "$work/xquad3" "$work/xquad4" && cp "$work/xquad3" "$work/xquad5" && printf 'x' >>"$work/xquad5"
    export XQUAD_DATA_DIR="$SCENARIOS/.."
    (cd "$work" && XQUAD_TEST_KILL_AT=journaled:1 "$work/xquad3" sweep s.yaml --out noid 2>/dev/null); [ $? -eq 137 ] || fail "kill (no ID)"
    (cd "$work" && "$work/xquad5" sweep s.yaml --out noid --resume 2>"$work/err"); rc=$?
    [ $rc -eq 2 ] && grep -q "another xquad build ran it" "$work/err" || fail "no ID, other file: exit $rc: $(cat "$work/err")"
    (cd "$work" && "$work/xquad4" sweep s.yaml --out noid --resume 2>"$work/err") || fail "no ID, same file: $(cat "$work/err")"
    grep -q "1 cases finished before" "$work/err" || fail "no ID, same file: $(cat "$work/err")"
    ;;
  sweep_resume_refuses_a_changed_sweep)
    sweep_file "$work/s.yaml"
    XQUAD_TEST_KILL_AT=journaled:1 "$xquad" sweep "$work/s.yaml" --out "$work/out" 2>/dev/null; [ $? -eq 137 ] || fail "kill"
    sed -i 's/csens: \[0, 0.18\]/csens: [0, 0.15]/' "$work/s.yaml"
    "$xquad" sweep "$work/s.yaml" --out "$work/out" --resume 2>"$work/err"; rc=$?
    [ $rc -eq 2 ] || fail "exit $rc, want 2"
    grep -q "^error: --resume: $work/out: the sweep changed since its interrupted run (grid was '[^']*0.18[^']*', is '[^']*0.15[^']*'" "$work/err" &&
      grep -q "run it without --resume to start over (its 1 finished cases are then discarded)" "$work/err" ||
      fail "message: $(cat "$work/err")"
    [ -s "$work/.out.sweep-staging/sweep-journal.jsonl" ] || fail "the refusal lost the journal"
    "$xquad" sweep "$work/s.yaml" --out "$work/out" 2>"$work/err" || fail "a fresh start: $(cat "$work/err")"
    grep -q "discarding 1 finished cases" "$work/err" || fail "no note of the discarded cases: $(cat "$work/err")"
    ;;
  sweep_lock_refuses_a_second_sweep)
    # The first sweep stops itself (SIGSTOP) after its first finished case: it holds the lock, deterministically.
    sweep_file "$work/s.yaml"
    XQUAD_TEST_STOP_AT=journaled:1 "$xquad" sweep "$work/s.yaml" --out "$work/out" 2>/dev/null & pid=$!
    for _ in $(seq 600); do [ "$(awk '{print $3}' /proc/$pid/stat 2>/dev/null)" = T ] && break; sleep 0.05; done
    [ "$(awk '{print $3}' /proc/$pid/stat 2>/dev/null)" = T ] || { kill -KILL $pid; fail "the first sweep did not stop"; }
    "$xquad" sweep "$work/s.yaml" --out "$work/out" --resume 2>"$work/err"; rc=$?
    kill -KILL $pid; wait $pid 2>/dev/null
    [ $rc -eq 74 ] || fail "exit $rc, want 74: $(cat "$work/err")"
    grep -q "^error: --out: $work/out: another xquad process is writing this folder" "$work/err" || fail "message: $(cat "$work/err")"
    # Killed, the first sweep holds nothing: the lock went with it, and its case comes back.
    "$xquad" sweep "$work/s.yaml" --out "$work/out" --resume 2>"$work/err" || fail "resume after the kill: $(cat "$work/err")"
    grep -q "1 cases finished before" "$work/err" || fail "$(cat "$work/err")"
    ;;
  sweep_random_kills_then_resume)
    # 6 times: resume, wait for one more finished case, SIGKILL at a seeded moment up to 20% of a whole sweep's
    # time later. Then resume to the end: the same bytes as an uninterrupted sweep.
    sweep_file "$work/s.yaml" 20 && sed -i 's/csens: \[0, 0.18\]/csens: [0, 0.1, 0.15, 0.18, 0.2, 0.25]/' "$work/s.yaml"
    start=$(date +%s%N); "$xquad" sweep "$work/s.yaml" -j 2 --out "$work/ref" 2>/dev/null || fail "reference sweep"
    span_ms=$((($(date +%s%N) - start) / 1000000)) log=""
    j="$work/.out.sweep-staging/sweep-journal.jsonl"
    cases_done() { [ -s "$j" ] && echo $(($(wc -l < "$j") - 1)) || echo 0; }
    for delay in $(awk -v span="$span_ms" 'BEGIN { srand(6); for (i = 0; i < 6; ++i) printf "%.3f\n", 0.2 * rand() * span / 1000 }'); do
      before=$(cases_done)
      "$xquad" sweep "$work/s.yaml" -j 2 --out "$work/out" --resume 2>/dev/null & pid=$!
      while kill -0 $pid 2>/dev/null && [ "$(cases_done)" -le "$before" ]; do sleep 0.02; done
      sleep "$delay"; kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null
      # Never a half result: no folder yet, or the whole sweep.
      [ ! -e "$work/out" ] || cmp -s "$work/ref/results.csv" "$work/out/results.csv" || fail "after ${delay}s: a partial result folder"
      log="$log $([ -e "$work/out" ] && echo done || cases_done)"
      [ -e "$work/out" ] && break
    done
    "$xquad" sweep "$work/s.yaml" -j 2 --out "$work/out" --resume 2>"$work/err" || fail "the last resume: $(cat "$work/err")"
    for f in results.csv sweep.json sweep_plot.csv sweep_plot.gp; do cmp "$work/ref/$f" "$work/out/$f" || fail "$f differs"; done
    echo "ok: cases in the journal after each kill:$log (of 12); last resume: $(grep -o '[0-9]* cases finished before' "$work/err" || echo 'nothing to resume')"
    ;;
  *) fail "unknown check" ;;
esac
echo "ok: $check"
