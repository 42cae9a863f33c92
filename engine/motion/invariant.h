// Invariants (thesis 5.1.5): geometric conditions a motion model asks to hold over an interval of
// its canonical time — foot plants, gaze, contact. An invariant is identified by its kind and
// the point it constrains; it has one value over its interval, and at most one invariant of a
// kind is active on a point at any instant. Motion models export them in canonical time so that
// they follow the action when its timing changes; this file is the one bridge that turns them
// into the constraint engine's ik::TimedConstraint.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ik/constraint_engine.h"
#include "motion/action_clock.h"
#include "style/style.h"

namespace shaker::motion {

enum class InvariantKind {
  kNail,         // the point stays at `point` (world)
  kOrientation,  // the point's bodypart keeps the world orientation `orientation`
  kAim,          // `axis` of the bodypart points from the point at `point` or at `target`
  kAboveFloor,   // the point stays at or above the floor height `point.y`
  kTouch,        // the point stays on `target`, another point of the same actor
};

struct ActionInvariant {
  std::string name;  // for reports: "L_Foot.ball plant", "gaze-on-watch"
  InvariantKind kind = InvariantKind::kNail;
  BodyPoint handle;
  Vec3 point{0.0};
  Quat orientation{1.0, 0.0, 0.0, 0.0};
  Vec3 axis{0.0, 0.0, 1.0};
  std::optional<BodyPoint> target;
  double from = 0.0;  // canonical time
  double to = 0.0;
  int priority = 0;    // 0: held exactly (plants); higher: as well as possible without them
  bool plant = false;  // a foot plant: what the quality metrics call "planted"
};

const char* invariant_kind_name(InvariantKind kind);

// Throws shaker::Error for an interval outside [0, key-time count - 1] or reversed, non-finite
// values, a bodypart the model lacks, and two invariants of one kind on one point whose
// intervals overlap.
void check_invariants(const CharacterModel& model, std::span<const ActionInvariant> invariants,
                      int key_time_count);

// The constraint engine's form: each invariant's interval converted from canonical time through
// the action's key-times (seconds of animation time), its constraint, and the groups between
// its bodypart and the root (for an aim at a point of the body, the aiming bodypart's own group
// and those between its target and the root). `actor` is the actor's index in the solve. With `motion` (the action's
// motion, as the actor passes it), an aim at a point of the body follows that point as `motion`
// moves it, so that the eyes watching a hand turn to it without pulling it towards them.
std::vector<ik::TimedConstraint> to_timed_constraints(const CharacterModel& model,
                                                      std::span<const ActionInvariant> invariants,
                                                      std::span<const KeyTime> key_times,
                                                      int actor = 0,
                                                      const ClipPtr& motion = nullptr);

// The same through an action's clock (its key-times and pauses).
std::vector<ik::TimedConstraint> to_timed_constraints(const CharacterModel& model,
                                                      std::span<const ActionInvariant> invariants,
                                                      const ActionClock& clock, int actor = 0,
                                                      const ClipPtr& motion = nullptr);

// An invariant's interval in seconds of animation time.
TimeInterval invariant_seconds(const ActionInvariant& inv, std::span<const KeyTime> key_times);
TimeInterval invariant_seconds(const ActionInvariant& inv, const ActionClock& clock);

// The same invariant on the lateral counterpart of the body (the mirror of a left-handed
// motion's invariants for a right-handed action): points through the model's mirror map,
// world values reflected across the actor frame's X = 0 plane (`point` and `axis` in the actor's
// frame at the time of mirroring).
ActionInvariant mirror_invariant(const CharacterModel& model, const ActionInvariant& inv);
BodyPoint mirror_point(const CharacterModel& model, const BodyPoint& p);

}  // namespace shaker::motion
