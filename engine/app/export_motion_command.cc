// shaker export-motion: a BVH motion (any the importer reads, our own final-cuts included) as
// MuJoCo joint trajectories of the humanoid export-mjcf writes, with contact labels and a
// sidecar (docs/motion-export.md). Every option and path is checked before the import, and the
// files are written all or nothing (io/output_files.h).
#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "app/cli_options.h"
#include "core/error.h"
#include "io/import_bvh.h"
#include "io/mjcf.h"
#include "io/motion_export.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

struct ExportMotionArgs {
  std::string file, out, mjcf;
  ImportOptions import;
  bool velocities = false;
};

ExportMotionArgs parse_args(std::span<const std::string> args) {
  ExportMotionArgs p;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& { return option_value(args, i); };
    if (a == "--out") {
      p.out = value();
    } else if (a == "--fps") {
      p.import.fps = parse_frame_rate(a, value());
    } else if (a == "--source-fps") {
      p.import.source_fps = parse_frame_rate(a, value());
    } else if (a == "--map") {
      p.import.map_file = value();
    } else if (a == "--mjcf") {
      p.mjcf = value();
    } else if (a == "--velocities") {
      p.velocities = true;
    } else if (!a.empty() && a[0] == '-') {
      throw Error(
          "unknown option " + describe_token(a) +
          did_you_mean(a, {"--out", "--fps", "--source-fps", "--map", "--mjcf", "--velocities"}));
    } else if (p.file.empty()) {
      p.file = a;
    } else {
      throw Error("unexpected argument " + describe_token(a) + " (one BVH file at a time)");
    }
  }
  if (p.file.empty() || p.out.empty())
    throw Error(
        "usage: shaker export-motion FILE.bvh --out X.csv|X.npy [--fps N] "
        "[--velocities] [--mjcf MODEL.xml] [--map MAP] [--source-fps N]");
  if (!p.mjcf.empty() && !p.mjcf.ends_with(".xml"))
    throw Error("--mjcf must name a file ending in .xml, got '" + p.mjcf + "'");
  return p;
}

// Each output's folder must exist. (The outputs cannot be one file: their endings differ.)
void check_destinations(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  for (const std::string& path : paths) {
    const fs::path dir = fs::path(path).parent_path();
    if (!dir.empty() && !fs::is_directory(dir))
      throw Error("cannot write '" + path + "': no folder '" + dir.string() + "'");
    if (fs::is_directory(path)) throw Error("cannot write '" + path + "': it is a folder");
  }
}

int count(const std::vector<char>& flags) {
  int n = 0;
  for (char f : flags) n += f != 0;
  return n;
}

}  // namespace

int run_export_motion(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  const ExportMotionArgs p = parse_args(args);
  const MotionFileNames names = motion_file_names(p.out, p.velocities);
  std::vector<std::string> paths = {names.qpos, names.sidecar, names.contacts};
  if (!names.qvel.empty()) paths.push_back(names.qvel);
  if (!p.mjcf.empty()) paths.push_back(p.mjcf);
  check_destinations(paths);

  const CharacterModel& h = humanoid();
  const ImportedMotion m = import_bvh(read_bvh_file(p.file), h, p.import);
  const JointTrajectory t = joint_trajectory(h, m.frames, p.velocities);
  const HandleContacts c = contact_labels(h, m.frames, m.footsteps);
  std::vector<OutputFile> files = motion_export_files(h, t, c, names);
  if (!p.mjcf.empty()) files.push_back({p.mjcf, format_mjcf(h)});
  write_output_files(files);

  out << "export-motion: " << p.file << "\n";
  out << "  joint map: " << m.report.map_name
      << (m.map_recognised ? " (recognised)" : " (map file)") << "\n";
  out << "  frames: " << t.frame_count << " at " << format_number(t.fps) << " fps; qpos "
      << t.layout.nq << " values, qvel " << t.layout.nv << " (" << t.layout.joints.size()
      << " MuJoCo joints)\n";
  out << "  plants: " << m.footsteps.size() << "; planted frames: L heel " << count(c.heel[0])
      << ", L ball " << count(c.ball[0]) << ", R heel " << count(c.heel[1]) << ", R ball "
      << count(c.ball[1]) << "\n";
  for (const std::string& w : m.report.warnings) out << "  warning: " << w << "\n";
  for (const OutputFile& f : files) out << "  wrote " << f.path << "\n";
  return 0;
}

}  // namespace shaker::app
