#include "motion/ballistic.h"

#include <cmath>

#include "core/error.h"

namespace shaker::motion {

namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The two elevations that reach (d, h) at speed s, low first; nullopt when s is too slow.
std::optional<std::pair<double, double>> launch_elevations(double d, double h, double s, double g) {
  const double s2 = s * s;
  const double disc = s2 * s2 - g * (g * d * d + 2.0 * h * s2);
  if (disc < 0.0) return std::nullopt;
  const double root = std::sqrt(disc);
  return std::pair{std::atan((s2 - root) / (g * d)), std::atan((s2 + root) / (g * d))};
}

// The speed that reaches (d, h) at elevation theta (which must rise above the target's line).
double speed_at_elevation(double d, double h, double theta, double g) {
  const double c = std::cos(theta);
  return std::sqrt(g * d * d / (2.0 * c * c * (d * std::tan(theta) - h)));
}

}  // namespace

Vec3 ballistic_position(const Vec3& p0, const Vec3& v, double t, double g) {
  return p0 + v * t + Vec3(0.0, -0.5 * g * t * t, 0.0);
}

Vec3 stepped_launch(const Vec3& v, double dt, double g) { return v + Vec3(0.0, 0.5 * g * dt, 0.0); }

double minimum_launch_speed(double d, double h, double g) {
  return std::sqrt(g * (h + std::sqrt(h * h + d * d)));
}

double maximum_throw_distance(double s, double h, double g) {
  const double r = s * s / g - h;
  return r > std::abs(h) ? std::sqrt(r * r - h * h) : 0.0;
}

BallisticLaunch plan_launch(const Vec3& from, const Vec3& to, double arc, const LaunchSpeeds& sp,
                            double g) {
  if (!finite(from) || !finite(to) || !std::isfinite(arc)) {
    throw Error("throw: expected finite release point, target and arc");
  }
  if (!(arc >= 0.0 && arc <= 1.0)) {
    throw Error("throw: expected an arc in 0..1, got " + format_number(arc));
  }
  if (!(sp.min > 0.0 && sp.min <= sp.max)) {
    throw Error("throw: expected launch speeds 0 < min <= max, got " + format_number(sp.min) +
                ".." + format_number(sp.max) + " m/s");
  }
  const Vec3 flat(to.x - from.x, 0.0, to.z - from.z);
  const double d = glm::length(flat);
  const double h = to.y - from.y;
  if (d < kMinThrowDistance) {
    throw Error("throw: the target is " + format_number(d) + " m from the release point along " +
                "the floor; expected at least " + format_number(kMinThrowDistance) + " m");
  }
  const double needed = minimum_launch_speed(d, h, g);
  if (needed > sp.max) {
    throw Error("throw: the target is " + format_number(d) + " m away and " + format_number(h) +
                " m above the release point and needs at least " + format_number(needed) +
                " m/s; the style throws " + format_number(sp.min) + ".." + format_number(sp.max) +
                " m/s, which reaches at most " +
                format_number(maximum_throw_distance(sp.max, h, g)) + " m at that height");
  }
  BallisticLaunch out;
  const auto [low, high] = *launch_elevations(d, h, sp.max, g);
  double theta = low + arc * (high - low);
  double s = speed_at_elevation(d, h, theta, g);
  if (s < sp.min) {
    const auto [slow_low, slow_high] = *launch_elevations(d, h, sp.min, g);
    theta = arc < 0.5 ? slow_low : slow_high;
    s = sp.min;
    out.report = "arc " + format_number(arc) + " needs " +
                 format_number(speed_at_elevation(d, h, low + arc * (high - low), g)) +
                 " m/s, below the style's slowest throw (" + format_number(sp.min) +
                 " m/s); thrown at " + format_number(sp.min) + " m/s on the " +
                 (arc < 0.5 ? "low" : "high") + " arc";
  }
  const Vec3 across = flat / d;
  out.speed = s;
  out.elevation = theta;
  out.velocity = s * (std::cos(theta) * across + Vec3(0.0, std::sin(theta), 0.0));
  out.flight_time = d / (s * std::cos(theta));
  return out;
}

}  // namespace shaker::motion
