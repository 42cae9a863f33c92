shaker_module(motion
  SOURCES parameter.cc actor_frame.cc invariant.cc footsteps.cc prepared_style.cc
          base_motion_weights.cc base_motion_blend.cc goal_warp.cc style_invariants.cc
          stance.cc gesture.cc motion_model.cc style_library.cc registry.cc
          transition_plan.cc mass_speed_table.cc action_clock.cc
          models/reach.cc models/check_watch.cc
          target_parameter.cc models/peer.cc models/foot_shuffle.cc
          models/jump.cc jump_flight.cc
          still_pose.cc models/motionless.cc models/rest.cc
          models/head_shake.cc models/relief_wipe.cc models/sigh.cc
          gesture_repeat.cc gesture_model.cc models/shrug.cc
          models/ah_ha.cc models/arms_akimbo.cc models/catch_breath.cc models/fist_shake.cc
          models/foot_stomp.cc
          path_parameter.cc gait.cc walk_path.cc walk_pieces.cc models/walk.cc models/walk_plants.cc
          ballistic.cc models/throw.cc reach_motion.cc models/catch.cc
          models/flinch.cc
  DEPS shaker_ik shaker_style shaker_clip shaker_skeleton)
