#!/bin/sh
# The explorer page's size for every motion of a folder (the target: a
# bandai-1 clip's page <= 300 KB, docs/explorer.md):
#   bench/explore/page_sizes.sh build/dyncomic ../shared/data/bandai-1/data
# prints each page's bytes, then the count, median and maximum.
set -eu
exe=$1
folder=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for motion in "$folder"/*.bvh; do
  "$exe" explore "$motion" -o "$out/page.html" 2>/dev/null
  printf '%s %s\n' "$(wc -c < "$out/page.html")" "$(basename "$motion")"
done | sort -n > "$out/sizes"
cat "$out/sizes"
awk '{ size[NR] = $1 } END {
  printf "%d pages: median %.0f KB, max %.0f KB\n", NR, size[int((NR + 1) / 2)] / 1024, size[NR] / 1024
}' "$out/sizes"
