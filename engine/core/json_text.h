// The few pieces of JSON text the output files are written from (no JSON library: the
// files are flat and written once): ground truth, metrics.json, glTF, so every writer quotes
// and formats numbers the same way.
#pragma once

#include <string>
#include <string_view>

#include "core/math.h"

namespace shaker {

// "text" with ", \ and control characters escaped.
std::string json_string(std::string_view text);
// A finite number in the shortest form that reads back to the same double ("0.5", "1e-07");
// throws shaker::Error for NaN or infinity, which JSON cannot carry.
std::string json_number(double v);
// [x, y, z]
std::string json_vec3(const Vec3& v);

}  // namespace shaker
