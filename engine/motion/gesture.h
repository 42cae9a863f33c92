// The gesture specialisation of motion models with one base motion (thesis appendix B:
// check-watch, shrug, head-shake...): no blending; the base motion is mirrored when the action's
// hand is not the one it was performed with, retimed so that its key-times fall where the
// model's timing parameters put them, placed in the actor's frame, and its footsteps fitted to
// the stance the actor is really in (motion/stance.h). The style's invariants come along,
// mirrored with it.
#pragma once

#include <span>
#include <vector>

#include "motion/action.h"
#include "motion/footsteps.h"
#include "motion/gesture_repeat.h"
#include "motion/stance.h"

namespace shaker::motion {

struct GestureMotion {
  ClipPtr motion;                  // world
  std::vector<KeyTime> key_times;  // seconds of animation time
  std::vector<FootPhase> phases;   // canonical time, fitted to the actor's real stance
  std::vector<PlantOverride> overrides;
  std::vector<std::string> notes;  // what the stance analyser changed
  bool mirrored = false;
};

// The base motion's key-times, shifted so that the first plays at `start_time`.
std::vector<KeyTime> shifted_key_times(const BaseMotion& base_motion, double start_time);

// A clip in the actor's frame at the origin, placed in the world frame `frame`.
ClipPtr place_in_frame(const ClipPtr& clip, const ActorFrame& frame);

// `key_times` as from shifted_key_times, possibly stretched by the model. With more than one
// cycle in `repeat`, the cycle is repeated after the retiming (the returned key-times and phases
// those of the repeated motion). Throws shaker::Error when the style has no base motion or the
// key-times do not fit it.
GestureMotion gesture_motion(const PreparedStyle& style, const ActionStart& start, Handedness hand,
                             std::span<const KeyTime> key_times, const GestureRepeat& repeat = {});

// `motion` with what it does over [from, to] steadied: mixed, by `weight` in [0, 1], with a
// Hermite from its pose at `from` to its pose at `to`. A hold shortened below the base motion's
// own plays the motion
// authored inside it (a head shake while reading the watch) faster; steadying it by the
// shortening keeps that texture from turning into a flicker.
ClipPtr steadied_hold(const ClipPtr& motion, double from, double to, double weight);

// `motion` held still at its pose at `from` over [from, to], mixed in by `weight` in [0, 1]; the
// displacement the hold skipped eases out over [to, settle] (a space-warp). A hold too short to
// read is still, with no Hermite bump between the poses at its ends.
ClipPtr frozen_hold(const ClipPtr& motion, double from, double to, double settle, double weight);

// The handedness a base motion is performed with, `kRight` when the style says none.
Handedness performed_hand(const BaseMotion& base_motion);

}  // namespace shaker::motion
