# tests of the quality module
shaker_test(shaker_quality_tests
  SOURCES plants_test.cc penetration_test.cc joint_limits_test.cc goals_test.cc
          continuity_test.cc support_polygon_test.cc validation_test.cc format_test.cc
          sample_clip_test.cc jerk_test.cc
  DEPS shaker_quality)
