// The sandbox loop of `shaker run` (issue 14; thesis 7.2, 9.3.3): named stages over the static
// SceneModel and the changing SceneState (MuJoCo's model / data):
//   direct_tolerant   run_scene, where an action that cannot meet its goal in the world
//                     (script::ActionFailure: a catch out of reach) is left out — the actor
//                     holds still in its place — and recorded for the triggers' action-failed;
//   predict_flights   when an actor reads a body's flight (a catch): the world simulated with
//                     the plan as it stands (run_loop's simulation without the triggers), that
//                     simulation the prediction the catchers are
//                     directed against again (from the world, not from the thrower's intent),
//                     repeated until the final-cuts are the ones the prediction simulated (a
//                     catch moves a throw that another catch reads);
//   run_loop          frame by frame to the scene's end: simulate the frame; its facts (the
//                     contacts that began and ended, every named entity where the world has
//                     it, the key-times reached, the failures); a planned grasp made early
//                     when its body strikes the hand first; the triggers; their body
//                     actions on the world and their script edits, each edited actor
//                     re-synthesised from the frame (every earlier frame kept byte for byte);
//                     the world resuming there, the new final-cuts its drive;
//   run_sandbox       the three, and state.bodies the result (without bodies or triggers:
//                     nothing).
#pragma once

#include <vector>

#include "motion/style_library.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::scene {

inline constexpr int kMaxFailures = 64;         // stand-ins per run, before giving up
inline constexpr int kMaxPredictionPasses = 8;  // simulate, re-direct the catchers
// s: how early a planned grasp is made when its body strikes the grasping hand first.
inline constexpr double kEarlyGrasp = 0.25;
// s a prediction runs past the scene's end (a catch's horizon is at most this far).
inline constexpr double kPredictionBeyond = 5.0;
// m from the palm to a body's surface within which a planned grasp is made (the world checks
// when the time comes; where the body is then is the world's business, not the plan's).
inline constexpr double kPlannedGraspReach = 0.3;
inline constexpr double kFlyingSpeed = 0.5;  // m/s: a body this fast is in flight
// s before its grasp a catch begins (its predecessor holding until then) when it may begin
// earlier: the transition into the reach and the reach at about their own pace.
inline constexpr double kCatchLead = 1.0;

void direct_tolerant(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                     const script::DirectorOptions& options, std::vector<FailureRecord>& failures);

void predict_flights(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                     const script::DirectorOptions& options, std::vector<FailureRecord>& failures);

// state.bodies, if set, is the prediction the run starts from (read by re-syntheses for the
// bodies' future); replaced by what the run makes. Throws what the triggers' actions throw.
void run_loop(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
              const script::DirectorOptions& options, std::vector<FailureRecord> failures);

// run_loop's simulation, with its triggers (`triggered`) or without (predict_flights').
void simulate_loop(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                   const script::DirectorOptions& options, std::vector<FailureRecord> failures,
                   bool triggered);

void run_sandbox(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                 const script::DirectorOptions& options);

}  // namespace shaker::scene
