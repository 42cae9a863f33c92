#include "io/pin_plants.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/error.h"
#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "io/bridged_contacts.h"
#include "io/heel_pitch.h"
#include "io/leg_fit.h"
#include "io/legs.h"
#include "io/nail_ramps.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

namespace {

// What a nail on a foot moves: its leg, not the root, unless the leg cannot reach it alone. Keys
// of the root solved for one foot's nails, frame by frame as those switch, moved the whole body,
// hands and the other foot too, in one frame (13_26's left heel 10.2 mm at frame 175 at 30 fps).
GroupSet leg_groups(const CharacterModel& model, int foot) {
  return ik::chain_groups(model, foot) & ~group_bit(root_group(model));
}

// Zero warp keys (bracketing keys with no constraint active) kEase before each leg's nails
// switch on and after they switch off, where the leg is free that long on both sides of the key:
// the displacement a leg's nails need eases in and out over kEase rather than spreading over
// the whole swing between two plants or stepping at a switch.
constexpr double kEase = 0.2;  // seconds

std::vector<ik::BracketKey> ease_keys(const SampledPrimitive& rough,
                                      const std::vector<ik::TimedConstraint>& nails,
                                      GroupSet groups) {
  const int frames = rough.frames().frame_count;
  const double fps = rough.frames().fps, start = rough.frames().start;
  const int ease = std::max(1, int(std::lround(kEase * fps)));
  std::vector<char> nailed(frames, 0);
  for (const ik::TimedConstraint& n : nails) {
    const int a = std::max(0, int(std::lround((n.active.start - start) * fps)));
    const int b = std::min(frames - 1, int(std::lround((n.active.end - start) * fps)));
    std::fill(nailed.begin() + a, nailed.begin() + b + 1, 1);
  }
  // Each gap between nailed runs (or before the first, after the last) long enough for an ease
  // out and an ease in gets a zero key kEase into it from each side it borders.
  std::vector<ik::BracketKey> keys;
  for (int f = 0; f < frames;) {
    if (nailed[f]) {
      ++f;
      continue;
    }
    int last = f;
    while (last + 1 < frames && !nailed[last + 1]) ++last;
    const bool after = f > 0, before = last + 1 < frames;
    if (last - f + 1 > ease * (int(after) + int(before))) {
      if (after) keys.push_back({rough.frame_time(f - 1 + ease), groups});
      if (before) keys.push_back({rough.frame_time(last + 1 - ease), groups});
    }
    f = last + 1;
  }
  return keys;
}

// The nails of one stretch of a plant's frames [first, last] where its heel ([0]) or ball ([1])
// touches, a nail per run of touching frames of each handle, in the order the runs start. A nail
// switching on pins its handle where the handle already is: at the run's first frame, moved as
// the other handle's nail then active has moved that handle (heel and ball are on one rigid foot,
// so their nails agree, and the foot is not snapped to another place as the nail takes hold:
// nailing each handle where it was at the stretch's flattest frame popped 13_26's left ball
// 12 mm in one frame at 30 fps).
struct StretchNails {
  const CharacterModel& model;
  const SampledFrames& frames;
  const std::array<ik::ActorPoint, 2>& points;
  const std::array<const std::vector<char>*, 2>& touch;
  int foot;  // the bodypart
  int first, last;

