// The rules on one bodypart's native DOF values, shared by keys and frames.
#include <cmath>
#include <cstdio>

#include "skeleton/ball_socket.h"
#include "style/style_validator.h"
#include "style/validation_report.h"

namespace shaker::style_rules {

std::string show(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

namespace {

std::string range_text(const Range& r) {
  return "[" + show(r.min * kRadToDeg) + ", " + show(r.max * kRadToDeg) + "] degrees";
}

}  // namespace

std::string check_joint_values(const CharacterModel& m, int b, const std::vector<double>& dofs,
                               size_t* bad) {
  const Bodypart& part = m.bodypart(b);
  const Joint& j = part.joint;
  const int n = dof_count(j.type);
  *bad = 0;
  if (int(dofs.size()) != n) {
    return "expected " + std::to_string(n) + " values for " + part.name + ", found " +
           std::to_string(dofs.size());
  }
  for (int d = 0; d < n; ++d) {
    if (!std::isfinite(dofs[d])) {
      *bad = d;
      return "expected a finite " + part.name + " " + dof_name(j, d) + ", found " + show(dofs[d]);
    }
  }
  if (j.type == JointType::kRigidBody) {
    for (int d = 0; d < 3; ++d) {
      if (std::fabs(dofs[d]) > kMaxRootTranslation) {
        *bad = d;
        return "expected " + part.name + "'s " + dof_name(j, d) + " within +-" +
               show(kMaxRootTranslation) + " metres, found " + show(dofs[d]);
      }
    }
    return "";
  }
  double rad[3];
  for (int d = 0; d < n; ++d) rad[d] = dofs[d] * kDegToRad;
  // A little slack so that values printed from clamped rotations read back as inside.
  constexpr double kSlack = 1e-6;
  if (joint_within_limits(j, std::span<const double>(rad, n), kSlack)) return "";
  if (j.type == JointType::kBallSocket) {
    if (rad[0] < j.limits[0].min - kSlack || rad[0] > j.limits[0].max + kSlack) {
      return "expected " + part.name + "'s twist within " + range_text(j.limits[0]) + ", found " +
             show(dofs[0]);
    }
    *bad = 1;
    const SwingBounds sb{j.limits[1].min, j.limits[1].max, j.limits[2].min, j.limits[2].max};
    return "expected " + part.name + "'s swing (sx, sz) inside its elliptical limit (sx " +
           range_text(j.limits[1]) + ", sz " + range_text(j.limits[2]) + "), found (" +
           show(dofs[1]) + ", " + show(dofs[2]) + "), " +
           show(std::sqrt(swing_ellipse_measure(sb, rad[1], rad[2]))) + " times the limit";
  }
  for (int d = 0; d < n; ++d) {
    if (rad[d] < j.limits[d].min - kSlack || rad[d] > j.limits[d].max + kSlack) {
      *bad = d;
      return "expected " + part.name + "'s " + dof_name(j, d) + " within " +
             range_text(j.limits[d]) + ", found " + show(dofs[d]);
    }
  }
  return "expected " + part.name + " within its limits";
}

}  // namespace shaker::style_rules
