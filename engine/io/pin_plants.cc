#include "io/pin_plants.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/error.h"
#include "ik/constraint_engine.h"
#include "ik/position_constraints.h"
#include "skeleton/forward_kinematics.h"

namespace shaker {

PinnedPlants pin_plants(const CharacterModel& model, const SampledFrames& frames,
                        const std::vector<FootPlant>& plants, int threads) {
  const char* const kSide[2] = {"L_Foot", "R_Foot"};
  for (const FootPlant& p : plants) {
    if (p.foot < 0 || p.foot > 1 || p.first_frame < 0 || p.last_frame < p.first_frame ||
        p.last_frame >= frames.frame_count)
      throw Error("pin plants: plant of foot " + std::to_string(p.foot) + " over frames " +
                  std::to_string(p.first_frame) + ".." + std::to_string(p.last_frame) +
                  " does not lie within the " + std::to_string(frames.frame_count) + " frames");
  }
  PinnedPlants out;
  // Nothing to pin, or one frame, which every nail at its own position already holds.
  if (plants.empty() || frames.frame_count < 2) {
    out.frames = frames;
    return out;
  }
  auto rough = std::make_shared<SampledPrimitive>(model, frames);
  std::vector<ik::TimedConstraint> nails;
  Pose pose;
  for (const FootPlant& p : plants) {
    const std::string side = kSide[p.foot];
    const ik::ActorPoint heel = ik::actor_point(model, side + ".heel");
    const ik::ActorPoint ball = ik::actor_point(model, side + ".ball");
    // The flattest frame: both handles as low as they get together.
    double best_height = HUGE_VAL;
    Vec3 heel_at{0.0}, ball_at{0.0};
    for (int f = p.first_frame; f <= p.last_frame; ++f) {
      sampled_pose(frames, f, model.bodypart_count(), pose);
      const Vec3 h = world_point(model, pose, heel.bodypart, heel.local);
      const Vec3 b = world_point(model, pose, ball.bodypart, ball.local);
      if (std::max(h.y, b.y) < best_height) {
        best_height = std::max(h.y, b.y);
        heel_at = h;
        ball_at = b;
      }
    }
    const TimeInterval active{rough->frame_time(p.first_frame), rough->frame_time(p.last_frame)};
    const GroupSet groups =
        ik::chain_groups(model, heel.bodypart) | ik::chain_groups(model, ball.bodypart);
    nails.push_back({std::make_shared<ik::NailConstraint>(heel, heel_at), active, groups});
    nails.push_back({std::make_shared<ik::NailConstraint>(ball, ball_at), active, groups});
  }
  out.nails = int(nails.size());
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
