#include "motion/parameter.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/error.h"
#include "motion/path_parameter.h"

namespace shaker::motion {

namespace {

struct TypeRow {
  ParameterType type;
  const char* name;
  const char* expected;  // what parse_value expects, for messages
};

constexpr TypeRow kTypes[] = {
    {ParameterType::kPosition, "position", "three numbers X,Y,Z in metres"},
    {ParameterType::kDirection, "direction", "three numbers X,Y,Z (a direction)"},
    {ParameterType::kScalar, "scalar", "a number"},
    {ParameterType::kBoolean, "boolean", "'true' or 'false'"},
    {ParameterType::kEnumeration, "enumeration", "one of the choices"},
    {ParameterType::kHandle, "handle", "a handle name or BODYPART:x,y,z"},
    {ParameterType::kTarget, "target", "X,Y,Z in metres, ACTOR:HANDLE or body:NAME"},
    {ParameterType::kDuration, "duration", "a duration in seconds"},
    {ParameterType::kPath, "path", "floor points X,Z;X,Z;... in metres"},
};

const TypeRow& row(ParameterType t) {
  for (const TypeRow& r : kTypes) {
    if (r.type == t) return r;
  }
  return kTypes[0];
}

// `suggestion` is a did-you-mean suffix; long tokens are cut so a message stays a line.
[[noreturn]] void bad_value(const ParameterDecl& d, std::string_view text, std::string expected,
                            const std::string& suggestion = "") {
  const std::string shown =
      text.size() > 64 ? std::string(text.substr(0, 64)) + "..." : std::string(text);
  throw Error("parameter '" + d.name + "': expected " + expected + ", found '" + shown + "'" +
              suggestion);
}

std::optional<double> read_number(std::string_view s) {
  double v = 0.0;
  const char* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v) || std::abs(v) > 1e9) return std::nullopt;
  return v;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t at = s.find(sep, start);
    out.push_back(
        s.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) return out;
    start = at + 1;
  }
}

std::optional<Vec3> read_vec3(std::string_view s) {
  const std::vector<std::string_view> parts = split(s, ',');
  if (parts.size() != 3) return std::nullopt;
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const std::optional<double> x = read_number(parts[i]);
    if (!x) return std::nullopt;
    v[i] = *x;
  }
  return v;
}

BodyPoint read_handle(const ParameterDecl& d, std::string_view text, const CharacterModel& m) {
  BodyPoint p;
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    const int h = m.find_handle(text);
    if (h < 0) {
      std::vector<std::string> names;
      for (const Handle& hd : m.handles()) names.push_back(hd.name);
      bad_value(d, text, "a handle name", did_you_mean(text, names));
    }
    p.handle = std::string(text);
    p.bodypart = m.handles()[h].bodypart;
    p.point = m.handles()[h].point;
    return p;
  }
  const std::string_view part = text.substr(0, colon);
  p.bodypart = m.find_bodypart(part);
  if (p.bodypart < 0) bad_value(d, text, "a bodypart name", did_you_mean(part, m.bodypart_names()));
  const std::optional<Vec3> v = read_vec3(text.substr(colon + 1));
  if (!v) bad_value(d, text, "BODYPART:x,y,z (metres in the bodypart's frame)");
  p.point = *v;
  return p;
}

TargetRef read_target(const ParameterDecl& d, std::string_view text) {
  TargetRef t;
  if (const std::optional<Vec3> v = read_vec3(text)) {
    t.point = *v;
    return t;
  }
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size()) {
    bad_value(d, text, row(d.type).expected);
  }
  const std::string_view left = text.substr(0, colon), right = text.substr(colon + 1);
  if (left == "body") {
    t.kind = TargetRef::Kind::kRigidBody;
    t.entity = std::string(right);
  } else {
    t.kind = TargetRef::Kind::kActorHandle;
    t.entity = std::string(left);
    t.handle = std::string(right);
  }
  return t;
}

std::string choices_text(const ParameterDecl& d) {
  std::string s;
  for (const std::string& c : d.choices) s += (s.empty() ? "" : "|") + c;
  return s;
}

std::string point_text(const Vec3& v) {
  return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

}  // namespace

ParameterDecl declare(std::string name, ParameterType type, std::string unit, std::string summary) {
  ParameterDecl d;
  d.name = std::move(name);
  d.type = type;
  d.unit = std::move(unit);
  d.summary = std::move(summary);
  return d;
}

