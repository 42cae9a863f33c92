// Spherical cubic interpolation of a keyed quaternion sequence, the rotation counterpart of a
// Hermite curve in thesis 4.2.2 and 4.3.2.1. Keys are rotations at strictly increasing times.
// Two evaluations of the same C1 curve family are offered: Shoemake's (1985) spherical Bezier
// by de Casteljau (six slerps), and the cheaper form the clips use, a cubic Hermite in the
// tangent space of each segment's first key (one exponential map), whose end tangent is mapped
// through the inverse right Jacobian of exp so the angular velocity is continuous at every key.
#pragma once

#include <span>
#include <vector>

#include "core/math.h"

namespace shaker {

// Body-frame angular velocity at each key (q_i * exp(w dt) ~ q(t_i + dt)): the chord through
// its neighbours, zero at the ends and beside a hold (equal keys), so that a held pose stays
// still instead of drifting out of its hold and back (a held arm rising before it lowers).
// `keys` must already be hemisphere-consistent (see align_hemispheres).
std::vector<Vec3> key_angular_velocities(std::span<const double> times, std::span<const Quat> keys);

// Flips keys to -q where needed so each consecutive pair has a non-negative dot product (same
// rotations; each segment then takes the short way round).
std::vector<Quat> align_hemispheres(std::span<const Quat> keys);

// Control points of one Bezier segment: q(t) runs from key[k] through a, b to key[k+1].
struct SphericalSegment {
  Quat a, b;
};

// Builds the inner control points for every segment; aligned keys are returned in `keys_out`.
std::vector<SphericalSegment> spherical_controls(std::span<const double> times,
                                                 std::span<const Quat> keys,
                                                 std::vector<Quat>& keys_out);

// de Casteljau evaluation of one segment at u in [0, 1].
Quat spherical_bezier(const Quat& q0, const Quat& a, const Quat& b, const Quat& q1, double u);

// One segment in its first key's tangent space: q(u) = q0 * exp(((a u + b) u + c) u), u in
// [0, 1]. Exact at u = 0; at u = 1 it reaches the next key to rounding (evaluate the key itself
// where exactness matters).
struct SphericalCubic {
  Quat q0;
  Vec3 a, b, c;

  Quat at(double u) const { return q0 * quat_exp(((a * u + b) * u + c) * u); }
};

// The C1 segments through `keys` (size n - 1) with the tangents of key_angular_velocities;
// aligned keys are returned in `keys_out`.
std::vector<SphericalCubic> spherical_cubics(std::span<const double> times,
                                             std::span<const Quat> keys,
                                             std::vector<Quat>& keys_out);

// Inverse right Jacobian of the exponential map: the rate of change of the rotation vector phi
// that produces body-frame angular velocity w at exp(phi).
Vec3 exp_map_rate(const Vec3& phi, const Vec3& w);

}  // namespace shaker
