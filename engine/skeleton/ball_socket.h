// The ball-and-socket joint's swing-twist parameterisation (humanoid.md): q = swing * twist, the
// twist about Y and the swing's rotation vector (sx, 0, sz), limited by a twist range and by
// elliptical swing quadrants.
#pragma once

#include "core/math.h"

namespace shaker {

struct SwingTwist {
  double twist = 0.0;
  double sx = 0.0;
  double sz = 0.0;
};

Quat swing_twist_to_quat(const SwingTwist& st);
SwingTwist swing_twist_from_quat(const Quat& q);

// Half-axes of the swing ellipse quadrant that (sx, sz) lies in.
struct SwingBounds {
  double sx_min, sx_max, sz_min, sz_max;
};
// (sx/ax)^2 + (sz/az)^2 with the quadrant's half-axes: <= 1 inside the swing limit.
double swing_ellipse_measure(const SwingBounds& b, double sx, double sz);
// The nearest point of the limited swing region to (sx, sz) (itself when inside).
void clamp_swing(const SwingBounds& b, double& sx, double& sz);

}  // namespace shaker
