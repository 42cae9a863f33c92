// The touches a plant's nails run over (import-bvh --clean, io/pin_plants.h): each handle's
// contacts inside a plant with short gaps bridged, runs not begun on a spike, and a ball held on
// its heel through a short gap.
#pragma once

#include <vector>

#include "io/footsteps.h"
#include "skeleton/character_model.h"

namespace shaker {

// The heel and ball contacts of `frames` (handle_contacts), edited inside each of `plants`; with
// `second` (the clean's second pass, on the first pass's pinned frames), a heel's gap of at most
// 0.2 s over which it rises at most 5 mm is bridged too, and a run does not end on a touch of one
// frame alone that it was bridged to.
HandleContacts bridged_contacts(const CharacterModel& model, const SampledFrames& frames,
                                const std::vector<FootPlant>& plants, bool second = false);

}  // namespace shaker
