# medea: deterministic discrete-event simulator of mEDEA swarms.
# Data flow, one folder each: scenarios/ -> src/ (engine) -> events/ (log) -> replay/ (consumers),
# then runs/ (a scenario run into a directory) and sweep/ (many runs), with cli/ holding the thin
# `medea` program that wires them.
cmake_minimum_required(VERSION 3.20)
# C is declared too: Debian's CapnProto config looks for libatomic through the C compiler.
project(medea VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Release (-O3) by default: faster than -O2 on the benchmarks (docs/performance.md, "Build
# options"), and results do not depend on the optimisation level (README.md, "Determinism
# contract"). Our invariant checks (MEDEA_CHECK) stay on anyway.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Link-time optimisation in optimised builds: inlining across files (the controller into the
# math functions, motion into the world) pays on bench_two_suns (docs/performance.md, "Build
# options"). It changes no result: the contract rests on IEEE operations in a fixed order, which
# inlining keeps. With clang it needs lld (cmake/clang_lto_linker.cmake says why).
include(CheckIPOSupported)
check_ipo_supported(RESULT MEDEA_IPO_SUPPORTED OUTPUT MEDEA_IPO_OUTPUT LANGUAGES CXX)

option(MEDEA_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(MEDEA_BUILD_BENCH "Build the benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(MEDEA_BUILD_FUZZ "Build the libFuzzer targets (clang only)" OFF)
set(MEDEA_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
# Off for a build whose every link would repeat the libraries' code generation for nothing: the
# cross-build check's clang build, which is there for its compiler, not for its speed.
option(MEDEA_LTO "Link-time optimisation in optimised builds" ON)
# For the cross-build check: sensing runs its 4-lane kernel even on a CPU with AVX2 or AVX-512,
# so that the kernels are compared end to end (they must write identical logs).
option(MEDEA_SENSING_4_LANES_ONLY "Never pick a wider (AVX2, AVX-512) sensing kernel" OFF)

# Determinism (README.md, "Determinism contract"): never fuse a*b+c into FMA, on every target, ours
# or not. Fast-math style options (value-changing FP reassociation, reciprocal tricks) are forbidden
# anywhere in this project: see README.md, "Determinism contract".
add_compile_options(-ffp-contract=off)
# We never read errno after a math call; without it sqrt is one instruction, with no libm
# fallback branch for negative inputs. No value changes.
add_compile_options(-fno-math-errno)

if(MEDEA_BUILD_FUZZ)
  # Coverage instrumentation for the libraries under test, not only the fuzz harnesses.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(MEDEA_LTO AND MEDEA_IPO_SUPPORTED AND NOT MEDEA_SANITIZE AND NOT MEDEA_BUILD_FUZZ
   AND CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    include(cmake/clang_lto_linker.cmake)
  else()
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  endif()
endif()

if(MEDEA_SANITIZE)
  add_compile_options(-fsanitize=${MEDEA_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${MEDEA_SANITIZE})
endif()

# Warnings on our own targets only.
function(medea_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
endfunction()

find_package(CapnProto CONFIG REQUIRED)
find_package(zstd CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# zlib: the replay page's gzip blobs, which browsers inflate with DecompressionStream.
find_package(ZLIB REQUIRED)

# The engine version is part of every log header and of the determinism contract.
set(MEDEA_ENGINE_VERSION "${PROJECT_VERSION}")

add_subdirectory(src)
add_subdirectory(events)
add_subdirectory(viewer)  # the replay page's source, bundled into one HTML file for replay/
add_subdirectory(replay)
add_subdirectory(runs)
add_subdirectory(sweep)
add_subdirectory(cli)

if(MEDEA_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(MEDEA_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(MEDEA_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
