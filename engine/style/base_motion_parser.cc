// The `base-motion NAME ... end` block of a style file.
#include <string>

#include "style/style_syntax.h"

namespace shaker::style_syntax {

namespace {

std::string dof_label(const CharacterModel& m, int b, int d) {
  const Joint& j = m.bodypart(b).joint;
  const bool metres = j.type == JointType::kRigidBody && d < 3;
  return m.bodypart(b).name + "'s " + dof_name(j, d) + (metres ? " in metres" : " in degrees");
}

std::string dof_list(const CharacterModel& m, int b) {
  const Joint& j = m.bodypart(b).joint;
  std::string s;
  for (int d = 0; d < dof_count(j.type); ++d) s += (d ? " " : "") + dof_name(j, d);
  return s;
}

// BODYPART v... ; returns the values and records where each came from.
JointValue parse_joint_line(const Cursor& c, const StyleLine& l, ValuesLocation& where) {
  JointValue v;
  v.bodypart = c.bodypart(l, 0);
  where.at = c.at(l, 0);
  const int n = dof_count(c.model().bodypart(v.bodypart).joint.type);
  for (int d = 0; d < n; ++d) {
    v.dofs.push_back(c.number(l, 1 + d, [&] { return dof_label(c.model(), v.bodypart, d); }));
    where.columns.push_back(c.at(l, 1 + d).column);
  }
  c.expect_end(l, 1 + n, [&] {
    return c.model().bodypart(v.bodypart).name + "'s " + std::to_string(n) + " values (" +
           dof_list(c.model(), v.bodypart) + ")";
  });
  return v;
}

PoseKey parse_key(Cursor& c, const StyleLine& open, BaseMotionLocations& where) {
  PoseKey k;
  k.time = c.number(open, 1, "the key's time in seconds");
  where.keys.push_back(c.at(open, 1));
  c.expect_end(open, 2, "the key's time");
  where.joints.emplace_back();
  where.goals.emplace_back();
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    if (l.tokens[0].text == "end") {
      c.expect_end(l, 1, "'end'");
      return k;
    }
    if (l.tokens[0].text == "goal") {
      where.goals.back().emplace_back();
      k.goals.push_back(parse_key_goal(c, l, where.goals.back().back()));
      continue;
    }
    if (c.model().find_bodypart(l.tokens[0].text) < 0) {
      c.expected(l, 0, "a bodypart name or 'end'",
                 did_you_mean(l.tokens[0].text, c.model().bodypart_names()));
    }
    where.joints.back().emplace_back();
    k.joints.push_back(parse_joint_line(c, l, where.joints.back().back()));
  }
  c.expected_at_end_of_file("'end' closing the key at line " + std::to_string(open.number));
}

void parse_frames(Cursor& c, const StyleLine& open, SampledCurves& s, BaseMotionLocations& where) {
  c.expect_end(open, 1, "'frames'");
  where.frames = c.at(open, 0);
  const size_t lines = c.lines_before_end();
  s.frames.reserve(lines);
  where.frame_lines.reserve(lines);
  const CharacterModel& m = c.model();
  // Without a `channels` line, a frame gives every bodypart in the model's order.
  auto all_channels = [&] {
    for (int b = 0; b < m.bodypart_count(); ++b) {
      s.channels.push_back(b);
      where.channels.push_back(where.frames);
    }
  };
  std::vector<std::pair<int, int>> columns;  // (bodypart, dof) of each value of a frame
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    const std::string_view first = l.tokens[0].text;
    if (first == "end") {
      c.expect_end(l, 1, "'end'");
      if (s.channels.empty()) all_channels();
      return;
    }
    if (first == "channels") {
      if (!s.channels.empty()) {
        c.expected(l, 0, "a frame of numbers or 'end' ('channels' comes once, before the frames)");
      }
      if (l.tokens.size() < 2) c.expected(l, 1, "a bodypart name");
      for (size_t i = 1; i < l.tokens.size(); ++i) {
        s.channels.push_back(c.bodypart(l, i));
        where.channels.push_back(c.at(l, i));
      }
      continue;
    }
    if (!Cursor::looks_like_number(first)) {
      c.expected(l, 0, "a frame of numbers, 'channels' or 'end'");
    }
    if (s.channels.empty()) all_channels();
    if (columns.empty()) {
      for (int b : s.channels) {
        for (int d = 0; d < dof_count(m.bodypart(b).joint.type); ++d) columns.push_back({b, d});
      }
    }
    std::vector<double> frame;
    frame.reserve(columns.size());
    ValuesLocation loc;
    loc.at = c.at(l, 0);
    for (size_t i = 0; i < columns.size(); ++i) {
      frame.push_back(c.number(l, i, [&] {
        return "value " + std::to_string(i + 1) + " of the frame (" +
               dof_label(m, columns[i].first, columns[i].second) + ")";
      }));
      loc.columns.push_back(c.at(l, i).column);
    }
    c.expect_end(l, columns.size(), [&] {
      return "the frame's " + std::to_string(columns.size()) + " values (one per channel DOF)";
    });
    s.frames.push_back(std::move(frame));
    where.frame_lines.push_back(std::move(loc));
  }
  c.expected_at_end_of_file("'end' closing 'frames' (line " + std::to_string(open.number) + ")");
}

