// Footsteps (thesis 5.1.1.2, 5.3.1): the phases a style's footstep annotations give each foot —
// free (in the air), heel-lock (from heel-strike: the heel nailed where it struck, the foot free
// to roll down onto it) and flat (from toe-strike until lift-off: heel and ball nailed, the toes
// flat on the floor) — and the invariants that enforce them, planted where the feet really are
// in the motion. (A toe-lock phase — the ball nailed, the heel only kept above the floor so it
// may rise before lift-off — needs a heel-off event the style format does not have yet; walking
// will add it.)
#pragma once

#include <span>
#include <vector>

#include "clip/clip.h"
#include "motion/invariant.h"
#include "style/style.h"

namespace shaker::motion {

// kToeLock (after a heel-off, until lift-off: the ball nailed, the toes flat, the heel only kept
// above the floor so it may rise) is what walking adds; a style's footstep lines have no
// heel-off, so a model finds it in its motion (motion/gait.h).
enum class FootState { kFree, kHeelLock, kFlat, kToeLock };

// One foot in one state over a canonical-time interval.
struct FootPhase {
  int foot = 0;  // the Foot bodypart
  FootState state = FootState::kFree;
  double from = 0.0;
  double to = 0.0;
  bool operator==(const FootPhase&) const = default;
};

const char* foot_state_name(FootState state);

// The phases of every annotated foot over the whole base motion, in canonical time (its
// key-times): each foot's events in time order; before its first event a foot is flat when that
// event is a lift-off and free otherwise. Events outside the key-times are clamped to them.
std::vector<FootPhase> foot_phases(const BaseMotion& base_motion);

// The phases of the mirrored motion (each foot its lateral counterpart).
std::vector<FootPhase> mirror_phases(const CharacterModel& model,
                                     std::span<const FootPhase> phases);

// The invariants of the planted phases, their values read from `motion` (world) at the start
// of each phase: heel-lock nails the heel; flat nails heel and ball and the toes' heading.
// Positions are put on the floor at the handle's height in the rest pose, so a plant neither sinks
// nor floats. `first` may place a foot's plant at canonical time 0 elsewhere (the stance analyser's
// real stance).
struct PlantOverride {
  int foot = -1;
  Vec3 ball{0.0};
  Vec3 heel{0.0};
  double heading = 0.0;
};
std::vector<ActionInvariant> footstep_invariants(const CharacterModel& model, const Clip& motion,
                                                 std::span<const KeyTime> key_times,
                                                 std::span<const FootPhase> phases,
                                                 std::span<const PlantOverride> first = {});

// The Toes bodypart of a Foot (its child), and the foot's heel and ball handle names.
int toes_of(const CharacterModel& model, int foot);
std::string heel_handle(const CharacterModel& model, int foot);
std::string ball_handle(const CharacterModel& model, int foot);

}  // namespace shaker::motion
