#include "ik/constraint_engine.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <thread>

#include "clip/recorder.h"
#include "clip/space_warp.h"
#include "core/error.h"
#include "ik/constraint_parts.h"
#include "skeleton/dofs.h"

namespace shaker::ik {

namespace {

// A constraint's active frames [first, last].
struct FrameSpan {
  int first = 0, last = -1;
};

struct Frames {
  double start = 0.0, fps = 30.0;
  int count = 0;
  double time(int f) const { return start + f / fps; }
  // Frame nearest t, clamped.
  int nearest(double t) const {
    return std::clamp(int(std::lround((t - start) * fps)), 0, count - 1);
  }
};

FrameSpan active_frames(const Frames& fr, const TimeInterval& iv) {
  if (iv.start == iv.end) {
    const int f = int(std::lround((iv.start - fr.start) * fr.fps));
    return f >= 0 && f < fr.count ? FrameSpan{f, f} : FrameSpan{};
  }
  FrameSpan s;
  s.first = std::max(0, int(std::ceil((iv.start - fr.start) * fr.fps - 1e-9)));
  s.last = std::min(fr.count - 1, int(std::floor((iv.end - fr.start) * fr.fps + 1e-9)));
  return s;
}

// Solves one frame: the constraints active at it, the pose `start` (also the reference), live
// groups `groups`. Returns the result; the solution is written into `pose`.
IkResult solve_frame(Solver& solver, const CharacterModel& m, const Pose& reference,
                     GroupSet groups, std::span<const ConstraintPtr> active, double time,
                     Pose& pose) {
  IkActor actor;
  actor.model = &m;
  actor.pose = reference;
  actor.reference = &reference;
  actor.live = live_dofs(m, groups);
  IkResult r = solver.solve(std::span<IkActor>(&actor, 1), active, time);
  pose = actor.pose;
  return r;
}

// Runs body(begin, end) over [0, count) split into contiguous blocks, one per thread; each item
// is computed the same way whatever the split, so results do not depend on the thread count.
template <typename Body>
void parallel_blocks(int count, int threads, const Body& body) {
  threads = std::max(1, std::min(threads, count));
  if (threads == 1) {
    body(0, count);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(threads);
  for (int i = 0; i < threads; ++i) {
    const int b = int(int64_t(count) * i / threads), e = int(int64_t(count) * (i + 1) / threads);
    pool.emplace_back([&, i, b, e] {
      try {
        body(b, e);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
  }
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

GroupSet chain_groups(const CharacterModel& model, int bodypart) {
  if (bodypart < 0 || bodypart >= model.bodypart_count())
    throw Error("chain_groups: bodypart index " + std::to_string(bodypart) + " is out of range");
  GroupSet g = kNoGroups;
  for (int b = bodypart; b >= 0; b = model.bodypart(b).parent)
    g |= group_bit(model.bodypart(b).group);
  return g;
}

ConstraintEngineResult run_constraint_engine(const ClipPtr& rough_cut,
                                             std::span<const TimedConstraint> constraints,
                                             std::span<const BracketKey> brackets,
                                             const ConstraintEngineOptions& options) {
  // ---- Validation, before any work.
  if (!rough_cut) throw Error("constraint engine: the rough-cut clip is null");
  const CharacterModel& m = rough_cut->model();
  if (!(options.fps > 0.0) || !std::isfinite(options.fps))
    throw Error("constraint engine: frame rate must be positive, found " +
                format_number(options.fps));
  if (options.threads < 0)
    throw Error("constraint engine: thread count must be >= 0, found " +
                std::to_string(options.threads));
  const TimeInterval iv = rough_cut->interval();
  Frames fr{iv.start, options.fps, int(std::floor(iv.duration() * options.fps + 1e-9)) + 1};
  if (!std::isfinite(iv.start) || !std::isfinite(iv.end) || iv.duration() * options.fps < 1.0)
    throw Error("constraint engine: the rough-cut is shorter than one frame at " +
                format_number(options.fps) + " fps");
  for (double t : {iv.start, iv.end}) {
    if (!rough_cut->full_complement(t))
      throw Error("constraint engine: the rough-cut does not define every group at t=" +
                  format_number(t) + " s");
  }
  const CharacterModel* models[] = {&m};
  std::vector<FrameSpan> spans(constraints.size());
  for (size_t i = 0; i < constraints.size(); ++i) {
    const TimedConstraint& c = constraints[i];
    const std::string which = "constraint " + std::to_string(i);
    if (!c.constraint) throw Error("constraint engine: " + which + " is null");
    c.constraint->validate(models);
    if (!std::isfinite(c.active.start) || !std::isfinite(c.active.end) ||
        c.active.end < c.active.start)
      throw Error("constraint engine: " + which + " (" + c.constraint->describe() +
                  ") has an interval that is not finite or ends before it starts");
    if (c.groups == kNoGroups || (c.groups & ~m.all_groups()) != 0)
      throw Error("constraint engine: " + which + " (" + c.constraint->describe() +
                  ") needs a non-empty set of the model's groups to key");
    spans[i] = active_frames(fr, c.active);
    if (spans[i].first > spans[i].last)
      throw Error("constraint engine: " + which + " (" + c.constraint->describe() +
                  ") is active at no frame of the rough-cut [" + format_number(iv.start) + ", " +
                  format_number(iv.end) + "] s");
  }
  for (size_t i = 0; i < brackets.size(); ++i) {
    const BracketKey& k = brackets[i];
    if (!std::isfinite(k.time) || !iv.contains(k.time))
      throw Error("constraint engine: bracketing key " + std::to_string(i) +
                  " at t=" + format_number(k.time) + " s lies outside the rough-cut [" +
                  format_number(iv.start) + ", " + format_number(iv.end) + "] s");
    if ((k.groups & ~m.all_groups()) != 0)
      throw Error("constraint engine: bracketing key " + std::to_string(i) +
                  " names groups the model lacks");
  }

  // The constraints a key at frame f solves and keys: those switching there and, through shared
  // groups, every active one that touches them or the bracketing key's groups. A persistent
  // constraint on groups nothing keyed there shares is left to its own keys: keying it would
  // bend its groups' warp between them (a layer's switch on the arms must not move the walking
  // legs). Constraints that reach the root, and bracketing keys on every group, share the root's
  // group, so a script without layers keys every active constraint.
  auto keyed_at = [&](int f, GroupSet g, std::vector<char>& in) {
    in.assign(constraints.size(), 0);
    if (!options.split_parts) {  // one solve: every active constraint keyed
      for (size_t i = 0; i < constraints.size(); ++i) {
        if (f < spans[i].first || f > spans[i].last) continue;
        in[i] = 1;
        g |= constraints[i].groups;
      }
      return g;
    }
    for (size_t i = 0; i < constraints.size(); ++i) {
      if (f != spans[i].first && f != spans[i].last) continue;
      in[i] = 1;
      g |= constraints[i].groups;
    }
    for (bool grew = true; grew;) {
      grew = false;
      for (size_t i = 0; i < constraints.size(); ++i) {
        if (in[i] || f < spans[i].first || f > spans[i].last || !(constraints[i].groups & g))
          continue;
        in[i] = 1;
        g |= constraints[i].groups;
        grew = true;
      }
    }
    return g;
  };
  // The constraints of `in`, solved from `reference` into `pose`: in one solve over `live` when
  // they are one part (constraint_parts.h), else part after part, each over its own groups.
  auto solve_chosen = [&](Solver& solver, const std::vector<char>& in, GroupSet live,
                          const Pose& reference, double t, std::vector<ConstraintPart>& parts,
                          Pose& pose) {
    if (options.split_parts) {
      split_parts(constraints, in, parts);
    } else {
      parts.assign(1, ConstraintPart{});
      for (size_t i = 0; i < in.size(); ++i)
        if (in[i]) parts[0].constraints.push_back(constraints[i].constraint);
    }
    IkResult all;
    all.solved = true;
    Pose from = reference;
    for (const ConstraintPart& part : parts) {
      const IkResult r = solve_frame(solver, m, from, parts.size() == 1 ? live : part.groups,
                                     part.constraints, t, pose);
      all.solved = all.solved && r.solved;
      all.iterations += r.iterations;
      all.residuals.insert(all.residuals.end(), r.residuals.begin(), r.residuals.end());
      from = pose;
    }
    return all;
  };

  // ---- 1. Warp keys at bracketing and (de)activation frames. Every constraint active at such
  // a frame is either switching there or persistent, so its groups are keyed.
  std::map<int, GroupSet> key_frames;
  for (const BracketKey& k : brackets) key_frames[fr.nearest(k.time)] |= k.groups;
  for (const FrameSpan& s : spans) {
    key_frames[s.first] |= kNoGroups;
    key_frames[s.last] |= kNoGroups;
  }
  const int threads = options.threads == 0 ? int(std::max(1u, std::thread::hardware_concurrency()))
                                           : options.threads;
  ConstraintEngineResult result;
  struct KeyFrame {
    int frame;
    GroupSet groups;
    Pose pose;
    bool zero;
  };
  std::vector<KeyFrame> key_list;
  for (const auto& [f, bracket_groups] : key_frames) {
    std::vector<char> in;
    const GroupSet g = keyed_at(f, bracket_groups, in);
    const bool none = std::find(in.begin(), in.end(), 1) == in.end();
    if (g != kNoGroups) key_list.push_back({f, g, Pose(), none});
  }
  // The key solves are independent of each other too.
  parallel_blocks(int(key_list.size()), threads, [&](int begin, int end) {
    Solver solver(options.solver);
    std::vector<char> in;
    std::vector<ConstraintPart> parts;
    Pose rough = m.rest_pose();
    for (int i = begin; i < end; ++i) {
      KeyFrame& k = key_list[i];
      if (k.zero) continue;
      const double t = fr.time(k.frame);
      keyed_at(k.frame, k.groups, in);
      rough_cut->pose(t, rough);
      solve_chosen(solver, in, k.groups, rough, t, parts, k.pose);
    }
  });
  SpaceWarpKeys keys;
  GroupSet keyed_after_start = kNoGroups;  // ease_from_start: groups keyed past frame 0
  for (const KeyFrame& k : key_list) {
    GroupSet eased = kNoGroups;
    if (options.ease_from_start && k.frame > 0) {
      eased = k.groups & ~keyed_after_start;
      keyed_after_start |= k.groups;
    }
    for (const auto& [groups, tangents] : {std::pair{k.groups & ~eased, WarpTangents::kSmooth},
                                           std::pair{eased, WarpTangents::kG1}}) {
      if (groups == kNoGroups) continue;
      if (k.zero)
        keys.zero(m, fr.time(k.frame), groups, tangents);
      else
        keys.pose(m, fr.time(k.frame), k.pose, groups, tangents);
    }
  }
  result.warp_keys = int(key_list.size());
  SpaceWarpOptions warp_options;
  warp_options.fps = options.fps;
  ClipPtr warped = keys.empty() ? rough_cut : make_space_warp(rough_cut, keys, warp_options);
  result.warped = warped;

  // ---- 2. Per-frame IK on the warped clip, frames split into contiguous blocks per thread.
  FrameRecorder recorder(m, fr.fps, fr.start, fr.count, m.all_groups());
  std::vector<double> residual(fr.count, 0.0);
  std::vector<char> constrained(fr.count, 0), ok(fr.count, 1);
  std::vector<int> iterations(fr.count, 0);
  auto run_block = [&](int begin, int end) {
    Solver s(options.solver);
    std::vector<char> in(constraints.size(), 0);
    std::vector<ConstraintPart> parts;
    Pose base = m.rest_pose(), out = base;
    for (int f = begin; f < end; ++f) {
      const double t = fr.time(f);
      warped->pose(t, base);
      GroupSet g = kNoGroups;
      for (size_t i = 0; i < constraints.size(); ++i) {
        in[i] = f >= spans[i].first && f <= spans[i].last;
        if (in[i]) g |= constraints[i].groups;
      }
      if (g == kNoGroups) {
        clamp_pose(m, base);
        recorder.record(f, base);
        continue;
      }
      const IkResult r = solve_chosen(s, in, g, base, t, parts, out);
      constrained[f] = 1;
      ok[f] = r.solved;
      iterations[f] = r.iterations;
      for (double x : r.residuals) residual[f] = std::max(residual[f], x);
      recorder.record(f, out);
    }
  };
  parallel_blocks(fr.count, threads, run_block);
  for (int f = 0; f < fr.count; ++f) {
    if (!constrained[f]) continue;
    ++result.constrained_frames;
    result.iterations += iterations[f];
    result.max_residual = std::max(result.max_residual, residual[f]);
    if (!ok[f]) result.unsolved_frames.push_back(f);
  }
  result.final_cut = recorder.finish();
  return result;
}

}  // namespace shaker::ik
