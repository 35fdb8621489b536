#!/usr/bin/env bash
# Times `dyncomic tree` on a 10-minute 120 fps motion and on its first eighth
# with /usr/bin/time -v, and checks the tree's speed targets (bench/README.md):
#   - the 10-minute tree in under 20 s with a peak memory under 1 GB;
#   - near-linear growth: 8× the frames in at most 12× the time.
#
# usage: bench/tree/time_tree.sh [BUILD_DIR]   (default: build)
# The motions are made under /tmp (never in the repository) from the cmu-131
# clips with bench/concat_bvh.py; 22 repeats of the three clips give
# 73,546 frames (10.2 minutes at 120 fps).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
dyncomic="$build/dyncomic"
shared="$root/../shared"
work="${TMPDIR:-/tmp}/tree_bench"
mkdir -p "$work"

long="$work/cmu131_10min.bvh"
eighth="$work/cmu131_10min_eighth.bvh"
if [[ ! -f "$long" ]]; then
  python3 "$root/bench/concat_bvh.py" "$long" "$shared"/data/cmu-131/*.bvh --repeat 22 >&2
fi
if [[ ! -f "$eighth" ]]; then
  # The first eighth of the frames of the same motion.
  python3 - "$long" "$eighth" <<'EOF'
import re, sys
text = open(sys.argv[1]).read()
head, _, motion = text.partition("MOTION")
lines = motion.strip("\n").split("\n")
frames = int(re.search(r"Frames:\s*(\d+)", lines[0]).group(1))
keep = frames // 8
open(sys.argv[2], "w").write(head + "MOTION\n" + "Frames: %d\n" % keep + lines[1] + "\n" +
                             "\n".join(lines[2:2 + keep]) + "\n")
EOF
fi

run() {  # run FILE → prints "wall-seconds cpu-seconds kilobytes"
  local log="$work/time.log"
  /usr/bin/time -v "$dyncomic" tree "$1" --json "$work/tree.json" > "$work/summary.txt" 2> "$log"
  cat "$work/summary.txt" >&2
  local wall user system rss
  wall=$(grep "Elapsed (wall clock)" "$log" | awk '{print $NF}')
  user=$(grep "User time (seconds)" "$log" | awk '{print $NF}')
  system=$(grep "System time (seconds)" "$log" | awk '{print $NF}')
  rss=$(grep "Maximum resident set size" "$log" | awk '{print $NF}')
  # m:ss.ss → seconds
  python3 -c "w='$wall'.split(':'); print(sum(float(x) * 60 ** i for i, x in enumerate(reversed(w))), round($user + $system, 2), $rss)"
}

read -r long_s long_cpu long_kb < <(run "$long")
read -r eighth_s eighth_cpu eighth_kb < <(run "$eighth")
# Growth is judged on CPU time, which other jobs on the machine disturb less.
ratio=$(python3 -c "print(round($long_cpu / $eighth_cpu, 2))")
echo "10-minute motion: ${long_s} s wall, ${long_cpu} s CPU, peak ${long_kb} kB"
echo "its first eighth: ${eighth_s} s wall, ${eighth_cpu} s CPU, peak ${eighth_kb} kB"
echo "8x the frames took ${ratio}x the CPU time ($(python3 -c "print(round($long_s / $eighth_s, 2))")x the wall time)"
python3 - "$long_s" "$long_kb" "$ratio" <<'EOF'
import sys
seconds, kilobytes, ratio = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
ok = True
for name, good in [("under 20 s", seconds < 20), ("under 1 GB", kilobytes < 1024 * 1024),
                   ("8x frames in at most 12x time", ratio <= 12)]:
    print(("PASS " if good else "FAIL ") + name)
    ok = ok and good
sys.exit(0 if ok else 1)
EOF
