#include "io/floor_lift.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "core/error.h"
#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "ik/solid_floor_constraint.h"
#include "io/footsteps.h"
#include "io/frame_range.h"
#include "io/import_quality.h"
#include "io/legs.h"
#include "io/path_nail.h"
#include "quality/metrics.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

namespace {

// Per frame and bodypart (frame-major), the lowest world y of the bodypart's solid.
std::vector<double> solid_heights(const CharacterModel& model, const SampledFrames& frames,
                                  int first, int last) {
  const int n = model.bodypart_count();
  std::vector<double> out(size_t(last - first + 1) * n);
  Pose pose;
  Transform world[kMaxBodyparts];
  for (int f = first; f <= last; ++f) {
    sampled_pose(frames, f, n, pose);
    world_transforms(model, pose, std::span<Transform>(world, n));
    for (int b = 0; b < n; ++b)
      out[size_t(f - first) * n + b] = lowest_point(model.bodypart(b), world[b]);
  }
  return out;
}

// Frames [first, last] lifted, the sunk ones [sunk_first, sunk_last] among them and the rest the
// eases around them.
struct Window {
  int first = 0, last = 0;
  int sunk_first = 0, sunk_last = 0;
};

// Each run of sunk frames with kFloorEase on either side; runs whose eases would overlap are one.
std::vector<Window> sunk_windows(const std::vector<char>& sunk, int ease) {
  const int frames = int(sunk.size());
  std::vector<Window> out;
  for (int f = 0; f < frames; ++f) {
    if (!sunk[f]) continue;
    int last = f;
    while (last + 1 < frames && sunk[last + 1]) ++last;
    if (!out.empty() && f - out.back().sunk_last <= 2 * ease) {
      out.back().sunk_last = last;
    } else {
      out.push_back({.sunk_first = f, .sunk_last = last});
    }
    f = last;
  }
  for (Window& w : out) {
    w.first = std::max(0, w.sunk_first - ease);
    w.last = std::min(frames - 1, w.sunk_last + ease);
    // The engine needs two frames.
    if (w.last == w.first) w.last < frames - 1 ? ++w.last : --w.first;
  }
  return out;
}

// What the constraints of one window read: the window's frames from time 0, the solids'
// heights there, and each foot's handles and contacts over the whole motion.
struct WindowInput {
  const CharacterModel& model;
  const SampledFrames& frames;  // the whole motion
  const HandleContacts& contacts;
  const std::array<Leg, 2>& legs;
  Window w;
  std::vector<double> heights;  // solid_heights over [w.first, w.last]
  int spread = 0;               // frames a raise is spread over either side (raise_of)
  GroupSet moved = ~kNoGroups;  // the groups the lift may move (LiftTry::root)

  double time(int f) const { return (f - w.first) / frames.fps; }
  double height(int f, int b) const {
    return heights[size_t(f - w.first) * model.bodypart_count() + b];
  }

  // The lowest of the solids of a bodypart and of every bodypart below it (a foot's toes).
  double subtree_height(int f, int bodypart) const {
    double lowest = height(f, bodypart);
    for (int b = bodypart + 1; b < model.bodypart_count(); ++b)
      if (below(b, bodypart)) lowest = std::min(lowest, height(f, b));
    return lowest;
  }
  bool below(int b, int ancestor) const {
    for (int p = model.bodypart(b).parent; p >= 0; p = model.bodypart(p).parent)
      if (p == ancestor) return true;
    return false;
  }

  // Every solid that comes within kFloorNear of the floor in the window, kept above it over the
  // whole window: over the eases too, where the warp carries the lift (the foot bent up out of
  // the floor at the first sunk frame pressed the toes 12 mm in a frame before it: 49_04's
  // frame 27 at 30 fps).
  void add_solids(std::vector<ik::TimedConstraint>& out) const {
    for (int b = 0; b < model.bodypart_count(); ++b) {
      double lowest = height(w.first, b);
      for (int f = w.first; f <= w.last; ++f) lowest = std::min(lowest, height(f, b));
      const GroupSet groups = ik::chain_groups(model, b) & moved;
      if (lowest > kFloorNear || groups == kNoGroups) continue;
      out.push_back({std::make_shared<ik::SolidAbovePlaneConstraint>(0, b, Vec3(0, 1, 0), 0.0),
                     {time(w.first), time(w.last)},
                     groups});
    }
  }

