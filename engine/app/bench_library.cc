// `shaker bench library [MODEL]`: the motion library's cost, one line per model (issue 12's
// goal: under 2 ms of CPU per second of motion on one core).
#include <algorithm>
#include <cmath>
#include <ostream>
#include <span>
#include <string>

#include "app/bench_timing.h"
#include "app/data_paths.h"
#include "core/error.h"
#include "script/actor.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

// A ball resting within the right hand's reach, for the models that act on a body (catch takes
// it, throw names it as its object): their default actions need one.
class BenchWorld final : public motion::WorldView {
 public:
  std::optional<Vec3> actor_handle(std::string_view, std::string_view, double) const override {
    return std::nullopt;
  }
  std::optional<Vec3> rigid_body(std::string_view body, double) const override {
    if (body == "ball") return Vec3(-0.3, 1.1, 0.45);
    return std::nullopt;
  }
  std::vector<std::string> actor_names() const override { return {}; }
  std::vector<std::string> rigid_body_names() const override { return {"ball"}; }
};

// `object=body:ball` for a model that declares an object.
std::vector<motion::ParameterSetting> bench_settings(const motion::MotionModelEntry& entry) {
  const motion::ParameterDecl* object = motion::find_decl(entry.parameters, "object");
  if (!object) return {};
  return {{"object", motion::parse_value(*object, "body:ball", humanoid())}};
}

struct Timed {
  int frames = 0;
  double fps = 30.0;
  double best_s = HUGE_VAL;
  double seconds() const { return frames > 1 ? (frames - 1) / fps : 0.0; }
};

// Parameters to final-cut (execute the model, assemble the rough-cut, the constraint engine) of a
// model's default action in its default style, one thread, best of 10; the style is loaded and
// aligned before the timing, as an interactive edit has it cached.
Timed time_default_action(const std::string& model) {
  motion::StyleLibrary styles(styles_dir(), humanoid());
  const motion::MotionModelEntry& entry = motion::motion_model_entry(model);
  styles.load(entry, "default");
  const BenchWorld world;
  const script::ActorModel actor{"actor", &humanoid(), {}, std::nullopt};
  Timed t;
  for (int run = 0; run < 10; ++run) {
    const double t0 = thread_cpu_seconds();
    script::ActorState state;
    script::perform(actor, state, {model, "default", bench_settings(entry)}, styles, world);
    const script::FinalCut cut = script::solve_final_cut(actor, state);
    t.best_s = std::min(t.best_s, thread_cpu_seconds() - t0);
    t.frames = cut.clip->frames().frame_count;
    t.fps = cut.clip->frames().fps;
  }
  return t;
}

void bench_model(const std::string& model, std::ostream& out) {
  const Timed t = time_default_action(model);
  out << "library: model=" << model << " frames=" << t.frames
      << " ms=" << fixed(1000.0 * t.best_s, 2)
      << " ms_per_s=" << (t.seconds() > 0.0 ? fixed(1000.0 * t.best_s / t.seconds(), 2) : "none")
      << "\n";
}

}  // namespace

// Every motion model's default action, or one.
int bench_library(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (args.size() > 1) throw Error("usage: shaker bench library [MODEL]");
  if (args.size() == 1) {
    bench_model(args[0], out);
    return 0;
  }
  for (const motion::MotionModelEntry& e : motion::motion_models()) bench_model(e.name, out);
  return 0;
}

}  // namespace shaker::app

namespace shaker::app {

// The motion models' interactive figure: one action, parameters to final-cut, as every edit
// re-synthesises it (default: the reach, 2.8 s of motion).
int bench_act(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (args.size() > 1) throw Error("usage: shaker bench act [MODEL]");
  const std::string model = args.empty() ? "reach" : args[0];
  const Timed t = time_default_action(model);
  out << "act-bench: model=" << model << " frames=" << t.frames
      << " ms=" << fixed(1000.0 * t.best_s, 2) << "\n";
  return 0;
}

}  // namespace shaker::app
