#include "quality/pairs.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "quality/measures.h"

namespace shaker::quality {

namespace {

struct Capsule {
  Vec3 a{0.0}, b{0.0};
  double radius = 0.0;
  Vec3 centre() const { return 0.5 * (a + b); }
  double reach() const { return 0.5 * glm::length(b - a) + radius; }
};

// The bodypart's solid as a capsule in its own frame: along the longest extent.
Capsule local_capsule(const Shape& s) {
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (s.extent[i] > s.extent[axis]) axis = i;
  double radius = 0.0;
  for (int i = 0; i < 3; ++i)
    if (i != axis) radius += 0.25 * s.extent[i];  // the mean of the two other half-extents
  if (s.kind == ShapeKind::kCapsule) axis = 1, radius = 0.5 * s.extent.x;
  Vec3 d{0.0};
  d[axis] = std::max(0.5 * s.extent[axis] - radius, 0.0);
  return {s.centre - d, s.centre + d, radius};
}

// The least distance between segments [p0, p1] and [q0, q1] (Ericson, Real-Time Collision
// Detection 5.1.9).
double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-12 && e <= 1e-12) return glm::length(r);
  if (a <= 1e-12) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= 1e-12) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2), denom = a * e - b * b;
      s = denom > 1e-12 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0, s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0, s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return glm::length((p0 + d1 * s) - (q0 + d2 * t));
}

std::vector<Capsule> world_capsules(const MotionGeometry& g, int f,
                                    const std::vector<Capsule>& local) {
  std::vector<Capsule> out;
  const std::span<const Transform> w = g.frame(f);
  for (size_t b = 0; b < local.size(); ++b)
    out.push_back({w[b].apply(local[b].a), w[b].apply(local[b].b), local[b].radius});
  return out;
}

// The signed gap between two sets of capsules (negative: the deepest overlap).
double least_gap(const std::vector<Capsule>& x, const std::vector<Capsule>& y) {
  double best = HUGE_VAL;
  for (const Capsule& p : x) {
    for (const Capsule& q : y) {
      const double bound = glm::length(p.centre() - q.centre()) - p.reach() - q.reach();
      if (bound >= best) continue;  // the broad phase: the spheres are farther than the best
      best = std::min(best, segment_distance(p.a, p.b, q.a, q.b) - p.radius - q.radius);
    }
  }
  return best;
}

std::vector<Capsule> model_capsules(const CharacterModel& m) {
  std::vector<Capsule> out;
  for (int b = 0; b < m.bodypart_count(); ++b) out.push_back(local_capsule(m.bodypart(b).shape));
  return out;
}

// One actor's solids at every frame, and the sphere bounding them at each.
struct ActorSolids {
  std::vector<std::vector<Capsule>> frames;
  std::vector<Vec3> centre;
  std::vector<double> radius;
};

ActorSolids actor_solids(const MotionFrames& m) {
  const MotionGeometry g(m);
  const std::vector<Capsule> local = model_capsules(*m.model);
  ActorSolids out;
  for (int f = 0; f < g.frames(); ++f) {
    out.frames.push_back(world_capsules(g, f, local));
    Vec3 c{0.0};
    for (const Capsule& k : out.frames.back()) c += k.centre();
    c /= double(local.size());
    double r = 0.0;
    for (const Capsule& k : out.frames.back())
      r = std::max(r, glm::length(k.centre() - c) + k.reach());
    out.centre.push_back(c);
    out.radius.push_back(r);
  }
  return out;
}

PairMeasures pair_of(const MotionFrames& a, const ActorSolids& sa, const MotionFrames& b,
                     const ActorSolids& sb) {
  if (a.fps != b.fps) throw Error("pair: the motions run at different rates");
  const int shift = int(std::lround((b.start - a.start) * a.fps));
  const int first = std::max(0, shift);
  const int last = std::min(int(a.poses.size()), shift + int(b.poses.size())) - 1;
  if (last < first) throw Error("pair: the motions share no frame");
  PairMeasures m;
  double least = HUGE_VAL;
  for (int f = first; f <= last; ++f) {
    const int g = f - shift;
    // The broad phase: actors whose bounding spheres are farther apart than the least gap so
    // far (and apart) cannot set it at this frame.
    const double bound = glm::length(sa.centre[size_t(f)] - sb.centre[size_t(g)]) -
                         sa.radius[size_t(f)] - sb.radius[size_t(g)];
    if (bound > 0.0 && bound >= least) continue;
    const double gap = least_gap(sa.frames[size_t(f)], sb.frames[size_t(g)]);
    least = std::min(least, gap);
    if (-gap * 1000.0 > kPairContactMm) ++m.interpenetration_frames;
  }
  m.min_distance_mm = 1000.0 * std::max(least, 0.0);
  m.interpenetration_mm = 1000.0 * std::max(-least, 0.0);
  return m;
}

}  // namespace

std::vector<PairMeasures> measure_pairs(std::span<const MotionFrames> motions) {
  std::vector<ActorSolids> solids;
  for (const MotionFrames& m : motions) {
    validate_inputs(m, {}, {}, {});
    solids.push_back(actor_solids(m));
  }
  std::vector<PairMeasures> out;
  for (size_t i = 0; i < motions.size(); ++i)
    for (size_t j = i + 1; j < motions.size(); ++j)
      out.push_back(pair_of(motions[i], solids[i], motions[j], solids[j]));
  return out;
}

}  // namespace shaker::quality
