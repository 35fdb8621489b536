# A program built on the installed dyncomic package, outside the project's
# build: what a newcomer's own CMake project looks like.
#   cmake -S examples/library -B build-app -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-app && build-app/comic_of_motion MOTION OUT.pdf
cmake_minimum_required(VERSION 3.25)
project(comic_of_motion LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(dyncomic 0.1 REQUIRED)
add_executable(comic_of_motion comic_of_motion.cpp)
target_link_libraries(comic_of_motion PRIVATE dyncomic::pipeline)
# The installed layouts, templates and fonts (the package's dyncomic_DATA_DIR).
target_compile_definitions(comic_of_motion PRIVATE DYNCOMIC_DATA="${dyncomic_DATA_DIR}")
