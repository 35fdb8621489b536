#!/usr/bin/env bash
# The snapshot tree of long captures (docs/method.md, "Balance at any length"):
# builds a 10-minute and a 1-hour 120 fps motion from the cmu-131 clips and
# checks, with tree_balance and the real command,
#   - on both: depth at most 4·log2(leaves), and the largest panel of the comic
#     of k panels (§6.1) at most 3/k of the frames for k = 2, 4, ..., 64;
#   - the default comic's panel count grows with duration without cliffs: from
#     10 minutes to one hour by at most 8×, and every prefix of the hour from
#     2 minutes on within a factor 2 of the 10 minutes' panels per minute;
#   - the tree of the hour in at most 8× the CPU time of the 10 minutes'.
# Exits 1 when a bound fails.
#
# usage: bench/tree/long_motions.sh [BUILD_DIR]   (default: build; build Release)
# The motions are made under /tmp (never in the repository) with
# bench/concat_bvh.py: the three clips × 22 (73,546 frames, 10.2
# minutes) and × 128 cut to its first 425,790 frames (59.1 minutes).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
shared="$root/../shared"
work="${TMPDIR:-/tmp}/tree_bench"
mkdir -p "$work"

ten="$work/cmu131_10min.bvh"
hour="$work/cmu131_1hour.bvh"
if [[ ! -f "$ten" ]]; then
  python3 "$root/bench/concat_bvh.py" "$ten" "$shared"/data/cmu-131/*.bvh --repeat 22 >&2
fi
if [[ ! -f "$hour" ]]; then
  python3 "$root/bench/concat_bvh.py" "$hour.full" "$shared"/data/cmu-131/*.bvh --repeat 128 >&2
  python3 - "$hour.full" "$hour" 425790 <<'EOF'
import re, sys
text = open(sys.argv[1]).read()
head, _, motion = text.partition("MOTION")
lines = motion.strip("\n").split("\n")
keep = int(sys.argv[3])
open(sys.argv[2], "w").write(head + "MOTION\n" + "Frames: %d\n" % keep + lines[1] + "\n" +
                             "\n".join(lines[2:2 + keep]) + "\n")
EOF
  rm "$hour.full"
fi

status=0
balance="$build/bench/tree/tree_balance"
"$balance" --check "$ten" | tee "$work/balance_10min.txt" || status=1
"$balance" --check --prefix-minutes 1,2,5,10,20,30,45 "$hour" | tee "$work/balance_1hour.txt" ||
  status=1

# The real command, as a user runs it: wall and CPU time, peak memory.
timed() {  # timed FILE → "wall-seconds cpu-seconds kilobytes"
  /usr/bin/time -f "%e %U %S %M" -o "$work/time.txt" "$build/dyncomic" tree "$1" >&2
  read -r wall user system kb < "$work/time.txt"
  python3 -c "print($wall, round($user + $system, 2), $kb)"
}
read -r ten_wall ten_cpu ten_kb < <(timed "$ten")
read -r hour_wall hour_cpu hour_kb < <(timed "$hour")
echo "dyncomic tree, 10 minutes: ${ten_wall} s wall, ${ten_cpu} s CPU, peak ${ten_kb} kB"
echo "dyncomic tree, 1 hour:     ${hour_wall} s wall, ${hour_cpu} s CPU, peak ${hour_kb} kB"

python3 - "$work/balance_10min.txt" "$work/balance_1hour.txt" "$ten_cpu" "$hour_cpu" <<'EOF' ||
import re, sys
def rows(path):
    out = []
    for line in open(path):
        m = re.search(r"([\d.]+) s, \d+ leaves.*built in [\d.]+ s \(([\d.]+) s CPU\).*default comic (\d+) panels", line)
        if m:
            out.append((float(m.group(1)), float(m.group(2)), int(m.group(3))))
    return out
ten = rows(sys.argv[1])[-1]
hour_rows = rows(sys.argv[2])
hour = hour_rows[-1]
ok = True
def verdict(name, good):
    global ok
    print(("PASS " if good else "FAIL ") + name)
    ok = ok and good
growth = hour[2] / ten[2]
verdict("default comic: %d panels for 10 minutes, %d for one hour (%.2fx for %.2fx the duration), at most 8x"
        % (ten[2], hour[2], growth, hour[0] / ten[0]), growth <= 8)
density = ten[2] / ten[0]
for seconds, _, panels in hour_rows:
    if seconds < 120:
        continue
    d = panels / seconds
    verdict("first %.0f s: %d panels, %.2f per minute against %.2f for the 10 minutes (within 2x)"
            % (seconds, panels, 60 * d, 60 * density), 0.5 <= d / density <= 2)
cpu_ratio = float(sys.argv[4]) / float(sys.argv[3])
verdict("dyncomic tree: one hour in %.2fx the CPU time of 10 minutes, at most 8x" % cpu_ratio, cpu_ratio <= 8)
tree_ratio = hour[1] / ten[1]
verdict("build_snapshot_tree: one hour in %.2fx the CPU time of 10 minutes, at most 8x" % tree_ratio,
        tree_ratio <= 8)
sys.exit(0 if ok else 1)
EOF
  status=1
exit $status
