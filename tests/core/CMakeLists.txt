shaker_test(core_test
  SOURCES math_test.cc error_test.cc curves_test.cc statistics_test.cc text_file_test.cc
  DEPS shaker_core)
