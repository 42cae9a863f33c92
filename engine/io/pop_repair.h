// The clean's last stage (issue 17): the pops the clean itself made, repaired. Pinning switches
// nails on and off and the floor lift raises stretches, and where a switch lands in one frame a
// handle steps further than the steps around it: its pop ratio (quality/metrics.h) rises past
// the uncleaned motion's. For each standard handle whose ratio is over the uncleaned one's,
// worst first, the clean's change around the frame it pops at — the cleaned motion's difference
// from the uncleaned one, per joint rotation (the local quaternion between them) and in the
// root's translation — is replaced over a short window by a cubic Hermite between the change at
// the window's ends (C1 with the change outside it), so that the change eases in instead of
// stepping, the motion inside the window following the uncleaned one's own shape. Windows of 2,
// 3, 5 and 8 frames either side of the step (at 30 fps, scaled by the frame rate) are tried in
// turn; the first is kept that brings the handle's ratio there to at most the uncleaned one's,
// raises no handle's past the larger of its ratio before and its uncleaned one, keeps the mean
// skate on the result's own contacts within kRepairSkate (and each step within kRepairSkateStep),
// the window's solids no deeper than kRepairSink (or as deep as they were) and adds no joint-limit
// violation. All is measured on the window and the frames beside it alone. Easing toward the
// uncleaned motion eases the pins away too, so an eased window short of the lowest tier is also
// re-solved with the pins held, and where no window of a size reaches it, the popping handle's
// path is smoothed with the pins held (io/pop_resolve.h); the same checks hold for both.
#pragma once

#include "clip/sampled_primitive.h"
#include "skeleton/character_model.h"

namespace shaker {

inline constexpr double kRepairSkate = 0.3e-3;  // metres per planted frame, the mean allowed
inline constexpr double kRepairSink = 1e-3;     // metres a window's solids may reach underfloor
// The longest step a window may give a heel or ball on its own contacts, unless one was as long
// there before: within the mean's budget a window unpinned a foot by 3.8 mm in one frame
// (tests/io/pin_plants_test.cc), and at 2 mm or 0.5 mm the pinned walk still skated 1.9 or
// 0.64 mm where clean_plants holds it under 0.1 mm.
inline constexpr double kRepairSkateStep = 0.05e-3;  // metres
inline constexpr int kRepairRounds = 24;  // windows kept at most (bounded, deterministic)

// What a kept window may cost (the defaults are the clean's).
struct PopRepairOptions {
  double skate = kRepairSkate;  // metres, the mean skate a window may raise the motion's to
  double sink = kRepairSink;    // metres, the depth a window's solids may reach
  double skate_step = kRepairSkateStep;  // metres, the longest contact step a window may give
  // Windows short of a repair also re-solved with the pins held (io/pop_resolve.h): each eased
  // one (`resolve`), and the window as it is with the popping handle's path smoothed (`smooth`).
  bool resolve = true;
  bool smooth = true;
};

struct PopRepair {
  SampledFrames frames;            // the cleaned motion, repaired
  int windows_tried = 0;           // candidate windows measured
  int windows_kept = 0;            // and kept
  int resolved_tried = 0;          // eased windows re-solved with their contacts held, measured
  int resolved_kept = 0;           // and kept
  int smoothed_tried = 0;          // windows with the popping handle's path smoothed, the pins held
  int smoothed_kept = 0;           // and kept
  int handles_popping = 0;         // handles whose ratio was over the uncleaned one's before
  int handles_repaired = 0;        // of those, at most the uncleaned one's after
  double worst_rise_before = 0.0;  // the largest rise of a handle's ratio over the uncleaned
  double worst_rise_after = 0.0;
  double skate_before = 0.0;  // metres, mean per planted frame on the motion's own contacts
  double skate_after = 0.0;
};

// `cleaned` repaired against `uncleaned` (the motion the clean started from, as many frames at
// the same rate). Throws shaker::Error for frames that are not one pose of `model` per frame
// defining every group at a positive rate, or two motions of different lengths or rates.
// Requires the foot handles of io/footsteps.h. Deterministic; a motion with no handle over its
// uncleaned ratio comes back unchanged.
PopRepair repair_pops(const CharacterModel& model, const SampledFrames& cleaned,
                      const SampledFrames& uncleaned, const PopRepairOptions& options = {});

}  // namespace shaker
