// Small worlds the physics tests share: a ball, a box, a box-shaped "hand" actor on a path.
#pragma once

#include <functional>

#include "core/error.h"
#include "physics/physics_state.h"
#include "skeleton/rigid_body.h"

namespace shaker::physics::testing {

inline BodyDesc ball(const std::string& name, double radius, const Vec3& at, double mass = 0.5) {
  BodyDesc b;
  b.name = name;
  b.shape = {BodyShape::kSphere, Vec3(2.0 * radius), {}};
  b.mass = mass;
  b.pose.translation = at;
  return b;
}

inline BodyDesc box(const std::string& name, const Vec3& size, const Vec3& at, double mass = 1.0) {
  BodyDesc b;
  b.name = name;
  b.shape = {BodyShape::kBox, size, {}};
  b.mass = mass;
  b.pose.translation = at;
  return b;
}

// A one-bodypart character: a 10 cm box whose proxy is "<actor>.Body".
inline const CharacterModel& hand_character() {
  static const CharacterModel c = make_box("hand", Vec3(0.1), 0.5);
  return c;
}

// The hand's frame along `path(t)` (its only bodypart), for every actor of the model.
using Path = std::function<Transform(double t)>;
inline ProxyDrive follow(std::vector<Path> paths) {
  return [paths](double t, ActorTransforms& out) {
    for (size_t a = 0; a < paths.size(); ++a) out[a][0] = paths[a](t);
  };
}

// Steps until time t.
inline void run_to(PhysicsState& s, double t) {
  while (time(s) < t - 1e-9) step(s);
}

}  // namespace shaker::physics::testing
