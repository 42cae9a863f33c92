// The generic rules of one base motion (thesis 5.1.1): key-times, curves, footsteps, annotations.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "style/style_keywords.h"
#include "style/style_lexer.h"
#include "style/style_validator.h"
#include "style/validation_report.h"

namespace shaker::style_rules {

namespace {

// The bytes of a style name, ASCII as the parser reads them (no locale call per byte: a style of
// 10^6 defaults checks 5*10^7 of them).
enum NameByte : unsigned char { kNotName, kLetter, kOtherName };
constexpr auto kNameBytes = [] {
  std::array<NameByte, 256> t{};
  for (int c = 'a'; c <= 'z'; ++c) t[size_t(c)] = t[size_t(c - 'a' + 'A')] = kLetter;
  for (int c = '0'; c <= '9'; ++c) t[size_t(c)] = kOtherName;
  t['-'] = t['_'] = kOtherName;
  return t;
}();

NameByte name_byte(char c) { return kNameBytes[static_cast<unsigned char>(c)]; }

}  // namespace

bool is_style_name(const std::string& s) {
  if (s.empty() || s.size() > 64 || name_byte(s[0]) != kLetter) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return name_byte(c) != kNotName; });
}

std::string quoted(const std::string& name) {
  return is_style_name(name) ? "'" + name + "'" : describe_token(name);
}

