// Cubic Hermite segments and Catmull-Rom tangents, for scalars and 3-vectors. Tangents are
// derivatives with respect to time (not to the unit parameter), so segments of any length join
// with C1 continuity.
#pragma once

#include <span>
#include <type_traits>

#include "core/math.h"

namespace shaker {

// Value of the cubic through (t0, p0, m0) and (t1, p1, m1) at t; requires t1 > t0.
template <typename T>
T hermite(double t0, const T& p0, const T& m0, double t1, const T& p1, const T& m1, double t) {
  const double h = t1 - t0;
  const double s = (t - t0) / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  return p0 * h00 + m0 * (h10 * h) + p1 * h01 + m1 * (h11 * h);
}

// Time derivative of the same cubic.
template <typename T>
T hermite_derivative(double t0, const T& p0, const T& m0, double t1, const T& p1, const T& m1,
                     double t) {
  const double h = t1 - t0;
  const double s = (t - t0) / h;
  const double s2 = s * s;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1;
  const double d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  return (p0 * d00 + p1 * d01) / h + m0 * d10 + m1 * d11;
}

// Catmull-Rom tangent at key i of a non-uniform sequence: the slope of the chord through its
// neighbours; one-sided at the ends (zero for a single key).
template <typename T>
T catmull_rom_tangent(std::span<const double> times, std::span<const T> values, size_t i) {
  const size_t n = times.size();
  if (n < 2) return values[0] * 0.0;
  const size_t a = i == 0 ? 0 : i - 1;
  const size_t b = i + 1 >= n ? n - 1 : i + 1;
  return (values[b] - values[a]) / (times[b] - times[a]);
}

// A key tangent that does not overshoot (Fritsch and Carlson's monotone condition, per
// component): zero where the values turn or hold on either side of the key, else the
// Catmull-Rom chord limited to three times the smaller adjacent slope, so a held value stays
// still. One-sided at the ends, as catmull_rom_tangent (two keys: a straight line).
double clamped_tangent(double slope_before, double slope_after, double chord);
template <typename T>
T clamped_tangent(std::span<const double> times, std::span<const T> values, size_t i) {
  const size_t n = times.size();
  if (i == 0 || i + 1 >= n) return catmull_rom_tangent(times, values, i);
  const T before = (values[i] - values[i - 1]) / (times[i] - times[i - 1]);
  const T after = (values[i + 1] - values[i]) / (times[i + 1] - times[i]);
  const T chord = catmull_rom_tangent(times, values, i);
  if constexpr (std::is_same_v<T, double>) {
    return clamped_tangent(before, after, chord);
  } else {
    T m = chord;
    for (int c = 0; c < 3; ++c) m[c] = clamped_tangent(before[c], after[c], chord[c]);
    return m;
  }
}

// Index k of the segment [times[k], times[k+1]] holding t (clamped to the first/last segment);
// requires at least two strictly increasing times.
size_t find_segment(std::span<const double> times, double t);

}  // namespace shaker
