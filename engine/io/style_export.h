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

// The style `name`, motion model "imported" (to be renamed by whoever adopts it), with one base
// motion `name`: key-times `start 0 end T` over the frames, every bodypart's native DOFs per
// frame (clamped to the joint limits, which a style's frames must respect) and the footsteps of
// the plants. Throws shaker::Error for a name that is not a style name.
Style imported_style(const CharacterModel& model, const SampledFrames& frames,
                     const std::vector<FootPlant>& plants, const std::string& name);

}  // namespace shaker
