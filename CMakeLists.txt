cmake_minimum_required(VERSION 3.22)
project(tmdopt VERSION 0.1.0 LANGUAGES CXX)

# tmdopt: benchmarking gradient-free optimisers on the vehicle–bridge–TMD design problem.
# Layout: optim/ (optimisers, harness; no physics), problems/ (analytic, SDOF TMD, vbtmd problem),
# vbtmd/ (the simulator; no optimiser knowledge), app/ (the tmdopt CLI), bench/, tests/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TMDOPT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TMDOPT_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(TMDOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TMDOPT_FUZZ "Build the libFuzzer harnesses (clang; preset fuzz)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(pagmo 2.18 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# MPI (parallel/) is an optional component: AUTO builds it when Open MPI (libopenmpi-dev) is found, ON
# requires it, OFF leaves it out. Without it tmdopt is one process and `tmdopt --help` says how to get it.
set(TMDOPT_MPI AUTO CACHE STRING "Build the MPI component: AUTO (when MPI is found), ON or OFF")
set_property(CACHE TMDOPT_MPI PROPERTY STRINGS AUTO ON OFF)
if(NOT TMDOPT_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS CXX)
  if(TMDOPT_MPI STREQUAL "ON" AND NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "TMDOPT_MPI=ON but MPI was not found (apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()
if(MPI_CXX_FOUND AND NOT TMDOPT_MPI STREQUAL "OFF")
  set(TMDOPT_WITH_MPI ON)
  message(STATUS "tmdopt: MPI component on (${MPIEXEC_EXECUTABLE})")
else()
  set(TMDOPT_WITH_MPI OFF)
  message(STATUS "tmdopt: MPI component off (apt-get install libopenmpi-dev openmpi-bin to have it)")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# Under ASan, Eigen's own guess of "malloc is 16-byte aligned" turns off (Memory.h tests __SANITIZE_ADDRESS__)
# and it switches to its handmade allocator, which frees by reading a byte before the block. Debian's
# libpagmo, built without sanitizers, allocates Eigen matrices with plain malloc; freeing them in our code
# then read outside the block (ASan: heap-buffer-overflow in handmade_aligned_free). glibc's malloc on x86-64
# is 16-byte aligned (and ASan's is too), so both sides are told to use plain malloc/free.
if(TMDOPT_SANITIZE OR TMDOPT_FUZZ)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(TMDOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TMDOPT_FUZZ)
  # Every object instrumented for coverage and checked by ASan + UBSan; fuzz/ links libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The project root is the include root: #include "optim/harness.hpp".
set(TMDOPT_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
# Shipped configs (bridges, vehicles, cases, campaigns) are found by name through this directory. Only the
# few files that read it get the definition (set_source_files_properties in their folders), so every other
# object is the same for any checkout path and a compiler cache (ccache, base_dir) can share it.
set(TMDOPT_CONFIG_DIR_DEFINITION TMDOPT_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")

add_subdirectory(base)
add_subdirectory(provenance)
add_subdirectory(parallel)
add_subdirectory(optim)
add_subdirectory(journal)
add_subdirectory(problems)
add_subdirectory(vbtmd)
add_subdirectory(experiment)
add_subdirectory(study)
add_subdirectory(app)
add_subdirectory(fuzz)

if(TMDOPT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TMDOPT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
