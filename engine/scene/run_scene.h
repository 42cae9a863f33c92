// Running a scene: its actors directed in coordination order, in short named stages over the
// static SceneModel into the SceneState (MuJoCo's mj_step into mjData):
//   prepare_state   the state for a model: each actor's script copied in, nothing directed;
//   resolve_waits   an actor's not_before times from the actions its `after`s name, as the
//                   others' last direction placed them, and the earliest starts the sandbox
//                   loop gave its catches (ActorRun::earliest);
//   direct_actor    the director over one actor's script, the world being the scene as it
//                   stands (the others' final-cuts);
//   run_scene       passes over the actors in actor_order until no actor's waits or readings
//                   changed (a reading changes when the actor read moves by over kSameFrames) (the
//                   first pass directs every actor; a later one re-directs those that waited on, or
//                   aimed at, an actor directed after them).
#pragma once

#include "motion/style_library.h"
#include "scene/scene_model.h"
#include "scene/scene_state.h"

namespace shaker::scene {

inline constexpr int kMaxPassesBeyondActors = 2;
// A final-cut within this of the last (m, rad) has not changed for the actors that read it.
inline constexpr double kSameFrames = 1e-4;

SceneState prepare_state(const SceneModel& scene);

// True when a not_before changed.
bool resolve_waits(const SceneModel& scene, int actor, SceneState& state);

// Throws shaker::Error naming the actor (and the director's action) for any failure.
void direct_actor(const SceneModel& scene, int actor, motion::StyleLibrary& styles,
                  SceneState& state, const script::DirectorOptions& options);

void run_scene(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
               const script::DirectorOptions& options);

// The scene's end: its duration, else when the last actor's final-cut ends.
double scene_end(const SceneModel& scene, const SceneState& state);

}  // namespace shaker::scene
