#include "io/path_nail.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

namespace shaker {

ik::TimedConstraint path_nail(const ik::ActorPoint& point, std::vector<Vec3> targets, double t0,
                              double fps, GroupSet groups, int priority) {
  const int last = int(targets.size()) - 1;
  auto at = [targets = std::move(targets), t0, fps, last](double t) {
    return targets[std::clamp(int(std::lround((t - t0) * fps)), 0, last)];
  };
  return {std::make_shared<ik::NailConstraint>(point, at, priority), {t0, t0 + last / fps}, groups};
}

}  // namespace shaker
