cmake_minimum_required(VERSION 3.25)
project(atc_doda VERSION 0.1.0 LANGUAGES CXX)

# ATC-DODA: a distributed en-route sector simulation in which every aircraft is
# its own process, flying a D2MAV-A speed-advisory policy made safer at
# execution time by the DODA module, over Fast DDS.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ATC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ATC_WERROR "Treat warnings as errors" OFF)

# Instruction set. The network's speed needs SIMD (Eigen uses SSE2 only by
# default), but results are only bit-reproducible on one ISA level, so we pick
# a named level (x86-64-v4 = AVX-512, v3 = AVX2+FMA), never "native", and
# record it in every run summary.
set(ATC_ISA "auto" CACHE STRING "x86-64 ISA level: auto, x86-64-v4, x86-64-v3, x86-64-v2, baseline")
if(ATC_ISA STREQUAL "auto")
  set(ATC_ISA "baseline")
  if(EXISTS /proc/cpuinfo)
    file(READ /proc/cpuinfo _cpuinfo)
    if(_cpuinfo MATCHES "avx512f" AND _cpuinfo MATCHES "avx512bw" AND _cpuinfo MATCHES "avx512vl"
       AND _cpuinfo MATCHES "avx512dq")
      set(ATC_ISA "x86-64-v4")
    elseif(_cpuinfo MATCHES " avx2" AND _cpuinfo MATCHES " fma")
      set(ATC_ISA "x86-64-v3")
    endif()
  endif()
endif()
message(STATUS "ATC ISA level: ${ATC_ISA}")
if(NOT ATC_ISA STREQUAL "baseline")
  add_compile_options(-march=${ATC_ISA})
endif()
# No silent contraction of a*b+c into FMA: the physics gives the same bits on
# every ISA level; Eigen still uses FMA where it asks for it explicitly.
add_compile_options(-ffp-contract=off)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

# Warnings for the project's own code only (generated and system code excluded).
add_library(atc_warnings INTERFACE)
target_compile_options(atc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Woverloaded-virtual
  # GCC 12 false positive in std::string concatenation (GCC PR 105329).
  -Wno-restrict
  # GCC 12 false positives inside Eigen's AVX-512 paths (avx512fintrin.h).
  -Wno-maybe-uninitialized
  $<$<BOOL:${ATC_WERROR}>:-Werror>)

# Every target includes from the repository root: #include "airspace_sim/...".
add_library(atc_root_include INTERFACE)
target_include_directories(atc_root_include INTERFACE ${PROJECT_SOURCE_DIR})
# No checkout path is compiled in: programs find their data at run time
# (airspace_sim/util/data_dir.h); only the tests know the source directory.
target_compile_definitions(atc_root_include INTERFACE
  ATC_ISA_LEVEL="${ATC_ISA}" ATC_VERSION="${PROJECT_VERSION}")

enable_testing()

add_subdirectory(idl)
add_subdirectory(airspace_sim)
add_subdirectory(doda)
if(EXISTS ${PROJECT_SOURCE_DIR}/aircraft_agent/CMakeLists.txt)
  add_subdirectory(aircraft_agent)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/supervisor/CMakeLists.txt)
  add_subdirectory(supervisor)
endif()
# Programs above every library: the in-process runner and the experiment tool.
add_subdirectory(tools)
if(ATC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# cmake --install and the Debian package (deploy/package.sh).
include(deploy/install.cmake)
