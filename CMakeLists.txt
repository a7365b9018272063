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
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(hwy REQUIRED)  # Highway: the lane types of the per-ISA kernel units (core/simd/)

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

# -DFOLAR_SANITIZE=ON (clang): everything built with AddressSanitizer and UndefinedBehaviorSanitizer
# (float-divide-by-zero included), any report fatal; -DFOLAR_FUZZ=ON adds libFuzzer's coverage to
# the libraries and builds the fuzz targets of tests/fuzz (docs/reliability.md). CI builds both in
# one tree (build-sanitize) and runs the tests and a short fuzz run there.
option(FOLAR_SANITIZE "Build with ASan and UBSan (clang)" OFF)
option(FOLAR_FUZZ "Build the libFuzzer targets (clang; implies FOLAR_SANITIZE)" OFF)
if(FOLAR_SANITIZE OR FOLAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FOLAR_SANITIZE and FOLAR_FUZZ need clang++")
  endif()
  set(folar_sanitizers -fsanitize=address,undefined,float-divide-by-zero -fno-sanitize-recover=all)
  add_compile_options(${folar_sanitizers} -fno-omit-frame-pointer)
  add_link_options(${folar_sanitizers})
  if(FOLAR_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

# Per-ISA kernel units (docs/determinism.md, "Instruction sets"). folar_isa_objects(<name>
# <sources>) makes the OBJECT libraries <name>_sse4, <name>_avx2 and <name>_avx512, compiling the
# same sources once per instruction set with its -m flags; the rest of the program stays at
# FOLAR_ARCH and calls them only through the dispatch of core/isa.h. No FMA or F16C/BMI2 flags:
# no fused multiply-add can be emitted on SSE4/AVX2 (the scalar path does not fuse), and
# Highway is told not to require them (HWY_DISABLE_*). tests/check_isa_objects.sh checks every
# object: only lane-typed global symbols, no FMA or approximate-reciprocal instruction.
set(FOLAR_ISA_FLAGS_sse4 -msse4.1 -msse4.2 -mpopcnt)
set(FOLAR_ISA_FLAGS_avx2 -msse4.1 -msse4.2 -mpopcnt -mavx -mavx2)
set(FOLAR_ISA_FLAGS_avx512 -msse4.1 -msse4.2 -mpopcnt -mavx -mavx2 -mavx512f -mavx512vl -mavx512dq -mavx512bw)
set(FOLAR_ISA_HWY_sse4 HWY_SSE4)
set(FOLAR_ISA_HWY_avx2 HWY_AVX2)
set(FOLAR_ISA_HWY_avx512 HWY_AVX3)
set(FOLAR_ISA_ENUM_sse4 Sse4)
set(FOLAR_ISA_ENUM_avx2 Avx2)
set(FOLAR_ISA_ENUM_avx512 Avx512)
set(FOLAR_ISAS sse4 avx2 avx512)
function(folar_isa_objects name)
  foreach(isa IN LISTS FOLAR_ISAS)
    add_library(${name}_${isa} OBJECT ${ARGN})
    target_compile_options(${name}_${isa} PRIVATE ${FOLAR_ISA_FLAGS_${isa}})
    target_compile_definitions(${name}_${isa} PRIVATE FOLAR_ISA_TU FOLAR_HWY_TARGET=${FOLAR_ISA_HWY_${isa}}
                               FOLAR_ISA_ENUM=${FOLAR_ISA_ENUM_${isa}} HWY_DISABLE_PCLMUL_AES HWY_DISABLE_BMI2_FMA
                               HWY_DISABLE_F16C)
    target_link_libraries(${name}_${isa} PRIVATE folar_flags hwy::hwy)
    target_include_directories(${name}_${isa} PRIVATE ${CMAKE_SOURCE_DIR}/core ${CMAKE_CURRENT_SOURCE_DIR})
  endforeach()
endfunction()

enable_testing()

add_subdirectory(core)
add_subdirectory(precompute)
add_subdirectory(raster)
add_subdirectory(baseline)
add_subdirectory(examples)
add_subdirectory(tests)
add_subdirectory(benchmarks)
