// Scripts for the director's tests: actions from words, run through the director, measured.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "motion/parameter.h"
#include "quality/action_metrics.h"
#include "script/action_words.h"
#include "script/director.h"
#include "skeleton/humanoid.h"

namespace shaker::script::test {

inline motion::StyleLibrary& library() {
  static motion::StyleLibrary l(std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid());
  return l;
}

// "reach target=0.4,1.2,0.5 transition-geometry=blend" appended to `s`, as `shaker act` reads it.
inline ScriptAction action(Script& s, const std::string& words,
                           const std::string& style = "default") {
  Script copy = s;
  add_action(copy, action_words(words, style));
  s.actor = copy.actor;
  return copy.actions.back();
}

inline Script script_of(const std::vector<std::string>& actions) {
  Script s;
  s.actor = {"a", &humanoid(), {}, std::nullopt};
  for (const std::string& words : actions) add_action(s, action_words(words));
  return s;
}

struct Directed {
  Script script;
  DirectorState state;
  quality::ActorMeasureInputs inputs;
  quality::Metrics metrics;
};

inline Directed direct_script(Script s) {
  Directed d{std::move(s), {}, {}, {}};
  const motion::EmptyWorld world;
  direct(d.script, library(), world, d.state);
  d.inputs = quality::actor_measure_inputs(d.script.actor, d.state.performance, *d.state.final_cut);
  d.metrics = quality::measure_motion(d.inputs.motion, d.inputs.plants, d.inputs.goals);
  return d;
}

inline Directed direct_script(const std::vector<std::string>& actions) {
  return direct_script(script_of(actions));
}

// The largest pop ratio over 0.2 s either side of each transition's start and end.
inline double transition_boundary_pop(const Directed& d) {
  double worst = 0.0;
  for (size_t i = 1; i < d.state.transitions.size(); ++i) {
    if (!d.state.transitions[i]) continue;
    for (double at :
         {d.state.transitions[i]->interval.start, d.state.transitions[i]->interval.end}) {
      const quality::ActorMeasureInputs part =
          quality::slice_measure_inputs(d.inputs, {at - 0.2, at + 0.2});
      worst =
          std::max(worst, quality::measure_motion(part.motion, part.plants, part.goals).pop_ratio);
    }
  }
  return worst;
}

// The clip's pose at t.
inline Pose pose_at(const Clip& c, double t) {
  Pose p;
  c.pose(t, p);
  return p;
}

// `f` throws a shaker::Error whose message holds `part`.
inline void expect_error(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error, expected one mentioning '" << part << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace shaker::script::test
