# compose benchmarks: planning the pages of a 10-minute 120 fps motion from its
# built tree (the target: under 1 s). Run build/bench/compose/compose_bench;
# the real long motion is read from $DYNCOMIC_LONG_MOTION (default /tmp/long.bvh,
# see compose_bench.cpp for how to make it).
add_executable(compose_bench compose_bench.cpp)
target_link_libraries(compose_bench PRIVATE dyncomic::pipeline benchmark::benchmark)
