// The quality metrics (quality/metrics.h, docs/metrics.md) of an imported motion, measured on
// the motion's own contacts: what `import-bvh --clean` reports before and after and what the
// importer's tests hold every shared trial to. Imported capture has no foot invariants, so its
// plants are where its own heels and balls touch the floor, found again on whatever frames are
// measured (the cleaned ones too), never carried over from the motion they came from.
#pragma once

#include <vector>

#include "io/footsteps.h"
#include "quality/metrics.h"

namespace shaker {

// Per frame, per foot: the heel or ball touching the floor (handle_contacts: within 3 cm of
// y = 0 and slower than 0.2 m/s) inside a plant detect_footsteps finds on the same frames
// (shorter touches are noise). Unlike contact_labels, a planted frame where neither touches is
// not labelled: a foot moving that fast is not standing.
HandleContacts own_contacts(const CharacterModel& model, const SampledFrames& frames);

// Each run of two or more contact frames of a handle as a plant of it (a lone frame has no skate
// to measure), by handle then frame.
std::vector<quality::Plant> contact_plants(const CharacterModel& model,
                                           const HandleContacts& contacts);

// The frames as the quality module's motion (the same poses, rate and start).
quality::MotionFrames quality_frames(const CharacterModel& model, const SampledFrames& frames);

// measure_motion over the frames with their own contact plants, the floor at y = 0.
quality::Metrics imported_quality(const CharacterModel& model, const SampledFrames& frames);

}  // namespace shaker
