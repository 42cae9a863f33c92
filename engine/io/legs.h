// A character's two legs, found from its data rather than from name prefixes: the feet are the
// bodyparts holding the standard "<Foot>.heel" handles (humanoid.md), the left one the foot
// further along +X at rest (left is +X), the right one its mirror (the table's mirror column);
// each foot's parent is the shin, the shin's the thigh, and the toes the foot's hinged child.
#pragma once

#include <array>

#include "skeleton/character_model.h"

namespace shaker {

struct Leg {
  int thigh = -1, shin = -1, foot = -1;
  int toes = -1;                 // -1 without a hinged child of the foot
  const Handle* heel = nullptr;  // "<Foot>.heel" and "<Foot>.ball", held by the foot
  const Handle* ball = nullptr;
};

// [0] the left leg, [1] the right. Throws unless the model has exactly two feet with heel and
// ball handles, mirrors of each other, each below a shin (a hinge) below a thigh.
std::array<Leg, 2> character_legs(const CharacterModel& model);

}  // namespace shaker
