#!/bin/sh
# The publishing target (bench/README.md): the a4-storyboard PDF of a 10-minute 120 fps motion, tree
# included, within 30 s on this machine. Times the real command end to end
# (reading, tree, plan, pages), then the library stages.
#
# usage: bench/render/bench_comic.sh [BUILD_DIR]   (default: build)
# needs: ../shared/data, python3, poppler-utils (pdfinfo); hyperfine if installed
set -eu
cd "$(dirname "$0")/../.."
build=${1:-build}
motion=/tmp/dyncomic-bench-10min.bvh
# cmu-131's three clips (3,343 frames at 120 fps) 22 times: 73,546 frames, 10.2 minutes.
[ -f "$motion" ] || python3 bench/concat_bvh.py "$motion" ../shared/data/cmu-131/*.bvh --repeat 22
echo "motion: $motion ($(stat -c %s "$motion") bytes, $(grep -m1 Frames: "$motion"), 120 fps)"
out=/tmp/dyncomic-bench-10min.pdf
if "$build/dyncomic" comic --help 2>/dev/null | grep -q -- "--layout"; then
  for mode in "" "--panels 990"; do
    rm -f "$out"
    start=$(date +%s.%N)
    # shellcheck disable=SC2086
    /usr/bin/time -f "peak memory %M KiB" "$build/dyncomic" comic "$motion" -o "$out" --layout a4-storyboard $mode
    end=$(date +%s.%N)
    echo "dyncomic comic ${mode:-(default comic)}: $(python3 -c "print(f'{$end - $start:.2f}')") s wall," \
         "$(pdfinfo "$out" | sed -n 's/^Pages: *//p') pages (target: 30 s)"
  done
else
  echo "dyncomic comic cannot write pages yet: timing the library stages only"
fi
"$build/bench/render/render_bench" "$motion"
