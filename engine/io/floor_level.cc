#include "io/floor_level.h"

#include <algorithm>
#include <cmath>

#include "core/statistics.h"
#include "io/footsteps.h"
#include "io/retarget.h"

namespace shaker {

namespace {

// y = plane.x + plane.y * x + plane.z * z through the contacts; zero when they do not span
// enough floor to show a tilt.
Vec3 fit_plane(const std::vector<Vec3>& contacts) {
  double xmin = 1e300, xmax = -1e300, zmin = 1e300, zmax = -1e300;
  for (const Vec3& c : contacts) {
    xmin = std::min(xmin, c.x), xmax = std::max(xmax, c.x);
    zmin = std::min(zmin, c.z), zmax = std::max(zmax, c.z);
  }
  Vec3 plane(0.0);
  if (contacts.size() < 20 || std::max(xmax - xmin, zmax - zmin) < 1.0) return plane;
  std::vector<char> keep(contacts.size(), 1);
  for (int pass = 0; pass < 2; ++pass) {
    Mat3 ata(0.0);
    Vec3 atb(0.0);
    for (size_t i = 0; i < contacts.size(); ++i) {
      if (!keep[i]) continue;
      const Vec3 row(1.0, contacts[i].x, contacts[i].z);
      ata += glm::outerProduct(row, row);
      atb += row * contacts[i].y;
    }
    if (std::abs(glm::determinant(ata)) < 1e-9) return Vec3(0.0);
    plane = glm::inverse(ata) * atb;
    for (size_t i = 0; i < contacts.size(); ++i)
      keep[i] = std::abs(contacts[i].y -
                         (plane.x + plane.y * contacts[i].x + plane.z * contacts[i].z)) < 0.02;
  }
  // A capture floor is level to a few degrees; a steeper fit means the points were not floor.
  if (std::hypot(plane.y, plane.z) > 0.1) return Vec3(0.0);
  return plane;
}

}  // namespace

SourceFloor fit_source_floor(const std::array<std::vector<Vec3>, 2>& heel,
                             const std::array<std::vector<Vec3>, 2>& ball, double fps) {
  SourceFloor out;
  std::vector<Vec3> contacts;
  for (int s = 0; s < 2; ++s) {
    const std::vector<Vec3>& p = heel[s];
    const int frames = int(p.size());
    for (int f = 0; f < frames; ++f) {
      const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
      const Vec3 d = p[b] - p[a];
      const double speed = b > a ? std::hypot(d.x, d.z) * fps / (b - a) : 0.0;
      if (speed < 0.2) contacts.push_back(p[f]);
    }
  }
  const Vec3 plane = fit_plane(contacts);
  if (plane.y != 0.0 || plane.z != 0.0)
    out.level = rotation_between(glm::normalize(Vec3(-plane.y, 1.0, -plane.z)), Vec3(0, 1, 0));
  out.tilt_degrees = std::atan(std::hypot(plane.y, plane.z)) * kRadToDeg;
  std::vector<double> h, b;
  for (int s = 0; s < 2; ++s) {
    for (const Vec3& p : heel[s]) h.push_back((out.level * p).y);
    for (const Vec3& p : ball[s]) b.push_back((out.level * p).y);
  }
  if (h.empty()) return out;
  out.heel_height = percentile(h, 0.05);
  out.ball_height = percentile(b, 0.05);
  return out;
}

}  // namespace shaker
