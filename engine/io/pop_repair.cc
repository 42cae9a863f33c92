#include "io/pop_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>

#include "core/error.h"
#include "io/footsteps.h"
#include "io/frame_range.h"
#include "io/import_quality.h"
#include "io/legs.h"
#include "io/pop_resolve.h"
#include "quality/metrics.h"
#include "skeleton/forward_kinematics.h"
#include "skeleton/joint.h"

namespace shaker {

namespace {

std::vector<double> pop_ratios(const CharacterModel& model, const SampledFrames& frames) {
  std::vector<double> out;
  for (const quality::HandlePop& p : quality::handle_pop_ratios(quality_frames(model, frames)))
    out.push_back(p.pop_ratio);
  return out;
}

// The horizontal travel of the heels and balls over their own contact frames (as
// quality::measure_plants counts skate): the sum, metres, and the steps counted.
struct Skate {
  double sum = 0.0;
  int steps = 0;
  double largest = 0.0;  // metres, the longest step
  double mean() const { return steps > 0 ? sum / steps : 0.0; }
};

Skate skate_of(const CharacterModel& model, const SampledFrames& frames) {
  Skate out;
  Pose pose, before;
  for (const quality::Plant& p : contact_plants(model, own_contacts(model, frames))) {
    const Handle& h = model.handle(p.handle);
    sampled_pose(frames, p.first_frame, model.bodypart_count(), before);
    Vec3 last = handle_position(model, before, h);
    for (int f = p.first_frame + 1; f <= p.last_frame; ++f) {
      sampled_pose(frames, f, model.bodypart_count(), pose);
      const Vec3 at = handle_position(model, pose, h);
      const double step = std::hypot(at.x - last.x, at.z - last.z);
      out.sum += step;
      out.largest = std::max(out.largest, step);
      ++out.steps;
      last = at;
    }
  }
  return out;
}

// The deepest any solid reaches below the floor over the frames (metres, 0 above it) and the
// bodypart-frames outside their joint's limits: the quality module's penetration and limit
// violations (no plants, the floor at y = 0).
struct Floor {
  double depth = 0.0;
  int violations = 0;
};

Floor floor_of(const CharacterModel& model, const SampledFrames& frames) {
  const quality::Metrics m = quality::measure_motion(quality_frames(model, frames), {}, {});
  return {m.penetration_mm / 1000.0, m.limit_violations};
}

// Cubic Hermite from p0 (slope m0) to p1 (slope m1) at u in [0, 1], slopes per unit u.
Vec3 hermite(const Vec3& p0, const Vec3& m0, const Vec3& p1, const Vec3& m1, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
         (u3 - u2) * m1;
}

// The clean's change at a frame: the root's offset, and per bodypart the local rotation from the
// uncleaned rotation to the cleaned one (as a rotation vector).
struct Delta {
  Vec3 root;
  std::vector<Vec3> turn;
};

struct Repairer {
  const CharacterModel& model;
  const SampledFrames& uncleaned;
  SampledFrames& frames;  // the motion being repaired
  int n = model.bodypart_count();

  Delta delta(int f) const {
    Delta d{frames.root[f] - uncleaned.root[f], std::vector<Vec3>(n)};
    for (int b = 0; b < n; ++b) {
      const size_t i = size_t(f) * n + b;
      d.turn[b] = quat_log(glm::conjugate(quat_exp(uncleaned.rotations[i])) *
                           quat_exp(frames.rotations[i]));
    }
    return d;
  }

  // Frames [a, b] with the change eased between its values at a and b (slopes from the frames
  // outside, zero at the motion's ends), from time 0: the root and every joint, or (`limb` >= 0)
  // only the joints of that bodypart group. An eased rotation the joint cannot reach, where the
  // cleaned one is within its limits, is clamped to them (the capture's own lie beyond them).
  SampledFrames eased(int a, int b, int limb) const {
    const int last = frames.frame_count - 1;
    const Delta da = delta(a), db = delta(b);
    const Delta pa = delta(std::max(0, a - 1)), nb = delta(std::min(last, b + 1));
    const double span = double(b - a);
    SampledFrames out = frame_range(frames, a, b);
    for (int f = a + 1; f < b; ++f) {
      const double u = (f - a) / span;
      if (limb < 0)
        out.root[f - a] = uncleaned.root[f] + hermite(da.root, span * (da.root - pa.root), db.root,
                                                      span * (nb.root - db.root), u);
      for (int j = 0; j < n; ++j) {
        const Bodypart& part = model.bodypart(j);
        if (limb >= 0 && part.group != limb) continue;
        const Vec3 turn = hermite(da.turn[j], span * (da.turn[j] - pa.turn[j]), db.turn[j],
                                  span * (nb.turn[j] - db.turn[j]), u);
        const size_t i = size_t(f) * n + j;
        Quat q = quat_exp(uncleaned.rotations[i]) * quat_exp(turn);
        const Quat c = quat_exp(frames.rotations[i]);
        if (part.joint.type != JointType::kRigidBody &&
            angle_between(c, joint_clamp_rotation(part.joint, c)) <= quality::kLimitTolerance)
          q = joint_clamp_rotation(part.joint, q);
        out.rotations[size_t(f - a) * n + j] = quat_log(q);
      }
    }
    return out;
  }

