// Shared by the fuzzers that start from a BVH file: the bytes through the parser and the import
// (a shipped joint map, 30 fps, footsteps detected), or nothing when either refuses them with a
// shaker::Error. Inputs of many frames are set aside so that each input stays fast.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "io/import_bvh.h"
#include "skeleton/humanoid.h"

namespace shaker::fuzz {

inline std::optional<ImportedMotion> import_bytes(const uint8_t* data, size_t size,
                                                  int max_frames) {
  try {
    const BvhMotion m =
        parse_bvh(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh");
    if (m.frame_count > max_frames) return std::nullopt;
    ImportOptions o;
    o.fps = 30.0;
    return import_bvh(m, humanoid(), o);
  } catch (const Error&) {
    return std::nullopt;
  }
}

inline bool finite_frames(const SampledFrames& f) {
  for (const Vec3& v : f.rotations)
    if (!is_finite(v)) return false;
  for (const Vec3& v : f.root)
    if (!is_finite(v)) return false;
  return true;
}

}  // namespace shaker::fuzz
