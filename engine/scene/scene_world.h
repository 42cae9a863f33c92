// The world as one actor of a running scene sees it (motion/world_view.h): the other actors'
// handles where their final-cuts put them at the time asked — standing at their start before
// they have been directed — the props where the scene declares them and the rigid bodies where
// the simulation put them at that time, once simulated (their centre; NAME.top the centre of
// their top face).
#pragma once

#include "motion/world_view.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::scene {

class SceneWorld final : public motion::WorldView {
 public:
  SceneWorld(const SceneModel& scene, const SceneState& state) : scene_(scene), state_(state) {}

  std::optional<Vec3> actor_handle(std::string_view actor, std::string_view handle,
                                   double t) const override;
  std::optional<Vec3> rigid_body(std::string_view body, double t) const override;
  std::optional<double> rigid_body_below(std::string_view body) const override;
  std::vector<std::string> actor_names() const override;
  std::vector<std::string> rigid_body_names() const override;

 private:
  const SceneModel& scene_;
  const SceneState& state_;
};

// A rigid body at time t: where the simulation put it (state.bodies), else where it is declared.
Vec3 body_position(const SceneModel& scene, const SceneState& state, Entity body, double t);
physics::BodyState body_state(const SceneModel& scene, const SceneState& state, Entity body,
                              double t);

// An actor's pose at time t: its final-cut's (held at its ends), else its start pose.
Pose actor_pose(const SceneModel& scene, const SceneState& state, int script, double t);

}  // namespace shaker::scene
