#include "io/nail_ramps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "core/error.h"
#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "io/foot_pops.h"
#include "io/footsteps.h"
#include "io/legs.h"
#include "io/path_nail.h"
#include "io/retarget.h"
#include "quality/metrics.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

namespace {

// The ramp after a nail's last frame `edge`: `inner` frames on their way, then frame end() on
// the path; turning about the foot's other handle, or with the handle moving on its own.
struct Ramp {
  int run = 0;  // its nail's index
  int handle = 0;
  int edge = 0;
  int inner = 0;
  bool turn = false;
  bool raised = false;  // raised_ramp's: toward the path's end point, not each frame's
  bool leads = false;   // lead_in's: raised, ending where the other handle's nail lets go
  int end() const { return edge + inner + 1; }
};

// What a ramp is checked against: the foot's handles, their pinned paths, and the nails.
struct RampFrames {
  const Leg& leg;
  const std::array<ik::ActorPoint, 2>& points;
  const std::vector<NailRun>& runs;
};

std::array<std::vector<char>, 2> nailed_frames(const std::vector<NailRun>& runs, int frames) {
  std::array<std::vector<char>, 2> nailed = {std::vector<char>(frames, 0),
                                             std::vector<char>(frames, 0)};
  for (const NailRun& r : runs)
    std::fill(nailed[r.handle].begin() + r.first, nailed[r.handle].begin() + r.last + 1, 1);
  return nailed;
}

// A release one frame before the other handle's, with no room for a ramp after it (turning about
// the other handle would outlast that one's nail, alone it would cross it): the ramp leads in,
// turning about the other handle from inside its own nail up to the other's last frame, toward
// the path's point there (raised_targets). Freed a frame before the heel, 13_26's left ball
// snapped 11.2 mm sideways at frame 452 at 30 fps as the foot's yaw was let go.
bool lead_in(const NailRun& n, const std::array<std::vector<char>, 2>& nailed,
             const std::vector<char>& taken, int longest, Ramp& r) {
  const int h = n.handle, o = 1 - h, e = n.last + 1, frames = int(taken.size());
  if (e + 1 >= frames || !nailed[o][e] || nailed[o][e + 1] || nailed[h][e] || taken[e])
    return false;
  int lead = 0;
  while (lead < std::min(longest, n.last - n.first - 1) && nailed[o][n.last - lead] &&
         !taken[n.last - lead])
    ++lead;
  if (lead == 0) return false;
  r.edge = n.last - lead;
  r.inner = lead;
  r.turn = r.raised = r.leads = true;
  return true;
}

// Each release's ramp, as long as it may be (up to `longest` inner frames), in order of rank and
// then of frames: its
// frames free of the handle's nails and of other ramps' inner frames, and of the other handle's
// nails unless it turns about that handle, when that one is nailed through to the ramp's end.
std::vector<Ramp> fit_ramps(const std::vector<NailRun>& runs, int frames, int longest) {
  std::vector<int> order(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const NailRun &x = runs[a], &y = runs[b];
    return std::tie(x.rank, x.last, x.handle) < std::tie(y.rank, y.last, y.handle);
  });
  const std::array<std::vector<char>, 2> nailed = nailed_frames(runs, frames);
  std::vector<char> taken(frames, 0);
  std::vector<Ramp> ramps;
  for (const int i : order) {
    const NailRun& n = runs[i];
    if (!n.ramped) continue;
    const int h = n.handle, o = 1 - h;
    Ramp r{i, h, n.last, 0, n.last + 1 < frames && nailed[o][n.last] && nailed[o][n.last + 1]};
    // Into a short gap before the handle's next nail, half of it: a ramp lags behind the path
    // and catches up at its end (02_04's left heel 27.5 mm in one frame at 30 fps where a ramp
    // filled the four frames between two nails).
    int gap = 0;
    while (n.last + gap + 1 < frames && !nailed[h][n.last + gap + 1]) ++gap;
    const bool shared = n.last + gap + 1 < frames;
    const int most = std::min(longest, shared ? (gap - 1) / 2 : gap - 1);
    for (int k = 1; k <= most; ++k) {
      const int f = n.last + k, e = f + 1;
      if (taken[f] || taken[e]) break;
      if (r.turn ? !(nailed[o][f] && nailed[o][e]) : bool(nailed[o][f])) break;
      r.inner = k;
    }
    if (r.inner == 0 && !lead_in(n, nailed, taken, longest, r)) continue;
    // Its end too: there its handle is back on the pinned path, which a ramp of the other handle
    // passing through that frame has left (a foot held in two places at once).
    for (int f = r.edge + 1; f <= r.end(); ++f) taken[f] = 1;
    ramps.push_back(r);
  }
  return ramps;
}

