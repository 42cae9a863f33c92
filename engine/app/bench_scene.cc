// `shaker bench scene [--actors N]`: the default scene (scenes/default.toml), synthesis and
// clean-up of every actor without rendering (the scene's stages: every actor directed in
// coordination order), best of 5, one thread, the styles loaded before the timing; then its
// figures (metrics.json's, pairs through their broad phase) timed on their own. --actors N (an
// even number, 2..64) repeats the scene's pair of actors N/2 times, 3 m apart, each copy
// reacting within itself.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <span>
#include <string>

#include "app/bench_timing.h"
#include "app/cli_options.h"
#include "app/data_paths.h"
#include "core/error.h"
#include "scene/run_scene.h"
#include "scene/scene_file.h"
#include "scene/scene_metrics.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

constexpr double kCopySpacing = 3.0;  // m between copies of the scene, along z

// Copy k of every actor of `base`: names suffixed with k, references and waits to the copy's
// own actors, standing k * kCopySpacing further along z.
void add_copy(const scene::SceneModel& base, int k, scene::SceneModel& out) {
  const std::string suffix = std::to_string(k);
  const int first = int(out.scripts.size());
  for (const scene::ActorScript& src : base.scripts) {
    scene::ActorScript s = src;
    scene::ActorComponent a = base.registry.get<scene::ActorComponent>(src.actor);
    a.start.origin.z += kCopySpacing * k;
    a.script = int(out.scripts.size());
    s.actor = out.registry.create();
    out.registry.add(s.actor, scene::Named{base.name_of(src.actor) + suffix});
    out.registry.add(s.actor, a);
    s.script.actor.name += suffix;
    s.script.actor.start = a.start;
    for (script::ScriptAction& x : s.script.actions)
      for (motion::ParameterSetting& p : x.action.settings)
        if (p.value.target.kind == motion::TargetRef::Kind::kActorHandle)
          p.value.target.entity += suffix;
    for (scene::SceneAction& x : s.actions) {
      if (!x.after) continue;
      x.after->actor += suffix;
      x.after->actor_script += first;
    }
    out.scripts.push_back(std::move(s));
  }
}

scene::SceneModel copies(const scene::SceneModel& base, int n) {
  scene::SceneModel out;
  out.source = base.source;
  out.fps = base.fps;
  for (int k = 0; k < n; ++k) add_copy(base, k, out);
  return out;
}

}  // namespace

int bench_scene(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  int actors = 2;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--actors") throw Error("usage: shaker bench scene [--actors N]");
    const double n = whole_number(option_value(args, i));
    if (!(n >= 2 && n <= 64 && std::fmod(n, 2.0) == 0.0))
      throw Error("--actors: expected an even number 2..64 (copies of the default scene's pair)");
    actors = int(n);
  }
  const std::string path = data_dir() + "/scenes/default.toml";
  const scene::SceneModel base = scene::load_scene(path, {styles_dir(), {}});
  const scene::SceneModel model = copies(base, actors / int(base.scripts.size()));
  motion::StyleLibrary styles(styles_dir(), humanoid());
  for (const scene::ActorScript& s : model.scripts)
    for (const script::ScriptAction& a : s.script.actions)
      styles.load(motion::motion_model_entry(a.action.motion_model), a.action.style);
  double best = HUGE_VAL, best_metrics = HUGE_VAL;
  scene::SceneState state;
  scene::SceneFigures figures;
  for (int run = 0; run < 5; ++run) {
    state = scene::prepare_state(model);
    const double t0 = thread_cpu_seconds();
    scene::run_scene(model, styles, state, {});
    const double t1 = thread_cpu_seconds();
    figures = scene::measure_scene(model, state, {});
    best = std::min(best, t1 - t0);
    best_metrics = std::min(best_metrics, thread_cpu_seconds() - t1);
  }
  int actions = 0, frames = 0;
  for (const scene::ActorRun& a : state.actors) {
    actions += int(a.script.actions.size());
    frames = std::max(frames, a.director.final_cut->clip->frames().frame_count);
  }
  // The fields in its order, then ours.
  out << "scene: actors=" << state.actors.size() << " actions=" << actions << " frames=" << frames
      << " ms=" << fixed(1000.0 * best, 1) << " passes=" << state.passes
      << " metrics_ms=" << fixed(1000.0 * best_metrics, 1) << " pairs=" << figures.pairs.size()
      << "\n";
  return 0;
}

}  // namespace shaker::app
