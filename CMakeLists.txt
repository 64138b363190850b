cmake_minimum_required(VERSION 3.20)
project(slamsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SLAMSIM_WITH_SIM "Build the MuJoCo harness (sim, sensors, scenario runs); OFF builds slam_core and `slamsim dataset` alone" ON)
option(SLAMSIM_BUILD_TESTS "Build the test suite" ON)
option(SLAMSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_compile_options(-Wall -Wextra)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(RequirePackage)
slamsim_require_package(Eigen3 3.3 NO_MODULE DEBIAN libeigen3-dev)
slamsim_require_package(yaml-cpp DEBIAN libyaml-cpp-dev)
slamsim_require_package(nlohmann_json 3 DEBIAN nlohmann-json3-dev)
slamsim_require_package(PNG DEBIAN libpng-dev)
slamsim_require_package(BZip2 DEBIAN libbz2-dev)
slamsim_require_package(nanoflann DEBIAN libnanoflann-dev)
slamsim_require_package(Ceres 2.1 DEBIAN libceres-dev)

# Where the binaries find robots/, worlds/ and scenarios/ unless SLAMSIM_ROOT says otherwise.
set(SLAMSIM_RESOURCE_ROOT ${CMAKE_SOURCE_DIR})

execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short HEAD
                OUTPUT_VARIABLE SLAMSIM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SLAMSIM_GIT_REVISION)
  set(SLAMSIM_GIT_REVISION unknown)
endif()

slamsim_require_package(CLI11 DEBIAN libcli11-dev)

add_subdirectory(config)
add_subdirectory(slam_core)
if(SLAMSIM_WITH_SIM)
  slamsim_require_package(mujoco 2.2 DEBIAN libmujoco-dev)
  add_subdirectory(sim)
  add_subdirectory(sensors_sim)
endif()
add_subdirectory(harness)
add_subdirectory(apps)
if(SLAMSIM_WITH_SIM)
  if(SLAMSIM_BUILD_BENCH)
    slamsim_require_package(benchmark DEBIAN libbenchmark-dev)
    add_subdirectory(bench)
  endif()
endif()

if(SLAMSIM_BUILD_TESTS)
  enable_testing()
  slamsim_require_package(GTest DEBIAN "libgtest-dev libgmock-dev")
  add_subdirectory(tests)
endif()
