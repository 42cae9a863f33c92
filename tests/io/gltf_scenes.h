// Small scenes for the glTF export's tests: the humanoid moving through simple known motion, a
// static box and an animated sphere, each with values the tests can predict.
#pragma once

#include "io/gltf_scene.h"

namespace shaker::testing {

// The humanoid at rest walking along +Z at 1 m/s from (0, 1, 0), its Waist turning a whole
// turn about +Y and its left elbow bending to 90 degrees over the frames.
GltfCharacter turning_humanoid(const std::string& name, int frames, double fps);
// A 0.4 x 0.3 x 0.6 box standing on the floor at (1, 0.15, 2), turned 30 degrees about +Y.
GltfSolid static_box(const std::string& name);
// A ball of radius 0.1 falling from y = 2 at x = -1: y = 2 - 4.9 t^2, frames at `fps`.
GltfSolid falling_ball(const std::string& name, int frames, double fps);
// The three above: "hero" (31 frames at 30 fps), "crate", "ball" (16 frames at 30 fps).
GltfScene three_object_scene();

}  // namespace shaker::testing
