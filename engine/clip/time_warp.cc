#include "clip/time_warp.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/hermite.h"

namespace shaker {

namespace {

// True when the cubic Hermite segment never moves against `sign` (its derivative, a quadratic,
// keeps the sign on [0, 1]).
bool segment_monotone(double p0, double m0, double p1, double m1, double h, double sign) {
  // p(s) = p0 + c s + b s^2 + a s^3 with tangents in s units.
  const double c = m0 * h, d = m1 * h, dp = p1 - p0;
  const double b = 3 * dp - 2 * c - d, a = -2 * dp + c + d;
  auto deriv = [&](double s) { return sign * ((3 * a * s + 2 * b) * s + c); };
  const double tol = -1e-12 * std::fabs(dp);
  if (deriv(0.0) < tol || deriv(1.0) < tol) return false;
  if (a != 0.0) {
    const double s = -b / (3 * a);
    if (s > 0.0 && s < 1.0 && deriv(s) < tol) return false;
  }
  return true;
}

}  // namespace

ClipTimeWarp::ClipTimeWarp(ClipPtr warped, std::vector<TimeWarpKey> keys)
    : Clip(warped ? warped->model() : throw Error("time-warp: the operand clip is null")),
      warped_(std::move(warped)),
      keys_(std::move(keys)) {
  if (keys_.empty()) throw Error("time-warp: needs at least one key");
  for (const TimeWarpKey& k : keys_) {
    if (!std::isfinite(k.original) || !std::isfinite(k.warped))
      throw Error("time-warp: key times must be finite");
  }
  std::stable_sort(keys_.begin(), keys_.end(),
                   [](const TimeWarpKey& a, const TimeWarpKey& b) { return a.warped < b.warped; });
  const size_t n = keys_.size();
  for (size_t i = 0; i < n; ++i) {
    w_.push_back(keys_[i].warped);
    o_.push_back(keys_[i].original);
  }
  for (size_t i = 1; i < n; ++i) {
    if (w_[i] == w_[i - 1])
      throw Error("time-warp: two keys at warped time " + format_number(w_[i]) + " s");
  }
  if (n >= 2) sign_ = o_[1] > o_[0] ? 1.0 : -1.0;
  for (size_t i = 1; i < n; ++i) {
    const double step = (o_[i] - o_[i - 1]) * sign_;
    if (!(step > 0.0)) {
      throw Error(
          "time-warp: keys are not monotone: original times must all increase or all "
          "decrease with warped time, found " +
          format_number(o_[i - 1]) + " s then " + format_number(o_[i]) + " s at warped " +
          format_number(w_[i - 1]) + " s and " + format_number(w_[i]) + " s");
    }
  }
  tangents_.assign(n, sign_);
  if (n >= 2) {
    for (size_t i = 0; i < n; ++i) tangents_[i] = catmull_rom_tangent<double>(w_, o_, i);
    // Shrink each segment's tangents until it is monotone (thesis 4.3.2.2); shared tangents keep
    // the map C1. Passes repeat because shrinking a key's tangent also changes its other
    // segment; zero tangents are always monotone, so this terminates.
    for (int pass = 0; pass < 100; ++pass) {
      bool changed = false;
      for (size_t k = 0; k + 1 < n; ++k) {
        const double h = w_[k + 1] - w_[k];
        for (int it = 0; it < 200; ++it) {
          if (segment_monotone(o_[k], tangents_[k], o_[k + 1], tangents_[k + 1], h, sign_)) break;
          changed = true;
          tangents_[k] *= 0.8;
          tangents_[k + 1] *= 0.8;
          if (it == 199) tangents_[k] = tangents_[k + 1] = 0.0;
        }
      }
      if (!changed) break;
    }
  }
  const TimeInterval iv = warped_->interval();
  const double a = warped_time_from_original(iv.start), b = warped_time_from_original(iv.end);
  interval_ = {std::min(a, b), std::max(a, b)};
}

double ClipTimeWarp::original_time(double w) const {
  const size_t n = w_.size();
  if (n == 1 || !(w > w_.front())) return o_.front() + sign_ * (w - w_.front());
  if (w >= w_.back()) return o_.back() + sign_ * (w - w_.back());
  const size_t k = find_segment(w_, w);
  if (w == w_[k]) return o_[k];
  return hermite(w_[k], o_[k], tangents_[k], w_[k + 1], o_[k + 1], tangents_[k + 1], w);
}

double ClipTimeWarp::rate(double w) const {
  const size_t n = w_.size();
  if (n == 1 || !(w > w_.front()) || w >= w_.back()) return sign_;
  const size_t k = find_segment(w_, w);
  return hermite_derivative(w_[k], o_[k], tangents_[k], w_[k + 1], o_[k + 1], tangents_[k + 1], w);
}

double ClipTimeWarp::warped_time_from_original(double o) const {
  const size_t n = w_.size();
  // Position of o along the keys in the direction of the map.
  const double first = o_.front(), last = o_.back();
  if (n == 1 || !(sign_ * (o - first) > 0.0)) return w_.front() + sign_ * (o - first);
  if (sign_ * (o - last) >= 0.0) return w_.back() + sign_ * (o - last);
  // The segment whose original-time span holds o.
  size_t k = 0;
  {
    size_t lo = 0, hi = n - 1;  // o lies strictly after key lo, not after key hi
    while (hi - lo > 1) {
      const size_t mid = (lo + hi) / 2;
      if (sign_ * (o - o_[mid]) >= 0.0)
        lo = mid;
      else
        hi = mid;
    }
    k = lo;
  }
  if (o == o_[k]) return w_[k];
  // Root of the monotone cubic p(s) = o on [0, 1]: safeguarded Newton (bisection keeps the
  // bracket when a Newton step leaves it), converging to rounding.
  const double h = w_[k + 1] - w_[k];
  const double p0 = o_[k], p1 = o_[k + 1], c = tangents_[k] * h, d = tangents_[k + 1] * h;
  const double dp = p1 - p0, b = 3 * dp - 2 * c - d, a = -2 * dp + c + d;
  double lo = 0.0, hi = 1.0, s = (o - p0) / dp;
  for (int it = 0; it < 100; ++it) {
    const double f = sign_ * (((a * s + b) * s + c) * s + p0 - o);
    if (f > 0.0)
      hi = s;
    else
      lo = s;
    if (f == 0.0 || hi - lo < 1e-16) break;
    const double df = sign_ * ((3 * a * s + 2 * b) * s + c);
    double next = df > 0.0 ? s - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - s) < 1e-17) break;
    s = next;
  }
  return w_[k] + s * h;
}

GroupSet ClipTimeWarp::defined_groups(double t, const BelowLevels* below) const {
  return warped_->defined_groups(original_time(t), below);
}

void ClipTimeWarp::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  warped_->evaluate(original_time(t), groups, out, below);
}

Quat ClipTimeWarp::rotation(int bodypart, double t, const BelowLevels* below) const {
  return warped_->rotation(bodypart, original_time(t), below);
}

Vec3 ClipTimeWarp::translation(double t, const BelowLevels* below) const {
  return warped_->translation(original_time(t), below);
}

ClipPtr make_time_warp(ClipPtr warped, std::vector<TimeWarpKey> keys) {
  return std::make_shared<const ClipTimeWarp>(std::move(warped), std::move(keys));
}

ClipPtr make_time_shift(ClipPtr clip, double original_start, double warped_start) {
  return make_time_warp(std::move(clip), {{original_start, warped_start}});
}

ClipPtr make_time_scale(ClipPtr clip, double warped_start, double warped_end) {
  if (!clip) throw Error("time-warp: the operand clip is null");
  const TimeInterval iv = clip->interval();
  return make_time_warp(std::move(clip), {{iv.start, warped_start}, {iv.end, warped_end}});
}

}  // namespace shaker
