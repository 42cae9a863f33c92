// libFuzzer target: any bytes through the BVH parser and, when they parse and a shipped joint
// map fits, through the whole import (retarget, resample, footsteps) and the BVH writer. Only
// shaker::Error may come out; a crash, a sanitizer report or a non-finite pose is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "io/bvh_writer.h"
#include "io/import_bvh.h"
#include "skeleton/humanoid.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace shaker;
  BvhMotion m;
  try {
    m = parse_bvh(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh");
  } catch (const Error&) {
    return 0;
  }
  for (size_t j = 0; j < m.joints.size(); ++j) {
    if (!is_finite(bvh_local_rotation(m, int(j), m.frame_count - 1))) std::abort();
  }
  if (m.frame_count > 2000) return 0;  // keep each input fast
  try {
    ImportOptions o;
    o.fps = 30.0;
    const ImportedMotion r = import_bvh(m, humanoid(), o);
    for (const Vec3& v : r.frames.rotations)
      if (!is_finite(v)) std::abort();
    for (const Vec3& v : r.frames.root)
      if (!is_finite(v)) std::abort();
    format_bvh(humanoid(), r.frames);
  } catch (const Error&) {
  }
  return 0;
}
