#include "scene/scene_triggers.h"

#include <cmath>

#include "scene/scene_world.h"
#include "script/resynthesis.h"
#include "script/script_edits.h"

namespace shaker::scene {

namespace {

constexpr double kKeyTimeSlack = 1e-9;  // s: a key-time at its window's end is reached

int action_index_of(const ActorRun& run, const std::string& id, const std::string& actor) {
  for (size_t i = 0; i < run.action_ids.size(); ++i)
    if (run.action_ids[i] == id) return int(i);
  throw Error("actor '" + actor + "' has no action '" + id + "'");
}

// The edited script for one action; `ids` follows it.
script::Script edited_script(const TriggerAction& a, double t, const ActorRun& run,
                             const script::DirectorOptions& options,
                             std::vector<std::string>& ids) {
  const script::ActorState& placed = run.director.performance;
  if (a.kind == TriggerActionKind::kSetParameter) {
    const int i = action_index_of(run, a.action, a.actor);
    const script::PerformedAction& p = placed.actions.at(size_t(i));
    if (p.window.start <= t)
      throw Error("set-parameter: action '" + a.action + "' of '" + a.actor + "' began at " +
                  format_number(p.window.start) + " s, not after " + format_number(t) + " s");
    script::Script s = run.script;
    script::set_action_parameter(s, i, a.parameter, a.value);
    return s;
  }
  const int current = script::current_action(placed, t);
  ids.insert(ids.begin() + current + 1, a.start_id);
  return a.mode == StartMode::kInterrupt
             ? script::interrupt_action(run.script, placed, t, a.start, options.fps)
             : script::start_after_current(run.script, placed, t, a.start, options.fps);
}

}  // namespace

std::vector<KeyTimeFact> key_time_facts(const SceneModel& scene, const SceneState& state,
                                        double after, double upto) {
  std::vector<KeyTimeFact> out;
  for (size_t s = 0; s < state.actors.size(); ++s) {
    const ActorRun& run = state.actors[s];
    const std::string& actor = scene.name_of(scene.scripts[s].actor);
    const std::vector<script::PerformedAction>& actions = run.director.performance.actions;
    for (size_t i = 0; i < actions.size() && i < run.action_ids.size(); ++i) {
      // Those past its window were never played: the transition out, or an interrupt, cut them.
      const double end = actions[i].window.end + kKeyTimeSlack;
      for (const KeyTime& k : actions[i].output.key_times)
        if (k.seconds > after && k.seconds <= upto && k.seconds <= end)
          out.push_back({actor, run.action_ids[i], k.name});
    }
  }
  return out;
}

std::vector<ScriptEditRecord> apply_trigger_actions(const SceneModel& scene,
                                                    std::span<const FiredTrigger> fired, double t,
                                                    motion::StyleLibrary& styles, SceneState& state,
                                                    const script::DirectorOptions& options) {
  t = std::round(t * options.fps) / options.fps;
  std::vector<ScriptEditRecord> done;
  for (const FiredTrigger& f : fired) {
    for (const TriggerAction& a : f.actions) {
      if (a.kind != TriggerActionKind::kStartAction && a.kind != TriggerActionKind::kSetParameter)
        continue;
      ActorRun& run = state.actors.at(size_t(a.actor_script));
      try {
        std::vector<std::string> ids = run.action_ids;
        const script::Script edited = edited_script(a, t, run, options, ids);
        const SceneWorld world(scene, state);
        script::resynthesize(edited, t, styles, world, run.director, options);
        run.script = edited;
        run.action_ids = std::move(ids);
        ++run.version;
      } catch (const Error& e) {
        throw Error("trigger '" + f.name + "' at " + format_number(t) + " s, actor '" + a.actor +
                    "': " + e.what());
      }
      done.push_back({a.actor_script, t, f.name, a.kind});
    }
  }
  return done;
}

}  // namespace shaker::scene