  // `frames` over [first, last] with `window` in place from frame a.
  SampledFrames with(int first, int last, int a, const SampledFrames& window) const {
    SampledFrames out = frame_range(frames, first, last);
    const size_t at = size_t(a - first);
    std::copy(window.root.begin(), window.root.end(), out.root.begin() + at);
    std::copy(window.rotations.begin(), window.rotations.end(), out.rotations.begin() + at * n);
    return out;
  }

  void put(int a, const SampledFrames& window) {
    std::copy(window.root.begin(), window.root.end(), frames.root.begin() + a);
    std::copy(window.rotations.begin(), window.rotations.end(),
              frames.rotations.begin() + size_t(a) * n);
  }
};

// A repaired or raised ratio stays this far under the uncleaned one. Set when the written file
// kept a micrometre and read ratios up to ~1e-3 off the frames' (02_06 at 120 fps: repaired to its
// uncleaned 0.0 over, the file read 1.1e-4 over; 131_01: 7.3e-4); io/bvh_writer.cc now keeps
// nanometres, and the margin is kept as the repair's own slack.
constexpr double kPopMargin = 2e-3;
constexpr double kMinGain = 0.01;  // the least a window that only lowers a pop must lower it
// A step's pop ratio reads the two steps either side; plants and contacts a longer stretch.
constexpr int kPopContext = 6;            // frames
constexpr double kSkateContext = 0.5;     // seconds
constexpr int kWindows[] = {2, 3, 5, 8};  // frames either side of the step at 30 fps

// One repair's state: the motion being repaired, the ratios it is held to and its skate.
struct RepairRun {
  const CharacterModel& model;
  const PopRepairOptions& options;
  Repairer& r;
  const std::vector<double>& unc;  // each handle's ratio on the uncleaned motion
  std::vector<double> cur;         // and now
  Skate skate;                     // the motion's, on its own contacts
  int skate_context = 0;           // frames either side of a window its contacts are found over
  std::array<Leg, 2> legs = character_legs(model);

  // How a window was made: the clean's change eased; that re-solved with the pins held; the
  // popping handle's path smoothed with the pins held (io/pop_resolve.h).
  enum class Kind { kEased, kResolved, kSmoothed };

  // A window, and what it costs.
  struct Candidate {
    int a = 0;
    SampledFrames window;
    Skate skate;  // the motion's with it
    int tier = -1;
    Kind kind = Kind::kEased;
  };

  // The motion's floor and skate as they are over a window's frames and its skate context: the
  // same for the whole body's and the limb's easing of one window, so measured once for both
  // (when the first of them passes the pop ratios).
  struct Before {
    Floor floor;
    Skate skate;
    int s0 = 0, s1 = 0;  // the skate context's frames
  };
  Before before(int a, int b) const {
    const int frames = r.frames.frame_count;
    const int s0 = std::max(0, a - skate_context), s1 = std::min(frames - 1, b + skate_context);
    return {floor_of(model, frame_range(r.frames, a, b)),
            skate_of(model, frame_range(r.frames, s0, s1)), s0, s1};
  }

  // How far the window brings handle `h` down: 0 under its uncleaned ratio by kPopMargin, 1 to
  // it, 2 half-way from its ratio now and by kMinGain at least (so that rounds make progress), -1
  // none of them, or another handle's ratio rising past max(now, uncleaned - kPopMargin), or the
  // floor, the limits or the skate refusing it.
  int tier(int h, Candidate& c, std::optional<Before>& pre) const {
    const int frames = r.frames.frame_count, b = c.a + c.window.frame_count - 1;
    const int p0 = std::max(0, c.a - kPopContext), p1 = std::min(frames - 1, b + kPopContext);
    const std::vector<double> after = pop_ratios(model, r.with(p0, p1, c.a, c.window));
    for (size_t i = 0; i < after.size(); ++i)
      if (after[i] > std::max(cur[i], unc[i] - kPopMargin)) return -1;
    const double bounds[] = {unc[h] - kPopMargin, unc[h],
                             std::min(0.5 * (cur[h] + unc[h]), cur[h] - kMinGain)};
    int t = 0;
    while (t < 3 && after[h] > bounds[t]) ++t;
    if (t == 3) return -1;
    if (!pre) pre = before(c.a, b);
    const Floor& fb = pre->floor;
    const Floor fa = floor_of(model, c.window);
    if (fa.depth > std::max(options.sink, fb.depth) || fa.violations > fb.violations) return -1;
    const Skate& sb = pre->skate;
    const Skate sa = skate_of(model, r.with(pre->s0, pre->s1, c.a, c.window));
    c.skate = {skate.sum + sa.sum - sb.sum, skate.steps + sa.steps - sb.steps};
    if (c.skate.mean() > std::max(options.skate, skate.mean()) && sa.sum > sb.sum) return -1;
    if (sa.largest > std::max(options.skate_step, sb.largest)) return -1;
    return t;
  }

