# Reading and posing: Google Benchmark of the library calls on a long real
# motion; bench_info.sh times the real command against Assimp.
add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE dyncomic::motion benchmark::benchmark)
