// The pop repair's second kind of window (io/pop_repair.h, issue 17): an eased window re-solved
// with the pins held. Easing the clean's change toward the uncleaned motion around a pop also
// eases the pins away, and most such windows are refused for unpinning a foot (a contact step of
// 0.05 mm or more). Re-solved, the eased window is the rough-cut of the constraint engine: every
// heel and ball in contact on the window's frames (the result's own contacts) is nailed where the
// motion being repaired holds it, and the popping handle follows its eased path on the frames it
// is free; only the legs holding those contacts move (and the popping handle's limb with them
// where it is one of them), so the rest of the body keeps the eased window's shape. Or the
// popping handle follows a path of its own (io/pop_repair.h: a C1 Hermite between the window's
// ends, on the window as it is), its limb moving with the held legs.
#pragma once

#include <optional>
#include <vector>

#include "clip/sampled_primitive.h"
#include "io/footsteps.h"
#include "skeleton/character_model.h"

namespace shaker {

// A window of `frames` (the motion being repaired) from frame `first`, eased (`eased`, its
// frames as a motion of their own from time 0), and the contacts it holds.
struct ResolveInput {
  const CharacterModel& model;
  const SampledFrames& frames;
  const HandleContacts& contacts;  // own contacts of `frames` over frames [contacts_first, ...]
  int contacts_first = 0;
  int first = 0;
  const SampledFrames& eased;
  int handle = -1;  // the popping handle (an index into model.handles())
  // The popping handle's path over the window, one point per frame, where it is to follow
  // another than its eased one (its limb then moves with the held legs).
  const std::vector<Vec3>* path = nullptr;
};

// The eased window with its contacts held, or none where the easing moves no contact held on
// its frames and no `path` is given (the re-solve would be the eased window itself). Requires
// the foot handles of io/legs.h and contacts covering the window. Deterministic.
std::optional<SampledFrames> resolve_window(const ResolveInput& in);

}  // namespace shaker