// 0 at 0 and 1 at 1 with zero slope at both: the ramp leaves the nail at rest and joins the path
// at its speed.
double smoothstep(double u) { return u * u * (3.0 - 2.0 * u); }

// A raised ramp's targets (raised_ramp): the arm from the other handle, a cubic from the pinned
// arm at rest to the path's arm at the ramp's end, with the path's own speed there, its length
// eased between the two.
std::vector<Vec3> raised_targets(const Ramp& r, const FootPath& path) {
  const std::vector<Vec3>& p = path.handle[r.handle];
  const std::vector<Vec3>& o = path.handle[1 - r.handle];
  const int e = r.end();
  const double span = double(r.inner + 1);
  const Vec3 from = p[r.edge] - o[r.edge], to = p[e] - o[e];
  // The path's speed there: its step into the end, or for a ramp leading in (whose step into the
  // end is the release's own) its step after it.
  const int a = r.leads ? e : e - 1, b = r.leads ? std::min(e + 1, int(p.size()) - 1) : e;
  const Vec3 speed = span * ((p[b] - o[b]) - (p[a] - o[a]));
  std::vector<Vec3> out;
  for (int f = r.edge; f <= e; ++f) {
    const double u = double(f - r.edge) / span, s = smoothstep(u);
    const Vec3 arm = (1.0 - s) * from + s * to + (u * u * u - u * u) * speed;
    const double length = glm::length(from) + s * (glm::length(to) - glm::length(from));
    out.push_back(o[f] + glm::normalize(arm) * length);
  }
  return out;
}

// The handle's target on each frame from the ramp's edge (the pinned point) to its end (the
// path): the path's offset from the pinned point scaled by the smoothstep, or, turning, the
// handle's arm from the other handle turned that far from the pinned arm toward the path's (the
// foot rigid about the handle nailed). Not turning, a target lags below the path by at most the
// room the path's sole has above the floor: a handle held low while its foot lifts off dipped
// the sole into the floor (33_01's right ball 11 mm at frame 202 at 30 fps), and such ramps were
// left out, the release a step.
std::vector<Vec3> ramp_targets(const Ramp& r, const FootPath& path) {
  const std::vector<Vec3>& p = path.handle[r.handle];
  const std::vector<Vec3>& o = path.handle[1 - r.handle];
  const Vec3 pinned = p[r.edge], arm = pinned - o[r.edge];
  std::vector<Vec3> out;
  if (r.raised) return raised_targets(r, path);
  for (int f = r.edge; f <= r.end(); ++f) {
    const double s = smoothstep(double(f - r.edge) / double(r.inner + 1));
    if (!r.turn) {
      const Vec3 target = pinned + s * (p[f] - pinned);
      out.push_back({target.x, std::max(target.y, p[f].y - std::max(0.0, path.sole[f])), target.z});
      continue;
    }
    const Vec3 to = p[f] - o[f];
    const Quat part =
        glm::slerp(identity_quat(), rotation_between(glm::normalize(arm), glm::normalize(to)), s);
    const double stretch = 1.0 + s * (glm::length(to) / glm::length(arm) - 1.0);
    out.push_back(o[f] + (part * arm) * stretch);
  }
  return out;
}

// A turning ramp the leg could not follow lags below its path where the hip pulls the leg
// straight: 06_14's left heel at frame 60 at 30 fps, the ball nailed 36 mm behind the capture's
// as the hip moves on 20 mm a frame, was out of reach on frames 61-64 held low. It is fitted
// again starting up to kRaiseLead earlier inside its nail and ending up to kRaiseTail later, the
// shortest fit (and of those the one leaving the nail latest) whose targets are nowhere below
// the path after the release: the heel rises before it lets go, where the leg still reaches.
constexpr double kRaiseLead = 0.3, kRaiseTail = 0.15;  // seconds

bool above_path(const Ramp& r, int release, const FootPath& path) {
  const std::vector<Vec3> targets = ramp_targets(r, path);
  for (int f = release + 1; f < r.end(); ++f)
    if (targets[f - r.edge].y < path.handle[r.handle][f].y) return false;
  return true;
}

