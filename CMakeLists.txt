cmake_minimum_required(VERSION 3.25)
project(shaker VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SHAKER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHAKER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHAKER_BUILD_BENCH "Build the Google Benchmark binaries" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShakerDependencies)
include(ShakerTargets)
include(ShakerArch)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SHAKER_SANITIZE)
  # float-cast-overflow is not part of GCC's -fsanitize=undefined: a double out of an int's range
  # converted to int is undefined behaviour all the same.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# The engine: one static library per module (architecture.md), linked together as shaker_engine.
add_subdirectory(engine)
# Fixtures the tests, benchmarks and the app's bench commands share (tests/fixtures/CMakeLists.txt).
add_subdirectory(tests/fixtures)
add_subdirectory(styles)

if(SHAKER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHAKER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
