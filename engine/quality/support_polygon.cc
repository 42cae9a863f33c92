// The support polygon (convex hull of the planted feet's contact points) and the frames where
// the centre of mass leaves it while both feet are planted.
#include "quality/support_polygon.h"

#include <algorithm>
#include <array>
#include <limits>

#include "quality/measures.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::quality {

namespace {

double cross(const FloorPoint& o, const FloorPoint& a, const FloorPoint& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double segment_distance(const FloorPoint& a, const FloorPoint& b, const FloorPoint& p) {
  const FloorPoint ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double u = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + u * ab));
}

}  // namespace

std::vector<FloorPoint> convex_hull(std::vector<FloorPoint> pts) {
  // Andrew's monotone chain; sorting by (x, z) makes the result independent of input order.
  std::sort(pts.begin(), pts.end(), [](const FloorPoint& a, const FloorPoint& b) {
    return a.x != b.x ? a.x < b.x : a.y < b.y;
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<FloorPoint> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

double distance_outside(std::span<const FloorPoint> hull, const FloorPoint& p) {
  const size_t n = hull.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  if (n == 1) return glm::length(p - hull[0]);
  bool inside = n >= 3;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < n; ++i) {
    const FloorPoint& a = hull[i];
    const FloorPoint& b = hull[(i + 1) % n];
    if (cross(a, b, p) < 0.0) inside = false;
    nearest = std::min(nearest, segment_distance(a, b, p));
  }
  return inside ? 0.0 : nearest;
}

namespace {

// A foot's heel and ball handles (absent ones skipped) and their per-frame planted masks.
struct FootHandles {
  std::vector<const Handle*> handles;
  std::vector<std::vector<char>> planted;
};

FootHandles foot_handles(const CharacterModel& model, std::span<const Plant> plants,
                         const char* side, int frames) {
  FootHandles foot;
  for (const char* point : {".heel", ".ball"}) {
    const std::string name = std::string(side) + "_Foot" + point;
    const int i = model.find_handle(name);
    if (i < 0) continue;
    foot.handles.push_back(&model.handles()[i]);
    foot.planted.push_back(planted_mask(plants, name, frames));
  }
  return foot;
}

bool any_planted(const FootHandles& foot, int f) {
  for (const std::vector<char>& m : foot.planted) {
    if (m[f]) return true;
  }
  return false;
}

// The planted handle's contact points: the handle on the floor, widened to either side along
// its bodypart's lateral (x) axis by half the width of the bodypart's solid.
void add_contact_points(const MotionGeometry& g, int f, const Handle& h,
                        std::vector<FloorPoint>& out) {
  const Transform& world = g.frame(f)[h.bodypart];
  const Vec3 at = world.apply(h.point);
  const Vec3 x = world.rotation * Vec3(1.0, 0.0, 0.0);
  const FloorPoint lateral(x.x, x.z);
  const double len = glm::length(lateral);
  const double half_width = 0.5 * g.model().bodypart(h.bodypart).shape.extent.x;
  const FloorPoint side = len > 1e-9 ? lateral * (half_width / len) : FloorPoint(0.0);
  out.push_back(FloorPoint(at.x, at.z) + side);
  out.push_back(FloorPoint(at.x, at.z) - side);
}

}  // namespace

int com_outside_frames(const MotionGeometry& g, std::span<const Plant> plants) {
  const std::array<FootHandles, 2> feet = {foot_handles(g.model(), plants, "L", g.frames()),
                                           foot_handles(g.model(), plants, "R", g.frames())};
  int count = 0;
  std::vector<FloorPoint> points;
  for (int f = 0; f < g.frames(); ++f) {
    if (!any_planted(feet[0], f) || !any_planted(feet[1], f)) continue;
    points.clear();
    for (const FootHandles& foot : feet) {
      for (size_t i = 0; i < foot.handles.size(); ++i) {
        if (foot.planted[i][f]) add_contact_points(g, f, *foot.handles[i], points);
      }
    }
    const Vec3 com = centre_of_mass(g.model(), g.frame(f));
    if (distance_outside(convex_hull(points), FloorPoint(com.x, com.z)) > kSupportMargin) ++count;
  }
  return count;
}

}  // namespace shaker::quality