  // Handle h's pop at `step` (the step from step - 1 to step) eased by the first window, widest
  // last, each of the whole body and then of h's limb alone, that reaches the lowest tier.
  // Returns whether one was kept.
  bool repair(int h, int step, PopRepair& out) {
    const int frames = r.frames.frame_count;
    const int limb = model.bodypart(model.handles()[h].bodypart).group;
    const double scale = r.frames.fps / 30.0;
    Candidate best;
    for (size_t k = 0; k < std::size(kWindows) && best.tier != 0; ++k) {
      const int w = std::max(1, int(std::lround(kWindows[k] * scale)));
      const int a = std::max(0, step - 1 - w), b = std::min(frames - 1, step + w);
      if (b - a < 2) continue;
      std::optional<Before> pre;
      std::optional<HandleContacts> contacts;
      for (const int part : {-1, limb}) {
        if (best.tier == 0) break;
        Candidate c;
        c.a = a;
        ++out.windows_tried;
        c.window = r.eased(a, b, part);
        c.tier = tier(h, c, pre);
        if (c.tier != 0 && options.resolve) resolve(h, c, pre, contacts, best, out);
        if (c.tier >= 0 && (best.tier < 0 || c.tier < best.tier)) best = std::move(c);
      }
      if (best.tier != 0 && options.smooth) {
        Candidate c;
        c.a = a;
        c.window = frame_range(r.frames, a, b);
        const std::vector<Vec3> path = smooth_path(h, step, a, b, held_frames(h, a, b, contacts));
        resolve(h, c, pre, contacts, best, out, &path);
      }
    }
    if (best.tier < 0) return false;
    r.put(best.a, best.window);
    skate = best.skate;
    ++(best.kind == Kind::kEased      ? out.windows_kept
       : best.kind == Kind::kResolved ? out.resolved_kept
                                      : out.smoothed_kept);
    return true;
  }

  // The own contacts of the frames over a window's skate context, found once per window.
  const HandleContacts& contacts_of(int a, int b, std::optional<HandleContacts>& contacts) const {
    const int frames = r.frames.frame_count;
    const int s0 = std::max(0, a - skate_context), s1 = std::min(frames - 1, b + skate_context);
    if (!contacts) contacts = own_contacts(model, frame_range(r.frames, s0, s1));
    return *contacts;
  }

  // Which of frames [a, b] handle h is in contact on (held there by the re-solve): none for a
  // handle that is no heel or ball.
  std::vector<char> held_frames(int h, int a, int b,
                                std::optional<HandleContacts>& contacts) const {
    std::vector<char> out(size_t(b - a + 1), 0);
    const Handle* handle = &model.handles()[h];
    for (int s = 0; s < 2; ++s) {
      const Leg& leg = legs[s];
      if (handle != leg.heel && handle != leg.ball) continue;
      const HandleContacts& c = contacts_of(a, b, contacts);
      const std::vector<char>& touch = handle == leg.heel ? c.heel[s] : c.ball[s];
      const int s0 = std::max(0, a - skate_context);
      for (int f = a; f <= b; ++f) out[size_t(f - a)] = touch[size_t(f - s0)];
    }
    return out;
  }

  // Handle h's positions over frames [a, b]: around its pop at `step`, a cubic Hermite from its
  // last held frame before the step (or a) to its first held frame after it (or b), its slopes
  // the steps just outside (none at the motion's ends), so that the path leaves and meets the
  // re-solve's nails where they hold it (spanning the whole window, it would jump to the curve
  // on the first free frame); its own positions elsewhere.
  std::vector<Vec3> smooth_path(int h, int step, int a, int b,
                                const std::vector<char>& held) const {
    const int last = r.frames.frame_count - 1;
    const Handle& handle = model.handles()[h];
    Pose pose;
    auto at = [&](int f) {
      sampled_pose(r.frames, f, model.bodypart_count(), pose);
      return handle_position(model, pose, handle);
    };
    int p0 = std::clamp(step - 1, a, b), p1 = std::clamp(step, a, b);
    while (p0 > a && !held[size_t(p0 - a)]) --p0;
    while (p1 < b && !held[size_t(p1 - a)]) ++p1;
    std::vector<Vec3> out;
    for (int f = a; f <= b; ++f) out.push_back(at(f));
    if (p1 - p0 < 2) return out;
    const Vec3 pa = at(p0), pb = at(p1), before = at(std::max(0, p0 - 1)),
               after = at(std::min(last, p1 + 1));
    const double span = double(p1 - p0);
    for (int f = p0; f <= p1; ++f)
      out[size_t(f - a)] =
          hermite(pa, span * (pa - before), pb, span * (after - pb), (f - p0) / span);
    return out;
  }

