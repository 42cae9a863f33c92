#include <iostream>
#include <string>

#include "app/command.h"

namespace shaker::app {

// One declaration and one table row per command; each lives in its own file.
int run_skeleton(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_demo(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_bench(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_validate(std::span<const std::string> args, std::ostream& out, std::ostream& err);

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
    {"bench", "run a benchmark and print its figures (shaker bench WHAT)",
     "usage: shaker bench WHAT [ARGS...]\n\nRuns one benchmark and prints its figures; run without "
     "WHAT for the list.\n",
     run_bench},
    {"validate", "check style files (shaker validate FILE...)",
     "usage: shaker validate FILE...\n\nParses each .style file (docs/style-format.md) and checks "
     "it: syntax, bodyparts,\n"
     "joint limits, ordering, and its motion model's requirements where registered. Prints\n"
     "'FILE: ok (N base motions)' or each error as file:line:column; exits 1 on any error.\n",
     run_validate},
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
