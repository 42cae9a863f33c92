// One declaration per motion model; each is defined in its own file in this folder and listed
// once in motion/registry.cc.
#pragma once

#include "motion/motion_model.h"

namespace shaker::motion {

MotionModelEntry reach_model();
MotionModelEntry check_watch_model();
MotionModelEntry peer_model();
MotionModelEntry foot_shuffle_model();
MotionModelEntry jump_model();
MotionModelEntry motionless_model();
MotionModelEntry rest_model();
MotionModelEntry head_shake_model();
MotionModelEntry relief_wipe_model();
MotionModelEntry sigh_model();
MotionModelEntry ah_ha_model();
MotionModelEntry arms_akimbo_model();
MotionModelEntry catch_breath_model();
MotionModelEntry fist_shake_model();
MotionModelEntry foot_stomp_model();
MotionModelEntry shrug_model();
MotionModelEntry walk_model();
MotionModelEntry throw_model();
MotionModelEntry catch_model();
MotionModelEntry flinch_model();

}  // namespace shaker::motion
