# softgl: a C++20 implementation of the real-time graphics pipeline.
cmake_minimum_required(VERSION 3.25)
project(softgl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SOFTGL_BUILD_TESTS "Build the tests (needs GoogleTest, glm and OSMesa)" ON)
option(SOFTGL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
if(SOFTGL_BUILD_TESTS)
  # Before any add_subdirectory, so unit tests beside the code (src/*/x_test.cpp) register too.
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(glm REQUIRED)
  include(cmake/Testing.cmake)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# x86-64 gets the AVX2 and AVX-512 builds of the hot loops, chosen at run time
# (util/simd_target.h); other targets have the scalar and vector builds only.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(SOFTGL_X86_BUILDS 1)
else()
  set(SOFTGL_X86_BUILDS 0)
endif()

# Modules, lowest first; each links only to the ones below it (docs/ARCHITECTURE.md).
add_subdirectory(src/util)
add_subdirectory(src/math)
add_subdirectory(src/shader)
add_subdirectory(src/raster)
add_subdirectory(src/gl)
add_subdirectory(src/scene)
add_subdirectory(src/io)
add_subdirectory(src/app)

if(SOFTGL_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# bench/ (issue #5): softgl against Mesa's llvmpipe, and per-stage microbenchmarks.
option(SOFTGL_BUILD_BENCH "Build the benchmarks (needs OSMesa and Google Benchmark)" ${SOFTGL_BUILD_TESTS})
if(SOFTGL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
