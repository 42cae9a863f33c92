# tests of the style module
shaker_test(style_test
  SOURCES style_parser_test.cc style_validator_test.cc style_writer_test.cc
          canonical_time_test.cc base_motion_clip_test.cc check_watch_style_test.cc
  DEPS shaker_style)
