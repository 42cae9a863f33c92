// Continuity: the pop ratio, each handle's frame-to-frame step against the steps around it.
#include <algorithm>
#include <limits>

#include "quality/measures.h"

namespace shaker::quality {

namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// The larger of a step's two neighbours; kNone at the motion's ends, where a step has one
// (compared with the step before alone, the last step of any motion that speeds up as it
// ends, or with the step after alone, the first of one that slows down as it starts, would
// read as a pop).
double neighbours(std::span<const double> steps, int k) {
  if (k < 1 || k + 1 >= int(steps.size())) return kNone;
  return std::max(steps[k - 1], steps[k + 1]);
}

// The larger of the steps flanking the pair steps[k], steps[k + 1]; kNone unless both exist (a
// one-frame spike is an out and back between two steps of the motion around it).
double pair_flanks(std::span<const double> steps, int k) {
  if (k < 1 || k + 2 >= int(steps.size())) return kNone;
  return std::max(steps[k - 1], steps[k + 2]);
}

// The step's reference: the smallest over the windows holding it — the step alone (the issue's
// definition) and the step paired with the one before or after it, so that a one-frame spike is
// measured against the motion around both its steps rather than against its own return.
double reference(std::span<const double> steps, int k) {
  return std::min({neighbours(steps, k), pair_flanks(steps, k - 1), pair_flanks(steps, k)});
}

HandlePop handle_pop_ratio(const MotionGeometry& g, const Handle& h, std::vector<double>& steps) {
  steps.clear();
  for (int f = 1; f < g.frames(); ++f)
    steps.push_back(glm::length(g.handle_position(f, h) - g.handle_position(f - 1, h)));
  HandlePop worst{h.name, 0.0, 0};
  for (int k = 0; k < int(steps.size()); ++k) {
    const double r = reference(steps, k);
    if (r == kNone) continue;  // the first and last steps: only ever neighbours
    const double ratio = steps[k] / std::max(r, kPopFloorStep);
    if (ratio > worst.pop_ratio) worst = {h.name, ratio, k + 1};
  }
  return worst;
}

}  // namespace

HandlePop pop_site(const MotionGeometry& g) {
  HandlePop worst;
  std::vector<double> steps;
  for (const Handle& h : g.model().handles()) {
    HandlePop p = handle_pop_ratio(g, h, steps);
    if (p.pop_ratio > worst.pop_ratio) worst = std::move(p);
  }
  return worst;
}

std::vector<HandlePop> handle_pop_ratios(const MotionFrames& motion) {
  validate_inputs(motion, {}, {}, {});
  const MotionGeometry g(motion);
  std::vector<HandlePop> out;
  std::vector<double> steps;
  for (const Handle& h : g.model().handles()) out.push_back(handle_pop_ratio(g, h, steps));
  return out;
}

}  // namespace shaker::quality
