#include <iostream>
#include <string>

#include "app/command.h"

namespace shaker::app {

// One declaration and one table row per command; each lives in its own file.
int run_skeleton(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_demo(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_import_bvh(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_export_mjcf(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_export_motion(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_bench(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_validate(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_preview(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_act(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_run(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_frame(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_view(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_describe(std::span<const std::string> args, std::ostream& out, std::ostream& err);
int run_list(std::span<const std::string> args, std::ostream& out, std::ostream& err);

namespace {

const Command kCommands[] = {
    {"run",
     "run a scene file: every actor's script, measured, written and rendered (shaker run SCENE)",
     "usage: shaker run [SCENE] [--out DIR] [--no-render] [--set ACTOR.ACTION.PARAM=VALUE]...\n"
     "                  [--every N] [--size WxH] [--export-handles] [--gltf] [--ground-truth]\n\n"
     "Loads SCENE (docs/scene-format.md; default: the shipped scenes/default.toml, written to\n"
     "out/), directs every actor in the order their `after`s and references make, and prints\n"
     "each actor's quality metrics (docs/metrics.md), each action's span and goal errors, and\n"
     "each pair of actors' closest approach. With --out DIR (created when missing; only the\n"
     "files this run makes are replaced) writes DIR/<actor>.bvh, DIR/metrics.json and, unless\n"
     "--no-render, every camera's frames (DIR/<camera>/frame_NNNNNN.png, contact.png, an MP4\n"
     "when ffmpeg is present); --every N renders every Nth frame, --size WxH sets the image size\n"
     "(default 1280x720); --export-handles adds DIR/<actor>.handles.csv (the standard handles'\n"
     "positions per frame), --gltf DIR/scene.gltf + scene.bin (the animated scene for Blender,\n"
     "three.js and glTF viewers, docs/gltf-export.md), --ground-truth every camera's depth,\n"
     "segment ids, keypoints and COCO file with DIR/cameras.json and segments.json\n"
     "(docs/ground-truth.md). --set ACTOR.ACTION.PARAM=VALUE (repeatable) "
     "overrides a value of\n"
     "the action with that id without editing the file; the overrides are recorded in\n"
     "metrics.json.\n",
     run_run},
    {"frame", "one frame of a scene as a PNG (shaker frame SCENE --time T --out FILE.png)",
     "usage: shaker frame SCENE --time T [--camera NAME] [--size WxH] [--set A.ACTION.P=V]...\n"
     "                    [--ground-truth] --out FILE.png\n\n"
     "Runs SCENE as `shaker run` does and renders the frame nearest T seconds through camera\n"
     "NAME (default: the scene's first), framed as `shaker run` frames it. --ground-truth adds\n"
     "FILE.depth.png, FILE.segment.png, FILE.keypoints.jsonl, FILE.coco.json, FILE.cameras.json\n"
     "and FILE.segments.json (FILE without .png; docs/ground-truth.md).\n",
     run_frame},
    {"view", "a scene in the GLFW viewer (shaker view SCENE)",
     "usage: shaker view SCENE [--set A.ACTION.P=V]...\n\n"
     "Runs SCENE as `shaker run` does and plays it in a window (needs a display; its keys are\n"
     "printed when it opens: play/pause, step, scrub, orbit, next camera...).\n",
     run_view},
    {"act", "perform one action of a motion model and measure it (shaker act MODEL NAME=VALUE...)",
     "usage: shaker act MODEL [--style S] [NAME=VALUE ...] [--out DIR] [--no-render] [--gltf]\n\n"
     "One action of motion model MODEL (shaker list) by an actor standing at rest at the origin\n"
     "facing +Z: parameters -> clip expression -> rough-cut -> invariants -> constraint engine\n"
     "-> final-cut. S is a style name under styles/MODEL/ or a path (default 'default');\n"
     "NAME=VALUE sets a parameter as `shaker describe MODEL` lists them, in the units a scene\n"
     "file writes: target=0.35,1.1,0.45 (metres, actor frame: x left, y up, z forward),\n"
     "hand=left, durations in seconds, angles in degrees. Prints one line of the quality\n"
     "metrics (docs/metrics.md); notes (clamped values) go to stderr. With --out DIR writes\n"
     "DIR/actor.bvh (the final-cut), DIR/metrics.json and, unless --no-render, the frames of\n"
     "two cameras, wide and close (DIR/wide/frame_NNNNNN.png, contact.png, wide.mp4 when\n"
     "ffmpeg is present, the same under close). --gltf adds DIR/scene.gltf + DIR/scene.bin,\n"
     "the animated actor for Blender, three.js and glTF viewers (docs/gltf-export.md).\n",
     run_act},
    {"describe", "a motion model's parameters, goals, key-times and styles (shaker describe MODEL)",
     "usage: shaker describe MODEL\n\nPrints the model's key-times, each parameter with its type, "
     "unit, legal range, the\npolicy outside it and its default in the default style, each goal "
     "with its tolerance,\nand the styles shipped for it.\n",
     run_describe},
    {"list", "the motion models and their styles",
     "usage: shaker list\n\nOne line per motion model: its name and the styles shipped for it.\n",
     run_list},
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
     "usage: shaker import-bvh FILE [--map MAP] [--source-fps N] [--resample N] [--clean]\n"
     "                         [--from S] [--to S] [--motion-model M] [--out OUT]\n\n"
     "Reads a BVH file, recognises its joint naming (cgspeed MotionBuilder or 3dsMax, raw CMU\n"
     "ASF, Daz/Poser, or shaker's own; --map FILE gives a map for any other skeleton), retargets\n"
     "it onto the canonical humanoid (rest-pose alignment, leg-length scale, joint limits) and\n"
     "annotates its footsteps. --source-fps N overrides a wrong Frame Time in the header (the\n"
     "source runs at N fps); --resample N resamples the result to N fps. --clean pins each "
     "detected\n"
     "plant (heel and ball) through the constraint engine so the feet do not skate. --out X.bvh\n"
     "writes a BVH of the humanoid's hierarchy, --out X.style a style whose one base motion\n"
     "holds the frames and the footsteps (motion model 'imported'). --from S --to S keep only\n"
     "seconds S to S of the source (from its first frame; either may be left out), starting the\n"
     "output at time 0. --motion-model M makes the style one of M's: its key-times are M's,\n"
     "spread evenly over the motion for the author to annotate ('start end' when M has not\n"
     "registered its requirements). A style from CMU data carries CMU's acknowledgement as a\n"
     "comment. Prints a report.\n",
     run_import_bvh},
    {"export-mjcf", "write a character model as MuJoCo MJCF",
     "usage: shaker export-mjcf [CHARACTER] --out FILE\n\n"
     "Writes the character (default: the canonical humanoid; or a character table .tsv in\n"
     "the humanoid.tsv layout) as MuJoCo XML: a free root, ball joints, hinges with limits,\n"
     "masses and inertias.\n",
     run_export_mjcf},
    {"export-motion", "write a BVH motion as MuJoCo joint trajectories (qpos) with contacts",
     "usage: shaker export-motion FILE.bvh --out X.csv|X.npy [--fps N] [--velocities]\n"
     "                            [--mjcf MODEL.xml] [--map MAP] [--source-fps N]\n\n"
     "Imports FILE as import-bvh does (any skeleton it recognises, retargeted onto the\n"
     "humanoid, or our own hierarchy: import-bvh --out and final-cuts) and writes each frame's\n"
     "generalised coordinates in the joint order of the MJCF export-mjcf writes: the free\n"
     "root's position and quaternion (w, x, y, z), each ball joint's quaternion, each hinge's\n"
     "angle in radians. Beside X: X.json (joint names, types, qpos and qvel addresses, shapes),\n"
     "X.contacts.csv (per frame, whether each foot's heel and ball is planted) and, with\n"
     "--velocities, X.qvel.csv or X.qvel.npy (MuJoCo's qvel layout, central differences).\n"
     "CSV: a header, a time column, one row a frame. NPY: float64, frames x nq.\n"
     "Layouts and a Python example: docs/motion-export.md.\n\n"
     "  --fps N          resample to N fps (default: the source's rate)\n"
     "  --velocities     write the qvel trajectory too\n"
     "  --mjcf MODEL.xml write the humanoid's MJCF beside it (the bytes of export-mjcf)\n"
     "  --map MAP        a joint map file for a skeleton import-bvh does not recognise\n"
     "  --source-fps N   the source runs at N fps (a wrong Frame Time in the header)\n\n"
     "Nothing is written unless every file can be: a bad option, path or BVH file exits 1.\n",
     run_export_motion},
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
