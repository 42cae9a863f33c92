#include <iostream>
#include <string>

#include "app/command.h"

namespace shaker::app {

// One declaration and one table row per command; each lives in its own file.
int run_skeleton(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_demo(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_import_bvh(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_export_mjcf(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_bench(std::span<const std::string> args, std::ostream& out, std::ostream& err);

namespace {

const Command kCommands[] = {
    {"skeleton", "print the canonical humanoid in the humanoid.tsv layout",
     "usage: shaker skeleton\n\nPrints the project's definition of the canonical humanoid (21 "
     "bodyparts, 7\n"
     "bodypart-groups, 49 DOFs) in the tab-separated layout of shared/design/humanoid.tsv.\n",
     run_skeleton},
    {"demo", "synthesise a short motion from the clip language and print what it made",
     "usage: shaker demo\n\nBuilds a small clip expression on the canonical humanoid, evaluates it "
     "at 30 fps\n"
     "and prints a summary of the motion (the main job until scenes land).\n",
     run_demo},
    {"import-bvh", "retarget a BVH motion capture file onto the humanoid",
     "usage: shaker import-bvh FILE [--map MAP] [--fps N] [--resample N] [--clean] [--out OUT]\n\n"
     "Reads a BVH file, recognises its joint naming (cgspeed MotionBuilder or 3dsMax, raw CMU\n"
     "ASF, Daz/Poser, or shaker's own; --map FILE gives a map for any other skeleton), retargets\n"
     "it onto the canonical humanoid (rest-pose alignment, leg-length scale, joint limits) and\n"
     "annotates its footsteps. --fps N overrides a wrong Frame Time in the header (the source\n"
     "runs at N fps); --resample N resamples the result to N fps. --clean (pinning the plants\n"
     "through the ik module's constraint engine) is not in this build yet and is refused.\n"
     "--out X.bvh writes a BVH of the humanoid's hierarchy,\n"
     "--out X.style style-file sampled frames with the footsteps. Prints a report.\n",
     run_import_bvh},
    {"export-mjcf", "write a character model as MuJoCo MJCF",
     "usage: shaker export-mjcf [CHARACTER] --out FILE\n\n"
     "Writes the character (default: the canonical humanoid; or a character table .tsv in\n"
     "the humanoid.tsv layout) as MuJoCo XML: a free root, ball joints, hinges with limits,\n"
     "masses and inertias.\n",
     run_export_mjcf},
    {"bench", "run a benchmark and print its figures (shaker bench WHAT)",
     "usage: shaker bench WHAT [ARGS...]\n\nRuns one benchmark and prints its figures; run without "
     "WHAT for the list.\n",
     run_bench},
};

}  // namespace

std::span<const Command> commands() { return kCommands; }

bool wants_help(std::span<const std::string> args) {
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") return true;
  }
  return false;
}

}  // namespace shaker::app
