// The walk's plants (motion/models/walk.cc): the gait's footsteps become plant invariants read
// from the rough-cut; these operations shape them into plants a rigid foot meets without the leg
// over-reaching, and key the rough-cut's feet onto them.
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "clip/clip.h"
#include "motion/footsteps.h"
#include "motion/motion_model.h"
#include "motion/stance.h"

namespace shaker::motion {

// The plants whose place a piece gave (a step in place) put there.
void place_plants(const CharacterModel& m,
                  std::span<const std::pair<FootPhase, FootPlacement>> placed,
                  std::vector<ActionInvariant>& invariants);

// A flat foot's ball put at the heel's rest distance along the heel-to-ball heading, its toes
// facing along it.
void square_flat_plants(const CharacterModel& m, std::vector<ActionInvariant>& invariants);

// A plant continuing the foot's previous one keeps the handle the two share where it was.
void continue_plants(const CharacterModel& m, std::vector<ActionInvariant>& invariants);

// Each stance between the walk's first and last moved to the mean of where the rough-cut has its
// nailed handles.
void centre_stances(const CharacterModel& m, const Clip& motion, std::span<const KeyTime> times,
                    std::vector<ActionInvariant>& invariants);

// Which legs a key of onto_plants moves: the walk's only where their own foot is planted (a
// swinging leg keyed at the other foot's keys leapt); a throw's both at every key (its feet stay
// put while it turns: keyed alone, the leg the other's keys left free snapped the hand, pop 6-8).
enum class PlantKeying { kPlantedLegs, kBothLegs };

// The rough-cut's feet keyed onto their plants through a space-warp of the root and legs.
ClipPtr onto_plants(const CharacterModel& m, const ClipPtr& motion,
                    std::span<const ActionInvariant> invariants, std::span<const KeyTime> times,
                    PlantKeying keying = PlantKeying::kPlantedLegs);

// A toe-lock's foot rolled back about its ball, at each frame (`fps` from the first key-time)
// where the rough-cut rolls it further than the toes' hinge lets them lie flat, by an eased
// space-warp of the root and legs (the other foot kept where it is).
ClipPtr cap_toe_roll(const CharacterModel& m, const ClipPtr& motion,
                     std::span<const ActionInvariant> invariants, std::span<const KeyTime> times,
                     double fps);

// The soles' corners kept above the floor between each foot's flat phases.
void add_sole_clearance(const CharacterModel& m, double last_canonical,
                        std::span<const FootPhase> phases,
                        std::vector<ActionInvariant>& invariants);

}  // namespace shaker::motion
