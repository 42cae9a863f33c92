#include "script/layer_handback.h"

#include "script/layer_clips.h"

namespace shaker::script {

namespace {

// The groups of the action's goals due within [from, to].
GroupSet goal_groups(const PerformedAction& a, double from, double to) {
  const CharacterModel& m = a.output.motion->model();
  GroupSet out = kNoGroups;
  for (const motion::ActionGoal& g : a.output.goals) {
    const double due = a.clock().seconds(g.canonical);
    if (due >= from && due <= to) out |= group_bit(m.bodypart(g.handle.bodypart).group);
  }
  return out;
}

// The stream action playing at t: the last whose transition in begins at or before it.
const HandbackStep& step_at(std::span<const HandbackStep> steps, double t) {
  size_t k = 0;
  for (size_t i = 0; i < steps.size(); ++i)
    if (steps[i].placed->transition_in.start <= t) k = i;
  return steps[k];
}

// Where the resumption of `b` from the layer's stream action `step` ends: with the transition
// into the action taking the groups back (the models timed it to reach that action's
// achieve-goal, where its goals on them begin), else sampled as a layer's resumption is.
double handback_end(const ScriptLayer& layer, const HandbackStep& step, const Clip& layered,
                    const Clip& below, const LayerHandback& b, const DirectorState& s, double fps) {
  const std::optional<TransitionRecord>& into = s.transitions[size_t(b.action)];
  const double u = b.resumption.start;
  if (into && into->interval.end > u) return into->interval.end;
  const PerformedAction& a = *step.action;
  const motion::TransitionMethods methods = motion::choose_methods(
      *a.entry, a.style->style().transition, layer.actions[size_t(a.stream_index)].transition);
  return u + resumption_seconds(methods, layered, below, b.groups, u,
                                step.placed->transition_in.duration(), fps);
}

}  // namespace

std::vector<LayerHandback> plan_handbacks(const ActorState& performance, int under, GroupSet groups,
                                          const TimeInterval& span) {
  std::vector<LayerHandback> out;
  GroupSet held = groups;
  for (size_t j = size_t(under) + 1; j < performance.actions.size() && held; ++j) {
    const PerformedAction& a = performance.actions[j];
    if (a.window.start <= span.start || a.window.start >= span.end) continue;
    const GroupSet taken = held & goal_groups(a, a.window.start, span.end);
    if (!taken) continue;
    out.push_back({int(j), taken, {a.window.start, a.window.start}});
    held &= ~taken;
  }
  return out;
}

void place_handbacks(const ScriptLayer& layer, const CompositePtr& below, GroupSet groups,
                     const TimeInterval& span, double fps, DirectorState& s,
                     std::span<const HandbackStep> steps) {
  const CompositePtr layered = s.performance.rough_cut;
  std::vector<CompositeSegment> segments;
  double from = span.start;
  GroupSet held = groups;
  for (LayerHandback b : plan_handbacks(s.performance, layer.spec.under, groups, span)) {
    const double u = b.resumption.start;
    const HandbackStep& step = step_at(steps, u);
    b.resumption.end = handback_end(layer, step, *layered, *below, b, s, fps);
    const int level = layered->next_free_level(b.groups);
    segments.emplace_back(transition_clip(layered, below, b.resumption, b.groups), b.groups, level,
                          b.resumption, u);
    if (span.end > b.resumption.end)
      segments.emplace_back(below, b.groups, level, TimeInterval{b.resumption.end, span.end},
                            b.resumption.end);
    // Its own again on the frame the resumption ends, where its goals on them are due.
    const double own = b.resumption.end - 0.5 / fps;
    yield_groups(s, held, {from, own});
    for (const HandbackStep& d : steps) d.action->yields.push_back({b.groups, {u, span.end}});
    held &= ~b.groups;
    from = own;
    step.placed->handbacks.push_back(b);
  }
  if (!segments.empty()) s.performance.rough_cut = layered->with_segments(segments);
  if (held && span.end > from) yield_groups(s, held, {from, span.end});
}

}  // namespace shaker::script
