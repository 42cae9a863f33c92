#include "scene/scene_metrics.h"

#include <cstdio>
#include <functional>

#include "core/json_text.h"
#include "quality/action_metrics.h"

namespace shaker::scene {

namespace {

// The worst error and its tolerance over the goals of action `index` of `count` (named
// "N.goal" when there are several, quality/action_metrics.h; every goal is the one action's).
void action_goals(const quality::Metrics& whole, size_t index, size_t count, ActionFigures& out) {
  const std::string prefix = std::to_string(index + 1) + ".";
  for (const quality::GoalResult& g : whole.goals) {
    if (count > 1 && g.name.rfind(prefix, 0) != 0) continue;
    const bool mm = g.kind == quality::GoalKind::kPosition;
    std::optional<double>& err = mm ? out.goal_error_mm : out.goal_error_deg;
    std::optional<double>& tol = mm ? out.goal_tolerance_mm : out.goal_tolerance_deg;
    if (!err || g.error > *err) err = g.error;
    if (!tol || g.tolerance < *tol) tol = g.tolerance;
  }
}

std::string fixed4(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4f", v);
  std::string s = b;
  return s == "-0.0000" ? "0.0000" : s;
}

std::string opt(const std::optional<double>& v) { return v ? fixed4(*v) : "null"; }

std::string action_json(const ActionFigures& a) {
  return "        {\"id\": " + json_string(a.id) + ", \"model\": " + json_string(a.model) +
         ", \"style\": " + json_string(a.style) + ", \"start_s\": " + fixed4(a.start_s) +
         ", \"end_s\": " + fixed4(a.end_s) + ", \"goal_error_mm\": " + opt(a.goal_error_mm) +
         ", \"goal_error_deg\": " + opt(a.goal_error_deg) +
         ", \"goal_tolerance_mm\": " + opt(a.goal_tolerance_mm) +
         ", \"goal_tolerance_deg\": " + opt(a.goal_tolerance_deg) + "}";
}

std::string actor_json(const ActorFigures& a) {
  const quality::Metrics& m = a.metrics;
  std::string s =
      "    {\"name\": " + json_string(a.name) + ", \"frames\": " + std::to_string(m.frames) +
      ", \"skate_mm\": " + fixed4(m.skate_mm) + ", \"skate_p95_mm\": " + fixed4(m.skate_p95_mm) +
      ", \"penetration_mm\": " + fixed4(m.penetration_mm) +
      ", \"float_mm\": " + fixed4(m.float_mm) +
      ", \"limit_violations\": " + std::to_string(m.limit_violations) +
      ", \"pop_ratio\": " + fixed4(m.pop_ratio) +
      ", \"com_outside_frames\": " + std::to_string(m.com_outside_frames) +
      ",\n      \"actions\": [";
  for (size_t i = 0; i < a.actions.size(); ++i)
    s += std::string(i ? "," : "") + "\n" + action_json(a.actions[i]);
  // The keys in its order, then ours.
  s += "\n      ],\n      \"jerk_p95\": " + fixed4(m.jerk_p95);
  if (a.sandbox) s += ",\n      " + sandbox_json(*a.sandbox);
  return s + "}";
}

}  // namespace

ActorFigures measure_actor(const script::Script& script, const script::DirectorState& director,
                           const std::vector<std::string>& ids, quality::MotionFrames* motion) {
  if (!director.final_cut) throw Error("actor '" + script.actor.name + "' was not directed");
  ActorFigures f;
  f.name = script.actor.name;
  const quality::ActorMeasureInputs in =
      quality::actor_measure_inputs(script.actor, director.performance, *director.final_cut);
  f.metrics = quality::measure_motion(in.motion, in.plants, in.goals);
  if (motion) *motion = in.motion;
  const std::vector<script::PerformedAction>& done = director.performance.actions;
  // Spans in the final-cut's time: a time tweak moves them (FinalCut::to_final_time).
  const std::function<double(double)>& to_final = director.final_cut->to_final_time;
  auto final_time = [&](double t) { return to_final ? to_final(t) : t; };
  for (size_t i = 0; i < done.size(); ++i) {
    ActionFigures a;
    a.id = i < ids.size() ? ids[i] : "action-" + std::to_string(i + 1);
    a.model = done[i].entry->name;
    a.style = done[i].style->name();
    a.start_s = final_time(done[i].window.start);
    a.end_s = final_time(done[i].window.end);
    action_goals(f.metrics, i, done.size(), a);
    f.actions.push_back(a);
  }
  return f;
}

SceneFigures measure_scene(const SceneModel& scene, const SceneState& state,
                           const std::vector<std::string>& overrides) {
  SceneFigures f;
  f.scene = scene.source;
  f.fps = scene.fps;
  f.overrides = overrides;
  std::vector<quality::MotionFrames> frames(state.actors.size());
  for (size_t s = 0; s < state.actors.size(); ++s) {
    // The run's ids: the file's, with those triggers' start-actions gave where they went in.
    std::vector<std::string> ids = state.actors[s].action_ids;
    if (ids.empty())
      for (const SceneAction& a : scene.scripts[s].actions) ids.push_back(a.id);
    f.actors.push_back(
        measure_actor(state.actors[s].script, state.actors[s].director, ids, &frames[s]));
    if (state.bodies) f.actors.back().sandbox = sandbox_figures(scene, state, int(s));
  }
  const std::vector<quality::PairMeasures> pairs = quality::measure_pairs(frames);
  size_t k = 0;
  for (size_t i = 0; i < frames.size(); ++i)
    for (size_t j = i + 1; j < frames.size(); ++j)
      f.pairs.push_back({f.actors[i].name, f.actors[j].name, pairs[k++]});

  return f;
}

std::string scene_metrics_json(const SceneFigures& f) {
  std::string s = "{\n  \"version\": 1,\n  \"scene\": " + json_string(f.scene) +
                  ",\n  \"fps\": " + fixed4(f.fps) + ",\n  \"overrides\": [";
  for (size_t i = 0; i < f.overrides.size(); ++i)
    s += (i ? ", " : "") + json_string(f.overrides[i]);
  s += "],\n  \"actors\": [";
  for (size_t i = 0; i < f.actors.size(); ++i)
    s += std::string(i ? "," : "") + "\n" + actor_json(f.actors[i]);
  s += "\n  ],\n  \"pairs\": [";
  for (size_t i = 0; i < f.pairs.size(); ++i) {
    const quality::PairMeasures& m = f.pairs[i].measures;
    s += std::string(i ? "," : "") + "\n    {\"actors\": [" + json_string(f.pairs[i].a) + ", " +
         json_string(f.pairs[i].b) + "], \"min_distance_mm\": " + fixed4(m.min_distance_mm) +
         ", \"interpenetration_mm\": " + fixed4(m.interpenetration_mm) +
         ", \"interpenetration_frames\": " + std::to_string(m.interpenetration_frames) + "}";
  }
  return s + (f.pairs.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

}  // namespace shaker::scene
