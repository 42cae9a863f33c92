#include "script/hold_placement.h"

#include "clip/hold.h"
#include "core/error.h"
#include "script/layer_clips.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::script {

namespace {

constexpr double kResumptionScale = 1.0;  // seconds the resumption's samples centre on

std::string action_text(const Script& script, int i) {
  return "action " + std::to_string(i + 1) + " ('" + script.actions[size_t(i)].action.motion_model +
         "')";
}

// What the hold keeps in the world: the first handle on the last bodypart of each held group
// (the palm of a held arm) nailed where it was at the instant, over the hold, moving only the
// held groups — the hand stays on the handle while the body beneath it turns. A performed
// action of its own, with the held action's model and style, timed by the hold's two ends.
PerformedAction held_points(const PerformedAction& a, const Clip& below, GroupSet groups,
                            const TimeInterval& span) {
  const CharacterModel& m = below.model();
  PerformedAction p;
  p.action = a.action;
  p.entry = a.entry;
  p.style = a.style;
  p.output.motion = a.output.motion;
  p.output.key_times = {{"hold", span.start}, {"release", span.end}};
  p.interval = p.window = span;
  p.groups = groups;
  Pose pose;
  below.pose(span.start, pose);
  for (int g = 0; g < m.group_count(); ++g) {
    if (!has_group(groups, g)) continue;
    const int b = m.group_members(g).back();
    for (const Handle& handle : m.handles()) {
      if (handle.bodypart != b) continue;
      motion::ActionInvariant nail;
      nail.name = handle.name + " held";
      nail.handle = {handle.name, b, handle.point};
      nail.point = world_point(m, pose, b, handle.point);
      nail.from = 0.0;
      nail.to = 1.0;
      nail.priority = 1;
      p.output.invariants.push_back(nail);
      break;
    }
  }
  return p;
}

}  // namespace

void place_hold(const Script& script, int index, const DirectorOptions& options, DirectorState& s) {
  const HoldSpec& h = script.holds.at(size_t(index));
  const int n = int(s.performance.actions.size());
  if (h.action < 0 || h.action >= n)
    throw Error("it holds action " + std::to_string(h.action + 1) + ", which the script lacks");
  if (h.until && (*h.until <= h.action || *h.until >= n))
    throw Error("hold-until: expected a later action, " + std::to_string(h.action + 2) + ".." +
                std::to_string(n) + ", found " + std::to_string(*h.until + 1));
  if (h.groups == kNoGroups) throw Error("it holds no bodypart-group");
  const PerformedAction& a = s.performance.actions[size_t(h.action)];
  const double canonical =
      entry_canonical(a, std::nullopt, h.at.empty() ? a.entry->achieve_goal : h.at);
  const double instant = frame_time(a.clock().seconds(canonical), options.fps);
  const CompositePtr below = s.performance.rough_cut;
  const double end = below->interval().end;
  const double release =
      h.until ? frame_time(s.performance.actions[size_t(*h.until)].window.end, options.fps) : end;
  if (release < instant + 1.0 / options.fps)
    throw Error("it would hold " + action_text(script, h.action) + "'s pose from " +
                format_number(instant) + " s to " + format_number(release) +
                " s, less than a frame");
  PlacedLayer placed;
  placed.groups = h.groups;
  placed.level = below->next_free_level(h.groups);
  placed.anchor = instant;
  placed.transition_in = {instant, instant};
  placed.body = {instant, release};
  placed.motion = make_hold(below, instant, placed.body);
  std::vector<CompositeSegment> segments;
  segments.emplace_back(placed.motion, h.groups, placed.level, placed.body, instant);
  placed.resumption = {release, release};
  if (release < end) {
    const double back = resumption_seconds(
        motion::choose_methods(*a.entry, a.style->style().transition, {}), *placed.motion, *below,
        h.groups, release, kResumptionScale, options.fps);
    placed.resumption = {release, release + back};
    segments.emplace_back(transition_clip(placed.motion, below, placed.resumption, h.groups),
                          h.groups, placed.level, placed.resumption, release);
  }
  yield_groups(s, h.groups, {instant, placed.resumption.end});
  s.performance.rough_cut = below->with_segments(segments);
  s.performance.layered.push_back(held_points(a, *below, h.groups, placed.body));
  s.holds.push_back(placed);
}

void place_holds(const Script& script, const DirectorOptions& options, DirectorState& s) {
  s.holds.clear();
  for (size_t k = 0; k < script.holds.size(); ++k) {
    try {
      place_hold(script, int(k), options, s);
    } catch (const Error& err) {
      throw Error("hold " + std::to_string(k + 1) + ": " + err.what());
    }
  }
}

}  // namespace shaker::script
