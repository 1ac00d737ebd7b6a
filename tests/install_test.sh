#!/usr/bin/env bash
# The path a newcomer takes: install xquad into a prefix, build the example plug-in against the installed package
# only, and run its scenario with the installed binary from a folder that is neither the checkout nor the prefix;
# render a short run with it.
#   install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work/elsewhere"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src/examples/custom_controller" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/example" >/dev/null
cd "$work/elsewhere"
unset XQUAD_DATA_DIR
xq="$work/prefix/bin/xquad"
# The installed binary finds its data: the default run and a shipped scenario by its relative name.
"$xq" run --out default -q
"$xq" run scenarios/paper/sine.yaml --out sine -q
cp "$src/examples/custom_controller/lqr_sine.yaml" .
"$xq" run lqr_sine.yaml --plugin "$work/example/libexample_lqr.so" --out lqr -q
for run in default sine lqr; do
  grep -q '"status": "ok"' "$run/summary.json" || { echo "install_test: $run did not end ok"; exit 1; }
done
grep -q '"type": "example_lqr"' lqr/summary.json || { echo "install_test: lqr did not run example_lqr"; exit 1; }
# The installed binary draws through the installed render module (LIBDIR/xquad/xquad_render.so), and loads none of
# the render stack until it does.
[ -n "$(find "$work/prefix" -path '*/xquad/xquad_render.so')" ] || { echo "install_test: no xquad/xquad_render.so"; exit 1; }
if ldd "$xq" | grep -E 'libOSMesa|libLLVM|libfreetype|libfontconfig|libpng'; then
  echo "install_test: the installed xquad links the render stack"; exit 1
fi
"$xq" render --help >/dev/null
"$xq" run --set duration_s=0.5 --out tiny -q
"$xq" render tiny --fps 10 --width 64 --height 48 2>/dev/null
[ -s tiny/video.mp4 ] && [ -s tiny/frames/frame_00000.png ] || { echo "install_test: the installed xquad did not render"; exit 1; }
echo "install_test: ok ($(grep -m1 max_abs_error_rad lqr/summary.json | tr -d ' ,'))"
