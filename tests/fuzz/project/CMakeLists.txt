# The libFuzzer targets, built with clang (-fsanitize=fuzzer,address,undefined) in a project of
# their own: the main build uses the default compiler (g++), which has no libFuzzer.
# tests/fuzz/CMakeLists.txt configures it through ExternalProject and runs the targets as tests.
cmake_minimum_required(VERSION 3.25)
project(shaker_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(glm CONFIG REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

# Every module the fuzzers reach, in one library compiled with the sanitizers and libFuzzer's
# coverage instrumentation; the app's option parsing too.
set(modules core skeleton clip style ik motion script quality scene io)
set(engine_sources ${SHAKER_ENGINE_DIR}/app/cli_options.cc)
foreach(m ${modules})
  file(GLOB_RECURSE s CONFIGURE_DEPENDS ${SHAKER_ENGINE_DIR}/${m}/*.cc)
  list(APPEND engine_sources ${s})
endforeach()

set(sanitizers address,undefined)
add_library(shaker_fuzz_engine STATIC ${engine_sources})
target_include_directories(shaker_fuzz_engine PUBLIC ${SHAKER_ENGINE_DIR})
target_compile_options(shaker_fuzz_engine PUBLIC -fsanitize=fuzzer-no-link,${sanitizers}
                       -fno-sanitize-recover=undefined -g -O1 -fno-omit-frame-pointer)
target_link_libraries(shaker_fuzz_engine PUBLIC glm::glm Eigen3::Eigen)
# toml++ compiled into the instrumented library (header-only mode), so the scene fuzzer's
# coverage reaches inside the TOML parser.
target_compile_definitions(shaker_fuzz_engine PUBLIC TOML_HEADER_ONLY=1)

# One executable per fuzzer: NAME_fuzzer from NAME_fuzzer.cc.
foreach(f ${SHAKER_FUZZERS})
  add_executable(${f}_fuzzer ${SHAKER_FUZZ_DIR}/${f}_fuzzer.cc)
  target_link_libraries(${f}_fuzzer PRIVATE shaker_fuzz_engine)
  target_link_options(${f}_fuzzer PRIVATE -fsanitize=fuzzer,${sanitizers})
endforeach()
