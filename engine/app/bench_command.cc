#include "app/bench_command.h"

#include <ostream>
#include <vector>

#include "core/error.h"

namespace shaker::app {

// One declaration and one table row per benchmark.
int bench_import_bvh(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_clip(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_ik(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_cleanup(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_render(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_library(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_act(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_script(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_scene(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_export_motion(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_ground_truth(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_parse(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_sandbox(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int bench_preview(std::span<const std::string> args, std::ostream& out, std::ostream& err);

namespace {

const Benchmark kBenchmarks[] = {
    {"clip", "shaker bench clip — full-pose evaluation of a 10-operator clip expression",
     bench_clip},
    {"library",
     "shaker bench library [MODEL] — synthesis plus clean-up (parameters to final-cut) of each "
     "motion model's default action in its default style, one thread; ms per second of motion",
     bench_library},
    {"act",
     "shaker bench act [MODEL] — parameters to final-cut of one action (default: the 2 s reach), "
     "one thread, best of 10, the style loaded before the timing",
     bench_act},
    {"script",
     "shaker bench script — synthesis plus clean-up of a 20-action segued script, one thread",
     bench_script},
    {"scene",
     "shaker bench scene [--actors N] — the default scene's actors synthesised and cleaned up "
     "(no rendering), then its figures; N actors as copies of its pair",
     bench_scene},
    {"sandbox",
     "shaker bench sandbox [--stress] [--scene FILE] — a directed scene's physics (240 Hz, "
     "proxies driven by the final-cuts, contacts, recording); --stress: 10 copies, 100 bodies",
     bench_sandbox},
    {"ik", "shaker bench ik FILE — the standard whole-body IK problems (../shared/bench)",
     bench_ik},
    {"cleanup", "shaker bench cleanup — the constraint engine on a 60 s rough-cut, feet planted",
     bench_cleanup},
    {"render",
     "shaker bench render [--device NAME] [--frames N] — floor vs full frame at 1280x720, 4x MSAA",
     bench_render},
    {"ground-truth",
     "shaker bench ground-truth [--device NAME] [--frames N] — the render scene with and without "
     "--ground-truth",
     bench_ground_truth},
    {"preview",
     "shaker bench preview [--device NAME] — preview --out of the check-watch style at 1280x720, "
     "one camera, against rendering the same frames unwritten; then with the MP4",
     bench_preview},
    {"import-bvh",
     "shaker bench import-bvh FILE — parse + retarget + resample (to 30 fps) of one BVH file, "
     "then --clean on the result",
     bench_import_bvh},
    {"export-motion",
     "shaker bench export-motion FILE — one BVH file at 120 fps to MuJoCo qpos, contact labels "
     "and NPY bytes, beyond the import",
     bench_export_motion},
    {"parse",
     "shaker bench parse — 64 MiB worst cases (a style of 10^6 defaults, a BVH of one line, a BVH "
     "of the most values) through parse and validate: CPU ms and peak memory",
     bench_parse},
};

}  // namespace

int run_bench(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> names;
  for (const Benchmark& b : kBenchmarks) names.push_back(b.name);
  if (args.empty()) {  // the list asked for: not an error
    out << "usage: shaker bench WHAT [ARGS...]\n";
    for (const Benchmark& b : kBenchmarks) out << "  " << b.usage << "\n";
    return 0;
  }
  for (const Benchmark& b : kBenchmarks) {
    if (args[0] == b.name) return b.run(args.subspan(1), out, err);
  }
  throw Error("unknown benchmark " + describe_token(args[0]) + did_you_mean(args[0], names));
}

}  // namespace shaker::app