void parse_footstep(const Cursor& c, const StyleLine& l, BaseMotion& b,
                    BaseMotionLocations& where) {
  Footstep f;
  FootstepLocations loc;
  f.foot = c.bodypart(l, 1);
  loc.foot = c.at(l, 1);
  std::vector<std::pair<const FootstepEvent*, int>> event_columns;  // each event given, once
  size_t i = 2;
  if (i >= l.tokens.size()) c.expected(l, i, "'lift-off', 'heel-strike' or 'toe-strike'");
  while (i < l.tokens.size()) {
    const FootstepEvent& e = c.keyword(l, i, kFootstepEvents, "a footstep event");
    for (const auto& [seen, column] : event_columns) {
      if (seen == &e) {
        c.expected(l, i, "each footstep event once",
                   " (the first is at column " + std::to_string(column) + ")");
      }
    }
    event_columns.emplace_back(&e, l.column(i));
    f.*e.time = c.number_or_none(l, i + 1, "the " + std::string(e.word) + " time");
    loc.*e.where = c.at(l, i + 1);
    i += 2;
  }
  where.footsteps.push_back(loc);
  b.footsteps.push_back(f);
}

void parse_annotation(const Cursor& c, const StyleLine& l, BaseMotion& b,
                      BaseMotionLocations& where) {
  Annotation a;
  a.name = c.name(l, 1, "an annotation name");
  where.annotations.push_back(c.at(l, 1));
  size_t i = 2;
  if (i < l.tokens.size() && !Cursor::looks_like_number(l.tokens[i].text)) {
    a.bodypart = c.bodypart(l, i);
    ++i;
    const Vec3 p = c.vec3(l, i, "the point of annotation '" + a.name + "'");
    a.values = {p.x, p.y, p.z};
    c.expect_end(l, i + 3, "the point of annotation '" + a.name + "'");
  } else {
    const std::string what = "a value of annotation '" + a.name + "'";
    if (i >= l.tokens.size())
      c.expected(l, i, what + " (1 or 3 numbers, or a bodypart and a point)");
    a.values.push_back(c.number(l, i, what));
    if (i + 1 < l.tokens.size()) {
      a.values.push_back(c.number(l, i + 1, what));
      a.values.push_back(c.number(l, i + 2, what + " (1 or 3 numbers)"));
      c.expect_end(l, i + 3, "the 3 values of annotation '" + a.name + "'");
    }
  }
  b.annotations.push_back(std::move(a));
}

enum class BaseMotionKey {
  kFps,
  kKeyTimes,
  kFootstep,
  kHandedness,
  kAnnotation,
  kKey,
  kFrames,
  kEnd
};
constexpr Keyword<BaseMotionKey> kBaseMotionKeys[] = {
    {"fps", BaseMotionKey::kFps},
    {"key-times", BaseMotionKey::kKeyTimes},
    {"footstep", BaseMotionKey::kFootstep},
    {"handedness", BaseMotionKey::kHandedness},
    {"annotation", BaseMotionKey::kAnnotation},
    {"key", BaseMotionKey::kKey},
    {"frames", BaseMotionKey::kFrames},
    {"end", BaseMotionKey::kEnd},
};

