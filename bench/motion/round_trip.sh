#!/bin/sh
# Every real motion of ../shared/data exported by `assimp export` to glTF 2.0,
# GLB and ASCII FBX and read back: positions against the BVH's (the largest
# error over every frame and joint, x body height; target < 1e-4) and the
# snapshot tree. The suite runs seven of them (every folder, every skeleton
# kind, and the two FBX exports off near gimbal lock); this runs all, through
# the same test.
#
# usage: bench/motion/round_trip.sh [BUILD_DIR]   (default: build)
set -eu
cd "$(dirname "$0")/../.."
build=${1:-build}
log=/tmp/dyncomic-round-trip.log
DYNCOMIC_ROUND_TRIP_ALL=1 "$build/tests/cli/cli_tests" \
  --gtest_filter=FormatInput.RealMotionsExportedByAssimpReadBackAsTheBvh >"$log" 2>&1 || status=$?
grep -c '^\[ round trip \]' "$log" | sed 's/^/exports read back: /'
for format in gltf2 glb2 fbxa; do
  grep "^\[ round trip \].* $format:" "$log" |
    awk -v f=$format '{ e = $9 + 0; if (e > m) { m = e; w = $5 } } END { printf "%-6s largest error %.3g x body height (%s)\n", f, m, w }'
done
tail -1 "$log"
exit ${status:-0}
