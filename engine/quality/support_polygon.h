// The support polygon of planted feet and the centre of mass against it, on the floor plane
// (world x, z).
#pragma once

#include <span>
#include <vector>

#include "core/math.h"

namespace shaker::quality {

using FloorPoint = glm::dvec2;  // (world x, world z)

// The convex hull, counter-clockwise in (x, z), without repeated or collinear points: 0 to 2
// points when the input is that degenerate.
std::vector<FloorPoint> convex_hull(std::vector<FloorPoint> points);

// How far p lies outside the hull (0 inside or on its boundary; infinity for an empty hull).
double distance_outside(std::span<const FloorPoint> hull, const FloorPoint& p);

}  // namespace shaker::quality
