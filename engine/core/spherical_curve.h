// Spherical cubic interpolation of a keyed quaternion sequence (Shoemake 1985's spherical
// Bezier, with Catmull-Rom-like inner control points), the rotation counterpart of a Hermite
// curve in thesis 4.2.2 and 4.3.2.1. Keys are rotations at strictly increasing times.
#pragma once

#include <span>
#include <vector>

#include "core/math.h"

namespace shaker {

// Control points of one segment: q(t) runs from key[k] through a, b to key[k+1].
struct SphericalSegment {
  Quat a, b;
};

// Builds the inner control points for every segment. The tangent at each key is the body-frame
// angular velocity of the chord through its neighbours, zero at the ends so a curve starts and
// ends at rest only when the keys do. Keys are made hemisphere-consistent first (returned in
// `keys_out`), so each segment takes the short way round.
std::vector<SphericalSegment> spherical_controls(std::span<const double> times,
                                                 std::span<const Quat> keys,
                                                 std::vector<Quat>& keys_out);

// de Casteljau evaluation of one segment at u in [0, 1].
Quat spherical_bezier(const Quat& q0, const Quat& a, const Quat& b, const Quat& q1, double u);

}  // namespace shaker
