// `shaker bench script`: synthesis plus clean-up of a one-actor script of 20 segued actions of
// every motion model (the director from the script to the final-cut: motion models,
// transitions, rough-cut, constraint engine), one thread, best of 5; the styles are loaded and
// aligned before the timing, as an interactive session has them cached.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <span>
#include <string>

#include "app/bench_timing.h"
#include "app/data_paths.h"
#include "core/error.h"
#include "quality/action_metrics.h"
#include "script/action_words.h"
#include "script/director.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

// Targets in the actor's frame at the script's start; the shuffles walk it about, so later
// targets are where it then stands.
constexpr const char* kScript[] = {
    "reach target=0.3,1.2,0.45 hold-duration=0.8",
    "check-watch hold-duration=1.5",
    "reach target=-0.35,1.0,0.4 hold-duration=1.0",
    "reach target=0.1,1.5,0.5 hold-duration=0.8",
    "check-watch hand=right hold-duration=1.2",
    "reach target=0.4,0.9,0.3 hold-duration=1.0",
    "check-watch hold-duration=1.0",
    "reach target=-0.2,1.3,0.5 hold-duration=0.8",
    "reach target=0.25,1.1,0.35 hold-duration=1.2",
    "check-watch hold-duration=1.4",
    "reach target=-0.4,1.2,0.3 hold-duration=0.8",
    "check-watch hand=right hold-duration=1.0",
    "reach target=0.3,1.4,0.4 hold-duration=1.0",
    "reach target=-0.1,1.0,0.5 hold-duration=1.0",
    "check-watch hold-duration=1.2",
    "reach target=0.35,1.2,0.5 hold-duration=0.8",
    "reach target=-0.3,1.3,0.4 hold-duration=1.0",
    "check-watch hand=right hold-duration=1.5",
    "reach target=0.2,1.0,0.4 hold-duration=1.2",
    "check-watch hold-duration=2.0",
};

}  // namespace

int bench_script(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty()) throw Error("usage: shaker bench script");
  motion::StyleLibrary styles(styles_dir(), humanoid());
  std::vector<script::ActionWords> words;
  for (const char* line : kScript) {
    words.push_back(script::action_words(line));
    styles.load(motion::motion_model_entry(words.back().model), "default");
  }
  const script::Script script =
      script::make_script({"actor", &humanoid(), {}, std::nullopt}, words);
  const motion::EmptyWorld world;
  double best = HUGE_VAL;
  script::DirectorState state;
  for (int run = 0; run < 5; ++run) {
    state = {};
    const double t0 = thread_cpu_seconds();
    script::direct(script, styles, world, state);
    best = std::min(best, thread_cpu_seconds() - t0);
  }
  const quality::Metrics m =
      quality::measure_actor(script.actor, state.performance, *state.final_cut);
  out << "script-bench: actions=" << script.actions.size() << " frames=" << m.frames
      << " ms=" << fixed(1000.0 * best, 1) << " " << quality::format_metrics(m) << "\n";
  return 0;
}

}  // namespace shaker::app