const char* parameter_type_name(ParameterType type) { return row(type).name; }

const char* range_policy_name(RangePolicy policy) {
  switch (policy) {
    case RangePolicy::kClamp:
      return "clamp";
    case RangePolicy::kAllow:
      return "allow";
    case RangePolicy::kRefuse:
      return "refuse";
  }
  return "clamp";
}

std::string describe_range(const ParameterDecl& d) {
  const std::string unit = d.unit.empty() ? "" : " " + d.unit;
  switch (d.type) {
    case ParameterType::kScalar:
    case ParameterType::kDuration:
      return format_number(d.min) + ".." + format_number(d.max) + unit;
    case ParameterType::kPosition:
    case ParameterType::kTarget:
      return "x " + format_number(d.min_point.x) + ".." + format_number(d.max_point.x) + ", y " +
             format_number(d.min_point.y) + ".." + format_number(d.max_point.y) + ", z " +
             format_number(d.min_point.z) + ".." + format_number(d.max_point.z) + unit;
    case ParameterType::kEnumeration:
      return choices_text(d);
    case ParameterType::kBoolean:
      return "true|false";
    case ParameterType::kPath:
      return "x " + format_number(d.min_point.x) + ".." + format_number(d.max_point.x) + ", z " +
             format_number(d.min_point.z) + ".." + format_number(d.max_point.z) + unit +
             ", at most " + std::to_string(kMaxPathPoints) + " points, " + format_number(d.max) +
             unit + " long";
    default:
      return "";
  }
}

std::string format_value(const ParameterDecl& d, const ParameterValue& v) {
  switch (d.type) {
    case ParameterType::kPosition:
    case ParameterType::kDirection:
      return point_text(v.vector);
    case ParameterType::kScalar:
    case ParameterType::kDuration:
      return format_number(v.number);
    case ParameterType::kBoolean:
      return v.flag ? "true" : "false";
    case ParameterType::kEnumeration:
      return v.word;
    case ParameterType::kHandle:
      return v.handle.handle.empty()
                 ? std::to_string(v.handle.bodypart) + ":" + point_text(v.handle.point)
                 : v.handle.handle;
    case ParameterType::kTarget:
      switch (v.target.kind) {
        case TargetRef::Kind::kPoint:
          return point_text(v.target.point);
        case TargetRef::Kind::kActorHandle:
          return v.target.entity + ":" + v.target.handle;
        case TargetRef::Kind::kRigidBody:
          return "body:" + v.target.entity;
      }
      break;
    case ParameterType::kPath:
      return format_path(v.path);
  }
  return "";
}

ParameterValue parse_value(const ParameterDecl& d, std::string_view text, const CharacterModel& m) {
  ParameterValue v;
  switch (d.type) {
    case ParameterType::kPosition:
    case ParameterType::kDirection: {
      const std::optional<Vec3> x = read_vec3(text);
      if (!x) bad_value(d, text, row(d.type).expected);
      if (d.type == ParameterType::kDirection) {
        if (glm::length(*x) < 1e-9) bad_value(d, text, "a non-zero direction");
        v.vector = glm::normalize(*x);
      } else {
        v.vector = *x;
      }
      return v;
    }
    case ParameterType::kScalar:
    case ParameterType::kDuration: {
      const std::optional<double> x = read_number(text);
      if (!x) bad_value(d, text, row(d.type).expected);
      v.number = *x;
      return v;
    }
    case ParameterType::kBoolean:
      if (text != "true" && text != "false") bad_value(d, text, row(d.type).expected);
      v.flag = text == "true";
      return v;
    case ParameterType::kEnumeration:
      if (std::find(d.choices.begin(), d.choices.end(), text) == d.choices.end()) {
        bad_value(d, text, "one of " + choices_text(d), did_you_mean(text, d.choices));
      }
      v.word = std::string(text);
      return v;
    case ParameterType::kHandle:
      v.handle = read_handle(d, text, m);
      return v;
    case ParameterType::kTarget:
      v.target = read_target(d, text);
      return v;
    case ParameterType::kPath:
      v.path = read_path(d, text);
      return v;
  }
  return v;
}

