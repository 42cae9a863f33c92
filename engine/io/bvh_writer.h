// The BVH writer for any motion of a character model, in the model's own hierarchy: joints
// named after the bodyparts, offsets in metres, the root with 6 channels and every other joint
// with 3 (Zrotation Xrotation Yrotation, R = Rz * Rx * Ry), End Sites at the leaves' solid
// centres. Six decimals: degrees to 1e-6, metres to a micrometre. Each frame's angles are the
// Euler solution nearest the previous frame's (the other solution or a turn of 360 degrees
// away), so tools that interpolate channels do not pop where a bend passes 90 degrees.
#pragma once

#include <string>

#include "clip/clip.h"
#include "clip/sampled_primitive.h"

namespace shaker {

std::string format_bvh(const CharacterModel& model, const SampledFrames& frames);
// Samples the clip at `fps` over its interval (a clip-composite or final-cut alike).
std::string format_bvh(const Clip& clip, double fps);
void write_bvh_file(const std::string& path, const std::string& text);

// Euler angles (radians) of q for R = Rz(z) * Rx(x) * Ry(y), as the writer's channels list them.
Vec3 euler_zxy(const Quat& q);
// The same rotation's Euler angles nearest `previous` (component-wise, radians): of the two
// solutions (x, y, z) and (pi - x, y + pi, z + pi), each turned by whole turns towards it.
Vec3 euler_zxy_near(const Quat& q, const Vec3& previous);

}  // namespace shaker
