cmake_minimum_required(VERSION 3.25)
project(dyncomic VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Dynamic comics from 3D skeletal animation (Choi et al. 2013)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DYNCOMIC_BUILD_TESTS "Build the test suite" ON)
option(DYNCOMIC_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(DYNCOMIC_WERROR "Treat warnings as errors" OFF)
option(DYNCOMIC_SANITIZERS "Instrument with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DYNCOMIC_FUZZ "Build the libFuzzer targets of fuzz/ (Clang only; fuzz/README.md)" OFF)
option(DYNCOMIC_TSAN "Instrument with ThreadSanitizer (.ci/check-tsan)" OFF)

# Warnings on everywhere, none left (see docs/conventions.md).
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 warns falsely about memcpy overlap in `"literal" + std::string`
# (GCC bug 105651); the warning is off for that compiler only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(DYNCOMIC_WERROR)
  add_compile_options(-Werror)
endif()
# The checks a Release build leaves out: with asserts on (a Debug build),
# every memory error and undefined behaviour aborts the test that meets it.
if(DYNCOMIC_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  # GCC 12 reports std::function inside std::regex as maybe uninitialised
  # once instrumented (a false positive); the Release build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
# The fuzz targets (fuzz/README.md): every library instrumented for
# libFuzzer's coverage and for ASan/UBSan, each target linked with
# libFuzzer's main. A separate build tree, configured with CC=clang CXX=clang++.
if(DYNCOMIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DYNCOMIC_FUZZ needs Clang (CXX=clang++) and libclang-rt-dev")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# Data races in the stages that run on several threads (.ci/check-tsan).
if(DYNCOMIC_TSAN)
  if(DYNCOMIC_SANITIZERS)
    message(FATAL_ERROR "DYNCOMIC_TSAN and DYNCOMIC_SANITIZERS exclude each other")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized -Wno-tsan)
  endif()
  add_link_options(-fsanitize=thread)
endif()

# Dependencies: Debian 12 packages (.ci/debian-packages; docs/dependencies.md
# says which stage uses which).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(FastFloat REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(nanoflann REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg cairo-png cairo-ft)
pkg_check_modules(HARFBUZZ REQUIRED IMPORTED_TARGET harfbuzz)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(POPPLER_GLIB REQUIRED IMPORTED_TARGET poppler-glib)
# Page boxes and annotations Cairo cannot write: qpdf finishes the PDF.
pkg_check_modules(QPDF REQUIRED IMPORTED_TARGET libqpdf)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
# Motion formats other than BVH: Assimp (FBX, glTF, Collada), xtensor's xnpy
# (.npy) and libzip (.npz, through pkg-config: Debian's CMake package for it
# names command-line tools that libzip-dev does not install).
find_package(assimp REQUIRED)
find_package(xtensor REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

# Where the shared real data lives (tests and benchmarks read it; it never enters the repo).
set(DYNCOMIC_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with real motion capture for tests (../shared/data)")

include(GNUInstallDirs)
# The whole command's installed folder (src/cli), and the way there from the
# front's (what it looks for, and what the tests copy).
set(DYNCOMIC_FULL_DIR ${CMAKE_INSTALL_LIBEXECDIR}/dyncomic)
file(RELATIVE_PATH DYNCOMIC_FULL_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${DYNCOMIC_FULL_DIR})
add_subdirectory(src)
add_subdirectory(examples)
add_subdirectory(packaging)
if(DYNCOMIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DYNCOMIC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DYNCOMIC_FUZZ OR DYNCOMIC_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
