// motion/gesture.h's frozen_hold: a hold kept still at its first pose, the displacement it skipped
// eased out afterwards; every invalid input refused.
#include <gtest/gtest.h>

#include "core/error.h"
#include "motion/gesture.h"
#include "motion/models/models.h"
#include "script/actor.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"

namespace shaker::motion {
namespace {

// The impatient check-watch's base motion, as the model places it: look at 0.6 s, lower at 1.1 s,
// end at 1.5 s.
GestureMotion impatient_glance() {
  StyleLibrary styles{std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid()};
  const PreparedStylePtr style = styles.load(motion_model_entry("check-watch"), "impatient");
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  const ActionStart start = script::action_start(actor, {});
  const std::vector<KeyTime> times = shifted_key_times(*style->base_motions().front().source, 0.0);
  return gesture_motion(*style, start, Handedness::kLeft, times);
}

Vec3 palm(const Clip& clip, double t) {
  Pose p;
  clip.pose(t, p);
  return handle_position(humanoid(), p, humanoid().handle("L_Hand.palm"));
}

TEST(FrozenHold, HoldsStillThenEasesBackOntoTheMotion) {
  const GestureMotion g = impatient_glance();
  const ClipPtr held = frozen_hold(g.motion, 0.6, 1.1, 1.5, 1.0);
  const Vec3 at_look = palm(*held, 0.6);
  EXPECT_LT(glm::length(at_look - palm(*g.motion, 0.6)), 1e-9);
  for (double t = 0.6; t <= 1.1; t += 0.05) EXPECT_LT(glm::length(palm(*held, t) - at_look), 1e-9);
  // The original motion moves its palm in the hold (the impatient head shake, the arm settling).
  EXPECT_GT(glm::length(palm(*g.motion, 1.1) - palm(*g.motion, 0.6)), 0.002);
  // Before the hold and from `settle` on, the motion itself.
  for (double t : {0.0, 0.3, 0.55, 1.5})
    EXPECT_LT(glm::length(palm(*held, t) - palm(*g.motion, t)), 1e-9) << t;
  // Between, no frame-to-frame step larger than the motion's own largest plus the eased-out
  // displacement's share: continuous, no jump at `to`.
  double largest = 0.0;
  for (double t = 1.1; t < 1.5; t += 1.0 / 30.0)
    largest = std::max(largest, glm::length(palm(*held, t + 1.0 / 30.0) - palm(*held, t)));
  EXPECT_LT(largest, 0.2);
  EXPECT_LT(glm::length(palm(*held, 1.1 + 1e-4) - at_look), 1e-3);
}

TEST(FrozenHold, WeightMixesTheStillHoldWithTheMotion) {
  const GestureMotion g = impatient_glance();
  EXPECT_EQ(frozen_hold(g.motion, 0.6, 1.1, 1.5, 0.0), g.motion);
  const ClipPtr half = frozen_hold(g.motion, 0.6, 1.1, 1.5, 0.5);
  const double moved = glm::length(palm(*g.motion, 0.9) - palm(*g.motion, 0.6));
  const double half_moved = glm::length(palm(*half, 0.9) - palm(*half, 0.6));
  EXPECT_GT(half_moved, 0.2 * moved);
  EXPECT_LT(half_moved, 0.8 * moved);
}

TEST(FrozenHold, AZeroLengthHoldOnlyEasesOut) {
  const GestureMotion g = impatient_glance();
  const ClipPtr held = frozen_hold(g.motion, 0.6, 0.6, 1.0, 1.0);
  EXPECT_LT(glm::length(palm(*held, 0.6) - palm(*g.motion, 0.6)), 1e-9);
  EXPECT_LT(glm::length(palm(*held, 1.2) - palm(*g.motion, 1.2)), 1e-9);
}

TEST(FrozenHold, RefusesEveryInvalidInput) {
  const GestureMotion g = impatient_glance();
  EXPECT_THROW(frozen_hold(nullptr, 0.6, 1.1, 1.5, 1.0), Error);
  EXPECT_THROW(frozen_hold(g.motion, 1.1, 0.6, 1.5, 1.0), Error);   // to before from
  EXPECT_THROW(frozen_hold(g.motion, 0.6, 1.1, 1.1, 1.0), Error);   // settle not after to
  EXPECT_THROW(frozen_hold(g.motion, -1.0, 1.1, 1.5, 1.0), Error);  // before the motion
  EXPECT_THROW(frozen_hold(g.motion, 0.6, 1.1, 9.0, 1.0), Error);   // after it
  EXPECT_THROW(frozen_hold(g.motion, std::nan(""), 1.1, 1.5, 1.0), Error);
  EXPECT_THROW(frozen_hold(g.motion, 0.6, 1.1, 1.5, 1.5), Error);
  EXPECT_THROW(frozen_hold(g.motion, 0.6, 1.1, 1.5, -0.1), Error);
  EXPECT_THROW(frozen_hold(g.motion, 0.6, 1.1, 1.5, std::nan("")), Error);
  try {
    frozen_hold(g.motion, 0.6, 1.1, 1.1, 1.0);
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "frozen hold: needs 0 <= from <= to < settle <= 1.5 (the motion's interval), got "
                 "0.6, 1.1, 1.1");
  }
}

}  // namespace
}  // namespace shaker::motion
