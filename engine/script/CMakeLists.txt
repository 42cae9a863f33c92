shaker_module(script
  SOURCES actor.cc
  DEPS shaker_motion shaker_ik shaker_style shaker_clip shaker_skeleton)
