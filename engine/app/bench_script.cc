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

// Targets in the actor's frame at the script's start (the shuffles walk the actor about); a
// trailing `--style S` picks the action's style.
constexpr const char* kScript[] = {
    "reach target=0.3,1.2,0.45 hold-duration=2",
    "foot-shuffle displacement=0.3,0,0.2 turn=20",
    "peer target=-1,1.6,2 hold-duration=2.3",
    "check-watch hold-duration=2.3",
    "foot-shuffle displacement=-0.2,0,-0.3 turn=-30",
    "reach target=-0.35,1.0,0.4 hold-duration=2",
    "peer target=1.5,1.2,1.5 hold-duration=2",
    "check-watch hand=right hold-duration=2",
    "foot-shuffle displacement=0,0,0.4",
    "reach target=0.25,1.1,0.35 hold-duration=1.8",
    "peer target=0,2.2,1.5 hold-duration=1.8",
    "foot-shuffle displacement=0.4,0,0 turn=-45 --style brisk",
    "reach target=0.1,1.5,0.5 hold-duration=1.8",
    "check-watch hold-duration=2.6",
    "peer target=-1.5,0.8,1 hold-duration=2 --style stealthy",
    "foot-shuffle displacement=-0.3,0,0.3 turn=40",
    "reach target=-0.2,1.3,0.5 hold-duration=2",
    "peer target=1,1.7,2 hold-duration=2.3 --style fast",
    "check-watch hand=right hold-duration=2.3",
    "reach target=0.35,1.0,0.4 hold-duration=3.85",
};

}  // namespace

int bench_script(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (!args.empty()) throw Error("usage: shaker bench script");
  motion::StyleLibrary styles(styles_dir(), humanoid());
  std::vector<script::ActionWords> words;
  for (std::string line : kScript) {
    std::string style = "default";
    if (const size_t at = line.find(" --style "); at != std::string::npos) {
      style = line.substr(at + 9);
      line.resize(at);
    }
    words.push_back(script::action_words(line, style));
    styles.load(motion::motion_model_entry(words.back().model), style);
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
