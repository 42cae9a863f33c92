shaker_module(quality
  SOURCES metrics.cc metrics_format.cc validate.cc motion_frames.cc plants.cc penetration.cc
          joint_limits.cc goals.cc continuity.cc support_polygon.cc jerk.cc pairs.cc
          action_metrics.cc
  DEPS shaker_script shaker_motion shaker_clip shaker_skeleton)