  Vec3 at(int h, int f, Pose& pose) const {
    sampled_pose(frames, f, model.bodypart_count(), pose);
    return world_point(model, pose, points[h].bodypart, points[h].local);
  }
  // How far the foot's own solid reaches below the floor at frame f (0 above it; the toes bend
  // out of it afterwards, lift_toes).
  double sole_depth(int f, Pose& pose) const {
    sampled_pose(frames, f, model.bodypart_count(), pose);
    Transform world[kMaxBodyparts];
    world_transforms(model, pose, std::span<Transform>(world, model.bodypart_count()));
    return std::max(0.0, -lowest_point(model.bodypart(foot), world[foot]));
  }
  // The last frame of handle h's run of touching frames from f.
  int run_end(int h, int f) const {
    while (f + 1 <= last && (*touch[h])[f + 1]) ++f;
    return f;
  }
  void add(const SampledPrimitive& rough, std::vector<ik::TimedConstraint>& nails,
           std::vector<NailRun>& held) const {
    struct Run {
      int handle, a, b;
    };
    std::vector<Run> runs;
    for (int h = 0; h < 2; ++h) {
      for (int f = first; f <= last; ++f) {
        if (!(*touch[h])[f] || (f > first && (*touch[h])[f - 1])) continue;
        runs.push_back({h, f, run_end(h, f)});
      }
    }
    std::sort(runs.begin(), runs.end(), [](const Run& x, const Run& y) {
      return x.a != y.a ? x.a < y.a : x.handle < y.handle;
    });
    Pose pose;
    // Planted feet rest on the floor: where the foot's sole reaches below it anywhere in the
    // stretch, every nail of the stretch is raised by as much (07_01's right sole sank 6.7 mm
    // under its nails at 30 fps).
    double lift = 0.0;
    for (int f = first; f <= last; ++f) lift = std::max(lift, sole_depth(f, pose));
    std::vector<Vec3> targets;
    for (size_t i = 0; i < runs.size(); ++i) {
      const Run& r = runs[i];
      Vec3 target = at(r.handle, r.a, pose);
      for (size_t j = 0; j < i; ++j) {  // the other handle's run holding this one's start
        const Run& o = runs[j];
        if (o.handle != r.handle && o.a <= r.a && r.a <= o.b)
          target += targets[j] - at(o.handle, r.a, pose);
        // or, a ball after the heel's nail let go the frame before (the foot rolling onto it),
        // it takes hold over the floor where the heel's nail left it (13_11's right ball 17 mm
        // in one frame at 30 fps, nailed where the capture had it at frame 45 after the heel's
        // nail held the foot to frame 44), at its own height. A heel coming down after the ball
        // swings back about it: held where the ball's nail left it, 02_04's right sole sank 6 mm
        // at 30 fps.
        if (r.handle == 1 && o.handle == 0 && o.b + 1 == r.a) {
          const Vec3 left = at(r.handle, r.a - 1, pose) + targets[j] - at(o.handle, r.a - 1, pose);
          target = {left.x, target.y, left.z};
        }
      }
      targets.push_back(target);
      target.y += lift;
      // A single frame has no skate to remove.
      if (r.b == r.a) continue;
      const TimeInterval active{rough.frame_time(r.a), rough.frame_time(r.b)};
      nails.push_back(
          {std::make_shared<ik::NailConstraint>(points[r.handle], target), active, kNoGroups});
      held.push_back({.handle = r.handle, .first = r.a, .last = r.b, .target = target});
    }
  }
};

// Where a nail let go, the handle took the motion's speed in one frame (131_01's right heel
// 11.3 mm at 120 fps after steps under 0.01 mm). The releases of a foot's nails are ramped on
// this pass's frames, and so are the earlier pass's nails that no nail of this pass on their
// handle overlaps (13_26's left ball 11.2 mm at frame 452 at 30 fps; one this pass holds again,
// released a frame later, kept this pass's own from ramping: 131_01's right heel at frame 396 at
// 120 fps). Ramped in the earlier pass, they moved the feet this pass detects and pins (21_01's
// right sole 11 mm into the floor at frame 410 at 120 fps, where the second pass had lifted it
// out). Ramped here, they fit in the frames this pass's ramps leave, and may not take the sole
// more than kFreedSole below the floor: slowed there, a capture's foot sunk in the floor off its
// contacts became a sunk contact (49_02's right sole 10.2 mm at frame 1634 at 120 fps).
constexpr double kFreedSole = 2e-3;  // metres

void ease_releases(const CharacterModel& model, int foot, GroupSet groups,
                   const FootPinning* earlier, int threads, FootPinning& pinning,
                   SampledFrames& frames) {
  std::vector<NailRun> runs = pinning.runs;
  for (const NailRun& r : earlier ? earlier->runs : std::vector<NailRun>{}) {
    const bool held = std::any_of(pinning.runs.begin(), pinning.runs.end(), [&](const NailRun& o) {
      return o.handle == r.handle && o.first <= r.last && r.first <= o.last;
    });
    if (held) continue;
    runs.push_back(r);
    runs.back().deepest = kFreedSole;
    runs.back().rank = 1;
  }
  RampedNails ramped = ramp_releases(model, frames, foot, runs, groups, threads);
  frames = std::move(ramped.frames);
  for (size_t i = 0; i < runs.size(); ++i) {
    const bool own = i < pinning.runs.size();
    (own ? pinning.ramps : pinning.earlier_ramps) += ramped.release[i] == Release::kRamped;
    (own ? pinning.dropped_ramps : pinning.earlier_dropped_ramps) +=
        ramped.release[i] == Release::kDropped;
  }
}

// The earlier pass's nails of a foot that this pass leaves free on their handle but overlaps
// with a nail of the other handle that lets go first, held from where the two overlap to their
// own last frame, and chained to that nail: the handle where the earlier pass held it, moved as
// this pass's nail of the other handle moves that one (its stretch's lift, its own hold), so the
// two agree on one rigid foot. Free, the handle took the leg's new displacement as the other's nail
// let go (16_11's right ball 4.1 pop rise at frame 59 at 30 fps); held where the earlier pass had
// it, it fought the other's raised nail and pulled the root in (33_01 at 30 fps). Their releases
// are ramped as this pass's own, the sole at most kFreedSole below the floor (49_02 at 120 fps).
void hold_earlier(const CharacterModel& model, const SampledFrames& frames,
                  const std::array<ik::ActorPoint, 2>& points, const SampledPrimitive& rough,
                  const FootPinning& earlier, std::vector<ik::TimedConstraint>& nails,
                  std::vector<NailRun>& runs) {
  const size_t own = runs.size();
  Pose pose;
  auto at = [&](int h, int f) {
    sampled_pose(frames, f, model.bodypart_count(), pose);
    return world_point(model, pose, points[h].bodypart, points[h].local);
  };
  for (const NailRun& r : earlier.runs) {
    auto overlaps = [&](const NailRun& o, int h) {
      return o.handle == h && o.first <= r.last && r.first <= o.last;
    };
    if (std::any_of(runs.begin(), runs.begin() + own,
                    [&](const NailRun& o) { return overlaps(o, r.handle); }))
      continue;
    for (size_t j = 0; j < own; ++j) {
      const NailRun& o = runs[j];
      if (!overlaps(o, 1 - r.handle)) continue;
      const int a = std::max(r.first, o.first);
      // Letting go with that nail or before, held they eased no pop (06_14's right ball at 120
      // fps popped 0.04 more, released with the heel at frame 173).
      if (a >= r.last || r.last <= o.last) continue;
      const Vec3 target = at(r.handle, a) + o.target - at(o.handle, a);
      nails.push_back({std::make_shared<ik::NailConstraint>(points[r.handle], target),
                       {rough.frame_time(a), rough.frame_time(r.last)},
                       kNoGroups});
      runs.push_back({.handle = r.handle,
                      .first = a,
                      .last = r.last,
                      .deepest = kFreedSole,
                      .target = target});
      break;
    }
  }
}

// Lets go of the held nails (those from `own` on, hold_earlier's) active on any of the (sorted)
// frames the leg missed.
void drop_missed(size_t own, const std::vector<int>& missed, std::vector<ik::TimedConstraint>& held,
                 std::vector<NailRun>& runs) {
  size_t kept = own;
  for (size_t i = own; i < held.size(); ++i) {
    const auto it = std::lower_bound(missed.begin(), missed.end(), runs[i].first);
    if (it != missed.end() && *it <= runs[i].last) continue;
    held[kept] = held[i];
    runs[kept++] = runs[i];
  }
  held.resize(kept);
  runs.resize(kept);
}

// Refuses a plant off the motion's frames or of a foot other than 0 or 1.
void check_plants(const std::vector<FootPlant>& plants, const SampledFrames& frames) {
  for (const FootPlant& p : plants) {
    if (p.foot < 0 || p.foot > 1 || p.first_frame < 0 || p.last_frame < p.first_frame ||
        p.last_frame >= frames.frame_count)
      throw Error("pin plants: plant of foot " + std::to_string(p.foot) + " over frames " +
                  std::to_string(p.first_frame) + ".." + std::to_string(p.last_frame) +
                  " does not lie within the " + std::to_string(frames.frame_count) + " frames");
  }
}

// One nail per run of contact frames of one handle inside a plant: the heel from heel-strike
// until it rises, the ball from toe-strike until lift-off, so the heel still peels off before
// toe-off and the body is left alone. Counts each foot's plants and nailed plants in `out`.
std::array<std::vector<ik::TimedConstraint>, 2> plant_nails(const CharacterModel& model,
                                                            const SampledFrames& frames,
                                                            const std::vector<FootPlant>& plants,
                                                            const SampledPrimitive& rough,
                                                            bool second, PinnedPlants& out) {
  const HandleContacts contacts = bridged_contacts(model, frames, plants, second);
  std::array<std::vector<ik::TimedConstraint>, 2> nails;  // per foot
  const std::array<Leg, 2> legs = character_legs(model);
  for (const FootPlant& p : plants) {
    const std::array<ik::ActorPoint, 2> points = {ik::actor_point(model, legs[p.foot].heel->name),
                                                  ik::actor_point(model, legs[p.foot].ball->name)};
    const std::array<const std::vector<char>*, 2> touch = {&contacts.heel[p.foot],
                                                           &contacts.ball[p.foot]};
    const size_t before = nails[p.foot].size();
    // A plant holds its foot where the foot touches: each stretch of frames with its heel or
    // ball touching is held on its own (a foot shuffling or turning on the spot inside one long
    // plant touches down anew each time).
    for (int a = p.first_frame; a <= p.last_frame;) {
      if (!(*touch[0])[a] && !(*touch[1])[a]) {
        ++a;
        continue;
      }
      int b = a;
      while (b + 1 <= p.last_frame && ((*touch[0])[b + 1] || (*touch[1])[b + 1])) ++b;
      const StretchNails stretch{model, frames, points, touch, legs[p.foot].foot, a, b};
      stretch.add(rough, nails[p.foot], out.feet[p.foot].runs);
      a = b + 1;
    }
    ++out.feet[p.foot].plants;
    out.feet[p.foot].nailed += nails[p.foot].size() > before;
  }
  return nails;
}

// Adds one foot's engine run to the totals of `out`.
void add_run(const ik::ConstraintEngineResult& r, PinnedPlants& out) {
  out.warp_keys += r.warp_keys;
  out.constrained_frames += r.constrained_frames;
  out.unsolved_frames.insert(out.unsolved_frames.end(), r.unsolved_frames.begin(),
                             r.unsolved_frames.end());
  out.max_residual = std::max(out.max_residual, r.max_residual);
}

}  // namespace

