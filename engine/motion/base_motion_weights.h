// Base-motion weights from parameters (thesis 5.2.2.1, 5.3.2.2): scattered-data interpolation
// over the parameter points the base motions carry as annotations.
//
// The scheme is Shepard's inverse-distance weighting made local (Franke and Little): with d_i
// the distance from the query to sample i and R the distance to the (k+1)-th nearest sample,
// w_i = ((R - d_i)+ / (R d_i))^2, normalised. Why this one: the weights are convex (never
// negative, summing to 1), so the blend never extrapolates a motion; a sample's own point gives
// that sample weight 1 exactly, so a base motion's own parameters reproduce it; only the k
// nearest samples contribute, so a reach low and forward does not average in the overhead one;
// and the weights are continuous in the query (a sample leaves the neighbourhood with weight 0).
// Radial basis functions (Rose's verbs and adverbs) interpolate as exactly but give negative
// weights between samples; a trilinear lattice (the thesis' reach) needs a complete grid in every
// style. The remaining inaccuracy is removed by the goal deformation (motion/goal_warp.h).
#pragma once

#include <span>
#include <vector>

#include "core/math.h"

namespace shaker::motion {

struct MotionWeight {
  int index = 0;  // into the samples
  double weight = 0.0;
};

// Weights of the samples for `query`, largest first (ties by index), zero weights dropped.
// Throws shaker::Error for no samples, non-finite values or neighbours < 1.
std::vector<MotionWeight> scattered_weights(std::span<const Vec3> samples, const Vec3& query,
                                            int neighbours = 4);

// Multilinear weights over a complete lattice (the thesis' bilinear and trilinear schemes,
// 5.3.2.1-5.3.2.2): the samples take a few distinct values on each axis and every combination
// is present (an axis with one value is ignored); the query is clamped to the lattice's box.
// Used where the blend must reproduce a quantity linear in the parameters exactly (the
// foot-shuffle's root lands where asked) or where the parameters are angles on a grid (peer's
// azimuth and elevation). Weights largest first (ties by index), zero weights dropped. Throws
// shaker::Error for no samples, non-finite values or a combination missing from the lattice.
std::vector<MotionWeight> lattice_weights(std::span<const Vec3> samples, const Vec3& query);

}  // namespace shaker::motion
