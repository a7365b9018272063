cmake_minimum_required(VERSION 3.25)
project(folar VERSION 0.1.0 LANGUAGES CXX)

# Release build by default: the golden images and benchmarks are defined for it.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Third-party packages, all from Debian (see .ci/setup).
find_package(glm REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# Flags for the project's own code. Bit-exactness rules (docs/determinism.md):
# no contraction into FMA, no fast-math, IEEE semantics. -fno-math-errno only stops
# sqrt from setting errno, it changes no result.
add_library(folar_flags INTERFACE)
target_compile_options(folar_flags INTERFACE
  -Wall -Wextra -Werror -ffp-contract=off -fno-math-errno)
# GCC 12's -Wrestrict misfires on std::string concatenation at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(folar_flags INTERFACE -Wno-restrict)
endif()
# x86-64-v2 (SSE4.1: floor as one instruction). Not v3: nothing depends on FMA, and the
# baseline keeps the binaries portable. Set FOLAR_ARCH to "" to use the compiler's default.
set(FOLAR_ARCH "x86-64-v2" CACHE STRING "-march value for x86-64 builds (empty: compiler default)")
if(FOLAR_ARCH AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(folar_flags INTERFACE -march=${FOLAR_ARCH})
endif()

enable_testing()

add_subdirectory(core)
add_subdirectory(precompute)
add_subdirectory(raster)
add_subdirectory(baseline)
add_subdirectory(glsl)
add_subdirectory(examples)
add_subdirectory(tests)
add_subdirectory(benchmarks)