std::optional<Ramp> raised_ramp(const Ramp& r, const NailRun& n, const FootPath& path,
                                const std::array<std::vector<char>, 2>& nailed,
                                const std::vector<char>& taken, double fps) {
  const int frames = int(path.sole.size()), h = r.handle, o = 1 - h;
  const int leads = std::min(int(std::lround(kRaiseLead * fps)), n.last - n.first - 1);
  const int tails = r.inner + int(std::lround(kRaiseTail * fps));
  // The frames free for it: the handle free after its release, the other handle nailed, no other
  // ramp's frames.
  auto free_after = [&](int f) { return f < frames && !nailed[h][f] && nailed[o][f] && !taken[f]; };
  auto free_before = [&](int f) { return nailed[o][f] && !taken[f]; };
  for (int length = r.inner + 1; length <= leads + tails; ++length) {
    for (int lead = 0; lead <= std::min(leads, length); ++lead) {
      const int tail = length - lead;  // inner frames after the release
      if (tail < r.inner || tail > tails) continue;
      bool free = true;
      for (int f = n.last - lead + 1; free && f <= n.last; ++f) free = free_before(f);
      for (int f = n.last + 1; free && f <= n.last + tail + 1; ++f) free = free_after(f);
      if (!free) continue;
      Ramp raised = r;
      raised.edge = n.last - lead;
      raised.inner = lead + tail;
      raised.raised = true;
      if (above_path(raised, n.last, path)) return raised;
    }
  }
  return std::nullopt;
}

// A nail on frames [first, first + targets - 1] following `targets`, one per frame.
ik::TimedConstraint following(const ik::ActorPoint& point, std::vector<Vec3> targets, int first,
                              const SampledFrames& f, GroupSet groups) {
  return path_nail(point, std::move(targets), f.start + first / f.fps, f.fps, groups);
}

// The ramps through the constraint engine: each ramp's handle following its targets and, turning,
// the other handle held where it is nailed, so that turning about it leaves it be. Every
// constraint is met by `pinned` at both ends of its ramp, so the engine's keys there are the
// pinned poses and the frames outside the ramps stay as they were.
ik::ConstraintEngineResult solve_ramps(const CharacterModel& model, const SampledFrames& pinned,
                                       const std::array<ik::ActorPoint, 2>& points,
                                       const FootPath& path, const std::vector<Ramp>& ramps,
                                       GroupSet groups, int threads) {
  std::vector<ik::TimedConstraint> constraints;
  for (const Ramp& r : ramps) {
    constraints.push_back(
        following(points[r.handle], ramp_targets(r, path), r.edge, pinned, groups));
    // The other handle on its own pinned path: where an earlier pass's nail held it, the path
    // has moved a little since, and a point fixed at the edge, unmet at the ramp's end, keyed a
    // warp that bent the frames after it (79_08's left foot at frame 400 at 120 fps).
    if (r.turn) {
      const std::vector<Vec3>& o = path.handle[1 - r.handle];
      constraints.push_back(following(
          points[1 - r.handle], std::vector<Vec3>(o.begin() + r.edge, o.begin() + r.end() + 1),
          r.edge, pinned, groups));
    }
  }
  ik::ConstraintEngineOptions options;
  options.fps = pinned.fps;
  options.threads = threads;
  return ik::run_constraint_engine(std::make_shared<SampledPrimitive>(model, pinned), constraints,
                                   {}, options);
}

// The foot at frame f: how far its own solid and its sole (foot and toes solids) reach below the
// floor, and where its handles are.
struct FootFrame {
  double depth = 0.0, sole = 0.0;
  std::array<Vec3, 2> handle;
};
FootFrame foot_frame(const CharacterModel& model, const SampledFrames& frames, int f, int foot,
                     const std::array<ik::ActorPoint, 2>& points) {
  Pose pose;
  Transform world[kMaxBodyparts];
  const int n = model.bodypart_count();
  sampled_pose(frames, f, n, pose);
  world_transforms(model, pose, std::span<Transform>(world, n));
  FootFrame out;
  const int part = points[0].bodypart;
  out.depth = std::max(0.0, -lowest_point(model.bodypart(part), world[part]));
  out.sole = std::max(0.0, -foot_lowest_point(model, std::span<const Transform>(world, n), foot));
  for (int h = 0; h < 2; ++h) out.handle[h] = world[points[h].bodypart].apply(points[h].local);
  return out;
}

