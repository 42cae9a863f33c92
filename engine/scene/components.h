// The components a scene's entities carry (the static model: what the scene file says). Each is
// plain data; what running the scene computes lives in scene/scene_state.h.
#pragma once

#include <string>
#include <vector>

#include "core/math.h"
#include "motion/actor_frame.h"
#include "scene/registry.h"
#include "skeleton/character_model.h"

namespace shaker::scene {

// Every entity has one: its name, unique in the scene (references use it).
struct Named {
  std::string name;
};

using Colour = Vec3;  // linear 0..1

struct ActorComponent {
  const CharacterModel* character = nullptr;
  motion::ActorFrame start;  // standing here at time 0
  Colour colour{0.80, 0.45, 0.25};
  int script = 0;  // index into SceneModel::scripts
};

// Props take the first three; rigid bodies any (a cylinder: diameter x, height y along Y; a
// convex hull: its points, `size` their bounding extents).
enum class Shape { kBox, kSphere, kCapsule, kCylinder, kConvexHull };

// A static box or platform (tables, steps): full extents, centred at `centre`, turned `facing`
// radians about +Y.
struct PropComponent {
  Shape shape = Shape::kBox;
  Vec3 size{1.0};  // box: full extents; sphere: diameter in x; capsule: diameter x, length y
  Vec3 centre{0.0};
  double facing = 0.0;
  Colour colour{0.55, 0.55, 0.60};
};

// A rigid body declared for the physics sandbox (issue 14 simulates it); until then it rests
// where it is declared.
struct RigidBodyComponent {
  Shape shape = Shape::kBox;
  Vec3 size{0.2};
  double mass = 1.0;  // kg
  Vec3 position{0.0};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
  Vec3 velocity{0.0};          // m/s
  Vec3 angular_velocity{0.0};  // rad/s
  Colour colour{0.30, 0.45, 0.80};
  double friction = 0.5;
  double restitution = 0.0;
  double rolling_friction = 0.0;
  std::vector<Vec3> points;  // kConvexHull, about the body's centre
};

enum class CameraMode { kFrameAll, kFollow, kFixed };

struct CameraComponent {
  CameraMode mode = CameraMode::kFrameAll;
  Vec3 position{0.0, 1.5, 5.0};    // kFixed
  Vec3 target{0.0, 1.0, 0.0};      // kFixed
  Vec3 direction{0.45, 0.3, 1.0};  // automatic modes: from the framed point towards the eye
  double fov_deg = 40.0;
  Entity actor;  // kFollow
  double margin = 1.2;
};

// sin(6 degrees): the lowest a light may shine from (render::RenderSettings refuses lower).
inline constexpr double kMinLightElevation = 0.1045;

// The scene's directional light (one at most: the renderer draws one).
struct LightComponent {
  Vec3 direction{-0.4, -1.0, -0.3};  // where the light travels
  double intensity = 1.0;
};

}  // namespace shaker::scene
