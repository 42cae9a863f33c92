#include "io/legs.h"

#include <string>
#include <vector>

#include "core/error.h"

namespace shaker {

namespace {

// Bodypart b's joint centre at rest, in the world (every rotation identity).
Vec3 rest_position(const CharacterModel& model, int b) {
  Vec3 p(0.0);
  for (; b >= 0; b = model.bodypart(b).parent) p += model.bodypart(b).offset;
  return p;
}

const Handle* foot_handle(const CharacterModel& model, int foot, const char* what) {
  const int h = model.find_handle(model.bodypart(foot).name + "." + what);
  return h >= 0 && model.handles()[h].bodypart == foot ? &model.handles()[h] : nullptr;
}

Leg leg_of(const CharacterModel& model, int foot) {
  Leg leg;
  leg.foot = foot;
  leg.shin = model.bodypart(foot).parent;
  leg.thigh = leg.shin > 0 ? model.bodypart(leg.shin).parent : -1;
  leg.heel = foot_handle(model, foot, "heel");
  leg.ball = foot_handle(model, foot, "ball");
  const std::string& name = model.bodypart(foot).name;
  if (leg.thigh <= 0 || model.bodypart(leg.shin).joint.type != JointType::kHinge)
    throw Error(model.class_name() + ": foot " + name +
                " must hang below a shin (a hinge) below a thigh");
  for (int c = foot + 1; c < model.bodypart_count() && leg.toes < 0; ++c) {
    if (model.bodypart(c).parent == foot && model.bodypart(c).joint.type == JointType::kHinge)
      leg.toes = c;
  }
  return leg;
}

}  // namespace

std::array<Leg, 2> character_legs(const CharacterModel& model) {
  std::vector<int> feet;
  for (const Handle& h : model.handles()) {
    if (h.name == model.bodypart(h.bodypart).name + ".heel") feet.push_back(h.bodypart);
  }
  if (feet.size() != 2 || model.bodypart(feet[0]).mirror != feet[1])
    throw Error(model.class_name() +
                ": expected two feet with '<Foot>.heel' handles, mirrors of each other, found " +
                std::to_string(feet.size()));
  if (rest_position(model, feet[1]).x > rest_position(model, feet[0]).x)
    std::swap(feet[0], feet[1]);  // left is +X
  std::array<Leg, 2> legs = {leg_of(model, feet[0]), leg_of(model, feet[1])};
  for (const Leg& leg : legs) {
    if (!leg.heel || !leg.ball)
      throw Error(model.class_name() + ": foot " + model.bodypart(leg.foot).name +
                  " needs '.heel' and '.ball' handles");
  }
  return legs;
}

}  // namespace shaker
