# Builds the style parser's libFuzzer target with clang (-fsanitize=fuzzer,address,undefined).
# A separate project, configured by tests/style/CMakeLists.txt through ExternalProject, because
# the main build uses the default compiler (g++), which has no libFuzzer.
cmake_minimum_required(VERSION 3.25)
project(shaker_style_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(glm CONFIG REQUIRED)

# The parser and everything below it: the core, skeleton, clip and style modules.
file(GLOB engine_sources CONFIGURE_DEPENDS
  ${SHAKER_ENGINE_DIR}/core/*.cc ${SHAKER_ENGINE_DIR}/skeleton/*.cc
  ${SHAKER_ENGINE_DIR}/clip/*.cc ${SHAKER_ENGINE_DIR}/style/*.cc)

set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
add_executable(style_parser_fuzzer ${SHAKER_FUZZER_SOURCE} ${engine_sources})
target_include_directories(style_parser_fuzzer PRIVATE ${SHAKER_ENGINE_DIR})
target_compile_options(style_parser_fuzzer PRIVATE ${sanitizers} -g -O1 -fno-omit-frame-pointer)
target_link_options(style_parser_fuzzer PRIVATE ${sanitizers})
target_link_libraries(style_parser_fuzzer PRIVATE glm::glm)
