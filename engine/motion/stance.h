// The stance analyser (thesis 5.3.1): an action begins from the stance the actor is really in.
// A motion authored from one stance (feet parallel, say) is fitted to the actor's real one by
// editing the footsteps at its start, foot by foot:
//   - the real foot is where the motion's is (within tolerance): nothing changes;
//   - the motion plants the foot and later lifts it: its first plant is extended to where the
//     foot really is (the motion's own step then carries it to the motion's next plant);
//   - the motion keeps the foot planted throughout: a step is inserted at the start, from the
//     real placement to the motion's, the leg lifted half-way (one foot after the other); when
//     the motion's first phase has no room even for short steps, the foot stays where it is;
//   - the motion starts with the foot in the air and lands it where the foot already is: the
//     step is deleted and the foot stays planted until the motion next lifts it.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "clip/clip.h"
#include "motion/actor_frame.h"
#include "motion/footsteps.h"

namespace shaker::motion {

// Where a foot is: its ball and heel on the floor (world) and the heading of its toes.
struct FootPlacement {
  int foot = 0;
  Vec3 ball{0.0};
  Vec3 heel{0.0};
  double heading = 0.0;
};

// Every foot of the model (each bodypart with `.heel` and `.ball` handles), in `pose`.
std::vector<FootPlacement> measure_stance(const CharacterModel& model, const Pose& pose);

// The actor's frame over the feet of `pose` as the rest pose's frame (the origin) is over its
// own: facing `facing`, its origin where the rest stance's centre (the mean of its balls and
// heels), turned by `facing`, falls on the real stance's centre; origin.y = floor_y. An action
// authored standing at rest, placed in it, stands on the feet where they are, wherever a crouch
// or a turn of the hips has left the root.
ActorFrame frame_over_feet(const CharacterModel& model, const Pose& pose, double facing,
                           double floor_y);

// The feet's heading in `pose` less their heading at rest, averaged over the feet (radians).
double stance_facing(const CharacterModel& model, const Pose& pose);

// Whether every foot of `pose` stands flat on the floor at floor_y: its ball and heel within
// `tolerance` of their rest heights above it.
bool stands_on_floor(const CharacterModel& model, const Pose& pose, double floor_y,
                     double tolerance = 0.01);

struct StanceOptions {
  double tolerance = 0.01;           // metres between real and authored ball or heel
  double heading_tolerance = 0.087;  // radians (5 degrees)
  double step_seconds = 0.4;  // an inserted step (shortened, to 0.25 s, to fit the first phase)
  double lift = 0.05;         // metres the foot rises at mid-step
  int step_keys = 1;          // the leg's keys along an inserted step (1: at its middle)
};

struct StanceFit {
  ClipPtr motion;                 // with the inserted steps' leg motion
  std::vector<FootPhase> phases;  // canonical time
  std::vector<PlantOverride> overrides;
  std::vector<std::string> notes;  // what was inserted, extended or deleted
};

// `motion` in the world, its key-times in seconds, its phases in canonical time; `start` the
// actor's real pose at the motion's first key-time. Each inserted step ends by the second
// key-time.
StanceFit fit_stance(const ClipPtr& motion, std::span<const KeyTime> key_times,
                     std::span<const FootPhase> phases, const Pose& start,
                     const StanceOptions& options = {});

}  // namespace shaker::motion