ParameterValue value_from_default(const ParameterDecl& d, const ParameterDefault& def) {
  ParameterValue v;
  const auto wrong = [&](const char* expected) {
    throw Error("style default '" + d.name + "': expected " + expected + " (a " +
                parameter_type_name(d.type) + " parameter)");
  };
  switch (d.type) {
    case ParameterType::kPosition:
    case ParameterType::kDirection:
      if (def.values.size() != 3) wrong("3 numbers");
      v.vector = {def.values[0], def.values[1], def.values[2]};
      if (d.type == ParameterType::kDirection) {
        if (glm::length(v.vector) < 1e-9) wrong("a non-zero direction");
        v.vector = glm::normalize(v.vector);
      }
      return v;
    case ParameterType::kTarget:
      if (def.values.size() != 3) wrong("3 numbers (a point)");
      v.target.point = {def.values[0], def.values[1], def.values[2]};
      return v;
    case ParameterType::kScalar:
    case ParameterType::kDuration:
      if (def.values.size() != 1) wrong("one number");
      v.number = def.values[0];
      return v;
    case ParameterType::kBoolean:
      if (def.word != "true" && def.word != "false") wrong("'true' or 'false'");
      v.flag = def.word == "true";
      return v;
    case ParameterType::kEnumeration:
      if (std::find(d.choices.begin(), d.choices.end(), def.word) == d.choices.end()) {
        wrong(("one of " + choices_text(d)).c_str());
      }
      v.word = def.word;
      return v;
    case ParameterType::kHandle:
      wrong("nothing: a handle has no style default");
    case ParameterType::kPath:
      if (def.values.empty() || def.values.size() % 2 != 0 ||
          def.values.size() > 2 * kMaxPathPoints) {
        wrong("pairs of numbers X Z (at most 64 points)");
      }
      for (size_t i = 0; i + 1 < def.values.size(); i += 2)
        v.path.push_back({def.values[i], 0.0, def.values[i + 1]});
      return v;
  }
  return v;
}

RangeCheck apply_range(const ParameterDecl& d, const ParameterValue& value) {
  RangeCheck r{value, std::nullopt};
  bool outside = false;
  switch (d.type) {
    case ParameterType::kScalar:
    case ParameterType::kDuration:
      outside = value.number < d.min || value.number > d.max;
      if (outside && d.policy == RangePolicy::kClamp)
        r.value.number = std::clamp(value.number, d.min, d.max);
      break;
    case ParameterType::kPosition:
    case ParameterType::kTarget: {
      if (d.type == ParameterType::kTarget && value.target.kind != TargetRef::Kind::kPoint) break;
      const Vec3 p = d.type == ParameterType::kPosition ? value.vector : value.target.point;
      const Vec3 c = glm::clamp(p, d.min_point, d.max_point);
      outside = c != p;
      if (outside && d.policy == RangePolicy::kClamp) {
        (d.type == ParameterType::kPosition ? r.value.vector : r.value.target.point) = c;
      }
      break;
    }
    case ParameterType::kPath: {
      const double length = path_length(value.path);
      if (length > d.max) {
        throw Error("parameter '" + d.name + "' = " + format_value(d, value) + " is " +
                    format_number(length) + " m long; expected at most " + format_number(d.max) +
                    " m");
      }
      const std::string first_outside = path_point_outside(d, value.path);
      outside = !first_outside.empty();
      if (outside && d.policy != RangePolicy::kAllow) {
        // A clamped path keeps its shape where it can: each point into the box.
        for (Vec3& p : r.value.path) p = glm::clamp(p, d.min_point, d.max_point);
      }
      if (outside && d.policy == RangePolicy::kRefuse) {
        throw Error("parameter '" + d.name + "': " + first_outside +
                    " is outside its legal range " + describe_range(d));
      }
      break;
    }
    default:
      break;
  }
  if (!outside) return r;
  const std::string what = "parameter '" + d.name + "' = " + format_value(d, value) +
                           " is outside its legal range " + describe_range(d);
  switch (d.policy) {
    case RangePolicy::kRefuse:
      throw Error(what);
    case RangePolicy::kClamp:
      r.report = what + "; clamped to " + format_value(d, r.value);
      break;
    case RangePolicy::kAllow:
      r.report = what + "; used as given";
      break;
  }
  return r;
}

const ParameterDecl* find_decl(const std::vector<ParameterDecl>& decls, std::string_view name) {
  for (const ParameterDecl& d : decls) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

}  // namespace shaker::motion