void parse_key_times(const Cursor& c, const StyleLine& l, BaseMotion& b,
                     BaseMotionLocations& where) {
  if (l.tokens.size() < 2) c.expected(l, 1, "a key-time name");
  for (size_t i = 1; i < l.tokens.size(); i += 2) {
    KeyTime kt;
    kt.name = c.name(l, i, "a key-time name");
    kt.seconds =
        c.number(l, i + 1, [&] { return "the time of key-time '" + kt.name + "' in seconds"; });
    where.key_time_names.push_back(c.at(l, i));
    where.key_times.push_back(c.at(l, i + 1));
    b.key_times.push_back(std::move(kt));
  }
}

// Keys and frames exclude each other; frames come in one block.
void check_curves_line(const Cursor& c, const StyleLine& l, BaseMotionKey key,
                       const BaseMotionLocations& where) {
  const int frames = where.frames.line;
  if (key == BaseMotionKey::kKey && frames > 0) {
    c.expected(l, 0, "no 'key' in a base motion given as frames",
               " ('frames' is at line " + std::to_string(frames) + ")");
  }
  if (key == BaseMotionKey::kFrames && frames > 0) {
    c.expected(l, 0, "a single 'frames' block",
               " (the first is at line " + std::to_string(frames) + ")");
  }
  if (key == BaseMotionKey::kFrames && !where.keys.empty()) {
    c.expected(l, 0, "no 'frames' in a base motion given as keys",
               " (a key is at line " + std::to_string(where.keys.back().line) + ")");
  }
}

void finish_base_motion(const Cursor& c, const StyleLine& l, const BaseMotion& b,
                        const FirstSeen<BaseMotionKey>& seen, BaseMotionLocations& where) {
  c.expect_end(l, 1, "'end'");
  where.end = c.at(l, 0);
  if (!seen.has(BaseMotionKey::kKeyTimes)) {
    c.expected(l, 0, "a 'key-times' line in base motion '" + b.name + "'");
  }
  if (b.keys.empty() && !b.is_sampled()) {
    c.expected(l, 0, "'key' or 'frames' blocks in base motion '" + b.name + "'");
  }
}

}  // namespace

BaseMotion parse_base_motion(Cursor& c, const StyleLine& header, BaseMotionLocations& where) {
  BaseMotion b;
  b.name = c.name(header, 1, "a base-motion name");
  where.header = c.at(header, 1);
  c.expect_end(header, 2, "the base motion's name");
  FirstSeen<BaseMotionKey> seen;
  while (!c.at_end()) {
    const StyleLine& l = c.next();
    const BaseMotionKey key = c.keyword(l, 0, kBaseMotionKeys, "a base-motion key").value;
    switch (key) {
      case BaseMotionKey::kFps:
        seen.once(c, l, key);
        b.fps = c.number(l, 1, "the frame rate in frames per second");
        where.fps = c.at(l, 1);
        c.expect_end(l, 2, "the frame rate");
        break;
      case BaseMotionKey::kKeyTimes:
        seen.once(c, l, key);
        parse_key_times(c, l, b, where);
        break;
      case BaseMotionKey::kFootstep:
        parse_footstep(c, l, b, where);
        break;
      case BaseMotionKey::kHandedness:
        seen.once(c, l, key);
        b.handedness = c.keyword(l, 1, kHandednessWords, "a handedness").value;
        c.expect_end(l, 2, "the handedness");
        break;
      case BaseMotionKey::kAnnotation:
        parse_annotation(c, l, b, where);
        break;
      case BaseMotionKey::kKey:
        check_curves_line(c, l, key, where);
        b.keys.push_back(parse_key(c, l, where));
        break;
      case BaseMotionKey::kFrames:
        check_curves_line(c, l, key, where);
        parse_frames(c, l, b.sampled, where);
        break;
      case BaseMotionKey::kEnd:
        finish_base_motion(c, l, b, seen, where);
        return b;
    }
  }
  c.expected_at_end_of_file("'end' closing base motion '" + b.name + "' (line " +
                            std::to_string(header.number) + ")");
}

}  // namespace shaker::style_syntax
