// libFuzzer target for the importer's clean-up (`import-bvh --clean`): a BVH file that imports
// has its detected plants pinned through the constraint engine; the final-cut must keep the
// input's frame count and rate and hold only finite values. Only shaker::Error may come out.
#include <cstdlib>

#include "fuzz_import.h"
#include "io/pin_plants.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace shaker;
  // The engine solves every planted frame by IK: a few seconds of motion at most per input.
  const auto m = fuzz::import_bytes(data, size, 240);
  if (!m || m->frames.frame_count > 90) return 0;
  try {
    const PinnedPlants p = pin_plants(humanoid(), m->frames, m->footsteps);
    if (p.frames.frame_count != m->frames.frame_count || p.frames.fps != m->frames.fps)
      std::abort();
    if (!fuzz::finite_frames(p.frames) || !(p.max_residual >= 0.0)) std::abort();
  } catch (const Error&) {
  }
  return 0;
}