namespace {

bool is_foot(const CharacterModel& m, int b) {
  const std::string& n = m.bodypart(b).name;
  return m.find_handle(n + ".heel") >= 0 && m.find_handle(n + ".ball") >= 0;
}

std::string key_path(const std::string& path, size_t k) {
  return path + ", key " + std::to_string(k + 1);
}

// The keys' time span (or the frames'), over which the key-times must lie.
struct Span {
  double start, end;
};

Span curve_span(const BaseMotion& b) {
  if (b.is_sampled()) {
    const double n = double(std::max<size_t>(b.sampled.frames.size(), 1) - 1);
    return {0.0, b.fps > 0.0 ? n / b.fps : 0.0};
  }
  if (b.keys.empty()) return {0.0, 0.0};
  Span s{b.keys.front().time, b.keys.front().time};
  for (const PoseKey& k : b.keys) {
    s.start = std::min(s.start, k.time);
    s.end = std::max(s.end, k.time);
  }
  return s;
}

void check_key_times(const BaseMotion& b, const BaseMotion* first, const BaseMotionLocations* w,
                     const std::string& path, Report& r) {
  const auto* names = w ? &w->key_time_names : nullptr;
  const auto* times = w ? &w->key_times : nullptr;
  const SourceLocation* header = w ? &w->header : nullptr;
  if (b.key_times.size() < 2) {
    r.add(header, path,
          "expected at least 2 key-times (a start and an end), found " +
              std::to_string(b.key_times.size()));
  }
  const Span span = curve_span(b);
  const std::vector<char> repeated =
      repeated_names(b.key_times, [](const KeyTime& k) -> const std::string& { return k.name; });
  for (size_t i = 0; i < b.key_times.size(); ++i) {
    const KeyTime& k = b.key_times[i];
    if (!is_style_name(k.name))
      r.add(item(names, i), path, "expected a key-time name, found " + quoted(k.name));
    if (repeated[i]) {
      r.add(item(names, i), path,
            "expected a new key-time name, found " + quoted(k.name) + " a second time");
    }
    if (!std::isfinite(k.seconds) || std::fabs(k.seconds) > kMaxStyleSeconds) {
      r.add(item(times, i), path,
            "expected a finite time for key-time " + quoted(k.name) + ", found " + show(k.seconds));
      continue;
    }
    if (i > 0 && !(k.seconds > b.key_times[i - 1].seconds)) {
      r.add(item(times, i), path,
            "expected key-time " + quoted(k.name) + " after " + quoted(b.key_times[i - 1].name) +
                " (" + show(b.key_times[i - 1].seconds) + " s), found " + show(k.seconds) + " s");
    }
    if (k.seconds < span.start - 1e-9 || k.seconds > span.end + 1e-9) {
      r.add(item(times, i), path,
            "expected key-time " + quoted(k.name) + " within the motion curves (" +
                show(span.start) + " to " + show(span.end) + " s), found " + show(k.seconds) +
                " s");
    }
  }
  if (!first) return;
  // Every base motion of a style performs the same phases: the same key-times in the same order.
  for (size_t i = 0; i < std::max(b.key_times.size(), first->key_times.size()); ++i) {
    const std::string want = i < first->key_times.size() ? first->key_times[i].name : "";
    const std::string got = i < b.key_times.size() ? b.key_times[i].name : "";
    if (want == got) continue;
    const SourceLocation* at = item(names, i) ? item(names, i) : header;
    r.add(at, path,
          "expected " +
              (want.empty() ? std::string("no more key-times") : "key-time " + quoted(want)) +
              " as in base motion " + quoted(first->name) + ", found " +
              (got.empty() ? std::string("none") : quoted(got)));
    break;
  }
}

void check_keys(const BaseMotion& b, const CharacterModel& m, const BaseMotionLocations* w,
                const std::string& path, Report& r) {
  std::vector<size_t> given(size_t(m.bodypart_count()), 0);  // 1 + the last key giving it
  for (size_t k = 0; k < b.keys.size(); ++k) {
    const PoseKey& key = b.keys[k];
    const SourceLocation* at = w ? item(&w->keys, k) : nullptr;
    const std::vector<ValuesLocation>* joints = w ? item(&w->joints, k) : nullptr;
    if (!std::isfinite(key.time) || std::fabs(key.time) > kMaxStyleSeconds) {
      r.add(at, key_path(path, k), "expected a finite key time, found " + show(key.time));
    } else if (k > 0 && !(key.time >= b.keys[k - 1].time + kMinKeySpacing)) {
      r.add(at, key_path(path, k),
            "expected a key time after the previous key's " + show(b.keys[k - 1].time) +
                " s, found " + show(key.time) + " s");
    }
    if (key.joints.empty() && key.goals.empty()) {
      r.add(at, key_path(path, k), "expected a bodypart or goal line in the key");
    }
    check_key_goals(key, m, w ? item(&w->goals, k) : nullptr, key_path(path, k), r);
    for (size_t j = 0; j < key.joints.size(); ++j) {
      const JointValue& v = key.joints[j];
      const ValuesLocation* vl = item(joints, j);
      if (v.bodypart < 0 || v.bodypart >= m.bodypart_count()) {
        r.add(vl ? &vl->at : nullptr, key_path(path, k),
              "expected a bodypart, found index " + std::to_string(v.bodypart));
        continue;
      }
      if (given[v.bodypart] == k + 1) {
        r.add(vl ? &vl->at : nullptr, key_path(path, k),
              "expected each bodypart once per key, found " + m.bodypart(v.bodypart).name +
                  " a second time");
      }
      given[v.bodypart] = k + 1;
      size_t bad = 0;
      const std::string msg = check_joint_values(m, v.bodypart, v.dofs, &bad);
      if (!msg.empty()) {
        const SourceLocation loc = vl ? vl->value(bad) : SourceLocation();
        r.add(vl ? &loc : nullptr, key_path(path, k), msg);
      }
    }
  }
}

void check_frames(const BaseMotion& b, const CharacterModel& m, const BaseMotionLocations* w,
                  const std::string& path, Report& r) {
  const SampledCurves& s = b.sampled;
  std::vector<char> seen(m.bodypart_count(), 0);
  for (size_t c = 0; c < s.channels.size(); ++c) {
    const int part = s.channels[c];
    const SourceLocation* at = w ? item(&w->channels, c) : nullptr;
    if (part < 0 || part >= m.bodypart_count()) {
      r.add(at, path, "expected a bodypart channel, found index " + std::to_string(part));
      return;
    }
    if (seen[part]++) {
      r.add(at, path,
            "expected each channel once, found " + m.bodypart(part).name + " a second time");
    }
  }
  if (s.frames.empty()) {
    r.add(w ? &w->frames : nullptr, path, "expected at least one frame");
  }
  std::vector<double> values;
  for (size_t f = 0; f < s.frames.size(); ++f) {
    const ValuesLocation* fl = w ? item(&w->frame_lines, f) : nullptr;
    const std::string fpath = path + ", frame " + std::to_string(f + 1);
    size_t offset = 0;
    for (int part : s.channels) {
      const size_t n = size_t(dof_count(m.bodypart(part).joint.type));
      if (offset + n > s.frames[f].size()) {
        r.add(fl ? &fl->at : nullptr, fpath, "expected a value for every channel DOF");
        break;
      }
      values.assign(s.frames[f].begin() + offset, s.frames[f].begin() + offset + n);
      size_t bad = 0;
      const std::string msg = check_joint_values(m, part, values, &bad);
      if (!msg.empty()) {
        const SourceLocation loc = fl ? fl->value(offset + bad) : SourceLocation();
        r.add(fl ? &loc : nullptr, fpath, msg);
      }
      offset += n;
    }
  }
}

// The time span a footstep covers: its first and last given event.
std::pair<double, double> footstep_span(const Footstep& f) {
  double first = std::numeric_limits<double>::infinity();
  double last = -std::numeric_limits<double>::infinity();
  for (const FootstepEvent& e : kFootstepEvents) {
    if (const std::optional<double>& t = f.*e.time) {
      first = std::min(first, *t);
      last = std::max(last, *t);
    }
  }
  return {first, last};
}

void check_footstep_times(const Footstep& f, double lo, double hi, const SourceLocation* at,
                          const FootstepLocations* fl, const std::string& fpath, Report& r) {
  for (const FootstepEvent& e : kFootstepEvents) {
    const std::optional<double>& t = f.*e.time;
    if (!t) continue;
    const SourceLocation* et = fl && (fl->*e.where).line > 0 ? &(fl->*e.where) : at;
    if (!(*t >= lo - 1e-9 && *t <= hi + 1e-9)) {
      r.add(et, fpath,
            std::string("expected the ") + e.word + " within the key-times (" + show(lo) + " to " +
                show(hi) + " s), found " + show(*t) + " s");
    } else if (e.time != &Footstep::lift_off && f.lift_off && !(*t > *f.lift_off)) {
      r.add(et, fpath,
            std::string("expected the ") + e.word + " after the lift-off (" + show(*f.lift_off) +
                " s), found " + show(*t) + " s");
    }
  }
}

void check_footsteps(const BaseMotion& b, const CharacterModel& m, const BaseMotionLocations* w,
                     const std::string& path, Report& r) {
  const double lo = b.key_times.empty() ? 0.0 : b.key_times.front().seconds;
  const double hi = b.key_times.empty() ? 0.0 : b.key_times.back().seconds;
  std::vector<int> last(size_t(m.bodypart_count()), -1);  // each foot's latest footstep
  for (size_t i = 0; i < b.footsteps.size(); ++i) {
    const Footstep& f = b.footsteps[i];
    const bool known = f.foot >= 0 && f.foot < m.bodypart_count();
    const int previous = known ? last[f.foot] : -1;
    if (known) last[f.foot] = int(i);
    const FootstepLocations* fl = w ? item(&w->footsteps, i) : nullptr;
    const SourceLocation* at = fl ? &fl->foot : nullptr;
    const std::string fpath = path + ", footstep " + std::to_string(i + 1);
    if (!known || !is_foot(m, f.foot)) {
      r.add(at, fpath,
            "expected a foot (a bodypart with .heel and .ball handles), found " +
                (f.foot >= 0 && f.foot < m.bodypart_count() ? m.bodypart(f.foot).name
                                                            : "an unknown bodypart"));
      continue;
    }
    if (!f.lift_off && !f.heel_strike && !f.toe_strike) {
      r.add(at, fpath,
            "expected a time for at least one of lift-off, heel-strike, toe-strike, "
            "found none for all three");
      continue;
    }
    check_footstep_times(f, lo, hi, at, fl, fpath, r);
    // Footsteps of one foot follow each other: this one starts after the previous one ends.
    if (previous >= 0) {
      const double prev_end = footstep_span(b.footsteps[previous]).second;
      const double start = footstep_span(f).first;
      if (!(start > prev_end)) {
        r.add(at, fpath,
              "expected this " + m.bodypart(f.foot).name +
                  " footstep after the previous one (which ends at " + show(prev_end) +
                  " s), found it starting at " + show(start) + " s");
      }
    }
  }
}

void check_annotations(const BaseMotion& b, const CharacterModel& m, const BaseMotionLocations* w,
                       const std::string& path, Report& r) {
  const std::vector<char> repeated = repeated_names(
      b.annotations, [](const Annotation& a) -> const std::string& { return a.name; });
  for (size_t i = 0; i < b.annotations.size(); ++i) {
    const Annotation& a = b.annotations[i];
    const SourceLocation* at = w ? item(&w->annotations, i) : nullptr;
    if (!is_style_name(a.name))
      r.add(at, path, "expected an annotation name, found " + quoted(a.name));
    if (repeated[i]) {
      r.add(at, path, "expected a new annotation name, found " + quoted(a.name) + " a second time");
    }
    const bool sized =
        a.bodypart >= 0 ? a.values.size() == 3 : a.values.size() == 1 || a.values.size() == 3;
    if (!sized || a.bodypart >= m.bodypart_count()) {
      r.add(at, path,
            "expected annotation " + quoted(a.name) +
                " to hold 1 or 3 numbers, or a bodypart and a point");
    }
    for (double v : a.values) {
      if (!std::isfinite(v)) {
        r.add(at, path, "expected finite values in annotation " + quoted(a.name));
        break;
      }
    }
  }
}

}  // namespace

