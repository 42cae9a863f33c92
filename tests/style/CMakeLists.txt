# tests of the style module
shaker_test(style_test
  SOURCES style_parser_test.cc style_keywords_test.cc key_goal_syntax_test.cc
          style_validator_test.cc style_writer_test.cc style_scaling_test.cc
          canonical_time_test.cc base_motion_clip_test.cc check_watch_style_test.cc
          validate_command_test.cc
  DEPS shaker_style shaker_cli_runner)
add_dependencies(style_test shaker)  # validate_command_test runs the CLI

# issue 15: importance tags per bodypart-group (thesis 6.2.1)
shaker_test(style_importance_test
  SOURCES style_importance_test.cc
  DEPS shaker_style)

# `shaker validate` over every shipped style (styles/CMakeLists.txt collects them).
add_test(NAME style_validate_shipped COMMAND shaker validate ${SHAKER_STYLE_FILES})
set_tests_properties(style_validate_shipped PROPERTIES
  PASS_REGULAR_EXPRESSION "check-watch/default.style: ok \\(1 base motion\\)"
  FAIL_REGULAR_EXPRESSION "error|expected")
# The parser's fuzzer is tests/fuzz/style_fuzzer.cc (tests/fuzz/CMakeLists.txt).
