// An actor's read-only view of its world (thesis 5.1.2's target parameters): where other actors'
// handles and rigid bodies are at a time. Motion models read targets only through it, never
// through globals, so the director can give each actor the world as it stands when the actor
// acts.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace shaker::motion {

class WorldView {
 public:
  virtual ~WorldView() = default;
  // World position of another actor's handle at time t; nullopt when the actor or handle is
  // unknown.
  virtual std::optional<Vec3> actor_handle(std::string_view actor, std::string_view handle,
                                           double t) const = 0;
  // World position of a rigid body's centre at time t; nullopt when unknown.
  virtual std::optional<Vec3> rigid_body(std::string_view body, double t) const = 0;
  // How far a rigid body's lowest point lies below its centre as it is declared (a sphere's
  // radius): a throw aims that point, the first to touch where it lands; nullopt when unknown.
  virtual std::optional<double> rigid_body_below(std::string_view) const { return std::nullopt; }
  // Names for did-you-mean messages.
  virtual std::vector<std::string> actor_names() const = 0;
  virtual std::vector<std::string> rigid_body_names() const = 0;
};

// A world with nobody else in it (`shaker act`).
class EmptyWorld final : public WorldView {
 public:
  std::optional<Vec3> actor_handle(std::string_view, std::string_view, double) const override {
    return std::nullopt;
  }
  std::optional<Vec3> rigid_body(std::string_view, double) const override { return std::nullopt; }
  std::vector<std::string> actor_names() const override { return {}; }
  std::vector<std::string> rigid_body_names() const override { return {}; }
};

}  // namespace shaker::motion