void check_base_motion(const BaseMotion& b, const BaseMotion* first, const CharacterModel& m,
                       const BaseMotionLocations* w, const std::string& path, Report& r) {
  if (!is_style_name(b.name)) {
    r.add(w ? &w->header : nullptr, path, "expected a base-motion name, found " + quoted(b.name));
  }
  if (!(b.fps > 0.0 && b.fps <= kMaxStyleFps)) {
    const SourceLocation* at = w && w->fps.line > 0 ? &w->fps : (w ? &w->header : nullptr);
    r.add(at, path,
          "expected a frame rate above 0 and at most " + show(kMaxStyleFps) +
              " frames per second, found " + show(b.fps));
  }
  if (!b.keys.empty() && b.is_sampled()) {
    r.add(w ? &w->header : nullptr, path, "expected keys or frames, found both");
  }
  if (b.keys.empty() && !b.is_sampled()) {
    r.add(w ? &w->end : nullptr, path, "expected keys or frames, found neither");
  }
  check_keys(b, m, w, path, r);
  if (b.is_sampled()) check_frames(b, m, w, path, r);
  check_key_times(b, first, w, path, r);
  check_footsteps(b, m, w, path, r);
  check_annotations(b, m, w, path, r);
}

}  // namespace shaker::style_rules
