// An imported motion as a style (docs/style-format.md): the retargeted frames become one base
// motion's sampled frames and the detected plants its footsteps, so that an import is a base
// motion of a style with little hand work.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "io/footsteps.h"
#include "style/style.h"

namespace shaker {

// The plants as style footsteps (thesis 5.3): a style footstep is a lift-off and the strikes that
// end the flight after it, so each plant's strikes go with the previous plant's lift-off (`none`
// where there is none: a motion starting in the air, or ending in it). A foot planted
// throughout is `lift-off none heel-strike 0 toe-strike 0`. Times in seconds from frame 0 of
// `frames`. The style's rules want a foot's footsteps strictly in order, so a strike on a
// plant's lift-off frame is moved to the frame before and one-frame plants are left out.
std::vector<Footstep> style_footsteps(const CharacterModel& model,
                                      const std::vector<FootPlant>& plants,
                                      const SampledFrames& frames);

// Footsteps as style-file lines with times to 4 decimals (the import report), one per line.
std::string format_style_footsteps(const CharacterModel& model, const std::vector<Footstep>& steps);

// A style name (a letter, then letters, digits, '-' or '_', at most 64 bytes) from a file
// stem: other characters become '_', and "bvh_" goes before a stem not starting with a letter.
std::string style_name_from(std::string_view stem);

// A segment of an imported motion: its frames, the first at time 0, and its plants.
struct MotionSegment {
  SampledFrames frames;
  std::vector<FootPlant> plants;
};

// The frames whose times (frame i at frames.start + i / fps) lie in [from, to] seconds, renumbered
// from time 0, with the plants that overlap them cut to them (their strikes and lift-offs kept
// inside). Throws shaker::Error unless at least two frames lie in the range.
MotionSegment cut_segment(const SampledFrames& frames, const std::vector<FootPlant>& plants,
                          double from, double to);

struct ImportedStyleOptions {
  std::string motion_model = "imported";  // to be renamed by whoever adopts it
  // Spread evenly over the frames (each on the nearest frame), the first at 0 and the last at the
  // end; the author then moves each to its event.
  std::vector<std::string> key_times = {"start", "end"};
};

// The options for a style of `motion_model`: its registered key-times
// (style_validator.h's find_motion_model_requirements), or `start end` when it has registered
// none. Throws shaker::Error for a motion model that is not a style name.
ImportedStyleOptions imported_style_options(const std::string& motion_model);

// The style `name` with one base motion `name`: the key-times of `options` over the frames,
// every bodypart's native DOFs per frame (clamped to the joint limits, which a style's frames
// must respect) and the footsteps of the plants. Throws shaker::Error for a name or motion model
// that is not a style name, fewer than two key-times, or fewer frames than key-times.
Style imported_style(const CharacterModel& model, const SampledFrames& frames,
                     const std::vector<FootPlant>& plants, const std::string& name,
                     const ImportedStyleOptions& options = {});

// The acknowledgement CMU asks for wherever its motion-capture data is used
// (../shared/mocap/README.md), as two lines.
inline constexpr std::string_view kCmuAcknowledgement =
    "The data used in this project was obtained from mocap.cs.cmu.edu.\n"
    "The database was created with funding from NSF EIA-0196217.";

// Whether a BVH file is CMU motion capture, so that what is made from it carries
// kCmuAcknowledgement: its skeleton is one of the CMU conversions' (joint maps
// cgspeed-motionbuilder, cgspeed-3dsmax, cmu-asf), its name is CMU's SUBJECT_TRIAL
// (`13_11.bvh`), or a folder on its path is named `cmu`.
bool is_cmu_capture(std::string_view path, std::string_view joint_map);

}  // namespace shaker
