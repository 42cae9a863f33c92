#include "physics/body_trajectory.h"

#include <cmath>

#include "core/error.h"

namespace shaker::physics {

BodyState BodyTrajectory::at(double t) const {
  if (frames.empty()) throw Error("body " + describe_token(name) + " has no recorded frames");
  if (!std::isfinite(t)) throw Error("body " + describe_token(name) + ": a time not finite");
  const double f = t * fps;
  if (f <= 0.0) return frames.front();
  const double last = double(frames.size() - 1);
  if (f >= last) return frames.back();
  const size_t k = size_t(std::floor(f));
  const double u = f - double(k);
  const BodyState& a = frames[k];
  const BodyState& b = frames[k + 1];
  return {glm::mix(a.position, b.position, u), slerp(a.rotation, b.rotation, u),
          glm::mix(a.velocity, b.velocity, u), glm::mix(a.angular_velocity, b.angular_velocity, u)};
}

std::vector<BodyTrajectory> start_trajectories(const PhysicsState& state, double fps) {
  if (!(fps > 0.0) || fps > 1000.0)
    throw Error("body trajectories: fps expected in (0, 1000], got " + format_number(fps));
  std::vector<BodyTrajectory> out;
  for (int i = 0; i < body_count(state); ++i)
    out.push_back({model(state).bodies[i].name, fps, {body_state(state, i)}});
  return out;
}

void record_frame(const PhysicsState& state, std::vector<BodyTrajectory>& trajectories) {
  if (int(trajectories.size()) != body_count(state))
    throw Error("body trajectories: " + std::to_string(trajectories.size()) + " trajectories for " +
                std::to_string(body_count(state)) + " bodies");
  for (int i = 0; i < body_count(state); ++i)
    trajectories[i].frames.push_back(body_state(state, i));
}

}  // namespace shaker::physics
