// `shaker act MODEL [--style S] [NAME=VALUE ...] [--out DIR] [--no-render]`: one action from rest
// at the origin facing +Z, through the whole pipeline (parameters, clip expression, rough-cut,
// invariants, constraint engine, final-cut), measured by the quality metrics.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "app/cli_options.h"
#include "app/data_paths.h"
#include "app/preview_motions.h"
#include "core/error.h"
#include "io/bvh_writer.h"
#include "quality/action_metrics.h"
#include "render/frame_writer.h"
#include "script/actor.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

struct ActOptions {
  std::string model, style = "default", out_dir;
  std::vector<std::string> settings;  // NAME=VALUE
  bool render = true;
};

ActOptions parse(std::span<const std::string> args) {
  ActOptions o;
  const std::vector<std::string> known = {"--style", "--out", "--no-render"};
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& { return option_value(args, i); };
    if (a == "--style") {
      o.style = value();
    } else if (a == "--out") {
      o.out_dir = value();
      if (o.out_dir.empty()) throw Error("--out needs a directory, found ''");
    } else if (a == "--no-render") {
      o.render = false;
    } else if (a.rfind("--", 0) == 0) {
      throw Error("unknown option '" + a + "'" + did_you_mean(a, known));
    } else if (o.model.empty()) {
      o.model = a;
    } else if (a.find('=') != std::string::npos) {
      o.settings.push_back(a);
    } else {
      throw Error("expected NAME=VALUE, found '" + a + "'");
    }
  }
  if (o.model.empty())
    throw Error("usage: shaker act MODEL [--style S] [NAME=VALUE ...] (see --help)");
  return o;
}

motion::ParameterSetting parse_setting(const motion::MotionModelEntry& e, const std::string& arg) {
  const size_t eq = arg.find('=');
  const std::string name = arg.substr(0, eq);
  const motion::ParameterDecl* d = motion::find_decl(e.parameters, name);
  if (!d) {
    std::vector<std::string> names;
    for (const motion::ParameterDecl& p : e.parameters) names.push_back(p.name);
    throw Error("motion model '" + e.name + "' has no parameter '" + name + "'" +
                did_you_mean(name, names));
  }
  return {name, motion::parse_value(*d, std::string_view(arg).substr(eq + 1), humanoid())};
}

// Written beside its final name and renamed into place: a failed run leaves no partial file.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp-" + std::to_string(getpid());
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) {
      std::filesystem::remove(tmp);
      throw Error("cannot write '" + path + "'");
    }
  }
  std::filesystem::rename(tmp, path);
}

void render_frames(const std::string& dir, const Clip& final_cut, double fps) {
  render::FrameSequence seq = preview_sequence(
      {{"actor", std::shared_ptr<const Clip>(&final_cut, [](const Clip*) {})}}, fps);
  render::GpuContext gpu(render::GpuOptions{});
  render::Renderer renderer(gpu, render::RenderSettings{1280, 720});
  render::OutputOptions w;
  w.dir = dir;
  render::Camera wide;
  wide.name = "wide";
  wide.mode = render::CameraMode::kFrameAll;
  wide.margin = 1.3;
  // The close camera (preview's) follows the actor from its left front, head to feet in view.
  render::Camera close;
  close.name = "close";
  close.mode = render::CameraMode::kFrameActor;
  close.actor = 0;
  close.direction = Vec3(0.3, 0.15, 1.0);
  close.margin = 1.0;
  w.cameras = {wide, close};
  render::write_frames(renderer, seq, w);
}

}  // namespace

int run_act(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  const ActOptions o = parse(args);
  const motion::MotionModelEntry& entry = motion::motion_model_entry(o.model);
  script::Action action{entry.name, o.style, {}};
  for (const std::string& s : o.settings) action.settings.push_back(parse_setting(entry, s));
  if (!o.out_dir.empty()) render::prepare_output_dir(o.out_dir);

  motion::StyleLibrary styles(styles_dir(), humanoid());
  const motion::EmptyWorld world;
  const script::ActorModel actor{"actor", &humanoid(), {}, std::nullopt};
  script::ActorState state;
  script::perform(actor, state, action, styles, world);
  const script::FinalCut cut = script::solve_final_cut(actor, state);
  const quality::Metrics m = quality::measure_actor(actor, state, cut);
  for (const std::string& r : state.actions[0].output.reports) err << "note: " << r << "\n";

  if (!o.out_dir.empty()) {
    if (o.render) render_frames(o.out_dir, *cut.clip, cut.clip->frames().fps);
    write_atomically(o.out_dir + "/actor.bvh", format_bvh(*cut.clip, cut.clip->frames().fps));
    write_atomically(o.out_dir + "/metrics.json", quality::metrics_json(m));
  }
  out << "act: model=" << entry.name << " style=" << state.actions[0].style->name()
      << " frames=" << m.frames << " " << quality::format_metrics(m) << "\n";
  return 0;
}

}  // namespace shaker::app
