// One declaration per motion model; each is defined in its own file in this folder and listed
// once in motion/registry.cc.
#pragma once

#include "motion/motion_model.h"

namespace shaker::motion {

MotionModelEntry reach_model();
MotionModelEntry check_watch_model();
MotionModelEntry peer_model();
MotionModelEntry foot_shuffle_model();
MotionModelEntry motionless_model();
MotionModelEntry rest_model();

}  // namespace shaker::motion
