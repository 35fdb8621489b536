#!/bin/sh
# fuzz/run.sh SECONDS [TARGET...]: builds the fuzz targets (Clang, libFuzzer,
# ASan + UBSan; a build tree of its own, $FUZZ_BUILD or build-fuzz) and runs
# each (default: all of them) for SECONDS, seeded from fuzz/corpus/TARGET
# with fuzz/dict/ and, when present, the real motions of ../shared/data.
# New inputs go to $FUZZ_BUILD/corpus/TARGET, crashes, leaks and timeouts
# to $FUZZ_BUILD/artifacts/TARGET; each target's log is
# $FUZZ_BUILD/logs/TARGET.log. Prints one line per target (executions,
# edges covered, corpus size) and exits non-zero if any target found
# something. FUZZ_TIMEOUT (s, default 5): an input that runs longer is a
# finding; FUZZ_NICE: run at nice 19 (for long campaigns beside other work);
# FUZZ_SHARED_SEEDS=0: leave the real motions out (a campaign whose corpus
# fuzz/merge.sh is to keep in the repository: what grew from them is theirs,
# and marked so, and is never kept); FUZZ_SEED=N: libFuzzer's -seed, so that
# a short run tries the same inputs on every machine (CI's smoke run: what
# it finds there, a rerun with the same seed finds again).
set -eu
cd "$(dirname "$0")/.."
seconds=${1:?usage: fuzz/run.sh SECONDS [TARGET...]}
shift
build=${FUZZ_BUILD:-build-fuzz}
timeout=${FUZZ_TIMEOUT:-5}
all="bvh npy npz poses_json skeleton_json assimp layout template length notes manifest cut comic"
targets=${*:-$all}

CC=clang CXX=clang++ cmake -S . -B "$build" -DDYNCOMIC_FUZZ=ON -DDYNCOMIC_WERROR=ON \
  -DDYNCOMIC_BUILD_TESTS=OFF -DDYNCOMIC_BUILD_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g" >/dev/null
build_targets=""
for t in $targets; do build_targets="$build_targets fuzz_$t"; done
# shellcheck disable=SC2086
cmake --build "$build" -j2 --target $build_targets

dict_of() {
  case $1 in
    comic) echo bvh ;;
    poses_json | skeleton_json) echo json ;;
    *) echo "$1" ;;
  esac
}
# Real captures, read only (never copied into the repository): the first
# 48 KB of a few (the hierarchy and the frames that fit; the reader keeps
# the complete frames of a short file, with a warning).
shared_seeds() {
  shared=../shared/data
  [ -d "$shared" ] || return 0
  [ "${FUZZ_SHARED_SEEDS:-1}" = 0 ] && return 0
  case $1 in
    bvh | comic) ;;
    *) return 0 ;;
  esac
  mkdir -p "$build/shared-seeds/$1"
  for f in $(find "$shared" -name '*.bvh' | sort | head -n 8); do
    head -c 49152 "$f" >"$build/shared-seeds/$1/$(basename "$f")"
  done
}

failed=0
printf '%-14s %12s %8s %8s %s\n' target executions edges corpus result
for t in $targets; do
  work="$build/corpus/$t" artifacts="$build/artifacts/$t/" log="$build/logs/$t.log"
  mkdir -p "$work" "$artifacts" "$(dirname "$log")"
  set -- "$work" "fuzz/corpus/$t"
  shared_seeds "$t"
  if [ -d "$build/shared-seeds/$t" ] && [ "${FUZZ_SHARED_SEEDS:-1}" != 0 ]; then
    set -- "$@" "$build/shared-seeds/$t"
    # What this corpus holds may now be pieces of the real motions.
    touch "$build/corpus/$t.from-shared-data"
  fi
  nice_cmd=""
  [ -n "${FUZZ_NICE:-}" ] && nice_cmd="nice -n 19"
  seed=""
  [ -n "${FUZZ_SEED:-}" ] && seed="-seed=$FUZZ_SEED"
  result=ok
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
  LSAN_OPTIONS=suppressions=fuzz/lsan.supp \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    $nice_cmd "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout="$timeout" \
      -rss_limit_mb=2560 -print_final_stats=1 -report_slow_units=1 $seed \
      -dict="fuzz/dict/$(dict_of "$t").dict" -artifact_prefix="$artifacts" "$@" \
      >"$log" 2>&1 || { result="FOUND (see $log)"; failed=1; }
  stats=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
  execs=$(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}')
  edges=$(echo "$stats" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
  corpus=$(echo "$stats" | sed -n 's/.* corp: \([0-9]*\).*/\1/p')
  printf '%-14s %12s %8s %8s %s\n' "$t" "${execs:-?}" "${edges:-?}" "${corpus:-?}" "$result"
done
exit $failed
