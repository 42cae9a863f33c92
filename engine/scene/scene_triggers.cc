#include "scene/scene_triggers.h"

#include <algorithm>
#include <cmath>

#include "scene/scene_world.h"
#include "script/action_failure.h"
#include "script/resynthesis.h"
#include "script/script_edits.h"

namespace shaker::scene {

namespace {

constexpr double kKeyTimeSlack = 1e-9;  // s: a key-time at its window's end is reached
constexpr int kMaxStandIns = 16;        // per edit, before giving up

int action_index_of(const std::vector<std::string>& ids, const std::string& id,
                    const std::string& actor) {
  for (size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == id) return int(i);
  throw Error("actor '" + actor + "' has no action '" + id + "'");
}

int action_index_of(const ActorRun& run, const std::string& id, const std::string& actor) {
  return action_index_of(run.action_ids, id, actor);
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

// The actor re-synthesised from t with `edited`, each action that fails its goal in the world
// replaced by holding still (the director state as it was before each attempt) and recorded.
void resynthesize_standing_in(const SceneModel& scene, script::Script& edited,
                              const std::vector<std::string>& ids, double t,
                              motion::StyleLibrary& styles, const SceneState& state, ActorRun& run,
                              const script::DirectorOptions& options, ScriptEditRecord& record) {
  for (;;) {
    try {
      const SceneWorld world(scene, state);
      script::resynthesize(edited, t, styles, world, run.director, options);
      break;
    } catch (const script::ActionFailure& f) {
      if (record.failures.size() >= size_t(kMaxStandIns)) throw;
      edited.actions.at(size_t(f.action())).action = script::Action{kFailedStandIn, "default", {}};
      record.failures.push_back({0.0, record.actor, ids.at(size_t(f.action())),
                                 "actor '" + f.actor() + "', " + f.what()});
    }
  }
  // Heard when the stand-in begins; the triggers of frame t have been heard already.
  for (FailureRecord& x : record.failures) {
    const int i = action_index_of(ids, x.action, edited.actor.name);
    const double start = run.director.performance.actions.at(size_t(i)).window.start;
    x.t =
        std::max(std::round(start * options.fps), std::round(t * options.fps) + 1.0) / options.fps;
  }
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
      ScriptEditRecord record{a.actor_script, t, f.name, a.kind, {}};
      try {
        std::vector<std::string> ids = run.action_ids;
        script::Script edited = edited_script(a, t, run, options, ids);
        resynthesize_standing_in(scene, edited, ids, t, styles, state, run, options, record);
        run.script = std::move(edited);
        run.action_ids = std::move(ids);
        ++run.version;
      } catch (const Error& e) {
        throw Error("trigger '" + f.name + "' at " + format_number(t) + " s, actor '" + a.actor +
                    "': " + e.what());
      }
      done.push_back(std::move(record));
    }
  }
  return done;
}

}  // namespace shaker::scene
