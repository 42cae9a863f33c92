#include "io/floor_level.h"

#include <algorithm>
#include <cmath>

#include "core/statistics.h"
#include "io/footsteps.h"
#include "io/retarget.h"

namespace shaker {

namespace {

struct Contact {
  Vec3 p;
  int foot = 0;
};

// The floor's slope (dy/dx, dy/dz) through the contacts, each foot with its own height (one
// foot's marker standing higher than the other's is no sideways tilt: fitted as one plane, the
// 1.2 cm of 07_01's feet tilted its walk 3.5 degrees about its own line). A slope only along
// the directions the contacts span over a metre (least squares, twice, the second time without
// the points more than 2 cm off the first fit), and none steeper than about 6 degrees.
glm::dvec2 fit_slope(const std::vector<Contact>& contacts) {
  if (contacts.size() < 20) return glm::dvec2(0.0);
  // The contacts' main horizontal direction u and its normal w.
  glm::dvec2 mean(0.0);
  for (const Contact& c : contacts) mean += glm::dvec2(c.p.x, c.p.z);
  mean /= double(contacts.size());
  double sxx = 0.0, sxz = 0.0, szz = 0.0;
  for (const Contact& c : contacts) {
    const glm::dvec2 d = glm::dvec2(c.p.x, c.p.z) - mean;
    sxx += d.x * d.x, sxz += d.x * d.y, szz += d.y * d.y;
  }
  const double angle = 0.5 * std::atan2(2.0 * sxz, sxx - szz);
  const glm::dvec2 u(std::cos(angle), std::sin(angle)), w(-u.y, u.x);
  auto spread = [&](const glm::dvec2& axis) {
    double lo = 1e300, hi = -1e300;
    for (const Contact& c : contacts) {
      const double t = glm::dot(glm::dvec2(c.p.x, c.p.z), axis);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    return hi - lo;
  };
  const bool along_u = spread(u) >= 1.0, along_w = spread(w) >= 1.0;
  if (!along_u) return glm::dvec2(0.0);
  // Unknowns: the two feet's heights, the slopes along u and w (an unused one held at 0).
  auto row = [&](const Contact& c) {
    const glm::dvec2 q(c.p.x, c.p.z);
    return glm::dvec4(c.foot == 0, c.foot == 1, glm::dot(q, u), along_w ? glm::dot(q, w) : 0.0);
  };
  std::vector<char> keep(contacts.size(), 1);
  glm::dvec4 x(0.0);
  for (int pass = 0; pass < 2; ++pass) {
    glm::dmat4 ata(0.0);
    glm::dvec4 atb(0.0);
    for (size_t i = 0; i < contacts.size(); ++i) {
      if (!keep[i]) continue;
      const glm::dvec4 r = row(contacts[i]);
      ata += glm::outerProduct(r, r);
      atb += r * contacts[i].p.y;
    }
    for (int k = 0; k < 4; ++k)
      if (ata[k][k] == 0.0) ata[k][k] = 1.0;  // a foot without contacts, or no w slope
    if (std::abs(glm::determinant(ata)) < 1e-9) return glm::dvec2(0.0);
    x = glm::inverse(ata) * atb;
    for (size_t i = 0; i < contacts.size(); ++i)
      keep[i] = std::abs(contacts[i].p.y - glm::dot(row(contacts[i]), x)) < 0.02;
  }
  const glm::dvec2 slope = x.z * u + x.w * w;
  // A capture floor is level to a few degrees; a steeper fit means the points were not floor.
  return glm::length(slope) > 0.1 ? glm::dvec2(0.0) : slope;
}

}  // namespace

double floor_height(const std::vector<Vec3>& points, const Quat& level) {
  std::vector<double> h;
  h.reserve(points.size());
  for (const Vec3& p : points) h.push_back((level * p).y);
  return h.empty() ? 0.0 : percentile(h, 0.05);
}

SourceFloor fit_source_floor(const std::array<std::vector<Vec3>, 2>& heel,
                             const std::array<std::vector<Vec3>, 2>& ball, double fps) {
  SourceFloor out;
  std::vector<Contact> contacts;
  for (int s = 0; s < 2; ++s) {
    const std::vector<Vec3>& p = heel[s];
    const int frames = int(p.size());
    for (int f = 0; f < frames; ++f) {
      const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
      const Vec3 d = p[b] - p[a];
      const double speed = b > a ? std::hypot(d.x, d.z) * fps / (b - a) : 0.0;
      if (speed < 0.2) contacts.push_back({p[f], s});
    }
  }
  const glm::dvec2 slope = fit_slope(contacts);
  if (slope.x != 0.0 || slope.y != 0.0)
    out.level = rotation_between(glm::normalize(Vec3(-slope.x, 1.0, -slope.y)), Vec3(0, 1, 0));
  out.tilt_degrees = std::atan(glm::length(slope)) * kRadToDeg;
  for (int s = 0; s < 2; ++s) {
    if (heel[s].empty() || ball[s].empty()) return out;
    out.heel_heights[s] = floor_height(heel[s], out.level);
    out.ball_heights[s] = floor_height(ball[s], out.level);
  }
  out.heel_height = 0.5 * (out.heel_heights[0] + out.heel_heights[1]);
  out.ball_height = 0.5 * (out.ball_heights[0] + out.ball_heights[1]);
  return out;
}

}  // namespace shaker
