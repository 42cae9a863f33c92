// The BVH writer for any motion of a character model, in the model's own hierarchy: joints
// named after the bodyparts, offsets in metres, the root with 6 channels and every other joint
// with 3 (Zrotation Xrotation Yrotation, R = Rz * Rx * Ry), End Sites at the leaves' solid
// centres. Six decimals: degrees to 1e-6, metres to a micrometre.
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

}  // namespace shaker
