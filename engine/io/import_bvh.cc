#include "io/import_bvh.h"

#include <cmath>

#include "io/contact_labels.h"
#include "io/resample.h"

namespace shaker {

ImportedMotion import_bvh(const BvhMotion& motion, const CharacterModel& target,
                          const ImportOptions& options) {
  ImportedMotion out;
  const JointMap map = options.map_file.empty() ? recognise_joint_map(motion)
                                                : read_joint_map_file(options.map_file);
  out.map_recognised = options.map_file.empty();
  out.source_fps_given = options.source_fps > 0.0;
  RetargetOptions ro;
  ro.source_fps = options.source_fps;
  ro.level_floor = map.name != "shaker";
  Retargeted r = retarget(motion, bind_joint_map(map, motion, target), target, ro);
  out.report = std::move(r.report);
  out.source_clamped = std::move(r.clamped);
  // amc2bvh writes 30 fps unless told otherwise, while CMU captured at 120 (16_01.bvh).
  if (options.source_fps <= 0.0 && std::abs(motion.frame_time - 0.033333) < 1e-6)
    out.report.warnings.push_back(
        "Frame Time 0.033333 is amc2bvh's default; CMU captures run at 120 fps "
        "(--fps 120 if this is one)");
  if (options.fps > 0.0 && std::abs(options.fps - r.frames.fps) > 1e-9) {
    out.frames = resample(target, r.frames, options.fps);
  } else {
    out.frames = std::move(r.frames);
  }
  if (options.footsteps) {
    // The source's feet say where the motion is planted; the retargeted feet stand there (on the
    // floor while planted) and carry the retargeting's own small slides, which --clean removes.
    out.source_footsteps = std::move(r.source_plants);
    const std::vector<FootPlant> plants = resample_plants(
        out.source_footsteps, out.report.source_fps, out.frames.fps, out.frames.frame_count);
    // The strikes where our own heel and ball first touch in each plant.
    out.footsteps = with_labelled_strikes(plants, contact_labels(target, out.frames, plants),
                                          out.frames.fps, out.frames.start);
  }
  return out;
}

}  // namespace shaker
