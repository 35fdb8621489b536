# Benchmarks: Google Benchmark programs and scripts that time the real
# command; one folder per stage (bench/<stage>/CMakeLists.txt), see bench/README.md.
find_package(benchmark REQUIRED)
foreach(stage motion snapshot tree compose render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()

# stage_profile MOTION: every stage of `dyncomic comic`, in CPU and wall time.
add_executable(stage_profile stage_profile.cpp)
target_link_libraries(stage_profile PRIVATE dyncomic::pipeline)
target_compile_definitions(stage_profile PRIVATE DYNCOMIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