  // Per frame of the window, how far a handle on `bodypart` is raised: as deep as the bodypart's
  // solid (or one below it) sinks there, spread over `spread` frames either side by a C2 bump
  // (smootherstep), the largest of the bumps at each frame, never less than the depth itself: a
  // raise that follows each frame's depth steps the foot up where the capture's toes dip for a
  // frame or two (79_91's right ball 15.5 against 3.1 at frame 315 at 120 fps), one spread
  // rises and settles over the ease.
  std::vector<double> raise_of(int bodypart) const {
    const int count = w.last - w.first + 1;
    std::vector<double> depth(count), out(count, 0.0);
    for (int f = 0; f < count; ++f)
      depth[f] = std::max(0.0, -subtree_height(w.first + f, bodypart));
    for (int f = 0; f < count; ++f)
      for (int k = std::max(0, f - spread); k <= std::min(count - 1, f + spread); ++k) {
        const double x = 1.0 - double(std::abs(f - k)) / double(spread + 1);
        out[f] = std::max(out[f], depth[k] * x * x * x * (x * (6.0 * x - 15.0) + 10.0));
      }
    return out;
  }

  // Every handle held on its path over the window, raised by as much as its bodypart's solid,
  // or one below it (a ball by its toes), sinks at each frame: a foot's heel or ball on the
  // motion's own contacts exactly (priority 1, below the floor's 0), every other handle as well as
  // the rest allows, one raised first (2) and then the rest (3): so that the lift moves what must
  // move and not the whole body (a hand lifted by the root carried 49_02's left foot 8 mm in a
  // frame at 30 fps).
  void add_handles(std::vector<ik::TimedConstraint>& out) const {
    static const std::vector<char> kNever;
    Pose pose;
    for (const Handle& h : model.handles()) {
      const std::vector<char>* touch = &kNever;
      for (int foot = 0; foot < 2; ++foot) {
        if (&h == legs[foot].heel) touch = &contacts.heel[foot];
        if (&h == legs[foot].ball) touch = &contacts.ball[foot];
      }
      auto touching = [&](int f) { return !touch->empty() && (*touch)[f]; };
      const ik::ActorPoint point = ik::actor_point(model, h.name);
      const GroupSet groups = ik::chain_groups(model, h.bodypart) & moved;
      if (groups == kNoGroups) continue;
      bool raised = false;
      for (int f = w.first; f <= w.last; ++f) raised |= subtree_height(f, h.bodypart) < 0.0;
      const std::vector<double> raise = raise_of(h.bodypart);
      for (int f = w.first; f <= w.last;) {
        int last = f;
        while (last + 1 <= w.last && touching(last + 1) == touching(f)) ++last;
        std::vector<Vec3> path;
        for (int g = f; g <= last; ++g) {
          sampled_pose(frames, g, model.bodypart_count(), pose);
          path.push_back(world_point(model, pose, point.bodypart, point.local) +
                         Vec3(0, raise[g - w.first], 0));
        }
        out.push_back(path_nail(point, std::move(path), time(f), frames.fps, groups,
                                touching(f) ? 1
                                : raised    ? 2
                                            : 3));
        f = last + 1;
      }
    }
  }
};

// The handles a lift holds are held to a micrometre: at the solver's default 20, the ones far
// from the floor moved enough to change their pop ratios.
constexpr double kLiftTolerance = 1e-6;  // metres

// The window's frames lifted, solved through the constraint engine.
ik::ConstraintEngineResult lift_window(const WindowInput& in, int threads) {
  std::vector<ik::TimedConstraint> constraints;
  in.add_solids(constraints);
  in.add_handles(constraints);
  const Window& w = in.w;
  std::vector<ik::BracketKey> brackets;
  for (int f : {w.first, w.last})
    if (f != w.sunk_first && f != w.sunk_last)
      brackets.push_back({in.time(f), in.model.all_groups()});
  ik::ConstraintEngineOptions options;
  options.fps = in.frames.fps;
  options.threads = threads;
  options.solver.position_tolerance = kLiftTolerance;
  return ik::run_constraint_engine(
      std::make_shared<SampledPrimitive>(in.model, frame_range(in.frames, w.first, w.last)),
      constraints, brackets, options);
}

// Does the lift pop: does any handle's pop ratio (quality/metrics.h) over the window and the
// steps beside it, with `lifted` in place of the window's frames of `frames`, rise past
// lift_pop_bound of its ratio there before and its worst over the whole motion (`whole`)? The
// whole motion's ratios then never rise past `whole`. A lift that holds a hand on the floor
// while the capture's hand slides over it can step where the capture did not (02_06's right palm
// 6.7 against 2.9 at frame 149 at 120 fps, until its raise was spread over 0.6 s). No allowance
// over the bound, not even the solve tolerance's 1e-6: the written file's ratio moves more than
// that (49_04 at 30 fps: a lift within 1e-6 of its right heel's worst read 2.1e-4 over the
// uncleaned motion's from the file).
constexpr int kPopContext = 6;  // frames: a step's pop ratio reads the two steps either side

bool pops(const CharacterModel& model, const SampledFrames& frames, const Window& w,
          const SampledFrames& lifted, const std::vector<quality::HandlePop>& whole) {
  const int first = std::max(0, w.first - kPopContext),
            last = std::min(frames.frame_count - 1, w.last + kPopContext);
  const SampledFrames before = frame_range(frames, first, last);
  SampledFrames after = before;
  const size_t n = size_t(model.bodypart_count()), at = size_t(w.first - first);
  std::copy(lifted.root.begin(), lifted.root.end(), after.root.begin() + at);
  std::copy(lifted.rotations.begin(), lifted.rotations.end(), after.rotations.begin() + at * n);
  const std::vector<quality::HandlePop> b =
      quality::handle_pop_ratios(quality_frames(model, before));
  const std::vector<quality::HandlePop> a =
      quality::handle_pop_ratios(quality_frames(model, after));
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].pop_ratio > lift_pop_bound(b[i].pop_ratio, whole[i].pop_ratio)) return true;
  return false;
}

