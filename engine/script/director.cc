#include "script/director.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "clip/pause.h"
#include "clip/time_warp.h"
#include "core/error.h"
#include "ik/mass_speed.h"
#include "ik/solver.h"
#include "motion/action_failed.h"
#include "motion/base_motion_blend.h"
#include "script/action_failure.h"
#include "script/hold_placement.h"
#include "script/layer_placement.h"
#include "script/tweak_cleanup.h"
#include "style/canonical_time.h"

namespace shaker::script {

namespace {

constexpr int kSpeedIterations = 4;
constexpr int kGoalTimeIterations = 3;
constexpr double kWaitBeforeExit = 1e-6;  // canonical time

std::string action_name(const Script& script, int i) {
  return "action " + std::to_string(i + 1) + " ('" + script.actions[size_t(i)].action.motion_model +
         "')";
}

double on_frame(double t, double fps) { return std::round(t * fps) / fps; }

bool same_start(const motion::ActionStart& a, const motion::ActionStart& b) {
  return a.time == b.time && a.frame.origin == b.frame.origin && a.frame.facing == b.frame.facing &&
         a.pose.root == b.pose.root &&
         std::memcmp(a.pose.rotations.data(), b.pose.rotations.data(), sizeof(a.pose.rotations)) ==
             0;
}

}  // namespace

double entry_canonical(const PerformedAction& a, const std::optional<double>& style_time,
                       const std::string& key_time) {
  if (style_time) return *style_time;
  const std::vector<KeyTime>& k = a.output.key_times;
  for (size_t i = 0; i < k.size(); ++i) {
    if (k[i].name == key_time) return double(i);
  }
  throw Error("motion model '" + a.entry->name + "' has no key-time '" + key_time + "'");
}

namespace {

// The rough-cut of the first `count` placed actions, each body cut where the next one's
// transition begins.
CompositePtr build_rough_cut(const CharacterModel& model, const DirectorState& s, size_t count) {
  std::vector<CompositeSegment> segments;
  for (size_t i = 0; i < count; ++i) {
    const PerformedAction& a = s.performance.actions[i];
    const double to = i + 1 < count ? s.performance.actions[i + 1].window.start : a.interval.end;
    if (s.transitions[i]) {
      // An interrupt (script_edits.h) may cut the transition itself.
      const TransitionRecord& t = *s.transitions[i];
      const TimeInterval played{t.interval.start, std::min(t.interval.end, to)};
      segments.emplace_back(t.clip, model.all_groups(), 0, played, played.start);
    }
    const double from = s.transitions[i] ? s.transitions[i]->interval.end : a.interval.start;
    if (to > from) {
      segments.emplace_back(a.output.motion, model.all_groups(), 0, TimeInterval{from, to}, from);
    }
  }
  return make_composite(model, std::move(segments));
}

// The largest mass speed over its limit of any group, frame to frame over the transition.
double peak_speed_ratio(const Clip& clip, const TimeInterval& i, std::span<const double> limits,
                        double fps) {
  std::vector<double> speed(clip.model().group_count());
  double worst = 0.0;
  const int frames = int(std::lround(i.duration() * fps));
  for (int f = 0; f < frames; ++f) {
    ik::mass_speed(clip, i.start + f / fps, 1.0 / fps, speed);
    for (size_t g = 0; g < speed.size(); ++g) worst = std::max(worst, speed[g] / limits[g]);
  }
  return worst;
}

// The successor's key-times with its prototype transition [first, `end_at`] scaled onto
// [start, start + seconds] and the rest shifted after it.
std::vector<KeyTime> retimed(std::span<const KeyTime> k, double end_at, double start,
                             double seconds) {
  std::vector<KeyTime> out(k.begin(), k.end());
  const double scale = seconds / (end_at - k.front().seconds);
  for (KeyTime& t : out) {
    t.seconds = t.seconds <= end_at ? start + (t.seconds - k.front().seconds) * scale
                                    : t.seconds + (start + seconds - end_at);
  }
  return out;
}

ClipPtr retime_motion(const ClipPtr& motion, std::span<const KeyTime> from,
                      std::span<const KeyTime> to, double end_at, double end_to) {
  std::vector<TimeWarpKey> keys;
  bool end_keyed = false;
  for (size_t k = 0; k < from.size(); ++k) {
    if (!end_keyed && from[k].seconds > end_at) {
      keys.push_back({end_at, end_to});
      end_keyed = true;
    }
    if (from[k].seconds == end_at) end_keyed = true;
    keys.push_back({from[k].seconds, to[k].seconds});
  }
  return make_time_warp(motion, std::move(keys));
}

// How long after its first key-time the last plant before `end_at` begins that follows a step
// (a plant starting after canonical 0); 0 when the prototype takes no step.
double last_strike(const motion::MotionModelOutput& out, double end_at) {
  double last = 0.0;
  for (const motion::ActionInvariant& inv : out.invariants) {
    if (!inv.plant || !(inv.from > 0.0)) continue;
    const double t = canonical_to_seconds(out.key_times, inv.from);
    if (t <= end_at + 1e-9) last = std::max(last, t - out.key_times.front().seconds);
  }
  return last;
}

void apply_pauses(std::vector<motion::Pause> pauses, double first_canonical, PerformedAction& a) {
  std::stable_sort(
      pauses.begin(), pauses.end(),
      [](const motion::Pause& x, const motion::Pause& y) { return x.canonical < y.canonical; });
  const double last = double(a.output.key_times.size()) - 1.0;
  double earlier = 0.0;
  const std::vector<KeyTime> unpaused = a.output.key_times;
  for (const motion::Pause& p : pauses) {
    if (p.canonical < first_canonical || p.canonical > last) {
      throw Error("pause at canonical time " + format_number(p.canonical) + ": expected " +
                  format_number(first_canonical) + ".." + format_number(last) +
                  (first_canonical > 0.0 ? " (after the transition into the action)" : ""));
    }
    const double instant = motion::ActionClock{unpaused, {}}.seconds(p.canonical) + earlier;
    a.output.motion = make_pause(a.output.motion, instant, p.seconds);
    earlier += p.seconds;
  }
  a.output.key_times = motion::paused_key_times(unpaused, pauses);
  a.pauses = std::move(pauses);
  a.interval = {a.output.key_times.front().seconds, a.output.key_times.back().seconds};
  a.window.end = a.interval.end;
}

// The actor at `t` with its feet where the predecessor's plants hold them (the constraint
// engine keys that frame exactly, a constraint switch): the rough-cut pose with the plants
// active at t enforced, so the successor's stance analysis starts from where the feet are, not
// from where the rough-cut's drifting feet are. Only the plants: the successor depends on the
// predecessor's other invariant values (a contact point) no more than through the rough-cut.
motion::ActionStart settled_start(const ActorModel& actor, const Clip& rough_cut,
                                  const PerformedAction& prev, double t) {
  motion::ActionStart start = action_start_at(actor, rough_cut, t);
  const CharacterModel& m = *actor.character;
  std::vector<motion::ActionInvariant> plants;
  for (const motion::ActionInvariant& inv : prev.output.invariants) {
    const std::optional<TimeInterval> when = active_seconds(prev, inv);
    if (inv.plant && when && when->start - 1e-9 <= t && t <= when->end + 1e-9)
      plants.push_back(inv);
  }
  std::vector<ik::ConstraintPtr> active;
  GroupSet groups = kNoGroups;
  for (const ik::TimedConstraint& c : motion::to_timed_constraints(m, plants, prev.clock())) {
    active.push_back(c.constraint);
    groups |= c.groups;
  }
  if (active.empty()) return start;
  const Pose reference = start.pose;
  ik::IkActor ik{actor.character, start.pose, &reference, ik::live_dofs(*actor.character, groups)};
  ik::Solver().solve(std::span(&ik, 1), active, t);
  start.pose = ik.pose;
  start.frame = motion::frame_of_pose(start.pose, actor.start.origin.y);
  return start;
}

}  // namespace

const FrozenPrefix* frozen_at(const std::vector<FrozenPrefix>& frozen, double t) {
  const FrozenPrefix* found = nullptr;
  for (const FrozenPrefix& f : frozen)
    if (f.from <= t + 1e-9) found = &f;
  return found;
}

double transition_start(const PerformedAction& p, double exit_offset, double fps) {
  const double exit = entry_canonical(p, p.style->style().transition.exit, p.entry->release_goal);
  return on_frame(p.clock().seconds(exit) + exit_offset, fps);
}

void clear(DirectorState& s) {
  s.performance = {};
  s.transitions.clear();
  s.layers.clear();
  s.holds.clear();
  s.placed_layers.clear();
  s.placed_holds.clear();
  s.final_cut.reset();
}

void execute_action(const Script& script, int i, motion::StyleLibrary& styles,
                    const motion::WorldView& world, const DirectorOptions& options,
                    DirectorState& s) {
  const ScriptAction& sa = script.actions[size_t(i)];
  const CharacterModel& model = *script.actor.character;
  motion::ActionStart start;
  if (i == 0) {
    start = action_start(script.actor, {});
  } else {
    const PerformedAction& prev = s.performance.actions[size_t(i - 1)];
    const double t = std::max(transition_start(prev, sa.exit_offset, options.fps),
                              sa.not_before ? on_frame(*sa.not_before, options.fps) : -HUGE_VAL);
    // A transition may begin within the one into its predecessor (an interrupt), not before.
    const double earliest = s.transitions[size_t(i - 1)]
                                ? s.transitions[size_t(i - 1)]->interval.start + 1.0 / options.fps
                                : prev.interval.start;
    // Within a microsecond: frame-rounded times at an interval's end compare equal.
    if (t < earliest - 1e-6 || t > prev.interval.end + 1e-6) {
      throw Error("the transition into it would begin at " + format_number(t) + " s, outside " +
                  action_name(script, i - 1) + "'s " + format_number(earliest) + ".." +
                  format_number(prev.interval.end) + " s (check exit-offset)");
    }
    // Re-synthesis: from t on, an action starts from the actor as the frozen final-cut shows it.
    const FrozenPrefix* frozen = frozen_at(s.frozen, t);
    start = frozen ? action_start_at(script.actor, *frozen->clip, t)
                   : settled_start(script.actor, *build_rough_cut(model, s, size_t(i)), prev, t);
  }
  const std::optional<double> goal_time =
      size_t(i) < s.goal_times.size() ? s.goal_times[size_t(i)] : std::nullopt;
  if (size_t(i) < s.executions.size()) {
    const Execution& e = s.executions[size_t(i)];
    if (e.action.action == sa.action && same_start(e.start, start) && e.goal_time == goal_time)
      return;
  }
  Execution e;
  e.action = sa;
  e.start = start;
  e.goal_time = goal_time;
  e.entry = &motion::motion_model_entry(sa.action.motion_model);
  e.style = styles.load(*e.entry, sa.action.style);
  motion::ActionInputs in{&model, e.style.get(), sa.action.settings, start,
                          &world, options.fps,   goal_time};
  e.output = e.entry->factory()->execute(in);
  s.executions.resize(std::max(s.executions.size(), size_t(i) + 1));
  s.executions[size_t(i)] = std::move(e);
  ++s.stats.executed;
}

namespace {

// Whether the action's key-times are the world's: a grasp of a body at the instant its model
// found the body there (a catch). Its transition may not move them.
bool world_timed(const motion::MotionModelOutput& out) {
  return out.grasp && !out.grasp->object.empty();
}

// The transition's seconds into a world-timed action: the model's own, so that its key-times
// stay where the world put them, when that is no faster than the transition needs (`needed`).
// Else the action cannot be in time: motion::ActionFailed.
double pinned_seconds(const PerformedAction& next, std::span<const KeyTime> raw, double end_at,
                      double needed, double fps) {
  const double own = end_at - raw.front().seconds;
  if (own + 0.5 / fps >= needed) return own;
  throw motion::ActionFailed(next.entry->name, "the transition into it needs " +
                                                   format_number(needed) + " s, but its " +
                                                   next.output.grasp->key_time + " is due " +
                                                   format_number(own) + " s after it begins");
}

// The transition from `from` (the predecessor) into the executed action `e`, starting at
// e.start.time: its methods, its duration (lengthened while a group would exceed its mass-speed
// limit under a method that promises to keep them), the successor retimed to it, and the clip.
TransitionRecord plan_transition(const ClipPtr& from, PerformedAction& next, const ScriptAction& sa,
                                 const DirectorOptions& options) {
  const CharacterModel& m = next.output.motion->model();
  const std::vector<KeyTime> raw = next.output.key_times;
  const double enter =
      entry_canonical(next, next.style->style().transition.enter, next.entry->achieve_goal);
  const double end_at = std::clamp(canonical_to_seconds(raw, enter) + sa.transition.enter_offset,
                                   raw.front().seconds + 1.0 / options.fps, raw.back().seconds);
  TransitionRecord r;
  r.methods = motion::choose_methods(*next.entry, next.style->style().transition, sa.transition);
  const std::vector<double> limits = motion::mass_speed_limits(m);
  motion::DurationInputs in;
  in.model = &m;
  in.groups = m.all_groups();
  in.start = next.start.pose;
  next.output.motion->pose(end_at, in.end);
  next.output.motion->pose(raw.front().seconds, in.proto_start);
  in.proto_seconds = end_at - raw.front().seconds;
  in.limits = limits;
  in.fps = options.fps;
  r.timing = motion::transition_duration(in, r.methods);
  r.shapes = motion::transition_shapes(m, r.methods, in.start, in.proto_start);
  const bool keep_limits =
      !r.methods.seconds && (r.methods.duration == TransitionDuration::kFastAsPossible ||
                             r.methods.resolve == TransitionResolve::kFastestLegal);
  const ClipPtr executed = next.output.motion;
  r.steps_seconds = last_strike(next.output, end_at);
  // An explicit duration is honoured even when it hurries the steps.
  double seconds = r.methods.seconds
                       ? r.timing.seconds
                       : std::max(r.timing.seconds,
                                  std::ceil(r.steps_seconds * options.fps - 1e-9) / options.fps);
  const bool pinned = world_timed(next.output);
  if (pinned) seconds = pinned_seconds(next, raw, end_at, seconds, options.fps);
  for (int iteration = 0;; ++iteration) {
    const double t0 = next.start.time;
    next.output.key_times = retimed(raw, end_at, t0, seconds);
    next.output.motion = retime_motion(executed, raw, next.output.key_times, end_at, t0 + seconds);
    TransitionSpec spec;
    spec.from = from;
    spec.to = next.output.motion;
    spec.interval = {t0, t0 + seconds};
    spec.groups = m.all_groups();
    spec.shapes = r.shapes;
    r.clip = make_transition(std::move(spec));
    r.interval = {t0, t0 + seconds};
    r.peak_speed_ratio = peak_speed_ratio(*r.clip, r.interval, limits, options.fps);
    if (pinned || !keep_limits || r.peak_speed_ratio <= 1.0 || iteration == kSpeedIterations) break;
    seconds = std::ceil(seconds * r.peak_speed_ratio * options.fps - 1e-9) / options.fps;
  }
  r.timing.seconds = seconds;
  return r;
}

// The pauses of placed action `a` (index i, `unpaused` before any pause): the script's, then
// the waits a scene's `after` puts in — at its first pose until its own not_before when it is
// the first action, at its exit until its successor's not_before. A wait under half a frame is
// none.
void apply_all_pauses(const Script& script, int i, double first_pause, double fps,
                      const PerformedAction& unpaused, PerformedAction& a) {
  const ScriptAction& own = script.actions[size_t(i)];
  std::vector<motion::Pause> pauses = own.pauses;
  if (i == 0 && own.not_before) {
    const double wait = on_frame(*own.not_before, fps) - unpaused.interval.start;
    if (wait > 0.5 / fps) pauses.push_back({0.0, wait});
  }
  if (!pauses.empty()) apply_pauses(pauses, first_pause, a);
  if (size_t(i) + 1 >= script.actions.size()) return;
  const ScriptAction& next = script.actions[size_t(i) + 1];
  if (!next.not_before) return;
  const double wait = on_frame(*next.not_before, fps) - transition_start(a, next.exit_offset, fps);
  if (wait <= 0.5 / fps) return;
  // Just before the exit, so that what ends there (a gaze held until the release) holds on
  // through the wait rather than letting go at its start.
  const double exit = entry_canonical(a, a.style->style().transition.exit, a.entry->release_goal);
  pauses.push_back({std::max(exit - kWaitBeforeExit, first_pause), wait});
  a = unpaused;
  apply_pauses(std::move(pauses), first_pause, a);
}

// Whether placed action i aims at another actor's handle and was executed reading it at another
// time than its goal is now due; records the time to read it at when so.
bool retarget(const Script& script, int i, const DirectorOptions& options, DirectorState& s) {
  bool moving = false;
  for (const motion::ParameterSetting& p : script.actions[size_t(i)].action.settings)
    moving = moving || p.value.target.kind == motion::TargetRef::Kind::kActorHandle;
  if (!moving) return false;
  const PerformedAction& a = s.performance.actions[size_t(i)];
  const double due = a.clock().seconds(entry_canonical(a, std::nullopt, a.entry->achieve_goal));
  s.goal_times.resize(std::max(s.goal_times.size(), size_t(i) + 1));
  std::optional<double>& read = s.goal_times[size_t(i)];
  if (read && std::abs(*read - due) <= 0.5 / options.fps) return false;
  read = due;
  return true;
}

}  // namespace

void place_action(const Script& script, int i, const DirectorOptions& options, DirectorState& s) {
  const Execution& e = s.executions.at(size_t(i));
  const ScriptAction& sa = script.actions[size_t(i)];
  s.performance.actions.resize(size_t(i));
  s.transitions.resize(size_t(i));
  PerformedAction a;
  a.action = sa.action;
  a.entry = e.entry;
  a.style = e.style;
  a.start = e.start;
  a.output = e.output;
  std::optional<TransitionRecord> transition;
  double first_pause = 0.0;
  if (i > 0) {
    // From the predecessor's motion; from the transition into it as it plays when that is still
    // playing (an interrupt); from the frozen final-cut in a re-synthesis, the actor as shown.
    const std::optional<TransitionRecord>& into = s.transitions[size_t(i - 1)];
    ClipPtr from = s.performance.actions[size_t(i - 1)].output.motion;
    if (const FrozenPrefix* frozen = frozen_at(s.frozen, e.start.time))
      from = frozen->clip;
    else if (into && e.start.time < into->interval.end)
      from = build_rough_cut(*script.actor.character, s, size_t(i));
    transition = plan_transition(from, a, sa, options);
    first_pause = seconds_to_canonical(a.output.key_times, transition->interval.end);
  }
  a.interval = {a.output.key_times.front().seconds, a.output.key_times.back().seconds};
  a.window = a.interval;
  const std::optional<double> successor_not_before = size_t(i) + 1 < script.actions.size()
                                                         ? script.actions[size_t(i) + 1].not_before
                                                         : std::nullopt;
  apply_all_pauses(script, i, first_pause, options.fps, PerformedAction(a), a);
  s.executions[size_t(i)].successor_not_before = successor_not_before;
  if (i > 0) s.performance.actions[size_t(i - 1)].window.end = a.window.start;
  s.performance.actions.push_back(std::move(a));
  s.transitions.push_back(std::move(transition));
  s.performance.rough_cut =
      build_rough_cut(*script.actor.character, s, s.performance.actions.size());
  ++s.stats.placed;
}

void solve(const Script& script, const DirectorOptions& options, DirectorState& s) {
  FinalCutOptions o;
  o.fps = options.fps;
  o.threads = options.threads;
  s.final_cut.reset();  // a failure leaves none
  s.tweaked.clear();
  if (script.tweaks.empty()) {
    s.final_cut = solve_final_cut(script.actor, s.performance, o);
  } else {
    const CleanupAdditions added =
        tweak_cleanup(script.actor, s.performance, script.tweaks, options.fps);
    s.final_cut = solve_final_cut(script.actor, s.performance, o, &added);
  }
  s.tweaked = script.tweaks;
  ++s.stats.solved;
}

bool place_script(const Script& script, motion::StyleLibrary& styles,
                  const motion::WorldView& world, DirectorState& s,
                  const DirectorOptions& options) {
  if (script.actions.empty()) throw Error("the script has no action");
  if (!script.actor.character) throw Error("actor '" + script.actor.name + "' has no character");
  const size_t n = script.actions.size();
  bool replaced = false;  // an earlier action was placed anew: every later one follows
  for (size_t i = 0; i < n; ++i) {
    try {
      const int executed = s.stats.executed;
      execute_action(script, int(i), styles, world, options, s);
      std::optional<double> successor_not_before;
      if (i + 1 < n) successor_not_before = script.actions[i + 1].not_before;
      const bool current = !replaced && s.stats.executed == executed &&
                           i < s.performance.actions.size() &&
                           s.executions[i].action == script.actions[i] &&
                           s.executions[i].successor_not_before == successor_not_before;
      if (current) continue;
      place_action(script, int(i), options, s);
      s.executions[i].action = script.actions[i];
      replaced = true;
      for (int k = 0; k < kGoalTimeIterations && retarget(script, int(i), options, s); ++k) {
        execute_action(script, int(i), styles, world, options, s);
        place_action(script, int(i), options, s);
        s.executions[i].action = script.actions[i];
      }
    } catch (const motion::ActionFailed& err) {
      clear(s);  // well-formed but unmeetable: the scene's loop may answer it
      throw ActionFailure(script.actor.name, int(i), err.model(),
                          action_name(script, int(i)) + ": " + err.what());
    } catch (const Error& err) {
      clear(s);
      throw Error(action_name(script, int(i)) + ": " + err.what());
    }
  }
  if (s.performance.actions.size() > n) {
    s.performance.actions.resize(n);
    s.transitions.resize(n);
    s.performance.actions.back().window.end = s.performance.actions.back().interval.end;
    s.performance.rough_cut = build_rough_cut(*script.actor.character, s, n);
    replaced = true;
  }
  const bool stacked =
      !script.layers.empty() || !s.layers.empty() || !script.holds.empty() || !s.holds.empty();
  const bool stack_current =
      !replaced && script.layers == s.placed_layers && script.holds == s.placed_holds;
  if (stacked && !stack_current) {
    // Layers go on after everything beneath them (thesis 7.1.2), onto level 0 alone; holds last.
    try {
      s.performance.rough_cut = build_rough_cut(*script.actor.character, s, n);
      place_layers(script, styles, world, options, s);
      place_holds(script, options, s);
    } catch (const Error&) {
      clear(s);
      throw;
    }
    s.placed_layers = script.layers;
    s.placed_holds = script.holds;
    replaced = true;
  }
  return replaced;
}

void direct(const Script& script, motion::StyleLibrary& styles, const motion::WorldView& world,
            DirectorState& s, const DirectorOptions& options) {
  s.stats = {};
  const bool placed = place_script(script, styles, world, s, options);
  if (!placed && s.final_cut && s.tweaked == script.tweaks) return;
  solve(script, options, s);
}

void set_invariant_point(DirectorState& s, int index, std::string_view name, const Vec3& point) {
  if (index < 0 || size_t(index) >= s.performance.actions.size())
    throw Error("no placed action " + std::to_string(index + 1));
  for (motion::ActionInvariant& inv : s.performance.actions[size_t(index)].output.invariants) {
    if (inv.name != name) continue;
    inv.point = point;
    s.final_cut.reset();
    return;
  }
  throw Error("action " + std::to_string(index + 1) + " has no invariant '" + std::string(name) +
              "'");
}

}  // namespace shaker::script
