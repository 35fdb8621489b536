# Tree stage benchmarks and reports (see docs/method.md):
# - tree_bench (Google Benchmark): pose complexity, snapshots and whole
#   trees on real data;
# - tree_calibration FILE.bvh...: the calibration and accuracy report;
# - tree_balance FILE.bvh...: depth, build time, the balance of the
#   comics of k panels and the default comic's panel count;
# - tree_criteria FILE.bvh...: candidate merge criteria side by side;
# - time_tree.sh: /usr/bin/time -v on `dyncomic tree` for a 10-minute 120 fps
#   motion and its eighth (speed, memory and growth targets);
# - long_motions.sh: the 10-minute and 1-hour motions' balance, default comics
#   and build times against their bounds.
add_executable(tree_calibration tree_calibration.cpp)
target_link_libraries(tree_calibration PRIVATE dyncomic::tree)

add_executable(tree_bench tree_bench.cpp)
target_link_libraries(tree_bench PRIVATE dyncomic::tree benchmark::benchmark)
target_compile_definitions(tree_bench PRIVATE DYNCOMIC_SHARED_DATA="${DYNCOMIC_SHARED_DATA}")

add_executable(tree_balance tree_balance.cpp)
target_link_libraries(tree_balance PRIVATE dyncomic::pipeline)

add_executable(tree_criteria merge_criteria.cpp)
target_link_libraries(tree_criteria PRIVATE dyncomic::pipeline)
