#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <string>

#include "app/cli_options.h"
#include "core/error.h"
#include "io/bvh_writer.h"
#include "io/import_bvh.h"
#include "io/legs.h"
#include "io/pin_plants.h"
#include "io/style_export.h"
#include "skeleton/humanoid.h"
#include "style/style_writer.h"

namespace shaker::app {

namespace {

std::string fixed(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Each foot --clean could not plant (no plant of it with a heel or ball touching the floor).
std::string clean_feet_line(const CharacterModel& h, const PinnedPlants& pinned) {
  std::string line;
  const std::array<Leg, 2> legs = character_legs(h);
  for (int s = 0; s < 2; ++s) {
    const FootPinning& f = pinned.feet[s];
    if (f.planted()) continue;
    line += "  --clean could not plant " + h.bodypart(legs[s].foot).name +
            (f.plants == 0 ? ": the motion never plants it\n"
                           : ": none of its " + std::to_string(f.plants) +
                                 " plants has a heel or ball touching the floor\n");
  }
  return line;
}

// The rest alignment: its largest residual, the bodyparts without a source direction, and the
// hands (or other leaves) turned from the motion.
std::string alignment_lines(const CharacterModel& h, const RetargetReport& r) {
  int worst = -1;
  std::string none, refined;
  for (int b = 0; b < h.bodypart_count() && b < int(r.alignment_residual_degrees.size()); ++b) {
    const double d = r.alignment_residual_degrees[b];
    if (d < 0.0) none += (none.empty() ? "" : ", ") + h.bodypart(b).name;
    if (d >= 0.0 && (worst < 0 || d > r.alignment_residual_degrees[worst])) worst = b;
    if (b < int(r.leaf_calibration_degrees.size()) && r.leaf_calibration_degrees[b] > 0.0)
      refined += (refined.empty() ? "" : ", ") + h.bodypart(b).name + " " +
                 fixed(r.leaf_calibration_degrees[b], 2) + " deg";
  }
  std::string out;
  if (worst >= 0)
    out += "  rest alignment: largest residual " + fixed(r.alignment_residual_degrees[worst], 2) +
           " deg (" + h.bodypart(worst).name + ")" +
           (none.empty() ? "" : "; no source direction: " + none) + "\n";
  if (!refined.empty())
    out +=
        "  rest alignment turned from the motion (beyond the limits in most frames): " + refined +
        "\n";
  return out;
}

void print_report(std::ostream& out, const std::string& file, const ImportedMotion& m,
                  const CharacterModel& h, const std::optional<PinnedPlants>& pinned,
                  double skate_before, double skate_after) {
  const RetargetReport& r = m.report;
  out << "import-bvh: " << file << "\n";
  out << "  joint map: " << r.map_name << (m.map_recognised ? " (recognised)" : " (map file)")
      << "\n";
  out << "  source: " << r.source_frames << " frames at " << fixed(r.source_fps, 3) << " fps"
      << (m.source_fps_given ? " (--fps)" : " (Frame Time)")
      << (r.dropped_first_frame ? ", synthetic T-pose frame 0 dropped" : "")
      << (r.dropped_frames > 1
              ? " with the " + std::to_string(r.dropped_frames - 1) + " frames easing out of it"
              : "")
      << "\n";
  out << "  scale: " << fixed(r.metres_per_unit, 5) << " m per unit (leg lengths); floor at "
      << fixed(r.floor_height, 4) << " m moved to y = 0\n";
  out << "  floor tilt levelled: " << fixed(r.floor_tilt_degrees, 2) << " deg\n";
  out << alignment_lines(h, r);
  out << "  output: " << m.frames.frame_count << " frames at " << fixed(m.frames.fps, 3)
      << " fps\n";
  out << "  clamped to joint limits: " << r.clamped_joint_frames << " joint-frames, max "
      << fixed(r.max_clamp_degrees, 2) << " deg\n";
  for (int b = 0; b < h.bodypart_count(); ++b) {
    const ClampStats& c = r.clamping[b];
    if (c.frames == 0) continue;
    out << "    " << h.bodypart(b).name << ": " << c.frames << " frames, max "
        << fixed(c.max_degrees, 2) << " deg\n";
  }
  out << "  footsteps: " << m.footsteps.size() << " planted intervals\n";
  const std::string lines = format_style_footsteps(h, style_footsteps(h, m.footsteps, m.frames));
  for (size_t a = 0, b; a < lines.size(); a = b + 1) {
    b = lines.find('\n', a);
    out << "    " << lines.substr(a, b - a) << "\n";
  }
  if (pinned) {
    out << "  --clean: " << pinned->nails << " nails (heel and ball while each touches), "
        << pinned->warp_keys << " warp keys, " << pinned->constrained_frames << " frames solved, "
        << pinned->unsolved_frames.size() << " unsolved, worst residual "
        << fixed(1000.0 * pinned->max_residual, 4) << " mm\n";
    out << "  foot skate: " << fixed(1000.0 * skate_before, 3) << " mm per planted frame before, "
        << fixed(1000.0 * skate_after, 4) << " mm after\n";
    out << clean_feet_line(h, *pinned);
  }
  for (const std::string& w : r.warnings) out << "  warning: " << w << "\n";
}

}  // namespace

int run_import_bvh(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  std::string file, outfile;
  ImportOptions opt;
  bool clean = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& { return option_value(args, i); };
    if (a == "--map") {
      opt.map_file = value();
    } else if (a == "--fps") {
      opt.source_fps = parse_frame_rate(a, value());
    } else if (a == "--resample") {
      opt.fps = parse_frame_rate(a, value());
    } else if (a == "--out") {
      outfile = value();
    } else if (a == "--clean") {
      clean = true;
    } else if (!a.empty() && a[0] == '-') {
      throw Error("unknown option '" + a + "'" +
                  did_you_mean(a, {"--map", "--fps", "--resample", "--out", "--clean"}));
    } else if (file.empty()) {
      file = a;
    } else {
      throw Error("unexpected argument '" + a + "' (one BVH file at a time)");
    }
  }
  if (file.empty())
    throw Error(
        "usage: shaker import-bvh FILE [--map MAP] [--fps N] [--resample N] [--clean] [--out OUT]");
  if (!outfile.empty() && !outfile.ends_with(".bvh") && !outfile.ends_with(".style"))
    throw Error("--out must end in .bvh or .style, got '" + outfile + "'");
  const CharacterModel& h = humanoid();
  ImportedMotion m = import_bvh(read_bvh_file(file), h, opt);
  std::optional<PinnedPlants> pinned;
  double skate_before = 0.0, skate_after = 0.0;
  if (clean) {
    // Skate where the imported motion's heels and balls touch, before and after.
    const HandleContacts touch = handle_contacts(h, m.frames);
    skate_before = max_plant_skate(h, m.frames, m.footsteps, touch);
    pinned = pin_plants(h, m.frames, m.footsteps, 0);
    skate_after = max_plant_skate(h, pinned->frames, m.footsteps, touch);
    m.frames = pinned->frames;  // the footsteps stay the plants just pinned
  }
  if (outfile.ends_with(".style")) {
    const std::string name = style_name_from(std::filesystem::path(file).stem().string());
    save_style(outfile, imported_style(h, m.frames, m.footsteps, name), h);
  } else if (!outfile.empty()) {
    write_bvh_file(outfile, format_bvh(h, m.frames));
  }
  print_report(out, file, m, h, pinned, skate_before, skate_after);
  if (!outfile.empty()) out << "  wrote " << outfile << "\n";
  return 0;
}

}  // namespace shaker::app
