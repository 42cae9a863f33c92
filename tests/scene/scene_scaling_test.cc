// Scene files of references read in time linear in their size (issue 16, docs/input-limits.md):
// every action of every actor waits on an action of the actor before it, and the work of
// reading the scene — counted as heap allocations (fixtures/allocation_counter.h), not
// timed — is the same per action for 2048 actions as for 16384 on eight times the actors' and
// actions' names to look through. While `after` listed every actor and every action id passed
// over for each reference it grew with both (98.8 and 230.4 allocations per action).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "fixtures/allocation_counter.h"
#include "scene/scene_file.h"

namespace shaker::scene {
namespace {

// Names past the short-string buffer, so that every copy of one allocates.
std::string actor_name(int a) { return "actor-with-a-long-name-" + std::to_string(a); }
std::string action_id(int i) { return "action-with-a-long-id-" + std::to_string(i); }

std::string chained_scene(int actors, int actions) {
  std::string s = "version = 1\n";
  for (int a = 0; a < actors; ++a) {
    s += "[[actor]]\nname = \"" + actor_name(a) + "\"\nposition = [" + std::to_string(2 * a) +
         ", 0, 0]\n";
    for (int i = 0; i < actions; ++i) {
      s += "  [[actor.action]]\n  id = \"" + action_id(i) +
           "\"\n  model = \"motionless\"\n  duration = 0.1\n";
      if (a > 0) s += "  after = \"" + actor_name(a - 1) + "." + action_id(i) + ".end\"\n";
    }
  }
  return s;
}

// Allocations per action of reading the scene.
double allocations_per_action(int actors, int actions) {
  const std::string text = chained_scene(actors, actions);
  const long before = test::allocation_count();
  const SceneModel m = parse_scene(text, "chain.toml");
  const long work = test::allocation_count() - before;
  EXPECT_EQ(m.scripts.size(), size_t(actors));
  EXPECT_EQ(m.scripts.back().actions.size(), size_t(actions));
  EXPECT_EQ(m.scripts.back().actions.back().after->action_index, actions - 1);
  return double(work) / double(actors * actions);
}

TEST(SceneScaling, ReferencesResolveInWorkLinearInTheScene) {
  parse_scene(chained_scene(2, 1), "warm.toml");  // the registries built before counting
  const double small = allocations_per_action(32, 64);
  const double large = allocations_per_action(128, 128);  // 8 times the actions
  std::printf("allocations per action: %.1f (2048 actions), %.1f (16384)\n", small, large);
  EXPECT_GT(small, 1.0);  // the counter sees the parse
  EXPECT_LT(large, 1.1 * small);
}

}  // namespace
}  // namespace shaker::scene
