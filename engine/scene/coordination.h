// Coordination across actors (thesis 7.2.1): the waits `after` makes between actions of
// different actors, checked for cycles when the scene loads, and the order in which the scene's
// actors are directed (the partial order of their waits and of the other actors they aim at,
// ties in the file's order).
#pragma once

#include <vector>

#include "scene/scene_model.h"

namespace shaker::scene {

// Throws shaker::Error listing the waits of a cycle (each action after its predecessor in its
// own script, and after what its `after` names), when there is one.
void check_no_cycle(const SceneModel& scene);

// The scripts of the actors that script `s`'s actions aim at (ACTOR:HANDLE targets).
std::vector<int> referenced_actors(const SceneModel& scene, int s);

// Every actor once: those an actor waits for or aims at before it where the dependencies allow
// (they may not: two actors that look at each other), else in the file's order.
std::vector<int> actor_order(const SceneModel& scene);

}  // namespace shaker::scene
