# Tree stage benchmarks and reports (see docs/method.md):
# - tree_bench (Google Benchmark): pose complexity, snapshots and whole
#   trees on real data;
# - tree_calibration FILE.bvh...: the calibration and accuracy report;
# - time_tree.sh: /usr/bin/time -v on `dyncomic tree` for a 10-minute 120 fps
#   motion and its eighth (the speed, memory and growth targets of bench/README.md).
add_executable(tree_calibration tree_calibration.cpp)
target_link_libraries(tree_calibration PRIVATE dyncomic::tree)

add_executable(tree_bench tree_bench.cpp)
target_link_libraries(tree_bench PRIVATE dyncomic::tree benchmark::benchmark)
target_compile_definitions(tree_bench PRIVATE DYNCOMIC_SHARED_DATA="${DYNCOMIC_SHARED_DATA}")
