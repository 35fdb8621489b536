#!/bin/sh
# The memory bound of docs/limits.md: the default comic of a one-hour 120 fps
# motion (432,000 frames) within 2 GiB of peak memory (resident set, as
# /usr/bin/time -v reports it), reading, tree, plan and pages included.
#
# usage: bench/render/hour_comic_memory.sh [BUILD_DIR]   (default: build)
# needs: ../shared/data (cmu-131), python3, GNU time (/usr/bin/time).
# Runs at nice 19 (it takes minutes of CPU); exits 1 when the bound fails.
# The motion is made under $TMPDIR (never in the repository) with
# bench/concat_bvh.py: cmu-131's three clips × 130, cut to 432,000 frames.
set -eu
cd "$(dirname "$0")/../.."
build=${1:-build}
work=${TMPDIR:-/tmp}/dyncomic-hour-comic
mkdir -p "$work"
motion=$work/cmu131_432000.bvh
limit_kib=$((2 * 1024 * 1024))
if [ ! -f "$motion" ]; then
  python3 bench/concat_bvh.py "$motion.full" ../shared/data/cmu-131/*.bvh --repeat 130 >&2
  python3 - "$motion.full" "$motion" 432000 <<'PY'
import sys
head, _, motion = open(sys.argv[1]).read().partition("MOTION")
lines = motion.strip("\n").split("\n")
keep = int(sys.argv[3])
open(sys.argv[2], "w").write(head + "MOTION\n" + "Frames: %d\n" % keep + lines[1] + "\n" +
                             "\n".join(lines[2:2 + keep]) + "\n")
PY
  rm -f "$motion.full"
fi
echo "motion: $motion ($(stat -c %s "$motion") bytes, $(grep -m1 Frames: "$motion"), 120 fps)"
out=$work/hour.pdf
rm -f "$out"
nice -n 19 /usr/bin/time -v "$build/dyncomic" comic "$motion" -o "$out" 2>"$work/time.txt"
peak=$(sed -n 's/^\tMaximum resident set size (kbytes): //p' "$work/time.txt")
cpu=$(sed -n -e 's/^\tUser time (seconds): //p' -e 's/^\tSystem time (seconds): //p' "$work/time.txt" |
      awk '{s += $1} END {print s}')
echo "default comic of 432,000 frames: $(pdfinfo "$out" 2>/dev/null | sed -n 's/^Pages: *//p') pages," \
     "peak memory $peak KiB (limit $limit_kib KiB), CPU $cpu s"
[ "$peak" -le "$limit_kib" ] || { echo "FAILED: over the limit" >&2; exit 1; }
