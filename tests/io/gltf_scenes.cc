#include "gltf_scenes.h"

#include "skeleton/humanoid.h"

namespace shaker::testing {

GltfCharacter turning_humanoid(const std::string& name, int frames, double fps) {
  const CharacterModel& h = humanoid();
  GltfCharacter c{name, &h, Vec3(0.2, 0.4, 0.9), {}};
  c.frames.fps = fps;
  c.frames.frame_count = frames;
  c.frames.groups = h.all_groups();
  for (int f = 0; f < frames; ++f) {
    const double u = frames > 1 ? double(f) / (frames - 1) : 0.0;
    c.frames.root.push_back(Vec3(0.0, 1.0, f / fps));
    for (int b = 0; b < h.bodypart_count(); ++b) {
      Vec3 r(0.0);
      if (b == kWaist) r = Vec3(0.0, 2.0 * kPi * u, 0.0);
      if (b == kLForearm) r = Vec3(-0.5 * kPi * u, 0.0, 0.0);
      c.frames.rotations.push_back(r);
    }
  }
  return c;
}

GltfSolid static_box(const std::string& name) {
  GltfSolid s;
  s.name = name;
  s.shape = {ShapeKind::kBox, Vec3(0.4, 0.3, 0.6), Vec3(0.0)};
  s.poses = {{Vec3(1.0, 0.15, 2.0), axis_angle(Vec3(0, 1, 0), 30.0 * kDegToRad)}};
  return s;
}

GltfSolid falling_ball(const std::string& name, int frames, double fps) {
  GltfSolid s;
  s.name = name;
  s.shape = {ShapeKind::kEllipsoid, Vec3(0.2), Vec3(0.0)};
  s.colour = Vec3(0.9, 0.1, 0.1);
  s.fps = fps;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    s.poses.push_back({Vec3(-1.0, 2.0 - 4.9 * t * t, 0.0), identity_quat()});
  }
  return s;
}

GltfScene three_object_scene() {
  return {{turning_humanoid("hero", 31, 30.0)},
          {static_box("crate"), falling_ball("ball", 16, 30.0)}};
}

}  // namespace shaker::testing
