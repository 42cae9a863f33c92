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
int run_validate(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_preview(std::span<const std::string> args, std::ostream& out, std::ostream& err);

namespace {

const Command kCommands[] = {
    {"skeleton", "print the canonical humanoid in the humanoid.tsv layout",
     "usage: shaker skeleton\n\nPrints the project's definition of the canonical humanoid (21 "
     "bodyparts, 7\n"
     "bodypart-groups, 49 DOFs) in the tab-separated layout of shared/design/humanoid.tsv.\n",
     run_skeleton},
    {"demo", "animate a style's base motion through the clip language and print what it made",
     "usage: shaker demo [STYLE]\n\nLoads STYLE (default styles/check-watch/default.style), turns "
     "its first base motion\n"
     "into a clip, mirrors it and stretches it to 1.5 times its duration, and prints the acting\n"
     "hand at every key-time of both and the frames outside joint limits (the main job until\n"
     "scenes land).\n",
     run_demo},
    {"import-bvh", "retarget a BVH motion capture file onto the humanoid",
     "usage: shaker import-bvh FILE [--map MAP] [--fps N] [--resample N] [--clean] [--out OUT]\n\n"
     "Reads a BVH file, recognises its joint naming (cgspeed MotionBuilder or 3dsMax, raw CMU\n"
     "ASF, Daz/Poser, or shaker's own; --map FILE gives a map for any other skeleton), retargets\n"
     "it onto the canonical humanoid (rest-pose alignment, leg-length scale, joint limits) and\n"
     "annotates its footsteps. --fps N overrides a wrong Frame Time in the header (the source\n"
     "runs at N fps); --resample N resamples the result to N fps. --clean pins each detected\n"
     "plant (heel and ball) through the constraint engine so the feet do not skate. --out X.bvh\n"
     "writes a BVH of the humanoid's hierarchy, --out X.style a style whose one base motion\n"
     "holds the frames and the footsteps (motion model 'imported'). Prints a report.\n",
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
    {"validate", "check style files (shaker validate FILE...)",
     "usage: shaker validate FILE...\n\nParses each .style file (docs/style-format.md) and checks "
     "it: syntax, bodyparts,\n"
     "joint limits, ordering, and its motion model's requirements where registered. Prints\n"
     "'FILE: ok (N base motions)' or each error as file:line:column; exits 1 on any error.\n",
     run_validate},
    {"preview", "draw a style's base motions, a BVH file or the demo into frames or a window",
     "usage: shaker preview FILE [--out DIR | --window] [OPTIONS]\n\n"
     "FILE is a .style file (its base motions one after another), a .bvh file (our own\n"
     "hierarchy as import-bvh --out writes it, or any other skeleton retargeted as import-bvh\n"
     "does) or 'demo'. With --out DIR,\n"
     "renders headless into DIR/<camera>/frame_NNNNNN.png, DIR/<camera>/contact.png and, when\n"
     "ffmpeg is on the PATH, DIR/<camera>.mp4; with --window, opens the viewer.\n\n"
     "  --cameras LIST   comma-separated: wide (all actors), close (follows the actor);\n"
     "                   default wide\n"
     "  --camera NAME:X,Y,Z:TX,TY,TZ[:FOV]  a fixed camera at X,Y,Z looking at TX,TY,TZ\n"
     "                   (metres, +Y up; FOV vertical, degrees); repeatable\n"
     "  --size WxH       image size, default 1280x720\n"
     "  --every N        every Nth frame (--out)\n"
     "  --from S --to S  a time range in seconds (--out)\n"
     "  --no-video --no-names --no-shadows\n"
     "  --ground-truth   also DIR/cameras.json, DIR/segments.json and per camera depth_NNNNNN.png\n"
     "                   (16-bit, mm), segment_NNNNNN.png (16-bit ids), keypoints.jsonl and\n"
     "                   coco.json (docs/ground-truth.md) (--out)\n"
     "  --device NAME    'lavapipe' or part of a device name; default: a GPU if present\n"
     "  --validate       enable the Khronos validation layer and print its messages\n\n"
     "Viewer keys: space play/pause, left/right step, [ ] one second, home/end, drag the\n"
     "bottom strip (or shift-drag) to scrub, left-drag orbit, right-drag pan, wheel zoom,\n"
     "tab/shift-tab next/previous actor, c next camera, f reset camera, escape quit.\n",
     run_preview},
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
