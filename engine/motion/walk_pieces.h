// The pieces a walk is built from, each starting where the previous one left the actor: a leg
// of the walk along a path (a start from standing, the style's gait repeated and bent onto the
// path, a stop into standing — thesis 5.2.2 step 5, the repetitions and the standing poses
// overlapped and clip-blended at their run-offs) and a turn (or a short shift) in place, whose
// steps the stance analyser inserts (motion/stance.h). Footstep phases are kept in seconds here;
// the model converts them to canonical time once the action's key-times are known.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "motion/actor_frame.h"
#include "motion/footsteps.h"
#include "motion/prepared_style.h"
#include "motion/stance.h"

namespace shaker::motion {

struct TimedPhase {
  int foot = 0;
  FootState state = FootState::kFree;
  double from = 0.0, to = 0.0;  // seconds
  // Where a plant is (else where the motion has the foot when it begins): a step in place lands
  // on its new place though the root is still turning when it strikes.
  std::optional<FootPlacement> at;
};

struct WalkPiece {
  ClipPtr clip;  // world
  TimeInterval span;
  double planted = 0.0;  // the last foot flat at the piece's end place
  std::vector<TimedPhase> phases;
  Pose end_pose;
  ActorFrame end_frame;
};

struct WalkSettings {
  const CharacterModel* model = nullptr;
  const PreparedBaseMotion* cycle = nullptr;
  double speed = 1.0;          // m/s along the path
  double corner_radius = 1.2;  // m, the largest arc a corner is rounded with
};

// The rest pose standing in `frame`.
Pose standing_in(const CharacterModel& m, const ActorFrame& frame);

// A leg of the walk from `start` (the actor's real pose in frame `from`, at `t0`) along
// `points` (world, the first being from.origin), ending standing at the last point facing
// along the last segment. nullopt when the leg is too short for one step of the gait.
std::optional<WalkPiece> walk_leg(const WalkSettings& s, const Pose& start, const ActorFrame& from,
                                  std::span<const Vec3> points, double t0);

// Steps in place (or a short way) from `start` in `from` to standing in `to`.
WalkPiece step_in_place(const CharacterModel& m, const Pose& start, const ActorFrame& to,
                        double t0);

}  // namespace shaker::motion
