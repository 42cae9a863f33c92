# tests of the style module
shaker_test(style_test
  SOURCES style_parser_test.cc style_keywords_test.cc key_goal_syntax_test.cc
          style_validator_test.cc style_writer_test.cc style_scaling_test.cc
          canonical_time_test.cc base_motion_clip_test.cc check_watch_style_test.cc
          validate_command_test.cc
  DEPS shaker_style shaker_cli_runner)
add_dependencies(style_test shaker)  # validate_command_test runs the CLI

# `shaker validate` over every shipped style (styles/CMakeLists.txt collects them).
add_test(NAME style_validate_shipped COMMAND shaker validate ${SHAKER_STYLE_FILES})
set_tests_properties(style_validate_shipped PROPERTIES
  PASS_REGULAR_EXPRESSION "check-watch/default.style: ok \\(1 base motion\\)"
  FAIL_REGULAR_EXPRESSION "error|expected")

# The parser's libFuzzer target, built with clang in its own project (the main build uses g++),
# and a bounded run of it: tens of thousands of inputs from the seed corpus, a few seconds.
if(SHAKER_CLANGXX)
  include(ExternalProject)
  ExternalProject_Add(style_parser_fuzzer_build
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
    BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/fuzz
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${SHAKER_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
               -DSHAKER_ENGINE_DIR=${PROJECT_SOURCE_DIR}/engine
               -DSHAKER_FUZZER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/style_parser_fuzzer.cc
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON
    USES_TERMINAL_BUILD OFF)
  add_test(NAME style_parser_fuzz
    COMMAND ${CMAKE_COMMAND}
            -DFUZZER=${CMAKE_CURRENT_BINARY_DIR}/fuzz/style_parser_fuzzer
            -DRUNS=30000 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz-run
            -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/style.dict
            "-DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus;${PROJECT_SOURCE_DIR}/styles/check-watch"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.cmake)
  set_tests_properties(style_parser_fuzz PROPERTIES TIMEOUT 300)
else()
  add_test(NAME style_parser_fuzz
    COMMAND ${CMAKE_COMMAND} -E echo "style_parser_fuzz SKIPPED: clang++ not found (install 'clang')")
  set_tests_properties(style_parser_fuzz PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
endif()
