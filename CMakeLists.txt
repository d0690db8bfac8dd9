cmake_minimum_required(VERSION 3.25)
project(rrtbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RRTBENCH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(RRTBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RRTBENCH_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(RRTBENCH_OMPL "Build rrtbench-ompl (OMPL's control::RRT on our scenarios) when OMPL is installed" ON)
option(RRTBENCH_BUILD_FUZZ "Build the libFuzzer targets in tests/fuzz/ (clang only; `make fuzz`)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# No fused multiply-add anywhere, whatever -march a user adds: results must be the same doubles
# on every machine (the vectorised clones in core/nearest_kdtree.cpp rely on it too).
# -fno-math-errno changes no value (nothing reads errno), but lets sqrt compile to one
# instruction, also in vectorised loops.
add_compile_options(-ffp-contract=off -fno-math-errno)
if(RRTBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer: every library instrumented for coverage (fuzzer-no-link) and checked by ASan and UBSan
# (an undefined-behaviour report aborts, so it is a finding); the targets link libFuzzer's main.
if(RRTBENCH_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RRTBENCH_BUILD_FUZZ needs clang with libFuzzer "
                        "(scripts/install-deps.sh --with-fuzz; configure with CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)  # for rrtbench itself, built here too
endif()

# Dependencies: Debian packages only, found through their CMake configs.
find_package(box2d CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED NO_MODULE)
# Boost.Math's distributions (core/stats.cpp) are header-only.
find_path(BOOST_MATH_INCLUDE_DIR boost/math/distributions/students_t.hpp REQUIRED)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(core)
# OMPL is an optional peer (scripts/install-deps.sh --with-ompl). Debian's omplConfig.cmake
# lists Boost libraries by absolute path without checking them, so a missing Boost -dev package
# would only show at link time: check them here.
if(RRTBENCH_OMPL)
  find_package(ompl QUIET)
  set(rrtbench_ompl_missing "")
  if(NOT OMPL_FOUND)
    set(rrtbench_ompl_missing "OMPL (libompl-dev)")
  else()
    foreach(lib IN LISTS OMPL_LIBRARIES)
      if(IS_ABSOLUTE "${lib}" AND NOT EXISTS "${lib}")
        list(APPEND rrtbench_ompl_missing "${lib}")
      endif()
    endforeach()
  endif()
  if(rrtbench_ompl_missing STREQUAL "")
    add_subdirectory(ompl_bridge)
  else()
    # NOTICE goes to stderr, so `make` shows it although it hides cmake's other output.
    message(NOTICE "rrtbench-ompl is not built: missing ${rrtbench_ompl_missing}; "
                   "scripts/install-deps.sh --with-ompl installs it")
  endif()
endif()

add_subdirectory(runner)
if(RRTBENCH_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(RRTBENCH_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RRTBENCH_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(tests/bench)
endif()
