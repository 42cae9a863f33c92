# tests of the script module: the director, its stages and the script's reserved parameters
shaker_test(script_test
  SOURCES director_test.cc director_wait_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# the gestures of issue 12 (part A) segued after and before the other models
shaker_test(gesture_segues_test
  SOURCES gesture_segues_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# issue 12, part B: head-shake, relief-wipe, sigh, motionless and rest segued with the others
shaker_test(gestures_b_segues_test
  SOURCES gestures_b_segues_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# issue 14: re-synthesis from an instant (triggers' script edits), the past kept byte for byte
shaker_test(resynthesis_test
  SOURCES resynthesis_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# issue 15: layering, resumptions and holds
shaker_test(layer_test
  SOURCES layer_test.cc hold_test.cc layer_importance_test.cc layer_stream_test.cc
    upward_resumption_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# issue 15: tweaks (keyframes, IK constraints, time and warp adjustments) in the clean-up alone
shaker_test(tweak_test
  SOURCES tweak_test.cc layer_tweak_test.cc
  DEPS shaker_quality shaker_script shaker_motion)