PinnedPlants pin_plants(const CharacterModel& model, const SampledFrames& frames,
                        const std::vector<FootPlant>& plants, int threads,
                        const PinnedPlants* earlier) {
  check_plants(plants, frames);
  PinnedPlants out;
  // Nothing to pin, or one frame, which has no skate.
  if (plants.empty() || frames.frame_count < 2) {
    for (const FootPlant& p : plants) ++out.feet[p.foot].plants;
    out.frames = frames;
    return out;
  }
  auto rough = std::make_shared<SampledPrimitive>(model, frames);
  const std::array<std::vector<ik::TimedConstraint>, 2> nails =
      plant_nails(model, frames, plants, *rough, earlier != nullptr, out);
  const std::array<Leg, 2> legs = character_legs(model);
  // With the earlier pass's nails this one leaves free held again (hold_earlier), per foot.
  std::array<std::vector<ik::TimedConstraint>, 2> held = nails;
  std::array<std::vector<NailRun>, 2> held_runs = {out.feet[0].runs, out.feet[1].runs};
  for (int foot = 0; earlier && foot < 2; ++foot)
    hold_earlier(model, frames,
                 {ik::actor_point(model, legs[foot].heel->name),
                  ik::actor_point(model, legs[foot].ball->name)},
                 *rough, earlier->feet[foot], held[foot], held_runs[foot]);
  out.nails = int(nails[0].size() + nails[1].size());
  out.frames = frames;
  // One leg after the other: a key of the engine solves every constraint active at its frame
  // from the rough-cut, so a key where the other foot's nails switch, one frame after this
  // foot's ball let go, put this foot back where the capture has it (33_01's right ball 21.5 mm
  // in one frame at 30 fps). Each leg's nails move only that leg.
  std::array<bool, 2> kept = {false, false};  // the feet whose held nails were kept
  for (int foot = 0; foot < 2; ++foot) {
    if (nails[foot].empty()) continue;
    const auto cut = foot == 0 ? rough : std::make_shared<SampledPrimitive>(model, out.frames);
    ik::ConstraintEngineOptions options;
    options.fps = frames.fps;
    options.threads = threads;
    // with: 0 this leg alone; 1 the root along, the feet pinned before held by their legs; 2
    // those feet's nails taking the root along too.
    auto run = [&](int with, bool hold) {
      std::vector<ik::TimedConstraint> active = hold ? held[foot] : nails[foot];
      const GroupSet groups =
          with == 0 ? leg_groups(model, legs[foot].foot) : ik::chain_groups(model, legs[foot].foot);
      for (ik::TimedConstraint& n : active) n.groups = groups;
      const std::vector<ik::BracketKey> brackets = ease_keys(*cut, active, groups);
      for (int other = 0; with > 0 && other < foot; ++other)
        for (ik::TimedConstraint n : kept[other] ? held[other] : nails[other]) {
          n.groups = with == 1 ? leg_groups(model, legs[other].foot)
                               : ik::chain_groups(model, legs[other].foot);
          active.push_back(n);
        }
      return ik::run_constraint_engine(cut, active, brackets, options);
    };
    // A nail the leg cannot reach alone (a straight knee, an ankle at its limit) takes the root
    // along (49_02's landings: 48 mm short with the leg alone), and the feet pinned before are
    // held where they were pinned as the root moves.
    // The earlier pass's nails held again only where the leg meets them alone: taking the root
    // along for them moved the hands (79_08 at 120 fps: 9 frames unsolved by the leg). Those
    // active on frames the leg misses are let go, the rest held through the passes that take the
    // root along: let go all at once where the leg missed a nail of this pass, they left 79_91's
    // left foot free where the first pass held it (pop rise 0.96 at 120 fps, held 0.004).
    bool hold = held[foot].size() > nails[foot].size();
    ik::ConstraintEngineResult r = run(0, hold);
    if (hold && !r.unsolved_frames.empty()) {
      const size_t before = held[foot].size();
      drop_missed(nails[foot].size(), r.unsolved_frames, held[foot], held_runs[foot]);
      hold = held[foot].size() > nails[foot].size();
      if (held[foot].size() < before) r = run(0, hold);
    }
    for (int with = 1; with <= 2 && !r.unsolved_frames.empty(); ++with) r = run(with, hold);
    if (hold) {
      out.feet[foot].runs = held_runs[foot];
      out.held += int(held[foot].size() - nails[foot].size());
    }
    kept[foot] = hold;
    out.frames = r.final_cut->frames();
    // The foot's pitch about a heel nail smoothed before the releases are ramped from it.
    if (earlier)
      out.frames = smooth_heel_pitch(model, out.frames, foot, out.feet[foot].runs,
                                     leg_groups(model, legs[foot].foot), threads)
                       .frames;
    if (earlier)
      ease_releases(model, foot, leg_groups(model, legs[foot].foot), &earlier->feet[foot], threads,
                    out.feet[foot], out.frames);
    if (out.frames.frame_count != frames.frame_count)
      throw Error("pin plants: the final-cut has " + std::to_string(out.frames.frame_count) +
                  " frames, the motion " + std::to_string(frames.frame_count));
    add_run(r, out);
  }
  std::sort(out.unsolved_frames.begin(), out.unsolved_frames.end());
  out.unsolved_frames.erase(std::unique(out.unsolved_frames.begin(), out.unsolved_frames.end()),
                            out.unsolved_frames.end());
  return out;
}

