#include "script/layer_handback.h"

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

}  // namespace shaker::script
