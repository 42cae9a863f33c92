// The RigidBody character class (thesis 4.1.1.1): one bodypart with a single Rigid-Body joint,
// used for balls, boxes and props.
#pragma once

#include <string>

#include "skeleton/character_model.h"

namespace shaker {

// A solid of uniform density; its frame's origin is its centre of mass.
CharacterModel make_rigid_body(const std::string& name, const Shape& shape, double mass);
CharacterModel make_ball(const std::string& name, double radius, double mass);
CharacterModel make_box(const std::string& name, const Vec3& extent, double mass);
// A capsule along Y: `length` between the cap centres.
CharacterModel make_capsule(const std::string& name, double radius, double length, double mass);

}  // namespace shaker
