shaker_module(clip
  SOURCES clip.cc sampled_primitive.cc keyframed_primitive.cc recorder.cc
  DEPS shaker_skeleton)
