#include "io/floor_level.h"

#include <algorithm>
#include <cmath>

#include "io/footsteps.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

namespace {

// The lowest point and the foot's position of both feet in every frame, the slow ones (< 0.2
// m/s horizontally) collected as floor contacts.
void collect(const CharacterModel& target, const SampledFrames& sf, std::vector<Vec3>& contacts,
             std::vector<double>& lows) {
  const int n = target.bodypart_count(), frames = sf.frame_count;
  contacts.clear();
  lows.assign(frames, 0.0);
  Pose pose;
  std::vector<Transform> world(n);
  std::array<std::vector<Vec3>, 2> foot;
  const int fb[2] = {target.bodypart_index("L_Foot"), target.bodypart_index("R_Foot")};
  for (int f = 0; f < frames; ++f) {
    sampled_pose(sf, f, n, pose);
    world_transforms(target, pose, world);
    double low = 1e300;
    for (int s = 0; s < 2; ++s) {
      const double y = foot_lowest_point(target, world, s);
      foot[s].push_back(Vec3(world[fb[s]].translation.x, y, world[fb[s]].translation.z));
      low = std::min(low, y);
    }
    lows[f] = low;
  }
  for (int s = 0; s < 2; ++s) {
    for (int f = 0; f < frames; ++f) {
      const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
      const Vec3 d = foot[s][b] - foot[s][a];
      const double speed = b > a ? std::hypot(d.x, d.z) * sf.fps / (b - a) : 0.0;
      if (speed < 0.2) contacts.push_back(foot[s][f]);
    }
  }
}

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

void level_floor(const CharacterModel& target, Retargeted& r) {
  SampledFrames& sf = r.frames;
  const int n = target.bodypart_count();
  std::vector<Vec3> contacts;
  std::vector<double> lows;
  collect(target, sf, contacts, lows);
  const Vec3 plane = fit_plane(contacts);
  if (plane.y != 0.0 || plane.z != 0.0) {
    const Quat level =
        rotation_between(glm::normalize(Vec3(-plane.y, 1.0, -plane.z)), Vec3(0, 1, 0));
    for (int f = 0; f < sf.frame_count; ++f) {
      sf.root[f] = level * sf.root[f];
      Vec3& r0 = sf.rotations[size_t(f) * n];
      r0 = quat_log(level * quat_exp(r0));
    }
    for (int s = 0; s < 2; ++s) {
      for (Vec3& p : r.source_heel[s]) p = level * p;
      for (Vec3& p : r.source_ball[s]) p = level * p;
    }
    collect(target, sf, contacts, lows);
  }
  r.report.floor_tilt_degrees = std::atan(std::hypot(plane.y, plane.z)) * kRadToDeg;
  // A foot at rest stands on the floor: the median lowest point of the slow feet, or with no
  // slow foot at all a low percentile of every frame's lowest point.
  std::vector<double> contact_y;
  for (const Vec3& c : contacts) contact_y.push_back(c.y);
  r.report.floor_height =
      contact_y.size() >= 10 ? percentile(contact_y, 0.5) : percentile(lows, 0.05);
  for (Vec3& p : sf.root) p.y -= r.report.floor_height;
}

}  // namespace shaker
