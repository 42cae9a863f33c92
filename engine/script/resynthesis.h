// Re-synthesis (issue 14): an actor's script edited at time t (a trigger fired; the edits are
// script/script_edits.h's) is re-directed from t on, every frame of its final-cut before t kept
// byte for byte. Short named stages over the director's state:
//   frozen_frames     how many frames of the old final-cut lie before t (t on a frame);
//   place_script      the director's steps 1-2 over the edited script (cached executions of
//                     the unchanged actions are kept), its rough-cut over the whole animation;
//   boundary_cut      the rough-cut from t on, starting exactly at the old final-cut's pose at
//                     t: a clip-transition on every group from the old final-cut, playing on
//                     (a blend; a warp of its last pose past its end), into the new rough-cut,
//                     over the transition that begins at t (an interrupt's), else over
//                     kBoundaryBlend;
//   constraints_from  every action's invariants and bracketing keys (level 0's and the layers',
//                     with their handover keys) cut to [t, end), and a key
//                     on every group at t: the constraint engine's space-warp keys never reach
//                     back across t, and none from after it displaces the pose at t; one the
//                     frozen pose at t does not meet begins when the boundary blend ends;
//   stitch            the old frames before t, then the constraint engine's frames from t.
#pragma once

#include "script/director.h"

namespace shaker::script {

inline constexpr double kBoundaryBlend = 0.5;  // seconds, when no transition begins at t

// The frames of `cut` before `t`, `t` on one of its frames (else throws): the frame index of t.
int frozen_frames(const SampledPrimitive& cut, double t);

// The rough-cut from `t` to `rough_cut`'s end, equal to `frozen` at t (and leaving it at its
// velocity where `frozen` goes on past t + blend) and to `rough_cut` from t + blend on.
ClipPtr boundary_cut(const ClipPtr& frozen, const ClipPtr& rough_cut, double t, double blend);

// The performance's invariants and bracketing keys active at or after `t`, cut to start there,
// and a bracketing key on every group at t. A constraint active at t that the `frozen` pose does
// not meet begins at `blend_end` instead (and is dropped if it ends before).
void constraints_from(const CharacterModel& model, const ActorState& performance, double t,
                      const Pose& frozen, double blend_end,
                      std::vector<ik::TimedConstraint>& constraints,
                      std::vector<ik::BracketKey>& brackets);

// `frozen`'s first `frames` frames (its last one held where it ends earlier), then `after`'s.
std::shared_ptr<const SampledPrimitive> stitch(const SampledPrimitive& frozen, int frames,
                                               const SampledPrimitive& after);

// Re-directs the edited `script` from `t` (seconds, snapped to a frame of options.fps) over a
// state the director last ran on the unedited one: `state.final_cut` before t is kept byte for
// byte, and [t, end) is the new rough-cut through the constraint engine. stats count what ran.
// Throws shaker::Error for a state with no final-cut, a t outside it or past the new rough-cut's
// last frame, and every error of direct (leaving `state` as it was).
void resynthesize(const Script& script, double t, motion::StyleLibrary& styles,
                  const motion::WorldView& world, DirectorState& state,
                  const DirectorOptions& options = {});

}  // namespace shaker::script
