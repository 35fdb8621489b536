# Tree stage benchmarks and reports (see docs/method.md):
# - dyncomic_tree_bench (Google Benchmark): pose complexity, snapshots and whole
#   trees on real data;
# - dyncomic_tree_calibration FILE.bvh...: the calibration and accuracy report;
# - time_tree.sh: /usr/bin/time -v on `dyncomic tree` for a 10-minute 120 fps
#   motion and its eighth (the speed, memory and growth targets of bench/README.md).
add_executable(dyncomic_tree_calibration tree_calibration.cpp)
target_link_libraries(dyncomic_tree_calibration PRIVATE dyncomic::tree)

add_executable(dyncomic_tree_bench tree_bench.cpp)
target_link_libraries(dyncomic_tree_bench PRIVATE dyncomic::tree benchmark::benchmark)
target_compile_definitions(dyncomic_tree_bench PRIVATE DYNCOMIC_SHARED_DATA="${DYNCOMIC_SHARED_DATA}")
