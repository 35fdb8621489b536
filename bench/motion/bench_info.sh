#!/bin/sh
# `dyncomic info` against `assimp info` on a long real motion (the reading target of bench/README.md:
# at least 5x faster, peak memory under 10x the file size).
#
# usage: bench/motion/bench_info.sh [BUILD_DIR]   (default: build)
# needs: ../shared/data, python3, assimp-utils, hyperfine (Debian packages)
set -eu
cd "$(dirname "$0")/../.."
build=${1:-build}
motion=/tmp/dyncomic-bench-cmu131x10.bvh
[ -f "$motion" ] || python3 bench/concat_bvh.py "$motion" ../shared/data/cmu-131/*.bvh --repeat 10
size=$(stat -c %s "$motion")
echo "motion: $motion ($size bytes, $(grep -m1 Frames: "$motion"))"
hyperfine --warmup 2 --runs 15 --export-json /tmp/dyncomic-bench-info.json \
  "$build/dyncomic info $motion" "assimp info $motion" >/dev/null
python3 - "$size" <<'PY'
import json, sys
runs = {r["command"].split()[0].split("/")[-1]: r for r in json.load(open("/tmp/dyncomic-bench-info.json"))["results"]}
d, a = runs["dyncomic"]["median"], runs["assimp"]["median"]
size = int(sys.argv[1])
print(f"dyncomic info: {d*1000:.1f} ms median ({size/d/1e6:.0f} MB/s)")
print(f"assimp info:   {a*1000:.1f} ms median ({size/a/1e6:.0f} MB/s)")
print(f"speed-up: {a/d:.1f}x (target >= 5x)")
PY
peak=$(/usr/bin/time -f %M "$build/dyncomic" info "$motion" 2>&1 >/dev/null | tail -1)
echo "dyncomic info peak memory: $((peak / 1024)) MiB = $(python3 -c "print(round($peak*1024/$size, 1))")x the file (target < 10x)"
peak=$(/usr/bin/time -f %M "$build/dyncomic" poses "$motion" -o /dev/null 2>&1 >/dev/null | tail -1)
echo "dyncomic poses (all frames posed, JSON written) peak memory: $((peak / 1024)) MiB"