// A lift's eases, tried in turn until one does not pop: a longer one spreads the warp's
// displacement over more of the motion's own steps, a shorter one keeps it off a pop site beside
// the stretch; then each again with the raise spread over the ease (raise_of), and a spread one
// of 0.6 s (02_06's hand on the floor at 120 fps). The unspread lifts come first: where they do
// not pop they hold the handles closer to the motion's own path.
// Last, each limb lifted on its own, the root left as it is: a lift moving the root moved every
// other handle within the solve's tolerance, and a capture's worst step beside the stretch rose
// by as much (49_04 at 30 fps: its left foot 7.8 mm in the floor on frames 0..2, its right heel's
// worst step at frame 4, 3e-6 higher on every lift).
struct LiftTry {
  double ease = 1.0;    // times kFloorEase
  double spread = 0.0;  // times the ease's frames (WindowInput::spread)
  bool root = true;     // the root moved as well
};
constexpr LiftTry kLiftTries[] = {{1.0, 0.0}, {2.0, 0.0}, {0.5, 0.0}, {1.0, 1.0},
                                  {2.0, 1.0}, {0.5, 1.0}, {3.0, 1.0}, {1.0, 0.0, false}};

struct LiftContext {
  const CharacterModel& model;
  const SampledFrames& frames;
  const HandleContacts& contacts;
  const std::array<Leg, 2>& legs;
  const std::vector<double>& heights;  // solid_heights over every frame
  const std::vector<quality::HandlePop>& whole;
  int threads;

