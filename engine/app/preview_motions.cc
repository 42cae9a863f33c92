#include "app/preview_motions.h"

#include <cmath>
#include <filesystem>

#include "clip/keyframed_primitive.h"
#include "clip/sampled_primitive.h"
#include "core/error.h"
#include "ik/key_goals.h"
#include "io/import_bvh.h"
#include "skeleton/humanoid.h"
#include "style/base_motion_clip.h"
#include "style/style_parser.h"

namespace shaker::app {

namespace {

using render::DrawList;
using render::Figure;

// Keys for one bodypart: rotation vectors (swing-twist or pivot angles as a rotation vector)
// at the given times.
RotationKeys keys(std::vector<double> t, const std::vector<Vec3>& rotation_vectors) {
  RotationKeys k;
  k.times = std::move(t);
  for (const Vec3& v : rotation_vectors) k.values.push_back(quat_exp(v));
  return k;
}

ClipPtr make_clip(const std::vector<std::pair<int, RotationKeys>>& parts, TranslationKeys root) {
  const CharacterModel& h = humanoid();
  KeyframedCurves c;
  c.groups = h.all_groups();
  c.rotations.resize(h.bodypart_count());
  for (const auto& [part, k] : parts) c.rotations[part] = k;
  c.root = std::move(root);
  return std::make_shared<KeyframedPrimitive>(h, std::move(c));
}

TranslationKeys standing(double end) { return {{0.0, end}, {Vec3(0, 1, 0), Vec3(0, 1, 0)}}; }

}  // namespace

std::vector<PreviewMotion> demo_motions() {
  const Vec3 z(0.0);
  std::vector<PreviewMotion> m;
  // Wave: the right arm up sideways (the right bicep's -sz abducts), the forearm swinging.
  {
    const std::vector<double> t = {0.0, 0.6, 0.9, 1.2, 1.5, 1.8, 2.4};
    const Vec3 up(0.0, 0.0, -2.5);
    const Vec3 a(-0.3, 0.0, 0.0), b(-1.1, 0.0, 0.0);
    m.push_back({"wave", make_clip({{kRBicep, keys(t, {z, up, up, up, up, up, z})},
                                    {kRForearm, keys(t, {z, a, b, a, b, a, z})}},
                                   standing(2.4))});
  }
  // Squat: hips flex (-sx), knees bend (+x), ankles keep the feet flat, arms forward, the root
  // lowered and moved back so the feet stay where they are.
  {
    const std::vector<double> t = {0.0, 1.0, 1.4, 2.4};
    const Vec3 hip(-1.1, 0.0, 0.0), knee(1.4, 0.0, 0.0), ankle(-0.3, 0.0, 0.0);
    const Vec3 arm(-1.4, 0.0, 0.0), lean(0.4, 0.0, 0.0);
    const Vec3 low(0.0, 0.07 + 0.42 * std::cos(0.3) + 0.44 * std::cos(1.1) + 0.07,
                   0.42 * std::sin(0.3) - 0.44 * std::sin(1.1));
    TranslationKeys root{t, {Vec3(0, 1, 0), low, low, Vec3(0, 1, 0)}};
    m.push_back({"squat", make_clip({{kLThigh, keys(t, {z, hip, hip, z})},
                                     {kRThigh, keys(t, {z, hip, hip, z})},
                                     {kLShin, keys(t, {z, knee, knee, z})},
                                     {kRShin, keys(t, {z, knee, knee, z})},
                                     {kLFoot, keys(t, {z, ankle, ankle, z})},
                                     {kRFoot, keys(t, {z, ankle, ankle, z})},
                                     {kAbdomen, keys(t, {z, lean, lean, z})},
                                     {kLBicep, keys(t, {z, arm, arm, z})},
                                     {kRBicep, keys(t, {z, arm, arm, z})}},
                                    root)});
  }
  // Look around: the head and the torso twist about their long (Y) axes, left then right.
  {
    const std::vector<double> t = {0.0, 0.6, 1.4, 2.0};
    const Vec3 hl(0.0, 1.0, 0.0), hr(0.0, -1.0, 0.0), tl(0.0, 0.4, 0.0), tr(0.0, -0.4, 0.0);
    m.push_back({"look around",
                 make_clip({{kHead, keys(t, {z, hl, hr, z})}, {kAbdomen, keys(t, {z, tl, tr, z})}},
                           standing(2.0))});
  }
  return m;
}

std::vector<PreviewMotion> load_preview_motions(const std::string& file) {
  if (file == "demo") return demo_motions();
  const std::string ext = std::filesystem::path(file).extension().string();
  if (ext == ".style") {
    // load_style reports a missing file and every syntax or rule problem as file:line:column.
    // Goals are solved as loading the style for a motion model does, so goal-keyed styles can
    // be looked at; an unmet goal is reported at its line.
    const ParsedStyle parsed = load_style_located(file, humanoid());
    const Style style = ik::resolve_key_goals(parsed.style, humanoid(), &parsed.where);
    if (style.base_motions.empty()) throw Error(file + ": the style has no base motions to show");
    std::vector<PreviewMotion> out;
    for (const BaseMotion& b : style.base_motions) {
      out.push_back({style.name + "/" + b.name, base_motion_clip(b, humanoid())});
    }
    return out;
  }
  if (ext == ".bvh") {
    // Our own hierarchy (as the BVH writer exports it) is recognised as the "shaker" map and
    // read back unchanged; any other skeleton goes through the importer's retargeting.
    ImportOptions o;
    o.footsteps = false;
    ImportedMotion m = import_bvh(read_bvh_file(file), humanoid(), o);
    return {{std::filesystem::path(file).stem().string() + " (" + m.report.map_name + ")",
             std::make_shared<SampledPrimitive>(humanoid(), std::move(m.frames))}};
  }
  if (!std::filesystem::exists(file)) {
    throw Error("cannot read '" + file +
                "': no such file (preview takes a .style or .bvh file, "
                "or 'demo')");
  }
  throw Error(file + ": expected a .style or .bvh file (or 'demo'), found extension " +
              describe_token(ext));
}

render::FrameSequence preview_sequence(const std::vector<PreviewMotion>& motions, double fps) {
  if (motions.empty()) throw Error("nothing to preview: no motions");
  // Start time of each motion on the shared timeline.
  auto starts = std::make_shared<std::vector<double>>();
  double total = 0.0;
  for (const PreviewMotion& m : motions) {
    starts->push_back(total);
    total += m.clip->interval().duration();
  }
  render::FrameSequence seq;
  seq.fps = fps;
  seq.frame_count = int(std::floor(total * fps + 1e-9)) + 1;
  seq.frame = [motions, starts, fps](int i) {
    const double t = i / fps;
    size_t k = 0;
    while (k + 1 < motions.size() && t >= (*starts)[k + 1] - 1e-12) ++k;
    const Clip& clip = *motions[k].clip;
    Figure f;
    f.model = &clip.model();
    f.pose = clip.model().rest_pose();
    clip.pose(clip.interval().clamp(clip.interval().start + t - (*starts)[k]), f.pose);
    f.colour = render::Colour(0.80f, 0.45f, 0.25f);
    f.name = motions[k].name;
    f.entity = "actor";  // one actor throughout, whichever motion it plays
    DrawList d;
    d.actors.push_back(f);
    d.show_names = true;
    d.frame_number = i;
    d.time = t;
    return d;
  };
  return seq;
}

}  // namespace shaker::app
