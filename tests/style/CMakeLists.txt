# tests of the style module
shaker_test(style_test
  SOURCES style_parser_test.cc
  DEPS shaker_style)
