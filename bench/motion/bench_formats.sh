#!/bin/sh
# Reading a 20-minute motion as BVH, glTF, GLB and .npy (the target: no
# format reads slower than 3x the BVH path), through the library
# (formats_bench) and the command (`dyncomic poses --every 1000000`, which
# reads and poses everything and writes one frame).
#
# usage: bench/motion/bench_formats.sh [BUILD_DIR]   (default: build)
# needs: ../shared/data, python3, assimp-utils; hyperfine for the command timings
set -eu
cd "$(dirname "$0")/../.."
build=${1:-build}
tmp=/tmp/dyncomic-bench-formats
mkdir -p "$tmp"
bvh=$tmp/long20.bvh
# cmu-131 x 45: 150,435 frames at 120 fps = 20.9 minutes.
[ -f "$bvh" ] || python3 bench/concat_bvh.py "$bvh" ../shared/data/cmu-131/*.bvh --repeat 45
[ -f "$tmp/long20.gltf" ] || assimp export "$bvh" "$tmp/long20.gltf" -fgltf2 >/dev/null
[ -f "$tmp/long20.glb" ] || assimp export "$bvh" "$tmp/long20.glb" -fglb2 >/dev/null
[ -f "$tmp/long20.npy" ] || "$build/bench/motion/make_npy" "$bvh" "$tmp/long20.npy" "$tmp/long20.skeleton.json"
ls -l "$bvh" "$tmp"/long20.gltf "$tmp"/long20.bin "$tmp"/long20.glb "$tmp"/long20.npy
"$build/bench/motion/formats_bench" "$bvh" "$tmp/long20.gltf" "$tmp/long20.glb" "$tmp/long20.npy" \
  "$tmp/long20.skeleton.json" --benchmark_format=json --benchmark_out="$tmp/formats.json" \
  --benchmark_out_format=json >/dev/null
python3 - "$tmp/formats.json" <<'PY'
import json, sys
runs = {b["name"].split("/")[1]: b["real_time"] for b in json.load(open(sys.argv[1]))["benchmarks"]}
bvh = runs["bvh"]
for name, ms in runs.items():
    print(f"load_motion {name:5s} {ms:8.1f} ms   {ms / bvh:4.2f}x the BVH path (target <= 3x)")
PY
if command -v hyperfine >/dev/null; then
  hyperfine --warmup 1 --runs 5 --export-json "$tmp/cli.json" \
    "$build/dyncomic poses $bvh --every 1000000 -o /dev/null" \
    "$build/dyncomic poses $tmp/long20.gltf --every 1000000 -o /dev/null" \
    "$build/dyncomic poses $tmp/long20.glb --every 1000000 -o /dev/null" \
    "$build/dyncomic poses $tmp/long20.npy --skeleton $tmp/long20.skeleton.json --every 1000000 -o /dev/null" >/dev/null
  python3 - "$tmp/cli.json" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["results"]
bvh = runs[0]["median"]
for r in runs:
    print(f"dyncomic poses {r['command'].split()[2].rsplit('.', 1)[1]:5s} {r['median']*1000:8.1f} ms   {r['median'] / bvh:4.2f}x")
PY
fi
for f in "$bvh" "$tmp/long20.gltf" "$tmp/long20.npy"; do
  extra=""; [ "${f##*.}" = npy ] && extra="--skeleton $tmp/long20.skeleton.json"
  peak=$(/usr/bin/time -f %M "$build/dyncomic" poses "$f" $extra --every 1000000 -o /dev/null 2>&1 >/dev/null | tail -1)
  echo "peak memory reading $(basename "$f"): $((peak / 1024)) MiB"
done
