#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "app/cli_options.h"
#include "core/error.h"
#include "io/bvh_writer.h"
#include "io/import_bvh.h"
#include "io/import_quality.h"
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

// How many nail releases --clean ramped and left out, per foot, the capture pass's and the
// result's own (io/nail_ramps.h).
std::string clean_ramps_line(const CharacterModel& h, const CleanedPlants& c) {
  std::string line = "  --clean ramped releases:";
  const std::array<Leg, 2> legs = character_legs(h);
  for (int s = 0; s < 2; ++s) {
    const FootPinning& b = c.own.feet[s];
    const int capture = b.earlier_ramps, capture_dropped = b.earlier_dropped_ramps;
    line += std::string(s == 0 ? " " : "; ") + h.bodypart(legs[s].foot).name + " " +
            std::to_string(capture + b.ramps) + " eased, " +
            std::to_string(capture_dropped + b.dropped_ramps) + " left out (capture's " +
            std::to_string(capture) + ", " + std::to_string(capture_dropped) + "; result's " +
            std::to_string(b.ramps) + ", " + std::to_string(b.dropped_ramps) + ")";
  }
  return line + "\n";
}

// What the floor lift did (io/floor_lift.h): the stretches of sunk frames it lifted, those it
// left as they were (each of its lifts popped a handle), and the deepest solid before and after.
std::string clean_floor_line(const FloorLift& f) {
  return "  --clean floor lift: " + std::to_string(f.stretches) + " stretches lifted, " +
         std::to_string(f.kept_stretches) + " left as they were (a lift popped); " +
         std::to_string(f.sunk_frames) + " frames sunk over " + fixed(1000.0 * kSinkTolerance, 0) +
         " mm; deepest " + fixed(1000.0 * f.deepest_before, 1) + " -> " +
         fixed(1000.0 * f.deepest_after, 1) + " mm\n";
}

