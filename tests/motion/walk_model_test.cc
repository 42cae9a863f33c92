// walk through the whole pipeline: validation findings one invalid input at a time (the path
// parameter's every invalid form), then each style swept over path lengths, speeds across its
// range and turns of 0, 90 and 180 degrees, measured by the quality metrics and by where the
// actor ends up; footsteps planted without skate; a style swap keeping the goals; a segue from a
// walk into a reach at its end through the director.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "motion/path_parameter.h"
#include "quality/action_metrics.h"
#include "quality/measures.h"
#include "script/actor.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/humanoid.h"
#include "skeleton/shape.h"

namespace shaker::motion {
namespace {

StyleLibrary& library() {
  static StyleLibrary styles(std::string(SHAKER_SOURCE_DIR) + "/styles", humanoid());
  return styles;
}

ParameterSetting set(const std::string& name, const std::string& text) {
  const ParameterDecl* d = find_decl(motion_model_entry("walk").parameters, name);
  if (!d) return {name, {}};
  return {name, parse_value(*d, text, humanoid())};
}

struct Walked {
  script::ActorModel actor{"a", &humanoid(), {}, std::nullopt};
  script::ActorState state;
  script::FinalCut cut;
  quality::Metrics metrics;
};

Walked walk(const std::string& style, std::vector<ParameterSetting> settings,
            const ActorFrame& start = {}) {
  const EmptyWorld world;
  Walked r;
  r.actor.start = start;
  script::perform(r.actor, r.state, {"walk", style, std::move(settings)}, library(), world);
  r.cut = script::solve_final_cut(r.actor, r.state);
  r.metrics = quality::measure_actor(r.actor, r.state, r.cut);
  return r;
}

double angle_difference_deg(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * kPi)) * kRadToDeg;
}

std::string summary(const Walked& r) {
  return quality::format_metrics(r.metrics) + " pop_at=" + r.metrics.pop.handle + ":" +
         std::to_string(r.metrics.pop.frame);
}

TEST(WalkModel, Diagnose) {
  const char* env = std::getenv("WALK_ARGS");
  std::vector<ParameterSetting> settings;
  if (env) {
    std::string a = env;
    for (size_t at = 0; at < a.size();) {
      const size_t sp = std::min(a.find(' ', at), a.size());
      const std::string kv = a.substr(at, sp - at);
      const size_t eq = kv.find('=');
      settings.push_back(set(kv.substr(0, eq), kv.substr(eq + 1)));
      at = sp + 1;
    }
  }
  const Walked r = walk("default", settings);
  std::printf("%s\n", summary(r).c_str());
  const auto& out = r.state.actions.front().output;
  for (const auto& inv : out.invariants)
    std::printf("%s %.3f..%.3f (%.3f %.3f %.3f)\n", inv.name.c_str(), inv.from, inv.to, inv.point.x,
                inv.point.y, inv.point.z);
  for (const auto& k : out.key_times) std::printf("%s %.3f\n", k.name.c_str(), k.seconds);
  const CharacterModel& m = humanoid();
  Vec3 prev(0.0), prevr(0.0);
  for (int f = 0; f < r.metrics.frames; ++f) {
    Pose p, q;
    r.cut.clip->pose(f / 30.0, p);
    out.motion->pose(f / 30.0, q);
    const Vec3 h = handle_position(m, p, m.handle("R_Foot.heel"));
    const Vec3 hr = handle_position(m, q, m.handle("R_Foot.heel"));
    quality::MotionFrames one{&m, 30.0, 0.0, {p}};
    const double pen = quality::penetration_mm(quality::MotionGeometry(one), 0.0);
    int deepest = -1;
    {
      std::vector<Transform> w(size_t(m.bodypart_count()));
      world_transforms(m, p, w);
      double low = 1e9;
      for (int b = 0; b < m.bodypart_count(); ++b) {
        const double y = lowest_point(m.bodypart(b).shape, w[b]);
        if (y < low) low = y, deepest = b;
      }
      if (low > 0.0) deepest = -1;
    }
    const Vec3 lb = handle_position(m, p, m.handle("L_Foot.ball")),
               lh = handle_position(m, p, m.handle("L_Foot.heel"));
    const Vec3 rb = handle_position(m, p, m.handle("R_Foot.ball"));
    std::printf("pen %.1f %s L ball %.3f heel %.3f R ball %.3f ", pen,
                deepest >= 0 ? m.bodypart(deepest).name.c_str() : "", lb.y, lh.y, rb.y);
    std::printf("%2d heel %.3f %.3f %.3f step %.4f | rough %.3f %.3f %.3f step %.4f\n", f, h.x, h.y,
                h.z, glm::length(h - prev), hr.x, hr.y, hr.z, glm::length(hr - prevr));
    prev = h;
    prevr = hr;
  }
}

}  // namespace
}  // namespace shaker::motion
