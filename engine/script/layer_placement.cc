#include "script/layer_placement.h"

#include <algorithm>
#include <cmath>

#include "clip/mix.h"
#include "clip/transition.h"
#include "core/error.h"
#include "script/layer_clips.h"
#include "script/layer_handback.h"
#include "script/script_edits.h"
#include "skeleton/forward_kinematics.h"
#include "style/canonical_time.h"

namespace shaker::script {

namespace {

constexpr int kGoalIterations = 4;
constexpr int kMinResumptionFrames = 6;
constexpr int kRefineSteps = 10;  // per frame, for an optimised start

double underlying_canonical(const LayerStart& s, const PerformedAction& under) {
  const std::vector<KeyTime>& k = under.output.key_times;
  if (s.key_time.empty()) {
    const double last = double(k.size()) - 1.0;
    if (s.value > last)
      throw Error("start: canonical time " + format_number(s.value) + " is past " +
                  under.entry->name + "'s last, " + format_number(last));
    return s.value;
  }
  std::vector<std::string> names;
  for (size_t i = 0; i < k.size(); ++i) {
    if (k[i].name == s.key_time) return double(i);
    names.push_back(k[i].name);
  }
  throw Error("start: " + under.entry->name + " has no key-time '" + s.key_time + "'" +
              did_you_mean(s.key_time, names));
}

Vec3 handle_point(const Clip& clip, const Handle& h, double t) {
  Pose p;
  clip.pose(t, p);
  return world_point(clip.model(), p, h.bodypart, h.point);
}

// The frame nearest the time in the underlying action's window that minimises `cost`, searched
// a tenth of a frame apart (a walking head bobs between frames), the first of equals.
template <typename Cost>
double best_frame(const PerformedAction& under, double fps, Cost cost) {
  const double step = 1.0 / (fps * kRefineSteps);
  const int first = int(std::ceil(under.window.start / step - 1e-9));
  const int last = int(std::floor(under.window.end / step + 1e-9));
  double best = HUGE_VAL, at = first * step;
  for (int k = first; k <= last; ++k) {
    const double c = cost(k * step);
    if (c < best) best = c, at = k * step;
  }
  return frame_time(at, fps);
}

// One setting's positions moved from the underlying action's frame into the layer's own.
void reframe(const motion::ParameterDecl& d, const motion::ActorFrame& from,
             const motion::ActorFrame& to, motion::ParameterValue& v) {
  auto point = [&](const Vec3& p) { return to.to_local(from.to_world(p)); };
  const Quat turn = glm::inverse(to.rotation()) * from.rotation();
  switch (d.type) {
    case motion::ParameterType::kPosition:
      v.vector = point(v.vector);
      break;
    case motion::ParameterType::kDirection:
      v.vector = turn * v.vector;
      break;
    case motion::ParameterType::kPath:
      for (Vec3& p : v.path) p = point(p), p.y = 0.0;
      break;
    case motion::ParameterType::kTarget:
      if (v.target.kind == motion::TargetRef::Kind::kPoint) v.target.point = point(v.target.point);
      break;
    default:
      break;
  }
}

struct LayerExecution {
  motion::PreparedStylePtr style;
  const motion::MotionModelEntry* entry = nullptr;
  motion::ActionStart start;
  motion::MotionModelOutput output;
};

// The actor's frame at `goal` as the layered action, which executes as if the body beneath it
// stood still from `t0`, has to read its positions: where the underlying motion carries the body
// by the goal (raised with its root, for a layer on a jump).
motion::ActorFrame frame_at_goal(const Clip& below, double t0, double goal, double floor) {
  Pose p0, p1;
  below.pose(t0, p0);
  below.pose(goal, p1);
  motion::ActorFrame f = motion::frame_of_pose(p1, floor);
  f.origin.y += p1.root.y - p0.root.y;
  return f;
}

// The model placed its goals and invariants in the world as if the body stood still at its start
// frame; the body is at `moving` by the goal, so they go where `moving` carries them.
void carry_outputs(const motion::ActorFrame& start, const motion::ActorFrame& moving,
                   motion::MotionModelOutput& out) {
  const Quat turn = moving.rotation() * glm::inverse(start.rotation());
  auto carry = [&](const Vec3& p) { return moving.to_world(start.to_local(p)); };
  for (motion::ActionGoal& g : out.goals) g.target = carry(g.target);
  for (motion::ActionInvariant& inv : out.invariants) {
    inv.point = carry(inv.point);
    inv.orientation = turn * inv.orientation;
  }
}

LayerExecution execute_layered(const Script& script, const ScriptAction& sa,
                               const PerformedAction& under, double t0, double goal,
                               motion::StyleLibrary& styles, const motion::WorldView& world,
                               const DirectorOptions& options, DirectorState& s) {
  LayerExecution e;
  e.entry = &motion::motion_model_entry(sa.action.motion_model);
  e.style = styles.load(*e.entry, sa.action.style);
  const Clip& below = *s.performance.rough_cut;
  e.start = action_start_at(script.actor, below, t0);
  const motion::ActorFrame moving = frame_at_goal(below, t0, goal, script.actor.start.origin.y);
  std::vector<motion::ParameterSetting> settings = sa.action.settings;
  for (motion::ParameterSetting& p : settings) {
    const motion::ParameterDecl* d = motion::find_decl(e.entry->parameters, p.name);
    if (!d) continue;
    reframe(*d, under.start.frame, moving, p.value);
    // A body or another actor's handle, read where it is at the goal, as a point in the frame
    // the layered action reads (a missing one is left for the model to report).
    motion::TargetRef& ref = p.value.target;
    if (d->type != motion::ParameterType::kTarget || ref.kind == motion::TargetRef::Kind::kPoint)
      continue;
    const std::optional<Vec3> at = ref.kind == motion::TargetRef::Kind::kRigidBody
                                       ? world.rigid_body(ref.entity, goal)
                                       : world.actor_handle(ref.entity, ref.handle, goal);
    if (at) ref = {motion::TargetRef::Kind::kPoint, moving.to_local(*at), "", ""};
  }
  const motion::ActionInputs in{
      script.actor.character, e.style.get(), settings, e.start, &world, options.fps, std::nullopt};
  e.output = e.entry->factory()->execute(in);
  carry_outputs(e.start.frame, moving, e.output);
  ++s.stats.executed;
  return e;
}

double achieve_seconds(const LayerExecution& e) {
  PerformedAction a;
  a.entry = e.entry;
  a.style = e.style;
  a.output = e.output;
  return a.clock().seconds(
      entry_canonical(a, e.style->style().transition.enter, e.entry->achieve_goal));
}

// The layer's groups combined with the composite beneath: replace and blend through one
// blend-mix, differential through a second, each over the groups it covers.
struct Combined {
  ClipPtr blend, differential;
  GroupSet blend_groups = kNoGroups, differential_groups = kNoGroups;
};

Combined combine(const CompositePtr& below, const ClipPtr& layer,
                 const std::vector<LayerGroup>& groups, double reference) {
  const CharacterModel& m = below->model();
  std::vector<double> wb(size_t(m.group_count()), 0.0), wd = wb;
  Combined c;
  for (const LayerGroup& g : groups) {
    if (!(g.weight > 0.0)) continue;
    const bool diff = g.combination == LayerCombination::kDifferential;
    (diff ? wd : wb)[size_t(g.group)] = g.weight;
    (diff ? c.differential_groups : c.blend_groups) |= group_bit(g.group);
  }
  if (c.blend_groups) c.blend = make_mix(below, layer, wb);
  if (c.differential_groups) {
    MixOptions o;
    o.mode = MixMode::kDifferential;
    o.reference_time = reference;
    c.differential = make_mix(c.blend ? c.blend : ClipPtr(below), layer, wd, o);
  }
  return c;
}

// The layer's clip over all its groups: the differential mix reads the blend-mix when both are
// there, so it holds every group.
ClipPtr combined_clip(const Combined& c) { return c.differential ? c.differential : c.blend; }

// The layered action's start: its anchor, or for a goal-positioned one the start that puts its
// goal there, re-executing until the start stops moving. `below` is the composite beneath the
// layer, on which the start method reads the underlying motion, on `timeline`'s (the action
// beneath); its positions are in `under`'s frame (the action it was layered on).
LayerExecution execute_at_anchor(const Script& script, const LayerStart& start,
                                 const ScriptAction& sa, const PerformedAction& under,
                                 const PerformedAction& timeline, const Clip& below,
                                 motion::StyleLibrary& styles, const motion::WorldView& world,
                                 const DirectorOptions& options, DirectorState& s, double& anchor) {
  LayerSpec spec;
  spec.start = start;
  anchor = layer_anchor(spec, timeline, below, options.fps);
  const bool goal_anchor = start.anchor == LayerAnchor::kGoal;
  double t0 = anchor;
  LayerExecution e = execute_layered(script, sa, under, t0, t0, styles, world, options, s);
  for (int k = 0; k < kGoalIterations; ++k) {
    const double lead = frame_time(achieve_seconds(e), options.fps) - t0;
    const double next = goal_anchor ? anchor - lead : t0;
    if (next < 0.0)
      throw Error("its goal at " + format_number(anchor) + " s would need it to begin at " +
                  format_number(next) + " s, before the animation does");
    if (k > 0 && next == t0) break;
    t0 = next;
    e = execute_layered(script, sa, under, t0, t0 + lead, styles, world, options, s);
    if (!goal_anchor) break;
  }
  return e;
}

// One action of a layer's stream as placed: what it performed, its spans, and its motion
// combined with the composite beneath.
struct StreamStep {
  PerformedAction action;
  PlacedLayer placed;
  Combined combined;
};

// The start method of stream action k: the layer's for the first; for a later one its own, else
// a segue at its predecessor's release-goal.
LayerStart step_start(const ScriptLayer& layer, size_t k, const std::vector<StreamStep>& done) {
  if (k == 0) return layer.spec.start;
  if (layer.actions[k].layer_start) return *layer.actions[k].layer_start;
  LayerStart segue;
  segue.time = LayerTime::kAbsolute;
  segue.value = done.back().placed.body.end;
  return segue;
}

// The body segments of a placed step over `span`, one per combination it uses.
void add_body(const StreamStep& step, const TimeInterval& span,
              std::vector<CompositeSegment>& out) {
  const Combined& c = step.combined;
  for (const auto& [clip, set] :
       {std::pair{c.blend, c.blend_groups}, std::pair{c.differential, c.differential_groups}}) {
    if (set && span.end > span.start)
      out.emplace_back(clip, set, step.placed.level, span, step.placed.body.start);
  }
}

// Stream action k executed and timed on the layer's level: the transition into it from the
// composite beneath, or — when it begins before its predecessor's resumption would end — from
// its predecessor, whose body then plays on until it begins and which resumes nothing.
StreamStep place_step(const Script& script, int layer_index, size_t k,
                      const std::vector<LayerGroup>& granted, const CompositePtr& below, int level,
                      motion::StyleLibrary& styles, const motion::WorldView& world,
                      const DirectorOptions& options, DirectorState& s,
                      std::vector<StreamStep>& done) {
  const ScriptLayer& layer = script.layers[size_t(layer_index)];
  const ScriptAction& sa = layer.actions[k];
  const PerformedAction& under = s.performance.actions[size_t(layer.spec.under)];
  // A later action's own start reads the action beneath as its predecessor lets go: the layer
  // has moved onto the next when the one it was layered on ended first (layer_handback.h).
  const PerformedAction& timeline =
      k > 0 && sa.layer_start
          ? s.performance
                .actions[size_t(current_action(s.performance, done.back().placed.body.end))]
          : under;
  StreamStep step;
  const LayerExecution e =
      execute_at_anchor(script, step_start(layer, k, done), sa, under, timeline, *below, styles,
                        world, options, s, step.placed.anchor);
  PerformedAction& a = step.action;
  a.action = sa.action;
  a.entry = e.entry;
  a.style = e.style;
  a.start = e.start;
  a.output = e.output;
  a.groups = taken_groups(granted);
  a.layer = layer_index;
  a.stream_index = int(k);
  a.interval = {a.output.key_times.front().seconds, a.output.key_times.back().seconds};
  const double t0 = e.start.time;
  const double t_in = std::max(t0, frame_time(achieve_seconds(e), options.fps));
  const double t_out =
      std::max(t_in, frame_time(a.clock().seconds(entry_canonical(
                                    a, e.style->style().transition.exit, e.entry->release_goal)),
                                options.fps));
  if (!done.empty() && t0 < done.back().placed.body.end)
    throw Error("its action " + std::to_string(k + 1) + " ('" + sa.action.motion_model +
                "') would begin at " + format_number(t0) + " s, before action " +
                std::to_string(k) + " lets go at " + format_number(done.back().placed.body.end) +
                " s");
  PlacedLayer& placed = step.placed;
  placed.groups = a.groups;
  placed.level = level;
  placed.motion = a.output.motion;
  a.window = {t0, t_out};
  // Its invariants hold until the resumption begins (thesis 6.2.3.3: it lets go of them there).
  if (placed.groups == kNoGroups) return step;
  step.combined = combine(below, a.output.motion, granted, t0);
  const ClipPtr layered = combined_clip(step.combined);
  const double back = resumption_seconds(
      motion::choose_methods(*e.entry, e.style->style().transition, sa.transition), *layered,
      *below, placed.groups, t_out, t_in - t0, options.fps);
  placed.transition_in = {t0, t_in};
  placed.body = {t_in, t_out};
  placed.resumption = {t_out, t_out + back};
  std::vector<CompositeSegment> segments;
  ClipPtr from = below;
  if (!done.empty() && t0 < done.back().placed.resumption.end) {
    StreamStep& prev = done.back();
    add_body(prev, {prev.placed.body.end, t0}, segments);
    prev.placed.body.end = t0;
    prev.placed.resumption = {t0, t0};
    from = combined_clip(prev.combined);
  } else if (!done.empty()) {
    const PlacedLayer& p = done.back().placed;
    segments.emplace_back(
        transition_clip(combined_clip(done.back().combined), below, p.resumption, p.groups),
        p.groups, level, p.resumption, p.resumption.start);
  }
  if (t_in > t0)
    segments.emplace_back(transition_clip(from, layered, placed.transition_in, placed.groups),
                          placed.groups, level, placed.transition_in, t0);
  add_body(step, placed.body, segments);
  s.performance.rough_cut = s.performance.rough_cut->with_segments(segments);
  return step;
}

}  // namespace

ClipPtr transition_clip(ClipPtr from, ClipPtr to, const TimeInterval& i, GroupSet groups) {
  TransitionSpec spec;
  spec.from = std::move(from);
  spec.to = std::move(to);
  spec.interval = i;
  spec.groups = groups;
  spec.shapes.fill(TransitionShape::kBlend);
  spec.from_source = i;  // both sides play on in real time
  return make_transition(std::move(spec));
}

double resumption_seconds(const motion::TransitionMethods& methods, const Clip& layer,
                          const Clip& below, GroupSet groups, double t, double in_seconds,
                          double fps) {
  const CharacterModel& m = below.model();
  if (methods.seconds) return std::max(1.0, std::round(*methods.seconds * fps)) / fps;
  const std::vector<double> limits = motion::mass_speed_limits(m);
  motion::DurationInputs in;
  in.model = &m;
  in.groups = groups;
  layer.pose(t, in.start);
  below.pose(t, in.proto_start);
  in.limits = limits;
  in.fps = fps;
  const int first = std::max(kMinResumptionFrames, int(std::lround(0.5 * in_seconds * fps)));
  const int last = std::max(first, int(std::lround(2.0 * in_seconds * fps)));
  double best = HUGE_VAL, seconds = first / fps;
  for (int f = first; f <= last; ++f) {
    in.proto_seconds = f / fps;
    below.pose(t + in.proto_seconds, in.end);
    const double miss = std::abs(motion::transition_duration(in, methods).seconds - f / fps);
    if (miss < best) best = miss, seconds = f / fps;
  }
  return seconds;
}

void yield_groups(DirectorState& s, GroupSet groups, const TimeInterval& span) {
  for (PerformedAction& a : s.performance.actions) {
    if (a.window.end > span.start && a.window.start < span.end) a.yields.push_back({groups, span});
  }
  for (PerformedAction& a : s.performance.layered) {
    if (a.window.end > span.start && a.window.start < span.end) a.yields.push_back({groups, span});
  }
}

double layer_anchor(const LayerSpec& layer, const PerformedAction& under, const Clip& below,
                    double fps) {
  const LayerStart& s = layer.start;
  const CharacterModel& m = below.model();
  switch (s.time) {
    case LayerTime::kOffset:
      return frame_time(under.start.time + s.value, fps);
    case LayerTime::kCanonical:
      return frame_time(under.clock().seconds(underlying_canonical(s, under)), fps);
    case LayerTime::kAbsolute:
      return frame_time(s.value, fps);
    case LayerTime::kClosestApproach: {
      const Handle& h = m.handle(s.handle);
      const Vec3 target = under.start.frame.to_world(s.target);
      return best_frame(under, fps,
                        [&](double t) { return glm::length(handle_point(below, h, t) - target); });
    }
    case LayerTime::kLeastVelocity: {
      const Handle& h = m.handle(s.handle);
      return best_frame(under, fps, [&](double t) {
        return glm::length(handle_point(below, h, t + 0.5 / fps) -
                           handle_point(below, h, t - 0.5 / fps));
      });
    }
  }
  return 0.0;
}

void place_layer(const Script& script, int index, motion::StyleLibrary& styles,
                 const motion::WorldView& world, const DirectorOptions& options, DirectorState& s) {
  const ScriptLayer& layer = script.layers.at(size_t(index));
  if (layer.actions.empty()) throw Error("the layer has no action");
  if (layer.spec.under < 0 || size_t(layer.spec.under) >= s.performance.actions.size())
    throw Error("it is layered on action " + std::to_string(layer.spec.under + 1) +
                ", which the script lacks (it has " + std::to_string(s.performance.actions.size()) +
                ")");
  const PerformedAction& under = s.performance.actions[size_t(layer.spec.under)];
  const std::vector<LayerGroup> granted =
      granted_groups(layer.spec, under.style->style(), *script.actor.character);
  const GroupSet groups = taken_groups(granted);
  const CompositePtr below = s.performance.rough_cut;
  const int level = below->next_free_level(groups);
  std::vector<StreamStep> done;
  for (size_t k = 0; k < layer.actions.size(); ++k)
    done.push_back(
        place_step(script, index, k, granted, below, level, styles, world, options, s, done));
  if (groups != kNoGroups) {
    const PlacedLayer& last = done.back().placed;
    s.performance.rough_cut = s.performance.rough_cut->with_segment(
        {transition_clip(combined_clip(done.back().combined), below, last.resumption, groups),
         groups, level, last.resumption, last.resumption.start});
    std::vector<HandbackStep> steps;
    for (StreamStep& d : done) steps.push_back({&d.action, &d.placed});
    place_handbacks(layer, below, groups,
                    {done.front().placed.transition_in.start, last.resumption.end}, options.fps, s,
                    steps);
  }
  for (StreamStep& step : done) {
    step.placed.under = current_action(s.performance, step.placed.body.end);
    // Its groups keyed back to the rough-cut where its resumption ends, if it has one.
    if (groups != kNoGroups && step.placed.resumption.duration() > 0.0)
      step.action.handover_keys = {step.placed.resumption.end};
    step.action.output.motion = s.performance.rough_cut;
    s.performance.layered.push_back(std::move(step.action));
    s.layers.push_back(step.placed);
    ++s.stats.placed;
  }
}

void place_layers(const Script& script, motion::StyleLibrary& styles,
                  const motion::WorldView& world, const DirectorOptions& options,
                  DirectorState& s) {
  s.layers.clear();
  s.performance.layered.clear();
  for (PerformedAction& a : s.performance.actions) a.yields.clear();
  for (size_t k = 0; k < script.layers.size(); ++k) {
    try {
      place_layer(script, int(k), styles, world, options, s);
    } catch (const Error& err) {
      const std::vector<ScriptAction>& acts = script.layers[k].actions;
      throw Error("layer " + std::to_string(k + 1) +
                  (acts.empty() ? "" : " ('" + acts.front().action.motion_model + "')") + ": " +
                  err.what());
    }
  }
}

}  // namespace shaker::script