namespace {

// Each frame's toes bent up just out of the floor (io/leg_fit.h toes_above_floor): a foot pinned
// at its ball while the heel rises pitches a little other than the capture's, and its toes, bent
// as the capture's, went up to 13 mm into the floor (07_01 at 30 fps).
constexpr double kMaxToesLift = 60.0 * kDegToRad;

void lift_toes(const CharacterModel& model, SampledFrames& frames) {
  const int n = model.bodypart_count();
  Pose pose;
  Transform world[kMaxBodyparts];
  for (const Leg& leg : character_legs(model)) {
    if (leg.toes < 0) continue;
    const Bodypart& toes = model.bodypart(leg.toes);
    for (int f = 0; f < frames.frame_count; ++f) {
      sampled_pose(frames, f, n, pose);
      world_transforms(model, pose, std::span<Transform>(world, n));
      if (lowest_point(toes, world[leg.toes]) >= 0.0) continue;
      double d[1];
      joint_from_quat(toes.joint, pose.rotations[leg.toes], d);
      const double angle = toes_above_floor(toes, world[leg.foot], d[0]);
      const Quat bent = axis_angle(unit_axis(toes.joint.axes[0]), angle);
      // A foot itself too low for a small bend to lift its toes keeps them as they are: bent
      // further they would only flap (85 degrees at 16_11's frame 135 at 120 fps).
      const Transform placed{world[leg.foot].apply(toes.offset), world[leg.foot].rotation * bent};
      if (lowest_point(toes, placed) < 0.0 || std::abs(angle - d[0]) > kMaxToesLift) continue;
      frames.rotations[size_t(f) * n + leg.toes] = quat_log(bent);
    }
  }
}

}  // namespace

CleanedPlants clean_plants(const CharacterModel& model, const SampledFrames& frames,
                           const std::vector<FootPlant>& plants, int threads) {
  CleanedPlants out;
  out.capture = pin_plants(model, frames, plants, threads);
  out.own_plants = detect_footsteps(model, out.capture.frames);
  out.own = pin_plants(model, out.capture.frames, out.own_plants, threads, &out.capture);
  lift_toes(model, out.own.frames);
  out.floor = lift_out_of_floor(model, out.own.frames, threads, &frames);
  out.pops = repair_pops(model, out.floor.frames, frames);
  return out;
}

}  // namespace shaker
