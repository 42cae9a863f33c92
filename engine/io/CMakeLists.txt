# The io module: BVH import (parser, joint maps, retargeting, resampling, footsteps), BVH and
# MJCF export.
shaker_module(io
  SOURCES bvh.cc joint_map.cc retarget.cc floor_level.cc leg_fit.cc resample.cc footsteps.cc import_bvh.cc bvh_writer.cc
          mjcf.cc
  DEPS shaker_clip shaker_skeleton shaker_core)
