// What `shaker preview` draws: a list of named motions (clips on one character) played one after
// another. A style file contributes its base motions in order; a BVH file its one motion (our
// own hierarchy as exported, or any other skeleton retargeted onto the humanoid by the
// importer); "demo" is a built-in stand-in needing no file.
#pragma once

#include <string>
#include <vector>

#include "clip/clip.h"
#include "render/frame_sequence.h"

namespace shaker::app {

struct PreviewMotion {
  std::string name;
  ClipPtr clip;
};

// "demo" is the built-in demo motion; FILE.style a style's base motions; FILE.bvh a BVH file,
// named "STEM (JOINT MAP)".
std::vector<PreviewMotion> load_preview_motions(const std::string& file);

// The built-in demo: three short motions on the canonical humanoid (a wave, a squat, a look
// around), each starting and ending at rest.
std::vector<PreviewMotion> demo_motions();

// The motions one after another at `fps`, each frame one actor named after its motion.
render::FrameSequence preview_sequence(const std::vector<PreviewMotion>& motions, double fps);

}  // namespace shaker::app