  // Lifts the stretch of `sunk` (a window from sunk_windows) into out.frames with the first ease
  // of kEaseTries that does not pop, its window within frames [from, to]; returns the window's
  // last frame, or -1 where each popped (out.frames is then as it was).
  int lift(const Window& sunk, int from, int to, FloorLift& out) const {
    const int n = model.bodypart_count();
    for (const LiftTry& k : kLiftTries) {
      const int ease = std::max(1, int(std::lround(k.ease * kFloorEase * frames.fps)));
      Window w = sunk;
      w.first = std::max(from, w.sunk_first - ease);
      w.last = std::min(to, w.sunk_last + ease);
      if (w.last == w.first) continue;
      WindowInput in{model, frames, contacts, legs, w, {}, int(std::lround(k.spread * ease))};
      if (!k.root) in.moved = ~group_bit(root_group(model));
      in.heights.assign(heights.begin() + size_t(w.first) * n,
                        heights.begin() + size_t(w.last + 1) * n);
      const ik::ConstraintEngineResult r = lift_window(in, threads);
      out.solved_frames += r.constrained_frames;
      const SampledFrames& lifted = r.final_cut->frames();
      if (pops(model, out.frames, w, lifted, whole)) continue;
      std::copy(lifted.root.begin(), lifted.root.end(), out.frames.root.begin() + w.first);
      std::copy(lifted.rotations.begin(), lifted.rotations.end(),
                out.frames.rotations.begin() + w.first * size_t(n));
      return w.last;
    }
    return -1;
  }
};

}  // namespace

double lift_pop_bound(double before, double worst) {
  return std::max({before, std::min(kLiftPop, worst), std::min(before + kLiftPopSlack, worst)});
}

FloorLift lift_out_of_floor(const CharacterModel& model, const SampledFrames& frames, int threads,
                            const SampledFrames* reference) {
  check_model_frames(model, frames, "floor lift", "frames");
  if (reference) {
    check_model_frames(model, *reference, "floor lift", "reference");
    if (reference->frame_count != frames.frame_count)
      throw Error("floor lift: the reference has " + std::to_string(reference->frame_count) +
                  " frames, the motion " + std::to_string(frames.frame_count));
  }
  FloorLift out;
  out.frames = frames;
  if (frames.frame_count < 2) return out;
  const int n = model.bodypart_count();
  const std::vector<double> heights = solid_heights(model, frames, 0, frames.frame_count - 1);
  std::vector<char> sunk(frames.frame_count, 0);
  for (int f = 0; f < frames.frame_count; ++f) {
    const double lowest =
        *std::min_element(heights.begin() + size_t(f) * n, heights.begin() + size_t(f + 1) * n);
    out.deepest_before = std::max(out.deepest_before, -lowest);
    sunk[f] = -lowest > kSinkTolerance;
    out.sunk_frames += sunk[f];
  }
  out.deepest_after = out.deepest_before;
  if (out.sunk_frames == 0) return out;
  const std::vector<Window> windows =
      sunk_windows(sunk, std::max(1, int(std::lround(kFloorEase * frames.fps))));
  const HandleContacts contacts = own_contacts(model, frames);
  const std::array<Leg, 2> legs = character_legs(model);
  // What each handle's ratio may reach: its worst over the frames or over `reference`.
  std::vector<quality::HandlePop> whole = quality::handle_pop_ratios(quality_frames(model, frames));
  if (reference) {
    const std::vector<quality::HandlePop> r =
        quality::handle_pop_ratios(quality_frames(model, *reference));
    for (size_t i = 0; i < whole.size(); ++i)
      whole[i].pop_ratio = std::max(whole[i].pop_ratio, r[i].pop_ratio);
  }
  const LiftContext context{model, frames, contacts, legs, heights, whole, threads};
  int free_from = 0;  // the first frame no lifted window holds
  for (size_t i = 0; i < windows.size(); ++i) {
    const int free_to = i + 1 < windows.size() ? windows[i + 1].first - 1 : frames.frame_count - 1;
    const int lifted_to = context.lift(windows[i], free_from, free_to, out);
    out.stretches += lifted_to >= 0;
    out.kept_stretches += lifted_to < 0;
    if (lifted_to >= 0) free_from = lifted_to + 1;
  }
  const std::vector<double> after = solid_heights(model, out.frames, 0, frames.frame_count - 1);
  out.deepest_after = std::max(0.0, -*std::min_element(after.begin(), after.end()));
  return out;
}

}  // namespace shaker