// What the pop repair did (io/pop_repair.h): the windows it tried and kept, of each kind (eased;
// re-solved or smoothed with the pins held: io/pop_resolve.h), and the handles over their
// uncleaned pop ratio before it and brought back to it.
std::string clean_pops_line(const PopRepair& p) {
  return "  --clean pop repair: " + std::to_string(p.windows_kept) + " of " +
         std::to_string(p.windows_tried) + " eased windows kept, " +
         std::to_string(p.resolved_kept) + " of " + std::to_string(p.resolved_tried) +
         " re-solved and " + std::to_string(p.smoothed_kept) + " of " +
         std::to_string(p.smoothed_tried) + " smoothed with the pins held; " +
         std::to_string(p.handles_repaired) + " of " + std::to_string(p.handles_popping) +
         " handles over their uncleaned pop ratio repaired; largest rise " +
         fixed(p.worst_rise_before, 3) + " -> " + fixed(p.worst_rise_after, 3) + "; skate " +
         fixed(1000.0 * p.skate_before, 3) + " -> " + fixed(1000.0 * p.skate_after, 3) + " mm\n";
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

// What --clean did, and the quality of the motion before and after it, each measured on its own
// contacts (io/import_quality.h) under the keys of docs/metrics.md.
struct CleanReport {
  CleanedPlants cleaned;
  quality::Metrics before, after;
};

void print_clean(std::ostream& out, const CharacterModel& h, const CleanReport& c) {
  const PinnedPlants &a = c.cleaned.capture, &b = c.cleaned.own;
  std::vector<int> unsolved = a.unsolved_frames;
  unsolved.insert(unsolved.end(), b.unsolved_frames.begin(), b.unsolved_frames.end());
  out << "  --clean: " << a.nails << " nails on the capture's plants and " << b.nails
      << " on the result's own (heel and ball while each touches), " << b.held
      << " of the capture's held through the result's, " << a.warp_keys + b.warp_keys
      << " warp keys, " << a.constrained_frames + b.constrained_frames << " frame solves, "
      << unsolved.size() << " unsolved, worst residual "
      << fixed(1000.0 * std::max(a.max_residual, b.max_residual), 4) << " mm\n";
  out << clean_ramps_line(h, c.cleaned);
  out << clean_floor_line(c.cleaned.floor);
  out << clean_pops_line(c.cleaned.pops);
  out << "  foot skate on each motion's own contacts (mean, p95): " << fixed(c.before.skate_mm, 3)
      << ", " << fixed(c.before.skate_p95_mm, 3) << " mm per planted frame before; "
      << fixed(c.after.skate_mm, 3) << ", " << fixed(c.after.skate_p95_mm, 3) << " after\n";
  out << "  quality before --clean: " << quality::format_metrics(c.before) << "\n";
  out << "  quality after --clean: " << quality::format_metrics(c.after) << "\n";
  out << clean_feet_line(h, a);
}

void print_report(std::ostream& out, const std::string& file, const ImportedMotion& m,
                  const CharacterModel& h, const std::optional<CleanReport>& clean) {
  const RetargetReport& r = m.report;
  out << "import-bvh: " << file << "\n";
  out << "  joint map: " << r.map_name << (m.map_recognised ? " (recognised)" : " (map file)")
      << "\n";
  out << "  source: " << r.source_frames << " frames at " << fixed(r.source_fps, 3) << " fps"
      << (m.source_fps_given ? " (--source-fps)" : " (Frame Time)")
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
  if (clean) print_clean(out, h, *clean);
  for (const std::string& w : r.warnings) out << "  warning: " << w << "\n";
}

// The part of the trial to import, in seconds of the source (time 0 at its first frame).
struct Segment {
  std::optional<double> from, to;
  bool given() const { return from || to; }
};

// Checks the segment against the trial before any import work: from < to, both within it.
void check_segment(const Segment& seg, const BvhMotion& bvh, const ImportOptions& opt,
                   const std::string& file) {
  const double fps = opt.source_fps > 0.0 ? opt.source_fps : 1.0 / bvh.frame_time;
  const double end = (bvh.frame_count - 1) / fps;
  const std::string range =
      " (" + file + " runs 0 to " + fixed(end, 4) + " s at " + fixed(fps, 3) + " fps)";
  for (const auto& [option, value] : {std::pair{"--from", seg.from}, std::pair{"--to", seg.to}}) {
    if (value && *value > end + 1e-9) {
      throw Error(std::string("expected ") + option + " within the trial" + range + ", got " +
                  format_number(*value));
    }
  }
}

// The segment in the imported frames' time: the source's time less a dropped T-pose frame.
MotionSegment cut_imported(const ImportedMotion& m, const Segment& seg) {
  const double shift = m.report.dropped_first_frame ? 1.0 / m.report.source_fps : 0.0;
  const double last = m.frames.start + (m.frames.frame_count - 1) / m.frames.fps;
  const double from = std::max(0.0, seg.from.value_or(0.0) - shift);
  const double to = seg.to ? *seg.to - shift : last;
  return cut_segment(m.frames, m.footsteps, from, to);
}

// The style made from the imported frames; what is wrong with them (a one-frame trial, say)
// named with the file they came from.
Style style_of(const std::string& file, const CharacterModel& h, const ImportedMotion& m,
               const std::string& name, const ImportedStyleOptions& options) {
  try {
    return imported_style(h, m.frames, m.footsteps, name, options);
  } catch (const Error& e) {
    throw Error(file + ": " + e.what());
  }
}

// What the author reads at the top of an imported style: its source, CMU's acknowledgement
// when the data is theirs, and the key-times still to annotate.
std::string style_comment(const std::string& file, const Segment& seg, const ImportedMotion& m,
                          const ImportedStyleOptions& o) {
  std::string c = "Imported by shaker import-bvh from " +
                  std::filesystem::path(file).filename().string() + " (joint map " +
                  m.report.map_name + ")";
  if (seg.given()) {
    c += ",\nseconds " + format_number(seg.from.value_or(0.0)) + " to " +
         (seg.to ? format_number(*seg.to) : std::string("the end")) + " of the source";
  }
  c += ".\n";
  if (is_cmu_capture(file, m.report.map_name)) c += std::string(kCmuAcknowledgement) + "\n";
  std::string names;
  for (const std::string& k : o.key_times) names += (names.empty() ? "" : " ") + k;
  c += "\nThe key-times (" + names + ") are spread evenly over the motion: annotate them,\n" +
       "moving each to the time its event happens (docs/style-format.md).";
  return c;
}

}  // namespace

