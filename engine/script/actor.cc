#include "script/actor.h"

#include "core/error.h"
#include "style/canonical_time.h"

namespace shaker::script {

Pose start_pose(const ActorModel& actor) {
  if (actor.pose) return *actor.pose;
  Pose p = actor.character->rest_pose();
  const Quat r = actor.start.rotation();
  p.root = actor.start.origin + r * p.root;
  p.rotations[0] = r * p.rotations[0];
  return p;
}

motion::ActionStart action_start(const ActorModel& actor, const ActorState& state) {
  motion::ActionStart s;
  if (state.actions.empty()) {
    s.frame = actor.start;
    s.pose = start_pose(actor);
    s.time = 0.0;
    return s;
  }
  return action_start_at(actor, *state.rough_cut, state.rough_cut->interval().end);
}

motion::ActionStart action_start_at(const ActorModel& actor, const Clip& rough_cut, double time) {
  motion::ActionStart s;
  s.time = time;
  rough_cut.pose(s.time, s.pose);
  s.frame = motion::frame_of_pose(s.pose, actor.start.origin.y);
  return s;
}

void perform(const ActorModel& actor, ActorState& state, const Action& action,
             motion::StyleLibrary& styles, const motion::WorldView& world) {
  if (!actor.character) throw Error("actor '" + actor.name + "' has no character model");
  const motion::MotionModelEntry& entry = motion::motion_model_entry(action.motion_model);
  PerformedAction done;
  done.action = action;
  done.entry = &entry;
  done.style = styles.load(entry, action.style);
  done.start = action_start(actor, state);
  motion::ActionInputs in{.model = actor.character,
                          .style = done.style.get(),
                          .settings = action.settings,
                          .start = done.start,
                          .world = &world};
  done.output = entry.factory()->execute(in);
  done.interval = {done.output.key_times.front().seconds, done.output.key_times.back().seconds};
  done.window = done.interval;
  // Level 0 of the rough-cut, one action after another (transitions between them come with
  // the segues issue as segments of their own).
  const CompositeSegment segment(done.output.motion, actor.character->all_groups(), 0,
                                 done.interval, done.interval.start);
  state.rough_cut = state.rough_cut ? state.rough_cut->with_segment(segment)
                                    : make_composite(*actor.character, {segment});
  state.actions.push_back(std::move(done));
}

std::vector<const PerformedAction*> all_actions(const ActorState& state) {
  std::vector<const PerformedAction*> out;
  for (const PerformedAction& a : state.actions) out.push_back(&a);
  for (const PerformedAction& a : state.layered) out.push_back(&a);
  return out;
}

std::optional<TimeInterval> active_seconds(const PerformedAction& a,
                                           const motion::ActionInvariant& inv) {
  const TimeInterval s = motion::invariant_seconds(inv, a.clock());
  TimeInterval cut{std::max(s.start, a.window.start), std::min(s.end, a.window.end)};
  const int group = a.output.motion->model().bodypart(inv.handle.bodypart).group;
  if (!has_group(a.groups, group)) return std::nullopt;
  for (const GroupYield& y : a.yields) {
    if (!has_group(y.groups, group) || cut.end <= y.span.start || cut.start >= y.span.end) continue;
    // What lies before the layer is kept, else what lies after it.
    if (cut.start < y.span.start) {
      cut.end = y.span.start;
    } else {
      cut.start = y.span.end;
    }
  }
  if (cut.end < cut.start || (cut.end == cut.start && s.end > s.start)) return std::nullopt;
  return cut;
}

bool gave_away(const PerformedAction& a, int bodypart, double t) {
  const int group = a.output.motion->model().bodypart(bodypart).group;
  if (!has_group(a.groups, group)) return true;
  for (const GroupYield& y : a.yields) {
    if (has_group(y.groups, group) && y.span.contains(t)) return true;
  }
  return false;
}

std::vector<ik::TimedConstraint> action_constraints(const CharacterModel& model,
                                                    const PerformedAction& a) {
  std::vector<ik::TimedConstraint> all =
      motion::to_timed_constraints(model, a.output.invariants, a.clock(), 0, a.output.motion);
  std::vector<ik::TimedConstraint> out;
  for (size_t i = 0; i < all.size(); ++i) {
    const std::optional<TimeInterval> cut = active_seconds(a, a.output.invariants[i]);
    // A layered action moves only the groups it took.
    all[i].groups &= a.groups;
    if (!cut || all[i].groups == kNoGroups) continue;
    all[i].active = *cut;
    out.push_back(std::move(all[i]));
  }
  return out;
}

FinalCut solve_final_cut(const ActorModel& actor, const ActorState& state,
                         const FinalCutOptions& options, const CleanupAdditions* additions) {
  if (!state.rough_cut || state.actions.empty()) {
    throw Error("actor '" + actor.name + "' has performed no action");
  }
  FinalCut out;
  std::vector<ik::BracketKey> brackets;
  for (const PerformedAction* ap : all_actions(state)) {
    const PerformedAction& a = *ap;
    const std::vector<ik::TimedConstraint> c = action_constraints(*actor.character, a);
    out.constraints.insert(out.constraints.end(), c.begin(), c.end());
    for (const motion::BracketTime& b : a.output.brackets) {
      const double t = a.clock().seconds(b.canonical);
      if (a.window.contains(t) && (b.groups & a.groups))
        brackets.push_back({t, b.groups & a.groups});
    }
    for (double t : a.handover_keys) {
      if (state.rough_cut->interval().contains(t)) brackets.push_back({t, a.groups});
    }
  }
  ClipPtr rough_cut = state.rough_cut;
  if (additions) {
    out.constraints.insert(out.constraints.end(), additions->constraints.begin(),
                           additions->constraints.end());
    if (additions->rough_cut) rough_cut = additions->rough_cut;
    out.to_final_time = additions->to_final_time;
    if (const auto& map = additions->to_final_time) {
      for (ik::TimedConstraint& c : out.constraints)
        c.active = {map(c.active.start), map(c.active.end)};
      for (ik::BracketKey& b : brackets) b.time = map(b.time);
    }
  }
  ik::ConstraintEngineOptions engine;
  engine.fps = options.fps;
  engine.threads = options.threads;
  engine.split_parts = true;  // layers' constraints apart from those beneath (thesis 6.2)
  out.engine = ik::run_constraint_engine(rough_cut, out.constraints, brackets, engine);
  out.clip = out.engine.final_cut;
  return out;
}

}  // namespace shaker::script
