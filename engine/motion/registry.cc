// The table of motion models: one row per model, each defined in its own file under
// motion/models/ (the way app/commands.cc lists commands).
#include "motion/models/models.h"
#include "motion/motion_model.h"

namespace shaker::motion {

std::span<const MotionModelEntry> motion_models() {
  static const std::vector<MotionModelEntry> table = {
      reach_model(),
      check_watch_model(),
      peer_model(),
      foot_shuffle_model(),
      jump_model(),
      motionless_model(),
      rest_model(),
      head_shake_model(),
      relief_wipe_model(),
      sigh_model(),
      ah_ha_model(),
      arms_akimbo_model(),
      catch_breath_model(),
      fist_shake_model(),
      foot_stomp_model(),
      shrug_model(),
      walk_model(),
      throw_model(),
      catch_model(),
      flinch_model(),
  };
  return table;
}

}  // namespace shaker::motion
