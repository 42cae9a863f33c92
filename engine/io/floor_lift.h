// The clean's last pass (issue 17): every bodypart's solid kept out of the floor. Pinning holds
// the feet where the capture has them, and where the capture itself sinks — a squat or turn past
// the ankle's limits, a subject kneeling or with a hand on the floor, a foot pivoting on a nailed
// heel or ball whose handle stands 20 mm above its sole — the cleaned body went as deep as the
// capture (49_02 kneeling: 68.6 mm at 30 fps). Each stretch of frames where some solid reaches
// deeper than kSinkTolerance is lifted through the constraint engine: every solid near the floor
// kept above it (ik/solid_floor_constraint.h), and every handle held on its path, raised by as
// much as its bodypart's solid (or one below it: a ball's toes) sinks at that frame — a heel or
// ball on the motion's own contacts exactly, so a pivoting foot rolls up out of the floor rather
// than being flattened and a planted foot stays where it was planted, the other handles as well
// as the floor allows, so the lift moves what must move and not the whole body. Zero warp keys
// kFloorEase before and after the stretch ease the lift in and out, and a body touching the
// floor rests on it. A lift that would make a handle pop (its pop ratio, quality/metrics.h,
// rising there past kLiftPop or past the motion's worst, lift_pop_bound) is tried again with a
// longer and a shorter ease, then with each handle's raise spread over the ease (rising and
// settling rather than following each frame's depth), then limb by limb with the root left as
// it is, and the stretch left as it was when each pops; the frames outside the stretches are
// left as they were.
#pragma once

#include <vector>

#include "clip/sampled_primitive.h"
#include "skeleton/character_model.h"

namespace shaker {

inline constexpr double kSinkTolerance = 1e-3;  // metres a solid may reach below the floor
inline constexpr double kFloorEase = 0.2;       // seconds, the lift's ease in and out
inline constexpr double kFloorNear = 0.1;       // metres: solids this near the floor are kept up
inline constexpr double kLiftPop = 3.0;         // the pop ratio a lift may give a handle
inline constexpr double kLiftPopSlack = 0.2;    // and the most it may raise one already past it

struct FloorLift {
  SampledFrames frames;         // the motion, lifted
  int stretches = 0;            // runs of sunk frames lifted (each with its eases)
  int kept_stretches = 0;       // and left as they were: lifted, a handle popped
  int sunk_frames = 0;          // frames deeper than kSinkTolerance before
  int solved_frames = 0;        // frames solved by IK
  double deepest_before = 0.0;  // metres, the deepest solid below the floor
  double deepest_after = 0.0;
};

// Requires "L_Foot.heel", "L_Foot.ball" (and R_) handles on the feet of `model`; throws
// shaker::Error for frames (or a reference) that are not one pose of `model` per frame defining
// every group, and a reference of another length. The floor is y = 0. threads as
// ik::ConstraintEngineOptions (0: every hardware thread); the result is the same for any thread
// count. Frames nowhere deeper than kSinkTolerance come back unchanged. With `reference` (the
// motion the frames were cleaned from, as many frames), a handle's pop ratio may also reach its
// ratio there.
// The most a lift may make a handle's pop ratio over a window where it was `before`, `worst`
// being the handle's worst over the whole motion (and its reference): `before`, or up to
// kLiftPop where the motion itself reaches it, or `before` raised by at most kLiftPopSlack where
// that stays within `worst` — so that a lift never raises the motion's worst for the handle,
// and a rise of a few thousandths at a step already past kLiftPop no longer refuses it (49_02's
// kneeling at 120 fps, its right ball 3.927 -> 3.931 where the motion reaches 51.9).
double lift_pop_bound(double before, double worst);

FloorLift lift_out_of_floor(const CharacterModel& model, const SampledFrames& frames,
                            int threads = 1, const SampledFrames* reference = nullptr);

}  // namespace shaker