// The frames a ramp left unmet, where it put the foot deeper into the floor than the pinned
// motion has it (a foot turned about its other handle dips a corner) or the sole more than
// `deepest` below the floor, where it turned a joint more than kMaxRampTurn from the pinned pose (a
// heel held back while the path pulls away: 49_02's left foot 20.8 degrees from the capture's at
// frame 1280 at 120 fps), or where the heel or the ball pops more around the ramp than around the
// release it eases (79_08's right ball 23.9 mm at frame 79 at 30 fps between steps of 13.9 and
// 8.4), sorted. A ramp leaving at rest beside a path already moving catches up faster than the
// path (a smoothstep of a path at constant speed peaks at 1.7 times its speed), no pop where it
// rises and falls over its frames: held to the release's step instead, 17 of 22 of 13_26's left
// ramps at 30 fps were left out (16 now, most for the depth).
std::vector<int> failed_frames(const CharacterModel& model, const SampledFrames& pinned,
                               const SampledFrames& ramped, const std::vector<int>& unsolved,
                               int foot, const std::vector<Ramp>& ramps, const RampFrames& at) {
  std::vector<int> failed;
  for (const int f : unsolved)  // those of the ramps left
    if (std::any_of(ramps.begin(), ramps.end(),
                    [&](const Ramp& r) { return r.edge <= f && f <= r.end(); }))
      failed.push_back(f);
  for (const Ramp& ramp : ramps) {
    for (int f = ramp.edge + 1; f < ramp.end(); ++f) {
      const FootFrame after = foot_frame(model, ramped, f, foot, at.points);
      const FootFrame before = foot_frame(model, pinned, f, foot, at.points);
      if (after.depth > before.depth + kRampSink || after.sole > before.sole + kRampToesSink ||
          after.sole > at.runs[ramp.run].deepest ||
          widest_turn(model, pinned, ramped, f) > kMaxRampTurn)
        failed.push_back(f);
    }
    // Around the ramp its handles may not pop more than around the release, beyond kSmoothPop.
    if (foot_pops_more(model, pinned, ramped, at.leg, ramp.edge, ramp.end()))
      failed.push_back(ramp.edge + 1);
  }
  std::sort(failed.begin(), failed.end());
  return failed;
}

// Removes the ramps over any of the (sorted) failed frames, their nails' releases dropped: their
// frames back to the pinned ones. A ramp's frames depend on
// the pinned frames alone (the engine's keys at its ends are the pinned poses, and no frame
// between ramps moves), so the others' solve stands: solved again without the dropped ones, they
// came out the same to 1e-13 (06_14, 13_26 and 33_01 at 30 fps, 79_08 at 120).
void drop_failed(const SampledFrames& pinned, const std::vector<int>& failed,
                 std::vector<Ramp>& ramps, SampledFrames& ramped, RampedNails& out) {
  const int n = int(pinned.rotations.size() / pinned.root.size());
  std::erase_if(ramps, [&](const Ramp& r) {
    const auto it = std::lower_bound(failed.begin(), failed.end(), r.edge);
    if (it == failed.end() || *it > r.end()) return false;
    for (int f = r.edge + 1; f < r.end(); ++f) {
      ramped.root[f] = pinned.root[f];
      std::copy_n(pinned.rotations.begin() + size_t(f) * n, n,
                  ramped.rotations.begin() + size_t(f) * n);
    }
    out.release[r.run] = Release::kDropped;
    ++out.dropped;
    return true;
  });
}

