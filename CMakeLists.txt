cmake_minimum_required(VERSION 3.16)
project(snns-gait VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(BUILD_TESTING "Build the GoogleTest suites" ON)

# SNNS's arithmetic is specified in float32 with a fixed order: no FMA
# contraction, no fast-math, no flush-to-zero (see shared/snns/ELMAN.md).
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)
if(SANITIZE)
  # -Og -g1: a third of -O2 -g's compile time under the sanitizers, with line
  # numbers in their reports (.ci/run builds this once per run).
  add_compile_options(-Og -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FUZZ)
  # Coverage instrumentation for everything the fuzz targets link.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/project_version.h @ONLY)

add_subdirectory(formats)
add_subdirectory(lib)
add_subdirectory(tools)
if(NOT SANITIZE)  # benchmarks time the release build only
  add_subdirectory(bench)
endif()
if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FUZZ)
  add_subdirectory(tests/fuzz)
endif()
