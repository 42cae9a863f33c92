#include "script/resynthesis.h"

#include <algorithm>
#include <cmath>

#include "clip/composite.h"
#include "clip/transition.h"
#include "core/error.h"
#include "ik/kinematics.h"
#include "script/tweak_cleanup.h"
#include "skeleton/dofs.h"

namespace shaker::script {

namespace {

// A time this close to a frame is on it (frame times are sums of 1/fps).
constexpr double kOnFrame = 1e-6;
// A constraint row within this (m, rad) at the frozen pose holds there.
constexpr double kFrozenSlack = 1e-3;

// The duration of the transition the placed performance begins at `t`, else kBoundaryBlend;
// at most what is left after t.
double blend_at(const DirectorState& s, double t, double end, double fps) {
  double blend = kBoundaryBlend;
  for (const std::optional<TransitionRecord>& r : s.transitions)
    if (r && std::abs(r->interval.start - t) < kOnFrame) blend = r->interval.duration();
  return std::max(1.0 / fps, std::min(blend, end - t));
}

// The largest row of the constraint's residual at the pose `fk` holds.
double largest_row(const ik::Constraint& c, const ik::Kinematics& fk, double t) {
  std::vector<int> columns(size_t(fk.model().dof_count()));
  for (size_t i = 0; i < columns.size(); ++i) columns[i] = int(i);
  const ik::Kinematics* actors[] = {&fk};
  const int* cols[] = {columns.data()};
  std::vector<double> rows(size_t(c.rows()));
  c.evaluate({actors, cols, t}, rows, {});
  double worst = 0.0;
  for (const double r : rows) worst = std::max(worst, std::abs(r));
  return worst;
}

// The script's tweaks over the future (tweak_cleanup.h): their warps on the rough-cut, their
// keys and nails from the end of the boundary blend on. A time adjustment would move the
// future against the frozen past, so a script with one is refused.
ClipPtr tweaks_from(const Script& script, const DirectorState& s, double blend_end,
                    const DirectorOptions& options, std::vector<ik::TimedConstraint>& out) {
  CleanupAdditions add = tweak_cleanup(script.actor, s.performance, script.tweaks, options.fps);
  if (add.to_final_time)
    throw Error(
        "re-synthesis: the script's time adjustments (tweak kind 'time') cannot be "
        "re-synthesised; remove them or the trigger");
  for (ik::TimedConstraint& c : add.constraints) {
    if (c.active.end < blend_end) continue;
    c.active.start = std::max(c.active.start, blend_end);
    out.push_back(std::move(c));
  }
  return add.rough_cut;
}

}  // namespace

int frozen_frames(const SampledPrimitive& cut, double t) {
  const SampledFrames& f = cut.frames();
  const double at = (t - f.start) * f.fps;
  if (!std::isfinite(t) || at < -kOnFrame || std::abs(at - std::round(at)) > kOnFrame * f.fps)
    throw Error("re-synthesis at " + format_number(t) + " s: expected a frame time of the " +
                format_number(f.fps) + " fps final-cut at or after " + format_number(f.start) +
                " s");
  return int(std::lround(at));
}

ClipPtr boundary_cut(const ClipPtr& frozen, const ClipPtr& rough_cut, double t, double blend) {
  const CharacterModel& m = rough_cut->model();
  const double end = rough_cut->interval().end;
  TransitionSpec spec;
  spec.from = frozen;
  spec.to = rough_cut;
  spec.interval = {t, t + blend};
  spec.groups = m.all_groups();
  // The old final-cut playing on, blended into the new rough-cut: the motion leaves t as the old
  // one was moving — a warp of the frozen pose alone would leave with the rough-cut's velocity,
  // a turn at t wherever the old clean-up was bending a hand onto a goal (a pop of 3.4). Past
  // its last frame, which a blend would hold back, its pose is warped onto the rough-cut.
  const bool plays_on = frozen->interval().end >= t + blend;
  spec.shapes.fill(plays_on ? TransitionShape::kBlend : TransitionShape::kWarp);
  if (plays_on) spec.from_source = spec.interval;
  std::vector<CompositeSegment> segments;
  segments.emplace_back(make_transition(std::move(spec)), m.all_groups(), 0,
                        TimeInterval{t, t + blend}, t);
  if (end > t + blend)
    segments.emplace_back(rough_cut, m.all_groups(), 0, TimeInterval{t + blend, end}, t + blend);
  return make_composite(m, std::move(segments));
}

void constraints_from(const CharacterModel& model, const ActorState& performance, double t,
                      const Pose& frozen, double blend_end,
                      std::vector<ik::TimedConstraint>& constraints,
                      std::vector<ik::BracketKey>& brackets) {
  const double end = performance.rough_cut->interval().end;
  std::vector<double> dofs(size_t(model.dof_count()));
  pose_to_dofs(model, frozen, dofs);
  ik::Kinematics fk(model);
  fk.update(dofs, true);
  // Every group keyed at t: a group the keys at t leave out would take a displacement
  // interpolated from its later keys, moving the pose at t off the frozen one.
  brackets.push_back({t, model.all_groups()});
  // Level 0 and the layers above it alike: a layered action's invariants hold after t as they
  // did in the run that froze the past.
  for (const PerformedAction* ap : all_actions(performance)) {
    const PerformedAction& a = *ap;
    for (ik::TimedConstraint& c : action_constraints(model, a)) {
      if (c.active.end < t - kOnFrame) continue;
      c.active.start = std::max(c.active.start, t);
      c.active.end = std::max(c.active.end, c.active.start);
      // One the frozen pose does not meet (a foot caught in the air, a plant a little aside)
      // begins once the boundary blend has brought the motion to it, not at t.
      if (c.active.start <= t && largest_row(*c.constraint, fk, t) > kFrozenSlack) {
        if (c.active.end < blend_end) continue;
        c.active.start = blend_end;
      }
      constraints.push_back(std::move(c));
    }
    for (const motion::BracketTime& b : a.output.brackets) {
      const double when = a.clock().seconds(b.canonical);
      if (a.window.contains(when) && when > t && when <= end && (b.groups & a.groups))
        brackets.push_back({when, b.groups & a.groups});
    }
    // A layer's resumption keys its groups back to the rough-cut (solve_final_cut's rule).
    for (const double when : a.handover_keys)
      if (when > t && when <= end) brackets.push_back({when, a.groups});
  }
}

std::shared_ptr<const SampledPrimitive> stitch(const SampledPrimitive& frozen, int frames,
                                               const SampledPrimitive& after) {
  const SampledFrames &a = frozen.frames(), &b = after.frames();
  const size_t n = size_t(frozen.model().bodypart_count());
  SampledFrames out;
  out.fps = a.fps;
  out.start = a.start;
  out.groups = a.groups;
  out.frame_count = frames + b.frame_count;
  for (int i = 0; i < frames; ++i) {
    const size_t k = size_t(std::min(i, a.frame_count - 1));
    out.root.push_back(a.root[k]);
    out.rotations.insert(out.rotations.end(), a.rotations.begin() + long(k * n),
                         a.rotations.begin() + long((k + 1) * n));
  }
  out.root.insert(out.root.end(), b.root.begin(), b.root.end());
  out.rotations.insert(out.rotations.end(), b.rotations.begin(), b.rotations.end());
  return std::make_shared<const SampledPrimitive>(frozen.model(), std::move(out));
}

void resynthesize(const Script& script, double t, motion::StyleLibrary& styles,
                  const motion::WorldView& world, DirectorState& state,
                  const DirectorOptions& options) {
  if (!state.final_cut) throw Error("re-synthesis needs the actor directed once");
  const std::shared_ptr<const SampledPrimitive> frozen = state.final_cut->clip;
  const int frames = frozen_frames(*frozen, t);
  t = frozen->frame_time(frames);
  DirectorState next = state;
  next.stats = {};
  // Earlier prefixes stay: actions begun after an earlier re-synthesis read the same start, and
  // stay cached; later ones are superseded, everything after t being made anew.
  std::erase_if(next.frozen, [&](const FrozenPrefix& f) { return f.from >= t; });
  next.frozen.push_back({frozen, t});
  place_script(script, styles, world, next, options);
  ClipPtr rough = next.performance.rough_cut;
  const double end = rough->interval().end;
  if (t + 1.0 / options.fps > end + kOnFrame)
    throw Error("re-synthesis at " + format_number(t) + " s: the edited script ends at " +
                format_number(end) + " s");
  const CharacterModel& m = *script.actor.character;
  const double blend = blend_at(next, t, end, options.fps);
  Pose at_t;
  frozen->pose(t, at_t);
  FinalCut cut;
  std::vector<ik::BracketKey> brackets;
  constraints_from(m, next.performance, t, at_t, t + blend, cut.constraints, brackets);
  if (!script.tweaks.empty())
    rough = tweaks_from(script, next, t + blend, options, cut.constraints);
  ik::ConstraintEngineOptions engine;
  engine.fps = options.fps;
  engine.threads = options.threads;
  engine.ease_from_start = true;  // the frozen motion's velocity carries on through t
  engine.split_parts = true;
  const ClipPtr from_t = boundary_cut(frozen, rough, t, blend);
  cut.engine = ik::run_constraint_engine(from_t, cut.constraints, brackets, engine);
  cut.clip = stitch(*frozen, frames, *cut.engine.final_cut);
  next.final_cut = std::move(cut);
  ++next.stats.solved;
  state = std::move(next);
}

}  // namespace shaker::script
