// The whole import of one BVH motion onto a character: joint map (given or recognised), the
// retargeting, resampling to a chosen frame rate and the footsteps (the source's plants, at the
// source's and at the output's rate). What `shaker import-bvh` and `shaker bench import-bvh` run.
#pragma once

#include <string>
#include <vector>

#include "io/footsteps.h"
#include "io/retarget.h"

namespace shaker {

struct ImportOptions {
  std::string map_file;     // empty: recognise a shipped map
  double fps = 0.0;         // output frame rate; 0 keeps the source's
  double source_fps = 0.0;  // > 0 overrides the header's Frame Time
  bool footsteps = true;
};

struct ImportedMotion {
  SampledFrames frames;                     // the retargeted motion at the output rate
  std::vector<FootPlant> footsteps;         // the source's plants at the output rate
  std::vector<FootPlant> source_footsteps;  // of the source's feet, at the source rate
  bool map_recognised = false;              // true when no map file was given
  bool source_fps_given = false;            // the header's Frame Time overridden
  std::vector<uint64_t> source_clamped;     // Retargeted::clamped, at the source rate
  RetargetReport report;
};

ImportedMotion import_bvh(const BvhMotion& motion, const CharacterModel& target,
                          const ImportOptions& options = {});

}  // namespace shaker
