# tests of the motion module (and the script module's actor, which runs motion models end to end)
shaker_test(motion_test
  SOURCES parameter_test.cc base_motion_weights_test.cc base_motion_blend_test.cc
          invariant_test.cc footsteps_test.cc check_watch_model_test.cc frozen_hold_test.cc
          reach_model_test.cc
          peer_model_test.cc foot_shuffle_model_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# transitions: their methods, durations and shapes, and the mass-speed table they rest on
shaker_test(transition_plan_test
  SOURCES mass_speed_table_test.cc transition_plan_test.cc
  DEPS shaker_motion shaker_io)

# jump: the ballistic flight, landings on the floor and on platforms, segues through the director
shaker_test(jump_model_test
  SOURCES jump_model_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# the table-driven gesture models (issue 12, part A): repetition, declarations, sweeps
shaker_test(gesture_models_test
  SOURCES gesture_models_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# walk: the path parameter, the gait, the bend onto a path, starts, stops and turns in place
shaker_test(walk_model_test
  SOURCES walk_model_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# issue 12, part B: head-shake, relief-wipe and sigh; the resting models motionless and rest
shaker_test(gestures_b_test
  SOURCES gestures_b_test.cc resting_models_test.cc
  DEPS shaker_quality shaker_script shaker_motion)

# throw, catch and flinch (issue 14): release velocity and landing over a sweep, catches of a ballistic
# flight, the flinch turning away from a hit; refusals
shaker_test(throw_model_test
  SOURCES throw_model_test.cc catch_model_test.cc flinch_model_test.cc throw_segue_test.cc
  DEPS shaker_quality shaker_script shaker_motion)
