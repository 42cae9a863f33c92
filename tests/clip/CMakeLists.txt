# tests of the clip module
shaker_test(shaker_clip_tests
  SOURCES primitives_test.cc time_warp_test.cc space_warp_test.cc pivot_test.cc mirror_test.cc
          select_test.cc blend_test.cc mix_test.cc repeater_test.cc hold_test.cc
          trajectory_test.cc example_throw_test.cc composite_test.cc transition_test.cc
          frame_cache_test.cc
  DEPS shaker_clip shaker_clip_fixtures shaker_allocation_counter GTest::gmock)
