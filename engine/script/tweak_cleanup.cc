#include "script/tweak_cleanup.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "clip/space_warp.h"
#include "clip/time_warp.h"
#include "core/error.h"
#include "ik/joint_constraint.h"
#include "ik/position_constraints.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::script {

namespace {

constexpr int kTweakPriority = 1;  // as well as possible without moving the plants

// Where tweak `t` is, in the rough-cut's seconds, once its canonical times are checked.
struct Placed {
  const Tweak* tweak = nullptr;
  const PerformedAction* action = nullptr;
  double at = 0.0;
  double until = 0.0;
};

double seconds_of(const PerformedAction& a, double canonical, const Tweak& t) {
  const double last = double(a.output.key_times.size()) - 1.0;
  if (canonical < 0.0 || canonical > last)
    throw Error("canonical time " + format_number(canonical) + " is outside " +
                tweak_action_name(t) + " ('" + a.action.motion_model + "')'s 0.." +
                format_number(last));
  return a.clock().seconds(canonical);
}

// The performed action the tweak is attached to: level 0's, or a layer's (by its layer and its
// place in the layer's stream, so that it follows that action wherever the layer puts it).
const PerformedAction& attached_action(const ActorState& state, const Tweak& t) {
  if (!t.layer) {
    if (size_t(t.action) >= state.actions.size())
      throw Error("it is attached to action " + std::to_string(t.action + 1) +
                  ", which the script lacks (it has " + std::to_string(state.actions.size()) + ")");
    return state.actions[size_t(t.action)];
  }
  for (const PerformedAction& a : state.layered)
    if (a.layer == t.layer && a.stream_index == t.action) return a;
  throw Error("it is attached to " + tweak_action_name(t) + ", which the script lacks");
}

// The action's key-times strictly either side of t (by half a frame), else the rough-cut's ends.
std::pair<double, double> barriers(const PerformedAction& a, const TimeInterval& whole, double t,
                                   double fps) {
  double before = whole.start, after = whole.end;
  for (const KeyTime& k : a.output.key_times) {
    if (k.seconds < t - 0.5 / fps) before = std::max(before, k.seconds);
    if (k.seconds > t + 0.5 / fps) after = std::min(after, k.seconds);
  }
  return {before, after};
}

Quat joint_rotation(const Tweak& t) { return quat_exp(glm::radians(t.rotate)); }

// The warp adjustments as one space-warp over the rough-cut: the desired value at the tweak's
// instant, zero at its barriers.
ClipPtr warped(const CharacterModel& m, const ClipPtr& rough, std::span<const Placed> warps,
               double fps) {
  SpaceWarpKeys keys;
  std::vector<std::pair<int, double>> used;  // (curve: bodypart, or -1 the root; time)
  auto claim = [&](int curve, double time, bool zero) {
    for (const auto& [c, at] : used) {
      if (c == curve && std::abs(at - time) < 1e-9) {
        if (zero) return false;
        throw Error("two warp adjustments on one curve at " + format_number(time) + " s");
      }
    }
    used.push_back({curve, time});
    return true;
  };
  Pose pose;
  for (const Placed& p : warps) {
    const Tweak& t = *p.tweak;
    const int b = tweak_bodypart(t, m);
    rough->pose(p.at, pose);
    const auto [before, after] = barriers(*p.action, rough->interval(), p.at, fps);
    if (glm::length(t.rotate) > 0.0) {
      claim(b, p.at, false);
      keys.rotation(b, p.at, pose.rotations[size_t(b)] * joint_rotation(t));
      for (double z : {before, after})
        if (std::abs(z - p.at) > 1e-9 && claim(b, z, true)) keys.zero_rotation(b, z);
    }
    if (glm::length(t.offset) > 0.0) {
      claim(-1, p.at, false);
      keys.translation(p.at, pose.root + t.offset);
      for (double z : {before, after})
        if (std::abs(z - p.at) > 1e-9 && claim(-1, z, true)) keys.zero_translation(z);
    }
  }
  if (keys.empty()) return rough;
  SpaceWarpOptions o;
  o.fps = fps;
  return make_space_warp(rough, keys, o);
}

// A keyframe: every rotational DOF of the joint to its rotation there turned by `rotate`, and
// the root's translation DOFs moved by `offset`, at the one frame of its instant.
void add_key(const CharacterModel& m, const Clip& rough, const Placed& p,
             std::vector<ik::TimedConstraint>& out) {
  const Tweak& t = *p.tweak;
  const int b = tweak_bodypart(t, m);
  Pose pose;
  rough.pose(p.at, pose);
  const GroupSet group = group_bit(m.bodypart(b).group);
  const TimeInterval instant{p.at, p.at};
  out.push_back({std::make_shared<ik::JointValueConstraint>(
                     m, 0, b, pose.rotations[size_t(b)] * joint_rotation(t), kTweakPriority),
                 instant, group});
  if (glm::length(t.offset) == 0.0) return;
  const Vec3 root = pose.root + t.offset;
  for (int axis = 0; axis < 3; ++axis) {
    out.push_back({std::make_shared<ik::JointValueConstraint>(0, m.first_dof(b) + axis, root[axis],
                                                              kTweakPriority),
                   instant, group});
  }
}

// An IK constraint: the handle nailed over the span (an instant: the one frame nearest it),
// keyed on the groups from its bodypart to the root as an invariant's nail is.
void add_nail(const CharacterModel& m, const Clip& rough, const Placed& p,
              std::vector<ik::TimedConstraint>& out) {
  const Tweak& t = *p.tweak;
  const Handle& h = m.handle(t.target);
  Vec3 point{0.0};
  if (t.point) {
    point = *t.point;
  } else {
    Pose pose;
    rough.pose(p.at, pose);
    point = world_point(m, pose, h.bodypart, h.point);
  }
  out.push_back(
      {std::make_shared<ik::NailConstraint>(ik::actor_point(m, h.name), point, kTweakPriority),
       TimeInterval{p.at, p.until}, ik::chain_groups(m, h.bodypart)});
}

// The time adjustments as the keys of one monotone time-warp (original = rough-cut time).
std::vector<TimeWarpKey> time_keys(std::span<const Placed> times, const TimeInterval& whole,
                                   double fps) {
  std::vector<TimeWarpKey> keys = {{whole.start, whole.start}};
  double delta = 0.0;  // how much later everything after the last span plays
  auto add = [&](double original, double warped) {
    if (original < keys.back().original - 1e-9 ||
        (std::abs(original - keys.back().original) <= 1e-9 &&
         std::abs(warped - keys.back().warped) > 1e-9))
      throw Error("time adjustments overlap at " + format_number(original) + " s");
    if (std::abs(original - keys.back().original) <= 1e-9) return;
    if (warped < keys.back().warped + 0.5 / fps)
      throw Error(
          "the time adjustment would run time backwards (or squeeze a span under half a frame) "
          "at " +
          format_number(original) + " s");
    keys.push_back({original, warped});
  };
  for (const Placed& p : times) {
    const Tweak& t = *p.tweak;
    if (t.until) {
      add(p.at, p.at + delta);
      add(p.until, p.at + delta + t.scale * (p.until - p.at));
      delta += (t.scale - 1.0) * (p.until - p.at);
      continue;
    }
    const auto [before, after] = barriers(*p.action, whole, p.at, fps);
    add(before, before + delta);
    add(p.at, p.at + t.shift + delta);
    add(after, after + delta);
  }
  add(whole.end, whole.end + delta);
  return keys;
}

}  // namespace

