// The one-line report and metrics.json of a Metrics: the keys of docs/metrics.md, in its order.
#include <cstdio>

#include "core/json_text.h"
#include "quality/metrics.h"

namespace shaker::quality {

namespace {

constexpr int kLineDecimals = 2;
constexpr int kJsonDecimals = 4;

// v with `decimals` digits after the point, "-0.00" written as "0.00".
std::string fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  const std::string s = b;
  return s.find_first_not_of("-0.") == std::string::npos ? s.substr(s[0] == '-') : s;
}

std::string optional_fixed(const std::optional<double>& v, int decimals, const char* none) {
  return v ? fixed(*v, decimals) : none;
}

// One key and its written value, in the table's order.
struct Field {
  const char* key;
  std::string value;
};

std::vector<Field> fields(const Metrics& m, int decimals, const char* none) {
  return {{"goal_error_mm", optional_fixed(m.goal_error_mm, decimals, none)},
          {"goal_error_deg", optional_fixed(m.goal_error_deg, decimals, none)},
          {"skate_mm", fixed(m.skate_mm, decimals)},
          {"skate_p95_mm", fixed(m.skate_p95_mm, decimals)},
          {"penetration_mm", fixed(m.penetration_mm, decimals)},
          {"float_mm", fixed(m.float_mm, decimals)},
          {"limit_violations", std::to_string(m.limit_violations)},
          {"pop_ratio", fixed(m.pop_ratio, decimals)},
          {"com_outside_frames", std::to_string(m.com_outside_frames)},
          {"jerk_p95", fixed(m.jerk_p95, decimals)}};
}

std::string goal_json(const GoalResult& r) {
  const bool position = r.kind == GoalKind::kPosition;
  const std::string unit = position ? "_mm" : "_deg";
  return std::string("    {\"name\": ") + json_string(r.name) + ", \"kind\": \"" +
         (position ? "position" : "direction") + "\", \"handle\": " + json_string(r.handle) +
         ", \"frame\": " + std::to_string(r.frame) + ", \"error" + unit +
         "\": " + fixed(r.error, kJsonDecimals) + ", \"tolerance" + unit +
         "\": " + fixed(r.tolerance, kJsonDecimals) + ", \"met\": " + (r.met ? "true" : "false") +
         "}";
}

}  // namespace

std::string format_metrics(const Metrics& m) {
  std::string out;
  for (const Field& f : fields(m, kLineDecimals, "none"))
    out += (out.empty() ? "" : " ") + std::string(f.key) + "=" + f.value;
  return out;
}

std::string metrics_json(const Metrics& m) {
  std::string out = "{\n  \"frames\": " + std::to_string(m.frames) + ",\n";
  for (const Field& f : fields(m, kJsonDecimals, "null"))
    out += "  \"" + std::string(f.key) + "\": " + f.value + ",\n";
  out += "  \"goals\": [";
  for (size_t i = 0; i < m.goals.size(); ++i)
    out += std::string(i ? "," : "") + "\n" + goal_json(m.goals[i]);
  out += m.goals.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace shaker::quality