  // The eased window `eased`, short of the lowest tier, re-solved with its contacts held
  // (io/pop_resolve.h): kept in `best` where it reaches a lower tier than both.
  void resolve(int h, const Candidate& eased, std::optional<Before>& pre,
               std::optional<HandleContacts>& contacts, Candidate& best, PopRepair& out,
               const std::vector<Vec3>* path = nullptr) const {
    const int b = eased.a + eased.window.frame_count - 1;
    const HandleContacts& held_contacts = contacts_of(eased.a, b, contacts);
    std::optional<SampledFrames> held =
        resolve_window({model, r.frames, held_contacts, std::max(0, eased.a - skate_context),
                        eased.a, eased.window, h, path});
    if (!held) return;
    Candidate c;
    c.a = eased.a;
    c.window = std::move(*held);
    c.kind = path ? Kind::kSmoothed : Kind::kResolved;
    ++(path ? out.smoothed_tried : out.resolved_tried);
    c.tier = tier(h, c, pre);
    if (c.tier >= 0 && (best.tier < 0 || c.tier < best.tier) &&
        (eased.tier < 0 || c.tier < eased.tier))
      best = std::move(c);
  }
};

}  // namespace

PopRepair repair_pops(const CharacterModel& model, const SampledFrames& cleaned,
                      const SampledFrames& uncleaned, const PopRepairOptions& options) {
  check_model_frames(model, cleaned, "pop repair", "cleaned motion");
  check_model_frames(model, uncleaned, "pop repair", "uncleaned motion");
  if (cleaned.frame_count != uncleaned.frame_count || cleaned.fps != uncleaned.fps)
    throw Error("pop repair: the cleaned motion has " + std::to_string(cleaned.frame_count) +
                " frames at " + std::to_string(cleaned.fps) + " fps, the uncleaned one " +
                std::to_string(uncleaned.frame_count) + " at " + std::to_string(uncleaned.fps));
  PopRepair out;
  out.frames = cleaned;
  if (cleaned.frame_count < 4) return out;
  const std::vector<double> unc = pop_ratios(model, uncleaned);
  // Each handle's ratio over the whole motion, measured again only after a window is kept.
  std::vector<quality::HandlePop> now =
      quality::handle_pop_ratios(quality_frames(model, out.frames));
  Repairer r{model, uncleaned, out.frames};
  std::vector<double> cur;
  for (const quality::HandlePop& p : now) cur.push_back(p.pop_ratio);
  RepairRun run{model,
                options,
                r,
                unc,
                cur,
                skate_of(model, cleaned),
                std::max(kPopContext, int(std::lround(kSkateContext * cleaned.fps)))};
  const size_t handles = unc.size();
  std::vector<char> popping(handles, 0), given_up(handles, 0);
  for (size_t i = 0; i < handles; ++i) {
    popping[i] = run.cur[i] > unc[i];
    out.handles_popping += popping[i];
    out.worst_rise_before = std::max(out.worst_rise_before, run.cur[i] - unc[i]);
  }
  out.skate_before = run.skate.mean();
  for (int round = 0; round < kRepairRounds; ++round) {
    int worst = -1;
    for (size_t i = 0; i < handles; ++i) {
      run.cur[i] = now[i].pop_ratio;
      if (!given_up[i] && run.cur[i] > unc[i] &&
          (worst < 0 || run.cur[i] - unc[i] > run.cur[worst] - unc[worst]))
        worst = int(i);
    }
    if (worst < 0) break;
    given_up[worst] = !run.repair(worst, now[worst].frame, out);
    if (!given_up[worst]) now = quality::handle_pop_ratios(quality_frames(model, out.frames));
  }
  for (size_t i = 0; i < handles; ++i) {
    out.handles_repaired += popping[i] && now[i].pop_ratio <= unc[i];
    out.worst_rise_after = std::max(out.worst_rise_after, now[i].pop_ratio - unc[i]);
  }
  out.skate_after = skate_of(model, out.frames).mean();
  return out;
}

}  // namespace shaker
