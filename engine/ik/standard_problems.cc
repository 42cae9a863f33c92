#include "ik/standard_problems.h"

#include <charconv>
#include <cmath>

#include "core/error.h"
#include "ik/orientation_constraints.h"
#include "ik/position_constraints.h"
#include "skeleton/dofs.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::ik {

namespace {

const char* const kFeet[] = {"L_Foot", "R_Foot"};

std::vector<std::string_view> split(std::string_view s, char sep, std::vector<size_t>* starts) {
  std::vector<std::string_view> out;
  size_t b = 0;
  for (;;) {
    const size_t e = s.find(sep, b);
    out.push_back(s.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b));
    if (starts) starts->push_back(b);
    if (e == std::string_view::npos) return out;
    b = e + 1;
  }
}

Vec3 parse_point(std::string_view s, const SourceLocation& at) {
  const auto parts = split(s, ',', nullptr);
  if (parts.size() != 3) throw Error(at, "expected x,y,z, found " + describe_token(s));
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    const std::string_view p = parts[i];
    const auto r = std::from_chars(p.data(), p.data() + p.size(), v[i]);
    if (r.ec != std::errc() || r.ptr != p.data() + p.size() || !std::isfinite(v[i])) {
      throw Error(at, "expected a number, found " + describe_token(p));
    }
  }
  return v;
}

Vec3 head_gaze_origin(const CharacterModel& m, const Pose& pose, Vec3& axis) {
  const Handle& eyes = m.handle("Head.eyes");
  Transform world[kMaxBodyparts];
  world_transforms(m, pose, std::span<Transform>(world, m.bodypart_count()));
  axis = world[eyes.bodypart].rotation * Vec3(0, 0, 1);
  return world[eyes.bodypart].apply(eyes.point);
}

}  // namespace

std::vector<StandardProblem> parse_standard_problems(std::string_view text,
                                                     const std::string& filename,
                                                     const CharacterModel& model) {
  std::vector<StandardProblem> out;
  std::vector<std::string> handle_names;
  for (const Handle& h : model.handles()) handle_names.push_back(h.name);
  int line_no = 0;
  for (std::string_view line : split(text, '\n', nullptr)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line[0] == '#') continue;
    std::vector<size_t> starts;
    const auto cells = split(line, '\t', &starts);
    auto at = [&](size_t i) { return SourceLocation{filename, line_no, int(starts[i]) + 1}; };
    if (cells.size() < 3) {
      throw Error(at(0), "expected 'id<TAB>kind<TAB>goal...', found " +
                             std::to_string(cells.size()) + " column(s)");
    }
    StandardProblem p;
    const auto r = std::from_chars(cells[0].data(), cells[0].data() + cells[0].size(), p.id);
    if (r.ec != std::errc() || r.ptr != cells[0].data() + cells[0].size()) {
      throw Error(at(0), "expected an integer id, found " + describe_token(cells[0]));
    }
    p.kind = std::string(cells[1]);
    for (size_t i = 2; i < cells.size(); ++i) {
      const std::string_view g = cells[i];
      if (g == "-") continue;  // no goal in this column
      const size_t eq = g.find('=');
      if (eq == std::string_view::npos) {
        throw Error(at(i),
                    "expected 'Bodypart.handle=x,y,z' or 'gaze=x,y,z', found " + describe_token(g));
      }
      const std::string name(g.substr(0, eq));
      const Vec3 v = parse_point(g.substr(eq + 1), at(i));
      if (name == "gaze") {
        p.has_gaze = true;
        p.gaze = v;
      } else {
        if (model.find_handle(name) < 0) {
          handle_names.push_back("gaze");
          throw Error(at(i),
                      "unknown handle " + describe_token(name) + did_you_mean(name, handle_names));
        }
        p.handles.push_back({name, v});
      }
    }
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<ConstraintPtr> standard_constraints(const CharacterModel& m,
                                                const StandardProblem& problem) {
  std::vector<ConstraintPtr> cs;
  const Pose rest = m.rest_pose();
  Transform world[kMaxBodyparts];
  world_transforms(m, rest, std::span<Transform>(world, m.bodypart_count()));
  for (const char* foot : kFeet) {
    const ActorPoint ball = actor_point(m, std::string(foot) + ".ball");
    cs.push_back(std::make_shared<NailConstraint>(ball, world[ball.bodypart].apply(ball.local), 0));
    cs.push_back(std::make_shared<OrientationConstraint>(BodyFrame{0, ball.bodypart},
                                                         world[ball.bodypart].rotation, 0));
  }
  for (const HandleGoal& g : problem.handles) {
    cs.push_back(std::make_shared<NailConstraint>(actor_point(m, g.handle), g.target, 1));
  }
  if (problem.has_gaze) {
    cs.push_back(std::make_shared<AimConstraint>(actor_point(m, "Head.eyes"), Vec3(0, 0, 1),
                                                 problem.gaze, 1));
  }
  return cs;
}

bool StandardErrors::solved() const {
  return finite && within_limits && handle_mm <= 1.0 && gaze_deg <= 0.1 && foot_mm <= 1.0 &&
         foot_deg <= 0.5;
}

StandardErrors standard_errors(const CharacterModel& m, const StandardProblem& problem,
                               const Pose& pose) {
  StandardErrors e;
  e.finite = is_finite(pose.root);
  for (int b = 0; b < m.bodypart_count(); ++b) e.finite &= is_finite(pose.rotations[b]);
  if (!e.finite) return e;
  e.within_limits = pose_within_limits(m, pose);
  for (const HandleGoal& g : problem.handles) {
    const double d = glm::length(handle_position(m, pose, m.handle(g.handle)) - g.target);
    e.handle_mm = std::max(e.handle_mm, 1000.0 * d);
  }
  if (problem.has_gaze) {
    Vec3 axis;
    const Vec3 eyes = head_gaze_origin(m, pose, axis);
    const double c = glm::dot(axis, glm::normalize(problem.gaze - eyes));
    e.gaze_deg = std::acos(std::clamp(c, -1.0, 1.0)) * kRadToDeg;
  }
  const Pose rest = m.rest_pose();
  Transform w0[kMaxBodyparts], w1[kMaxBodyparts];
  world_transforms(m, rest, std::span<Transform>(w0, m.bodypart_count()));
  world_transforms(m, pose, std::span<Transform>(w1, m.bodypart_count()));
  for (const char* foot : kFeet) {
    const Handle& ball = m.handle(std::string(foot) + ".ball");
    const int b = ball.bodypart;
    e.foot_mm = std::max(e.foot_mm,
                         1000.0 * glm::length(w1[b].apply(ball.point) - w0[b].apply(ball.point)));
    e.foot_deg = std::max(e.foot_deg, angle_between(w0[b].rotation, w1[b].rotation) * kRadToDeg);
  }
  return e;
}

}  // namespace shaker::ik
