// Per-frame contact labels of the feet for robotics tools: whether each foot's heel and ball is
// planted, from the footstep detection of io/footsteps.h (a point touches the floor — within
// 3 cm and slower than 0.2 m/s — inside one of its foot's detected plants; touches shorter than
// a plant are noise and left out; a planted frame where neither touches so labels its lower
// point, so that a foot is labelled on exactly its planted frames).
#pragma once

#include <string>
#include <vector>

#include "io/footsteps.h"

namespace shaker {

// [0] left, [1] right; one flag a frame. `plants` are those detected on `frames`
// (detect_footsteps, or ImportedMotion::footsteps). Throws shaker::Error for a plant outside
// the frames.
HandleContacts contact_labels(const CharacterModel& model, const SampledFrames& frames,
                              const std::vector<FootPlant>& plants);

// The plants with their heel- and toe-strikes at the first frames their heel and ball are
// labelled (the plant's first frame for a point never labelled in it); times start + frame / fps.
std::vector<FootPlant> with_labelled_strikes(const std::vector<FootPlant>& plants,
                                             const HandleContacts& labels, double fps,
                                             double start);

// CSV: a header "frame,time,L_Foot.heel,L_Foot.ball,R_Foot.heel,R_Foot.ball", then one row a
// frame of 0s and 1s, the time start + frame / fps in seconds (shortest round-trip form).
std::string format_contacts_csv(const HandleContacts& labels, double fps, double start);

}  // namespace shaker