// The turning ramps with unsolved frames fitted again (raised_ramp) and solved on their own:
// a ramp's frames depend on the pinned frames alone (drop_failed), so the others' solve stands.
// Their frames replace theirs in `ramped`, and their misses their old ones in `unsolved`.
void raise_unsolved(const CharacterModel& model, const SampledFrames& pinned,
                    const std::array<ik::ActorPoint, 2>& points, const FootPath& path,
                    const std::vector<NailRun>& runs, GroupSet groups, int threads,
                    std::vector<Ramp>& ramps, SampledFrames& ramped, std::vector<int>& unsolved) {
  auto missed = [&](const Ramp& r) {
    return std::any_of(unsolved.begin(), unsolved.end(),
                       [&](int f) { return r.edge < f && f < r.end(); });
  };
  const std::array<std::vector<char>, 2> nailed = nailed_frames(runs, pinned.frame_count);
  std::vector<char> taken(pinned.frame_count, 0);
  for (const Ramp& r : ramps)
    for (int f = r.edge + 1; f <= r.end(); ++f) taken[f] = 1;
  std::vector<Ramp> raised;
  for (Ramp& r : ramps) {
    if (!r.turn || !missed(r)) continue;
    for (int f = r.edge + 1; f <= r.end(); ++f) taken[f] = 0;
    const std::optional<Ramp> again = raised_ramp(r, runs[r.run], path, nailed, taken, pinned.fps);
    const Ramp& now = again ? *again : r;
    for (int f = now.edge + 1; f <= now.end(); ++f) taken[f] = 1;
    if (!again) continue;
    std::erase_if(unsolved, [&](int f) { return r.edge < f && f < r.end(); });
    r = *again;
    raised.push_back(r);
  }
  if (raised.empty()) return;
  const ik::ConstraintEngineResult again =
      solve_ramps(model, pinned, points, path, raised, groups, threads);
  const SampledFrames& frames = again.final_cut->frames();
  const int n = model.bodypart_count();
  for (const Ramp& r : raised)
    for (int f = r.edge + 1; f < r.end(); ++f) {
      ramped.root[f] = frames.root[f];
      std::copy_n(frames.rotations.begin() + size_t(f) * n, n,
                  ramped.rotations.begin() + size_t(f) * n);
    }
  unsolved.insert(unsolved.end(), again.unsolved_frames.begin(), again.unsolved_frames.end());
  std::sort(unsolved.begin(), unsolved.end());
}

}  // namespace

RampedNails ramp_releases(const CharacterModel& model, const SampledFrames& pinned, int foot,
                          const std::vector<NailRun>& runs, GroupSet groups, int threads) {
  if (foot < 0 || foot > 1)
    throw Error("nail ramps: foot " + std::to_string(foot) + " is neither 0 (left) nor 1 (right)");
  for (const NailRun& r : runs)
    if (r.handle < 0 || r.handle > 1 || r.first < 0 || r.last <= r.first ||
        r.last >= pinned.frame_count)
      throw Error("nail ramps: a nail of handle " + std::to_string(r.handle) + " over frames " +
                  std::to_string(r.first) + ".." + std::to_string(r.last) +
                  " is not a heel (0) or ball (1) nail within the " +
                  std::to_string(pinned.frame_count) + " frames");
  RampedNails out;
  out.frames = pinned;
  out.release.assign(runs.size(), Release::kStep);
  const int longest = std::max(1, int(std::lround(kNailRamp * pinned.fps)));
  std::vector<Ramp> ramps = fit_ramps(runs, pinned.frame_count, longest);
  if (ramps.empty()) return out;
  const Leg leg = character_legs(model)[foot];
  const std::array<ik::ActorPoint, 2> points = {ik::actor_point(model, leg.heel->name),
                                                ik::actor_point(model, leg.ball->name)};
  const FootPath path = foot_path(model, pinned, foot, points);
  // A turning ramp the leg cannot follow is fitted again (raise_unsolved); one it still cannot,
  // or that fails a check, is dropped, and the others are checked
  // again, until every ramp left passes: one solve. Solved again after each drop, at most three
  // times, a foot whose third solve still missed came back with none of its ramps, the good ones
  // too.
  const ik::ConstraintEngineResult r =
      solve_ramps(model, pinned, points, path, ramps, groups, threads);
  SampledFrames ramped = r.final_cut->frames();
  std::vector<int> unsolved = r.unsolved_frames;
  raise_unsolved(model, pinned, points, path, runs, groups, threads, ramps, ramped, unsolved);
  for (;;) {
    const std::vector<int> failed =
        failed_frames(model, pinned, ramped, unsolved, foot, ramps, {leg, points, runs});
    if (failed.empty()) break;
    const size_t before = ramps.size();
    drop_failed(pinned, failed, ramps, ramped, out);
    if (ramps.size() < before) continue;
    // A miss on no ramp's frames (none is expected): every ramp left out.
    for (const Ramp& ramp : ramps) out.release[ramp.run] = Release::kDropped;
    out.dropped += int(ramps.size());
    ramps.clear();
    ramped = pinned;
  }
  out.frames = std::move(ramped);
  out.ramps = int(ramps.size());
  for (const Ramp& ramp : ramps) out.release[ramp.run] = Release::kRamped;
  return out;
}

}  // namespace shaker
