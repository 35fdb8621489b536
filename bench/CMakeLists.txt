# Benchmarks: Google Benchmark programs and scripts that time the real
# command; one folder per stage (bench/<stage>/CMakeLists.txt), see bench/README.md.
find_package(benchmark REQUIRED)
foreach(stage motion snapshot tree compose render)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
