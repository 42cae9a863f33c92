#include "io/rest_frame.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace shaker {

namespace {

// The 75th percentile over the joints with channels (the root aside) of their rotation change
// from frame f to f + 1, degrees.
double joints_jump(const BvhMotion& m, int f) {
  std::vector<double> turn;
  for (size_t j = 1; j < m.joints.size(); ++j) {
    if (m.joints[j].channels.empty()) continue;
    turn.push_back(
        angle_between(bvh_local_rotation(m, int(j), f), bvh_local_rotation(m, int(j), f + 1)));
  }
  if (turn.empty()) return 0.0;
  std::sort(turn.begin(), turn.end());
  return turn[turn.size() * 3 / 4] * kRadToDeg;
}

double root_jump(const BvhMotion& m, int f) {
  return angle_between(bvh_local_rotation(m, 0, f), bvh_local_rotation(m, 0, f + 1)) * kRadToDeg;
}

bool rest_like(const BvhMotion& m, double max_degrees) {
  for (size_t j = 1; j < m.joints.size(); ++j) {
    if (m.joints[j].channels.empty()) continue;
    if (angle_between(bvh_local_rotation(m, int(j), 0), identity_quat()) * kRadToDeg > max_degrees)
      return false;
  }
  return true;
}

int window_frames(const BvhMotion& m, const RestFrameCriteria& c) {
  return std::max(1, int(std::lround(c.window_seconds / m.frame_time)));
}

// Does `jump` at frame 0 stand out from the frames after it?
template <typename Jump>
bool pops(const BvhMotion& m, const RestFrameCriteria& c, double min_degrees, Jump jump) {
  const double first = jump(m, 0);
  if (first < min_degrees) return false;
  double next = 0.0;
  for (int f = 1; f <= window_frames(m, c) && f + 1 < m.frame_count; ++f)
    next = std::max(next, jump(m, f));
  return first >= c.jump_ratio * next;
}

bool typed_in(const BvhMotion& m) {
  const double* f0 = m.frame(0);
  const double* f1 = m.frame(1);
  bool any_nonzero = false;
  for (const BvhJoint& j : m.joints) {
    for (size_t i = 0; i < j.channels.size(); ++i) {
      const int c = j.first_channel + int(i);
      const bool rotation = int(j.channels[i]) >= 3;
      if (j.parent < 0) {
        if (rotation ? f0[c] != 0.0 : f0[c] != f1[c]) return false;
      } else if (rotation) {
        if (f0[c] != std::floor(f0[c])) return false;
        any_nonzero |= f0[c] != 0.0;
      }
    }
  }
  return any_nonzero;
}

bool synthetic_first_frame(const BvhMotion& m, const RestFrameCriteria& c) {
  if (m.frame_count < 2 || m.joints.empty() || !(m.frame_time > 0.0)) return false;
  if (!rest_like(m, c.max_joint_degrees)) return false;
  if (typed_in(m)) return true;
  return m.frame_count >= 3 && (pops(m, c, c.min_jump_degrees, joints_jump) ||
                                pops(m, c, c.min_root_jump_degrees, root_jump));
}

}  // namespace

int synthetic_lead_in_frames(const BvhMotion& m, const RestFrameCriteria& c) {
  if (!synthetic_first_frame(m, c)) return 0;
  // The capture's typical jump: the median over its first second.
  const int second = std::max(2, int(std::lround(1.0 / m.frame_time)));
  std::vector<double> jumps;
  for (int f = 1; f + 1 < m.frame_count && f <= second; ++f) jumps.push_back(joints_jump(m, f));
  if (jumps.empty()) return 1;
  std::vector<double> sorted = jumps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double typical = sorted[sorted.size() / 2];
  int frames = 1;
  while (frames <= window_frames(m, c) && frames + 1 < m.frame_count &&
         jumps[size_t(frames) - 1] > c.ease_ratio * typical)
    ++frames;
  return frames;
}

bool has_synthetic_first_frame(const BvhMotion& m, const RestFrameCriteria& c) {
  return synthetic_first_frame(m, c);
}

}  // namespace shaker
