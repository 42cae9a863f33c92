#include "motion/footsteps.h"

#include <algorithm>

#include "core/error.h"
#include "motion/actor_frame.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::motion {

namespace {

struct Event {
  double canonical = 0.0;
  FootState next = FootState::kFree;
};

std::vector<Event> events_of(const BaseMotion& b, int foot) {
  const double last = double(b.key_times.size() - 1);
  const auto canon = [&](double s) {
    const double lo = b.key_times.front().seconds, hi = b.key_times.back().seconds;
    return std::clamp(seconds_to_canonical(b.key_times, std::clamp(s, lo, hi)), 0.0, last);
  };
  std::vector<Event> ev;
  for (const Footstep& f : b.footsteps) {
    if (f.foot != foot) continue;
    if (f.lift_off) ev.push_back({canon(*f.lift_off), FootState::kFree});
    if (f.heel_strike) ev.push_back({canon(*f.heel_strike), FootState::kHeelLock});
    if (f.toe_strike) ev.push_back({canon(*f.toe_strike), FootState::kFlat});
  }
  std::stable_sort(ev.begin(), ev.end(),
                   [](const Event& a, const Event& b) { return a.canonical < b.canonical; });
  return ev;
}

ActionInvariant base_invariant(const std::string& name, InvariantKind kind, const BodyPoint& p,
                               const FootPhase& phase, bool plant) {
  ActionInvariant inv;
  inv.name = name;
  inv.kind = kind;
  inv.handle = p;
  inv.from = phase.from;
  inv.to = phase.to;
  inv.plant = plant;
  return inv;
}

BodyPoint handle_point(const CharacterModel& m, const std::string& name) {
  const Handle& h = m.handle(name);
  return {name, h.bodypart, h.point};
}

double rest_height(const CharacterModel& m, const BodyPoint& p) {
  return world_point(m, m.rest_pose(), p.bodypart, p.point).y;
}

}  // namespace

const char* foot_state_name(FootState state) {
  switch (state) {
    case FootState::kFree:
      return "free";
    case FootState::kHeelLock:
      return "heel-lock";
    case FootState::kFlat:
      return "flat";
    case FootState::kToeLock:
      return "toe-lock";
  }
  return "free";
}

std::vector<FootPhase> foot_phases(const BaseMotion& b) {
  std::vector<int> feet;
  for (const Footstep& f : b.footsteps) {
    if (std::find(feet.begin(), feet.end(), f.foot) == feet.end()) feet.push_back(f.foot);
  }
  const double last = double(b.key_times.size() - 1);
  std::vector<FootPhase> out;
  for (int foot : feet) {
    const std::vector<Event> ev = events_of(b, foot);
    if (ev.empty()) continue;
    FootState state = ev.front().next == FootState::kFree ? FootState::kFlat : FootState::kFree;
    double from = 0.0;
    for (const Event& e : ev) {
      if (e.canonical > from) out.push_back({foot, state, from, e.canonical});
      state = e.next;
      from = e.canonical;
    }
    if (last > from || out.empty()) out.push_back({foot, state, from, last});
  }
  return out;
}

std::vector<FootPhase> mirror_phases(const CharacterModel& m, std::span<const FootPhase> phases) {
  std::vector<FootPhase> out(phases.begin(), phases.end());
  for (FootPhase& p : out) p.foot = m.bodypart(p.foot).mirror;
  return out;
}

int toes_of(const CharacterModel& m, int foot) {
  for (int b = 0; b < m.bodypart_count(); ++b) {
    if (m.bodypart(b).parent == foot) return b;
  }
  throw Error("footsteps: bodypart '" + m.bodypart(foot).name + "' has no toes");
}

std::string heel_handle(const CharacterModel& m, int foot) {
  return m.bodypart(foot).name + ".heel";
}
std::string ball_handle(const CharacterModel& m, int foot) {
  return m.bodypart(foot).name + ".ball";
}

std::vector<ActionInvariant> footstep_invariants(const CharacterModel& m, const Clip& motion,
                                                 std::span<const KeyTime> key_times,
                                                 std::span<const FootPhase> phases,
                                                 std::span<const PlantOverride> first) {
  std::vector<ActionInvariant> out;
  for (const FootPhase& ph : phases) {
    if (ph.state == FootState::kFree) continue;
    // An override places the plant the motion opens with (canonical time 0).
    const PlantOverride* o = nullptr;
    for (const PlantOverride& c : first) {
      if (ph.from <= 0.0 && c.foot == ph.foot) o = &c;
    }
    Pose p;
    motion.pose(canonical_to_seconds(key_times, ph.from), p);
    const BodyPoint heel = handle_point(m, heel_handle(m, ph.foot));
    const BodyPoint ball = handle_point(m, ball_handle(m, ph.foot));
    const std::string foot = m.bodypart(ph.foot).name;
    if (ph.state == FootState::kHeelLock) {
      ActionInvariant inv =
          base_invariant(heel.handle + " plant", InvariantKind::kNail, heel, ph, true);
      inv.point = o ? o->heel : world_point(m, p, heel.bodypart, heel.point);
      inv.point.y = rest_height(m, heel);
      out.push_back(inv);
      continue;
    }
    if (ph.state == FootState::kToeLock) {
      // The ball nailed and the toes flat; the heel free to rise but kept above the floor.
      ActionInvariant nail =
          base_invariant(ball.handle + " plant", InvariantKind::kNail, ball, ph, true);
      nail.point = o ? o->ball : world_point(m, p, ball.bodypart, ball.point);
      nail.point.y = rest_height(m, ball);
      out.push_back(nail);
      ActionInvariant above =
          base_invariant(heel.handle + " above floor", InvariantKind::kAboveFloor, heel, ph, false);
      above.point.y = rest_height(m, heel);
      out.push_back(above);
      const int toes = toes_of(m, ph.foot);
      std::vector<Transform> world(size_t(m.bodypart_count()));
      world_transforms(m, p, world);
      ActionInvariant flat = base_invariant(foot + " toes flat", InvariantKind::kOrientation,
                                            {"", toes, Vec3(0.0)}, ph, false);
      flat.orientation =
          axis_angle({0.0, 1.0, 0.0}, o ? o->heading : heading(world[toes].rotation));
      out.push_back(flat);
      continue;
    }
    // Flat: heel and ball both nailed where the foot is (a standing foot neither slides nor
    // rocks), the toes flat on the floor.
    for (const BodyPoint* point : {&ball, &heel}) {
      ActionInvariant nail =
          base_invariant(point->handle + " plant", InvariantKind::kNail, *point, ph, true);
      const Vec3 real = point == &ball ? (o ? o->ball : Vec3(0.0)) : (o ? o->heel : Vec3(0.0));
      nail.point = o ? real : world_point(m, p, point->bodypart, point->point);
      nail.point.y = rest_height(m, *point);
      out.push_back(nail);
    }
    const int toes = toes_of(m, ph.foot);
    std::vector<Transform> world(size_t(m.bodypart_count()));
    world_transforms(m, p, world);
    ActionInvariant flat = base_invariant(foot + " toes flat", InvariantKind::kOrientation,
                                          {"", toes, Vec3(0.0)}, ph, false);
    flat.orientation = axis_angle({0.0, 1.0, 0.0}, o ? o->heading : heading(world[toes].rotation));
    out.push_back(flat);
  }
  return out;
}

}  // namespace shaker::motion