CleanupAdditions tweak_cleanup(const ActorModel& actor, const ActorState& state,
                               std::span<const Tweak> tweaks, double fps) {
  const CharacterModel& m = *actor.character;
  std::vector<Placed> placed;
  for (size_t i = 0; i < tweaks.size(); ++i) {
    const Tweak& t = tweaks[i];
    try {
      check_tweak(t, m);
      const PerformedAction& a = attached_action(state, t);
      Placed p{&t, &a, seconds_of(a, t.at, t), 0.0};
      // A key or a warp holds at one frame: the one nearest its instant, where it is measured.
      if (t.kind == TweakKind::kKey || t.kind == TweakKind::kWarp)
        p.at = std::round(p.at * fps) / fps;
      p.until = t.until ? seconds_of(a, *t.until, t) : p.at;
      placed.push_back(p);
    } catch (const Error& e) {
      throw Error("tweak " + std::to_string(i + 1) + " (" + tweak_kind_name(t.kind) +
                  "): " + e.what());
    }
  }
  auto of_kind = [&](TweakKind k) {
    std::vector<Placed> out;
    for (const Placed& p : placed)
      if (p.tweak->kind == k) out.push_back(p);
    std::stable_sort(out.begin(), out.end(),
                     [](const Placed& a, const Placed& b) { return a.at < b.at; });
    return out;
  };
  CleanupAdditions out;
  out.rough_cut = warped(m, state.rough_cut, of_kind(TweakKind::kWarp), fps);
  for (const Placed& p : of_kind(TweakKind::kKey)) add_key(m, *out.rough_cut, p, out.constraints);
  for (const Placed& p : of_kind(TweakKind::kNail)) add_nail(m, *out.rough_cut, p, out.constraints);
  const std::vector<Placed> times = of_kind(TweakKind::kTime);
  if (times.empty()) return out;
  auto warp = std::make_shared<ClipTimeWarp>(out.rough_cut,
                                             time_keys(times, out.rough_cut->interval(), fps));
  out.rough_cut = warp;
  out.to_final_time = [warp](double t) { return warp->warped_time_from_original(t); };
  return out;
}

}  // namespace shaker::script
