#include "io/pin_plants.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/error.h"
#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "io/legs.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

PinnedPlants pin_plants(const CharacterModel& model, const SampledFrames& frames,
                        const std::vector<FootPlant>& plants, int threads) {
  for (const FootPlant& p : plants) {
    if (p.foot < 0 || p.foot > 1 || p.first_frame < 0 || p.last_frame < p.first_frame ||
        p.last_frame >= frames.frame_count)
      throw Error("pin plants: plant of foot " + std::to_string(p.foot) + " over frames " +
                  std::to_string(p.first_frame) + ".." + std::to_string(p.last_frame) +
                  " does not lie within the " + std::to_string(frames.frame_count) + " frames");
  }
  PinnedPlants out;
  // Nothing to pin, or one frame, which has no skate.
  if (plants.empty() || frames.frame_count < 2) {
    for (const FootPlant& p : plants) ++out.feet[p.foot].plants;
    out.frames = frames;
    return out;
  }
  auto rough = std::make_shared<SampledPrimitive>(model, frames);
  const HandleContacts contacts = handle_contacts(model, frames);
  std::vector<ik::TimedConstraint> nails;
  Pose pose;
  const int n = model.bodypart_count();
  auto at = [&](const ik::ActorPoint& point, int frame) {
    sampled_pose(frames, frame, n, pose);
    return world_point(model, pose, point.bodypart, point.local);
  };
  // One nail per run of contact frames of one handle inside a plant: the heel from heel-strike
  // until it rises, the ball from toe-strike until lift-off, so the heel still peels off before
  // toe-off and the body is left alone. Heel and ball are on one rigid foot, so where both touch
  // their nails must agree: every nail of a plant takes its handle where it is at the plant's
  // flattest frame with both touching (the one whose higher handle is lowest); a plant where
  // they never touch together nails each run at the handle's mean position over it.
  auto nail_runs = [&](int first, int end, const ik::ActorPoint& point,
                       const std::vector<char>& touch, int flat) {
    const GroupSet groups = ik::chain_groups(model, point.bodypart);
    for (int f = first; f <= end;) {
      if (!touch[f]) {
        ++f;
        continue;
      }
      int last = f;
      while (last + 1 <= end && touch[last + 1]) ++last;
      // A single frame has no skate to remove.
      if (last > f) {
        Vec3 target = flat >= 0 ? at(point, flat) : Vec3(0.0);
        if (flat < 0) {
          for (int g = f; g <= last; ++g) target += at(point, g);
          target /= double(last - f + 1);
        }
        const TimeInterval active{rough->frame_time(f), rough->frame_time(last)};
        nails.push_back({std::make_shared<ik::NailConstraint>(point, target), active, groups});
      }
      f = last + 1;
    }
  };
  const std::array<Leg, 2> legs = character_legs(model);
  for (const FootPlant& p : plants) {
    const ik::ActorPoint heel = ik::actor_point(model, legs[p.foot].heel->name);
    const ik::ActorPoint ball = ik::actor_point(model, legs[p.foot].ball->name);
    const std::vector<char>& hc = contacts.heel[p.foot];
    const std::vector<char>& bc = contacts.ball[p.foot];
    const size_t before = nails.size();
    // A plant holds its foot where the foot touches: each stretch of frames with its heel or
    // ball touching is held on its own (a foot shuffling or turning on the spot inside one long
    // plant touches down anew each time), at the stretch's flattest frame.
    for (int a = p.first_frame; a <= p.last_frame;) {
      if (!hc[a] && !bc[a]) {
        ++a;
        continue;
      }
      int b = a;
      while (b + 1 <= p.last_frame && (hc[b + 1] || bc[b + 1])) ++b;
      int flat = -1;
      double flat_height = HUGE_VAL;
      for (int f = a; f <= b; ++f) {
        if (!hc[f] || !bc[f]) continue;
        const double y = std::max(at(heel, f).y, at(ball, f).y);
        if (y < flat_height) {
          flat_height = y;
          flat = f;
        }
      }
      nail_runs(a, b, heel, hc, flat);
      nail_runs(a, b, ball, bc, flat);
      a = b + 1;
    }
    ++out.feet[p.foot].plants;
    out.feet[p.foot].nailed += nails.size() > before;
  }
  out.nails = int(nails.size());
  if (nails.empty()) {
    out.frames = frames;
    return out;
  }
  ik::ConstraintEngineOptions options;
  options.fps = frames.fps;
  options.threads = threads;
  const ik::ConstraintEngineResult r = ik::run_constraint_engine(rough, nails, {}, options);
  out.frames = r.final_cut->frames();
  if (out.frames.frame_count != frames.frame_count)
    throw Error("pin plants: the final-cut has " + std::to_string(out.frames.frame_count) +
                " frames, the motion " + std::to_string(frames.frame_count));
  out.warp_keys = r.warp_keys;
  out.constrained_frames = r.constrained_frames;
  out.unsolved_frames = r.unsolved_frames;
  out.max_residual = r.max_residual;
  return out;
}

}  // namespace shaker
