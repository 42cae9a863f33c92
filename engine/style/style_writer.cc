#include "style/style_writer.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/text_file.h"
#include "style/style_keywords.h"
#include "style/style_validator.h"

namespace shaker {

namespace {

class Writer {
 public:
  explicit Writer(const CharacterModel& m) : m_(m) {}

  Writer& word(std::string_view w) {
    if (!at_line_start_) out_ += ' ';
    out_ += w;
    at_line_start_ = false;
    return *this;
  }
  Writer& num(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return word(std::string_view(buf, r.ptr - buf));
  }
  Writer& vec(const Vec3& v) { return num(v.x).num(v.y).num(v.z); }
  Writer& time(const std::optional<double>& t) { return t ? num(*t) : word("none"); }
  Writer& part(int b) { return word(m_.bodypart(b).name); }
  Writer& point(const BodyPoint& p) {
    if (!p.handle.empty()) return word(p.handle);
    return part(p.bodypart).vec(p.point);
  }
  Writer& line(int indent) {
    out_ += '\n';
    out_.append(size_t(indent) * 2, ' ');
    at_line_start_ = true;
    return *this;
  }
  std::string& text() { return out_; }

 private:
  const CharacterModel& m_;
  std::string out_;
  bool at_line_start_ = true;
};

void write_goal(Writer& w, const KeyGoal& g) {
  w.line(2).word("goal").word(g.handle.handle);
  if (g.kind != KeyGoalKind::kPosition) w.word(key_goal_kind_name(g.kind));
  w.vec(g.target);
  if (g.kind == KeyGoalKind::kAim && g.axis != Vec3(0.0, 0.0, 1.0)) w.word("axis").vec(g.axis);
}

void write_base_motion(Writer& w, const BaseMotion& b) {
  w.line(0).word("base-motion").word(b.name);
  w.line(1).word("fps").num(b.fps);
  w.line(1).word("key-times");
  for (const KeyTime& k : b.key_times) w.word(k.name).num(k.seconds);
  if (b.handedness != Handedness::kNone) {
    w.line(1).word("handedness").word(handedness_name(b.handedness));
  }
  for (const Footstep& f : b.footsteps) {
    w.line(1).word("footstep").part(f.foot);
    for (const FootstepEvent& e : kFootstepEvents) w.word(e.word).time(f.*e.time);
  }
  for (const Annotation& a : b.annotations) {
    w.line(1).word("annotation").word(a.name);
    if (a.bodypart >= 0) w.part(a.bodypart);
    for (double v : a.values) w.num(v);
  }
  for (const PoseKey& k : b.keys) {
    w.line(1).word("key").num(k.time);
    for (const JointValue& j : k.joints) {
      w.line(2).part(j.bodypart);
      for (double v : j.dofs) w.num(v);
    }
    for (const KeyGoal& g : k.goals) write_goal(w, g);
    w.line(1).word("end");
  }
  if (b.is_sampled()) {
    w.line(1).word("frames");
    w.line(2).word("channels");
    for (int c : b.sampled.channels) w.part(c);
    for (const std::vector<double>& f : b.sampled.frames) {
      w.line(2);
      for (double v : f) w.num(v);
    }
    w.line(1).word("end");
  }
  w.line(0).word("end");
}

std::string comment_lines(std::string_view comment) {
  std::string out;
  while (!comment.empty()) {
    const size_t end = std::min(comment.find('\n'), comment.size());
    const std::string_view line = comment.substr(0, end);
    out += line.empty() ? "#\n" : "# " + std::string(line) + "\n";
    comment.remove_prefix(std::min(end + 1, comment.size()));
  }
  return out.empty() ? out : out + "\n";
}

}  // namespace

std::string write_style(const Style& s, const CharacterModel& m, std::string_view comment) {
  check_style(s, m);
  Writer w(m);
  w.text() = comment_lines(comment);
  w.word("style").word(s.name);
  w.line(0).word("motion-model").word(s.motion_model);
  w.line(0).word("character").word(s.character);
  const TransitionPreferences& t = s.transition;
  if (!(t == TransitionPreferences())) {
    w.line(0).line(0).word("transition");
    if (t.duration != TransitionDuration::kUnspecified) {
      w.line(1).word("duration").word(transition_duration_name(t.duration));
    }
    if (t.geometry != TransitionGeometry::kUnspecified) {
      w.line(1).word("geometry").word(transition_geometry_name(t.geometry));
      for (const std::string& g : t.warp_groups) w.word(g);
    }
    if (t.resolve != TransitionResolve::kUnspecified) {
      w.line(1).word("resolve").word(transition_resolve_name(t.resolve));
    }
    for (const TransitionTime& c : kTransitionTimes) {
      if (t.*c.value) w.line(1).word(c.word).num(*(t.*c.value));
    }
    w.line(0).word("end");
  }
  if (!s.defaults.empty()) {
    w.line(0).line(0).word("defaults");
    for (const ParameterDefault& d : s.defaults) {
      w.line(1).word(d.name);
      if (!d.word.empty()) w.word(d.word);
      for (double v : d.values) w.num(v);
    }
    w.line(0).word("end");
  }
  if (!s.importance.empty()) {
    w.line(0).line(0).word("importance");
    for (const ImportanceTag& t : s.importance)
      w.line(1).word(t.group).word(group_importance_name(t.importance));
    w.line(0).word("end");
  }
  for (const Invariant& inv : s.invariants) {
    w.line(0).line(0).word("invariant").word(inv.name);
    w.line(1).word("kind").word(invariant_kind_name(inv.kind));
    w.line(1).word("handle").point(inv.handle);
    if (inv.target) w.line(1).word("target").point(*inv.target);
    if (inv.kind == InvariantKind::kAim || inv.axis != Vec3(0.0, 0.0, 1.0)) {
      w.line(1).word("axis").vec(inv.axis);
    }
    w.line(1).word("during").num(inv.from).num(inv.to);
    w.line(0).word("end");
  }
  for (const BaseMotion& b : s.base_motions) {
    w.line(0);
    write_base_motion(w, b);
  }
  w.line(0);
  return std::move(w.text());
}

void save_style(const std::string& path, const Style& style, const CharacterModel& model,
                std::string_view comment) {
  write_text_file(path, write_style(style, model, comment), "style");
}

}  // namespace shaker
