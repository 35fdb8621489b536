#!/bin/sh
# fuzz/merge.sh [TARGET...]: keeps what a campaign found. Adds to
# fuzz/corpus/TARGET the inputs of the campaign's corpus
# ($FUZZ_BUILD/corpus/TARGET, as fuzz/run.sh leaves it) that reach coverage
# the kept corpus does not (libFuzzer's -merge=1, which names them by their
# SHA-1), so that the next campaign, on any machine, starts where this one
# stopped; the replay tests then run them too. A corpus that grew from the
# real motions of ../shared/data (fuzz/run.sh marks it) is refused: those
# are not ours to copy; run such campaigns with FUZZ_SHARED_SEEDS=0.
# Kept inputs are cut to MAX_LEN bytes (default 4096; libFuzzer judges them
# so cut), which keeps the corpora small in the repository and quick to
# replay. Prints, per target, the files and bytes kept before and after.
set -eu
cd "$(dirname "$0")/.."
build=${FUZZ_BUILD:-build-fuzz}
max_len=${MAX_LEN:-4096}
all="bvh npy npz poses_json skeleton_json assimp layout template length notes manifest cut comic"
targets=${*:-$all}
for t in $targets; do
  found="$build/corpus/$t"
  kept="fuzz/corpus/$t"
  [ -d "$found" ] || { echo "$t: no campaign corpus in $found"; continue; }
  if [ -e "$found.from-shared-data" ]; then
    echo "$t: refused: $found grew from the real motions (rerun with FUZZ_SHARED_SEEDS=0)"
    continue
  fi
  before="$(ls "$kept" | wc -l) files, $(du -sb "$kept" | cut -f1) bytes"
  ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
    "$build/fuzz/fuzz_$t" -merge=1 -max_len="$max_len" -timeout=30 -rss_limit_mb=2560 \
      "$kept" "$found" >"$build/logs/$t.merge.log" 2>&1
  echo "$t: $before -> $(ls "$kept" | wc -l) files, $(du -sb "$kept" | cut -f1) bytes"
done
