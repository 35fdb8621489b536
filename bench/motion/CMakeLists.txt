# Reading and posing: Google Benchmark of the library calls on a long real
# motion; bench_info.sh times the real command against Assimp;
# bench_formats.sh reads one long motion in every format; round_trip.sh
# exports every real motion with Assimp and reads it back.
add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE dyncomic::motion benchmark::benchmark)
add_executable(formats_bench formats_bench.cpp)
target_link_libraries(formats_bench PRIVATE dyncomic::motion benchmark::benchmark)
add_executable(make_npy make_npy.cpp)
target_link_libraries(make_npy PRIVATE dyncomic::motion xtensor nlohmann_json::nlohmann_json)
