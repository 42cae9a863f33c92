#include "io/pop_resolve.h"

#include <array>
#include <memory>
#include <vector>

#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "io/legs.h"
#include "io/path_nail.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

namespace {

// The held handles to a micrometre, as the floor lift holds them: at the solver's default 20 um
// a held heel could step 0.04 mm, near the repair's 0.05 mm bound on a contact's step.
constexpr double kResolveTolerance = 1e-6;  // metres
constexpr double kMoved = 1e-9;             // metres an eased contact must have moved

// Where `point` is on `count` frames of `f` from frame `from`.
std::vector<Vec3> path_of(const CharacterModel& model, const SampledFrames& f, int from, int count,
                          const ik::ActorPoint& point) {
  std::vector<Vec3> out;
  Pose pose;
  for (int i = 0; i < count; ++i) {
    sampled_pose(f, from + i, model.bodypart_count(), pose);
    out.push_back(world_point(model, pose, point.bodypart, point.local));
  }
  return out;
}

struct Resolve {
  explicit Resolve(const ResolveInput& input) : in(input), held(size_t(count), 0) {}
  const ResolveInput& in;
  int count = in.eased.frame_count;
  double fps = in.eased.fps;
  std::vector<ik::TimedConstraint> nails;
  GroupSet legs = kNoGroups;  // the legs holding a contact
  std::vector<char> held;     // the popping handle's held frames
  bool moved = false;         // the easing moved a held contact

  // Each run of contact frames of one heel or ball on the window, nailed where `frames` has it.
  void hold(const Handle& h, const std::vector<char>& touch, GroupSet leg) {
    const ik::ActorPoint point = ik::actor_point(in.model, h.name);
    const bool popping = &h == &in.model.handles()[in.handle];
    std::vector<Vec3> want, have;
    for (int i = 0; i < count;) {
      if (!touch[in.first + i - in.contacts_first]) {
        ++i;
        continue;
      }
      int j = i;
      while (j + 1 < count && touch[in.first + j + 1 - in.contacts_first]) ++j;
      if (want.empty()) {
        want = path_of(in.model, in.frames, in.first, count, point);
        have = path_of(in.model, in.eased, 0, count, point);
      }
      for (int k = i; k <= j; ++k) {
        moved |= glm::length(want[k] - have[k]) > kMoved;
        if (popping) held[k] = 1;
      }
      nails.push_back(path_nail(point, std::vector<Vec3>(want.begin() + i, want.begin() + j + 1),
                                i / fps, fps, leg));
      legs |= leg;
      i = j + 1;
    }
  }

  // The popping handle on its eased path where it is free, below the contacts: where a held leg
  // carries it, that leg's solve would otherwise pull it back toward the pop.
  void follow() {
    const Handle& h = in.model.handles()[in.handle];
    const GroupSet limb = group_bit(in.model.bodypart(h.bodypart).group);
    if (in.path) legs |= limb;
    if (!(limb & legs)) return;
    const ik::ActorPoint point = ik::actor_point(in.model, h.name);
    const std::vector<Vec3> path =
        in.path ? *in.path : path_of(in.model, in.eased, 0, count, point);
    for (int i = 0; i < count;) {
      if (held[i]) {
        ++i;
        continue;
      }
      int j = i;
      while (j + 1 < count && !held[j + 1]) ++j;
      nails.push_back(path_nail(point, std::vector<Vec3>(path.begin() + i, path.begin() + j + 1),
                                i / fps, fps, limb, 1));
      i = j + 1;
    }
  }
};

}  // namespace

std::optional<SampledFrames> resolve_window(const ResolveInput& in) {
  Resolve r(in);
  const std::array<Leg, 2> legs = character_legs(in.model);
  for (int s = 0; s < 2; ++s) {
    const Leg& leg = legs[s];
    const GroupSet bit = group_bit(in.model.bodypart(leg.foot).group);
    r.hold(*leg.heel, in.contacts.heel[s], bit);
    r.hold(*leg.ball, in.contacts.ball[s], bit);
  }
  if (!r.moved && !in.path) return std::nullopt;
  r.follow();
  // The window's ends are the motion's own (the easing leaves them): keyed there, the warp
  // leaves the frames beside the window as they are.
  const std::array<ik::BracketKey, 2> ends = {ik::BracketKey{0.0, r.legs},
                                              ik::BracketKey{(r.count - 1) / r.fps, r.legs}};
  ik::ConstraintEngineOptions options;
  options.fps = r.fps;
  options.solver.position_tolerance = kResolveTolerance;
  const ik::ConstraintEngineResult solved = ik::run_constraint_engine(
      std::make_shared<SampledPrimitive>(in.model, in.eased), r.nails, ends, options);
  return solved.final_cut->frames();
}

}  // namespace shaker
