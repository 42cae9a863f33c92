// The canonical humanoid "adult-male-180" (thesis 4.1.1.2, ../shared/design/humanoid.tsv): 21
// bodyparts, 7 bodypart-groups, 49 DOFs, 75 kg, with the standard IK handles of humanoid.md.
#pragma once

#include <string>

#include "skeleton/character_model.h"

namespace shaker {

// Bodypart indices, in the table's order.
enum HumanoidPart : int {
  kWaist,
  kAbdomen,
  kChest,
  kNeck,
  kHead,
  kLShoulder,
  kLBicep,
  kLForearm,
  kLHand,
  kRShoulder,
  kRBicep,
  kRForearm,
  kRHand,
  kLThigh,
  kLShin,
  kLFoot,
  kLToes,
  kRThigh,
  kRShin,
  kRFoot,
  kRToes,
  kHumanoidPartCount
};

// Group indices, in the thesis' order.
enum HumanoidGroup : int {
  kGroupWaist,
  kGroupTorso,
  kGroupHeadNeck,
  kGroupLeftLeg,
  kGroupRightLeg,
  kGroupLeftArm,
  kGroupRightArm,
  kHumanoidGroupCount
};

// The project's own definition, built once.
const CharacterModel& humanoid();
// Its table (with the header comments), as `shaker skeleton` prints it.
std::string humanoid_table();

}  // namespace shaker