int run_import_bvh(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  std::string file, outfile, motion_model;
  ImportOptions opt;
  Segment seg;
  bool clean = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& { return option_value(args, i); };
    if (a == "--map") {
      opt.map_file = value();
    } else if (a == "--source-fps") {
      opt.source_fps = parse_frame_rate(a, value());
    } else if (a == "--fps") {
      // Once the header override; export-motion's --fps resamples. Refused rather than given a
      // new meaning, so that no script changes what it does without a word.
      throw Error(
          "import-bvh has no --fps: --source-fps N says the source runs at N fps (a wrong Frame "
          "Time in its header), --resample N resamples the output to N fps");
    } else if (a == "--resample") {
      opt.fps = parse_frame_rate(a, value());
    } else if (a == "--out") {
      outfile = value();
    } else if (a == "--clean") {
      clean = true;
    } else if (a == "--from") {
      seg.from = parse_seconds(a, value());
    } else if (a == "--to") {
      seg.to = parse_seconds(a, value());
    } else if (a == "--motion-model") {
      motion_model = value();
    } else if (!a.empty() && a[0] == '-') {
      throw Error("unknown option '" + a + "'" +
                  did_you_mean(a, {"--map", "--source-fps", "--resample", "--out", "--clean",
                                   "--from", "--to", "--motion-model"}));
    } else if (file.empty()) {
      file = a;
    } else {
      throw Error("unexpected argument '" + a + "' (one BVH file at a time)");
    }
  }
  if (file.empty())
    throw Error(
        "usage: shaker import-bvh FILE [--map MAP] [--source-fps N] [--resample N] [--clean] "
        "[--from S] [--to S] [--motion-model M] [--out OUT]");
  if (!outfile.empty() && !outfile.ends_with(".bvh") && !outfile.ends_with(".style"))
    throw Error("--out must end in .bvh or .style, got '" + outfile + "'");
  if (seg.from && seg.to && !(*seg.from < *seg.to)) {
    throw Error("expected --from before --to, got --from " + format_number(*seg.from) + " --to " +
                format_number(*seg.to));
  }
  if (!motion_model.empty() && !outfile.ends_with(".style"))
    throw Error("--motion-model names the motion model of a style: give --out X.style");
  const ImportedStyleOptions style_options =
      imported_style_options(motion_model.empty() ? "imported" : motion_model);
  const CharacterModel& h = humanoid();
  const BvhMotion bvh = read_bvh_file(file);
  check_segment(seg, bvh, opt, file);
  ImportedMotion m = import_bvh(bvh, h, opt);
  std::optional<CleanReport> clean_report;
  if (clean) {
    CleanReport c{clean_plants(h, m.frames, m.footsteps, 0), {}, {}};
    c.before = imported_quality(h, m.frames);
    c.after = imported_quality(h, c.cleaned.frames());
    m.frames = c.cleaned.frames();  // the footsteps stay the capture's plants
    clean_report = std::move(c);
  }
  if (seg.given()) {
    MotionSegment cut = cut_imported(m, seg);
    m.frames = std::move(cut.frames);
    m.footsteps = std::move(cut.plants);
  }
  if (outfile.ends_with(".style")) {
    const std::string name = style_name_from(std::filesystem::path(file).stem().string());
    save_style(outfile, style_of(file, h, m, name, style_options), h,
               style_comment(file, seg, m, style_options));
  } else if (!outfile.empty()) {
    write_bvh_file(outfile, format_bvh(h, m.frames));
  }
  print_report(out, file, m, h, clean_report);
  if (seg.given()) {
    out << "  segment: seconds " << fixed(seg.from.value_or(0.0), 4) << " to "
        << (seg.to ? fixed(*seg.to, 4) : std::string("the end")) << " of the source, "
        << m.frames.frame_count << " frames from time 0\n";
  }
  if (!outfile.empty()) out << "  wrote " << outfile << "\n";
  return 0;
}

}  // namespace shaker::app
