#include "motion/path_parameter.h"

#include <charconv>
#include <cmath>

#include "core/error.h"

namespace shaker::motion {

namespace {

std::optional<double> finite_number(std::string_view s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || p != end || !std::isfinite(v) || std::abs(v) > 1e9)
    return std::nullopt;
  return v;
}

std::string shown(std::string_view text) {
  return text.size() > 40 ? std::string(text.substr(0, 40)) + "..." : std::string(text);
}

[[noreturn]] void bad_path(const ParameterDecl& d, const std::string& what) {
  throw Error("parameter '" + d.name + "': " + what);
}

}  // namespace

std::vector<Vec3> read_path(const ParameterDecl& d, std::string_view text) {
  std::vector<Vec3> points;
  if (text.empty()) bad_path(d, "expected at least one point X,Z, found ''");
  size_t start = 0;
  while (start <= text.size()) {
    const size_t at = std::min(text.find(';', start), text.size());
    const std::string_view point = text.substr(start, at - start);
    const size_t index = points.size() + 1;
    if (index > kMaxPathPoints) {
      bad_path(d, "expected at most " + std::to_string(kMaxPathPoints) +
                      " points X,Z;X,Z;..., found more");
    }
    const size_t comma = point.find(',');
    const std::optional<double> x =
        comma == std::string_view::npos ? std::nullopt : finite_number(point.substr(0, comma));
    const std::optional<double> z =
        comma == std::string_view::npos ? std::nullopt : finite_number(point.substr(comma + 1));
    if (!x || !z) {
      bad_path(d, "expected point " + std::to_string(index) +
                      " as two finite numbers X,Z (metres), found '" + shown(point) + "'");
    }
    points.push_back({*x, 0.0, *z});
    start = at + 1;
  }
  return points;
}

std::string format_path(std::span<const Vec3> points) {
  std::string s;
  for (const Vec3& p : points) {
    s += (s.empty() ? "" : ";") + format_number(p.x) + "," + format_number(p.z);
  }
  return s;
}

double path_length(std::span<const Vec3> points) {
  double length = 0.0;
  Vec3 from(0.0);
  for (const Vec3& p : points) {
    length += std::hypot(p.x - from.x, p.z - from.z);
    from = p;
  }
  return length;
}

std::string path_point_outside(const ParameterDecl& d, std::span<const Vec3> points) {
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    if (p.x < d.min_point.x || p.x > d.max_point.x || p.z < d.min_point.z || p.z > d.max_point.z) {
      return "point " + std::to_string(i + 1) + " (" + format_number(p.x) + "," +
             format_number(p.z) + ")";
    }
  }
  return "";
}

}  // namespace shaker::motion
