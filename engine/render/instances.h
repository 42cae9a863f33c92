// The CPU half of a frame: a DrawList turned into GPU instances of the unit meshes (every
// bodypart's shape placed by forward kinematics), the shadow casters' bounds (the light's frustum
// is fitted to them in shadow_fit.h), and the overlay's characters.
#pragma once

#include <string>
#include <vector>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/gpu_types.h"

namespace shaker::render {

struct FrameInstances {
  std::vector<GpuInstance> spheres;    // ellipsoids and capsule caps
  std::vector<GpuInstance> boxes;      // box bodyparts and solids
  std::vector<GpuInstance> cylinders;  // capsules' bodies and cylinders
  Bounds casters;                      // everything that casts a shadow
};

// Each instance's colour.w is its segment id (segments.h): 1, 2, ... over the actors' bodyparts,
// the bodies' bodyparts and the solids, in the list's order (a capsule's three pieces share
// their bodypart's).
FrameInstances build_instances(const DrawList& list);

// Sphere meshes by projected size (triangles are what lavapipe pays for: spend them where they
// show). Level l is used up to max_radius_px (the largest semi-axis, in pixels), where its
// silhouette strays 1.5 pixels at most (silhouette_error * max_radius_px <= 1.5): at 2 a head
// of 12 pixels already shows corners. Frequency 0 is the pentakis dodecahedron, the others geodesic
// spheres (sphere_mesh.h).
struct SphereLod {
  int frequency;
  double max_radius_px;
};
inline constexpr SphereLod kSphereLods[] = {{1, 10.0},  {0, 22.7},  {2, 30.6}, {3, 69.7},
                                            {4, 112.8}, {6, 254.8}, {8, 1e30}};
inline constexpr int kSphereLodCount = 7;

// The level of each sphere instance seen through `view_proj` (perspective or orthographic),
// where a unit length at clip-space w = 1 covers `pixels_per_unit` pixels.
std::vector<int> sphere_levels(const std::vector<GpuInstance>& spheres, const glm::mat4& view_proj,
                               double pixels_per_unit);

// The default unit vector towards the directional light (a scene's light replaces it): above,
// in front of the actors and to their right, so shadows fall behind them and towards the default
// cameras' side.
Vec3 light_direction();

// The text of the overlay: "frame N  t=S.SSS s" at the top left, and each actor's name centred
// above it when the list asks for names.
std::vector<GpuGlyph> build_overlay(const DrawList& list, const CameraView& view, int width,
                                    int height);
// The overlay's first line, e.g. "frame 12  t=0.400 s".
std::string overlay_caption(const DrawList& list);

}  // namespace shaker::render
