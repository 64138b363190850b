cmake_minimum_required(VERSION 3.20)
project(slamsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SLAMSIM_WITH_SIM "Build the MuJoCo harness (sim, scenarios, apps); OFF builds slam_core alone" ON)
option(SLAMSIM_BUILD_TESTS "Build the test suite" ON)
option(SLAMSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(BZip2 REQUIRED)
find_package(nanoflann REQUIRED)

# Where the binaries find robots/, worlds/ and scenarios/ unless SLAMSIM_ROOT says otherwise.
set(SLAMSIM_RESOURCE_ROOT ${CMAKE_SOURCE_DIR})

execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short HEAD
                OUTPUT_VARIABLE SLAMSIM_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT SLAMSIM_GIT_REVISION)
  set(SLAMSIM_GIT_REVISION unknown)
endif()

add_subdirectory(slam_core)
if(SLAMSIM_WITH_SIM)
  find_package(mujoco 2.2 REQUIRED)
  find_package(CLI11 REQUIRED)
  add_subdirectory(sim)
  add_subdirectory(sensors_sim)
  add_subdirectory(scenarios)
  add_subdirectory(apps)
  if(SLAMSIM_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
  endif()
endif()

if(SLAMSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
