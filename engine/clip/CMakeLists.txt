shaker_module(clip
  SOURCES clip.cc sampled_primitive.cc keyframed_primitive.cc recorder.cc
          pose_blend.cc displacement_curve.cc
          time_warp.cc space_warp.cc pivot.cc mirror.cc select.cc blend.cc mix.cc repeater.cc
          hold.cc trajectory.cc composite.cc transition.cc pause.cc frame_cache.cc
  DEPS shaker_skeleton)
