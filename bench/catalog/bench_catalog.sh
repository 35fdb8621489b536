#!/usr/bin/env bash
# Benchmarks of `dyncomic catalog` (docs/catalog.md):
#  1. bandai-1 (174 files) cold (--no-cache) with -j 1 and -j 2: wall and CPU
#     time, the 1 → 2 core scaling;
#  2. the same warm (a filled cache);
#  3. a 2,000-motion library made here, in a temporary folder, from copies of
#     the real files, each with a harmless change (a comment-free change of
#     its Frame Time in the last digits, so every file hashes differently and
#     the cache cannot merge them): cold with -j 2, peak memory.
# Wall and CPU times and peak memory come from /usr/bin/time (the median of
# RUNS runs, default 3), with the two ratios the targets name; with `perf`
# available, instruction counts too. Targets: 174 files cold ≤ 15 s,
# warm ≤ 20% of cold; 2,000 files ≤ 3 min and ≤ 1 GB peak; 1 → 2 cores ≥ 1.7×.
# Usage: bench/catalog/bench_catalog.sh [BUILD] [DATA] (BUILD default build,
# DATA default ../shared/data). Set DYNCOMIC_BENCH_LARGE=0 to skip step 3.
set -euo pipefail
build=${1:-build}
data=${2:-../shared/data}
exe="$build/dyncomic"
bandai="$data/bandai-1/data"
work=$(mktemp -d /tmp/dyncomic-catalog-bench.XXXXXX)
trap 'rm -rf "$work"' EXIT
export SOURCE_DATE_EPOCH=0

# run NAME ARGS...: RUNS runs (default 3; a fresh cache is not refilled),
# the median wall time, its user+sys CPU time and the largest peak memory;
# the median wall time is kept in $work/NAME.wall for the ratios.
runs=${RUNS:-3}
run() {
  local name=$1
  shift
  local n=${RUNS_THIS:-$runs} walls=() line wall cpu peak=0
  for ((r = 0; r < n; r++)); do
    /usr/bin/time -f '%e %U %S %M' -o "$work/$name.time" "$exe" catalog "$@" --quiet \
      >/dev/null 2>"$work/$name.err" || true
    read -r wall user sys kb <"$work/$name.time"
    walls+=("$wall $(echo "$user + $sys" | bc)")
    ((kb > peak)) && peak=$kb
  done
  line=$(printf '%s\n' "${walls[@]}" | sort -n | sed -n "$(((n + 1) / 2))p")
  wall=${line% *}
  cpu=${line#* }
  echo "$wall" >"$work/$name.wall"
  printf '%-28s wall %6.2f s  cpu %6.2f s  peak %6d MiB  (median of %d)\n' "$name" "$wall" \
    "$cpu" $((peak / 1024)) "$n"
}
ratio() { echo "scale=3; $(cat "$work/$1.wall") / $(cat "$work/$2.wall")" | bc; }

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
run "bandai cold -j1" "$bandai" --no-cache -j 1 -o "$work/j1.pdf"
run "bandai cold -j2" "$bandai" --no-cache -j 2 -o "$work/j2.pdf"
cmp "$work/j1.pdf" "$work/j2.pdf" && echo "-j 1 and -j 2: the same bytes"
RUNS_THIS=1 run "bandai fill cache -j2" "$bandai" --cache "$work/cache" -j 2 -o "$work/fill.pdf"
run "bandai warm -j2" "$bandai" --cache "$work/cache" -j 2 -o "$work/warm.pdf"
cmp "$work/j1.pdf" "$work/warm.pdf" && echo "cold and warm: the same bytes"
echo "warm / cold at -j 2: $(ratio "bandai warm -j2" "bandai cold -j2") (target <= 0.20)"
echo "1 -> 2 cores, cold: $(ratio "bandai cold -j1" "bandai cold -j2")x (target >= 1.7)"
if command -v perf >/dev/null && perf stat -e instructions true 2>/dev/null; then
  for j in 1 2; do
    perf stat -x, -e instructions -o "$work/perf$j" "$exe" catalog "$bandai" --no-cache -j $j \
      --quiet -o "$work/p$j.pdf" || true
    echo "instructions -j $j: $(grep instructions "$work/perf$j" | cut -d, -f1)"
  done
fi

if [[ ${DYNCOMIC_BENCH_LARGE:-1} != 0 ]]; then
  large="$work/library"
  mkdir -p "$large"
  files=("$bandai"/*.bvh)
  for ((i = 0; i < 2000; i++)); do
    src=${files[$((i % ${#files[@]}))]}
    # A harmless change: the Frame Time's last digits (1e-9 s) differ per copy.
    sed "s/^Frame Time:.*/Frame Time: 0.0333333$(printf '%04d' "$i")/" "$src" \
      >"$large/take_$(printf '%04d' "$i").bvh"
  done
  echo "2,000-motion library: $(du -sh "$large" | cut -f1)"
  RUNS_THIS=1 run "2000 cold -j2" "$large" --no-cache -j 2 -o "$work/large.pdf"
  ls -l "$work/large.pdf" | awk '{print "2,000-motion book: " $5 " bytes"}'
fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
