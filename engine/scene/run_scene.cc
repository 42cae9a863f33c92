#include "scene/run_scene.h"

#include <algorithm>

#include "scene/coordination.h"
#include "scene/scene_connections.h"
#include "scene/scene_world.h"
#include "script/action_failure.h"

namespace shaker::scene {

namespace {

// The seconds the action reaches the key-time `after` names, plus its offset; nullopt before
// that actor has been directed.
std::optional<double> wait_until(const After& after, const SceneState& state) {
  const script::DirectorState& d = state.actors[size_t(after.actor_script)].director;
  if (!d.final_cut || size_t(after.action_index) >= d.performance.actions.size())
    return std::nullopt;
  const script::PerformedAction& a = d.performance.actions[size_t(after.action_index)];
  const std::vector<KeyTime>& k = a.output.key_times;
  for (size_t i = 0; i < k.size(); ++i)
    if (k[i].name == after.key_time) return a.clock().seconds(double(i)) + after.offset;
  return std::nullopt;
}

std::vector<int> read_versions(const SceneModel& scene, int s, const SceneState& state) {
  std::vector<int> out;
  for (const int other : referenced_actors(scene, s))
    out.push_back(state.actors[size_t(other)].version);
  for (const SceneAction& a : scene.scripts[size_t(s)].actions)
    if (a.after) out.push_back(state.actors[size_t(a.after->actor_script)].version);
  return out;
}

// Whether a new final-cut is the old one again to within kSameFrames (metres of root, radians
// of rotation vector): the version, which the others' readings track, only moves when what they
// read moved. Two actors aiming at each other otherwise re-direct each other on every pass for
// changes far below a millimetre.
bool same_frames(const SampledPrimitive& a, const SampledPrimitive& b) {
  const SampledFrames &x = a.frames(), &y = b.frames();
  if (x.fps != y.fps || x.start != y.start || x.frame_count != y.frame_count ||
      x.rotations.size() != y.rotations.size())
    return false;
  for (size_t i = 0; i < x.root.size(); ++i)
    if (glm::length(x.root[i] - y.root[i]) > kSameFrames) return false;
  for (size_t i = 0; i < x.rotations.size(); ++i)
    if (glm::length(x.rotations[i] - y.rotations[i]) > kSameFrames) return false;
  return true;
}

}  // namespace

SceneState prepare_state(const SceneModel& scene) {
  SceneState state;
  for (const ActorScript& s : scene.scripts) {
    ActorRun run;
    run.script = s.script;
    for (const SceneAction& a : s.actions) run.action_ids.push_back(a.id);
    state.actors.push_back(std::move(run));
  }
  return state;
}

bool resolve_waits(const SceneModel& scene, int s, SceneState& state) {
  bool changed = false;
  const ActorScript& model = scene.scripts[size_t(s)];
  script::Script& script = state.actors[size_t(s)].script;
  for (size_t i = 0; i < model.actions.size(); ++i) {
    std::optional<double> t;
    if (model.actions[i].after) t = wait_until(*model.actions[i].after, state);
    const std::map<std::string, double>& earliest = state.actors[size_t(s)].earliest;
    if (const auto e = earliest.find(model.actions[i].id); e != earliest.end() && e->second >= 0.0)
      t = std::max(t.value_or(e->second), e->second);
    if (t) *t = std::max(*t, 0.0);
    changed = changed || script.actions[i].not_before != t;
    script.actions[i].not_before = t;
  }
  return changed;
}

void direct_actor(const SceneModel& scene, int s, motion::StyleLibrary& styles, SceneState& state,
                  const script::DirectorOptions& options) {
  ActorRun& run = state.actors[size_t(s)];
  const std::vector<int> reads = read_versions(scene, s, state);
  const std::shared_ptr<const SampledPrimitive> before =
      run.director.final_cut ? run.director.final_cut->clip : nullptr;
  // The director's cache does not see the world: an actor whose readings changed starts afresh.
  if (!run.read_versions.empty() && reads != run.read_versions &&
      !referenced_actors(scene, s).empty())
    run.director = {};
  const SceneWorld world(scene, state);
  try {
    script::direct(run.script, styles, world, run.director, options);
  } catch (const script::ActionFailure& f) {
    throw script::ActionFailure(f.actor(), f.action(), f.model(),
                                "actor '" + run.script.actor.name + "', " + f.what());
  } catch (const Error& e) {
    throw Error("actor '" + run.script.actor.name + "', " + e.what());
  }
  run.read_versions = reads;
  if (!before || !same_frames(*before, *run.director.final_cut->clip)) ++run.version;
}

void run_scene(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
               const script::DirectorOptions& options) {
  const std::vector<int> order = actor_order(scene);
  const int max_passes = int(order.size()) + kMaxPassesBeyondActors;
  for (state.passes = 0; state.passes < max_passes;) {
    ++state.passes;
    bool changed = false;
    for (const int s : order) {
      ActorRun& run = state.actors[size_t(s)];
      const bool waits = resolve_waits(scene, s, state);
      const bool fresh = !run.director.final_cut;
      if (!fresh && !waits && read_versions(scene, s, state) == run.read_versions) continue;
      direct_actor(scene, s, styles, state, options);
      changed = true;
    }
    if (!changed) break;
  }
}

double scene_end(const SceneModel& scene, const SceneState& state) {
  if (scene.duration) return *scene.duration;
  double end = 0.0;
  for (const ActorRun& a : state.actors)
    if (a.director.final_cut) end = std::max(end, a.director.final_cut->clip->interval().end);
  // What is thrown is seen to land (and a little after).
  if (const std::optional<double> land = last_landing(state)) end = std::max(end, *land + 0.5);
  return end;
}

}  // namespace shaker::scene
