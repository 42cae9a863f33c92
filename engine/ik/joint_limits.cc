#include "ik/joint_limits.h"

#include <algorithm>
#include <cmath>

#include "ik/solver.h"
#include "skeleton/ball_socket.h"

namespace shaker::ik {

namespace {

constexpr double kSlack = 1e-12;

double half_axis(double v, double lo, double hi) { return v >= 0.0 ? hi : -lo; }

}  // namespace

bool activate_limits(const CharacterModel& model, LimitActivation& s) {
  bool added = false;
  std::vector<double>& qdot = *s.qdot;
  std::vector<double>& q0 = *s.q0dot;
  std::vector<char>& fixed = *s.fixed;
  auto fix = [&](int b, int i, int c, double value) {
    fixed[c] = 1;
    q0[c] = value;
    s.active->push_back({s.actor, b, i, false});
    added = true;
  };
  for (int b = 1; b < model.bodypart_count(); ++b) {
    const Joint& j = model.bodypart(b).joint;
    const int first = model.first_dof(b);
    const int count = dof_count(j.type);
    for (int i = 0; i < count; ++i) {
      if (j.type == JointType::kBallSocket && i > 0) break;  // the swing is handled below
      const int c = s.columns[first + i];
      if (c < 0 || fixed[c]) continue;
      const double q = s.dofs[first + i], t = q + qdot[c];
      if (t > j.limits[i].max + kSlack)
        fix(b, i, c, j.limits[i].max - q);
      else if (t < j.limits[i].min - kSlack)
        fix(b, i, c, j.limits[i].min - q);
    }
    if (j.type != JointType::kBallSocket) continue;
    const int cx = s.columns[first + 1], cz = s.columns[first + 2];
    if (cx < 0 && cz < 0) continue;
    if ((cx >= 0 && (fixed[cx] || (*s.tangent_of)[cx] >= 0)) ||
        (cz >= 0 && (fixed[cz] || (*s.tangent_of)[cz] >= 0)))
      continue;
    const double sx = s.dofs[first + 1], sz = s.dofs[first + 2];
    double tx = sx + (cx >= 0 ? qdot[cx] : 0.0), tz = sz + (cz >= 0 ? qdot[cz] : 0.0);
    const SwingBounds sb{j.limits[1].min, j.limits[1].max, j.limits[2].min, j.limits[2].max};
    if (swing_ellipse_measure(sb, tx, tz) <= 1.0 + kSlack) continue;
    if (cx < 0 || cz < 0) {
      // One swing DOF held: keep the live one where it is.
      fix(b, 1, cx >= 0 ? cx : cz, 0.0);
      s.active->back().swing = true;
      continue;
    }
    clamp_swing(sb, tx, tz);
    const double ax = half_axis(tx, sb.sx_min, sb.sx_max), az = half_axis(tz, sb.sz_min, sb.sz_max);
    const double gx = ax > 0.0 ? tx / (ax * ax) : 0.0, gz = az > 0.0 ? tz / (az * az) : 0.0;
    const double gn = std::hypot(gx, gz);
    if (!(gn > 0.0) || ax <= 0.0 || az <= 0.0) {
      fix(b, 1, cx, tx - sx);
      fix(b, 2, cz, tz - sz);
      s.active->pop_back();
      s.active->back().swing = true;
      continue;
    }
    q0[cx] = tx - sx;
    q0[cz] = tz - sz;
    (*s.tangent_of)[cx] = int(s.tangents->size());
    (*s.tangent_of)[cz] = int(s.tangents->size());
    s.tangents->push_back({cx, cz, -gz / gn, gx / gn});
    s.active->push_back({s.actor, b, 1, true});
    added = true;
  }
  return added;
}

bool clamp_bodypart_dofs(const CharacterModel& model, int bodypart, std::span<double> dofs) {
  const Joint& j = model.bodypart(bodypart).joint;
  double* d = dofs.data() + model.first_dof(bodypart);
  if (j.type != JointType::kRigidBody)
    return joint_clamp(j, std::span<double>(d, dof_count(j.type)));
  const Vec3 v(d[3], d[4], d[5]);
  const double len = glm::length(v);
  if (!(len > kPi)) return false;
  // The same rotation by the shorter way round.
  const Vec3 u = v * (1.0 - 2.0 * kPi / len);
  d[3] = u.x, d[4] = u.y, d[5] = u.z;
  return true;
}

void clamp_dofs(const CharacterModel& model, std::span<double> dofs) {
  for (int b = 0; b < model.bodypart_count(); ++b) clamp_bodypart_dofs(model, b, dofs);
}

bool leave_straight_limbs(const CharacterModel& m, const std::vector<char>& live, double margin,
                          std::span<double> dofs) {
  bool moved = false;
  if (!(margin > 0.0)) return moved;
  for (int b = 1; b < m.bodypart_count(); ++b) {
    const Joint& j = m.bodypart(b).joint;
    if (j.type != JointType::kHinge && j.type != JointType::kElbow) continue;
    const int d = m.first_dof(b);
    if (!live.empty() && !live[d]) continue;
    const Range& r = j.limits[0];
    const double inset = std::min(margin, 0.5 * (r.max - r.min));
    if (dofs[d] <= r.min) {
      dofs[d] = r.min + inset;
      moved = true;
    } else if (dofs[d] >= r.max) {
      dofs[d] = r.max - inset;
      moved = true;
    }
  }
  return moved;
}

}  // namespace shaker::ik
