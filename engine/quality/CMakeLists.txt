shaker_module(quality
  SOURCES metrics.cc metrics_format.cc validate.cc motion_frames.cc plants.cc penetration.cc
          joint_limits.cc goals.cc continuity.cc support_polygon.cc
  DEPS shaker_clip shaker_skeleton)
