// A path parameter: a polyline of floor points in the actor's frame at the action's start,
// written `X,Z;X,Z;...` (metres, x left, z forward), as a walk follows it. The actor's own
// origin is the path's implicit first point. Bounded so that any input is cheap to reject: at
// most kMaxPathPoints points, each within the declaration's box, the whole at most the
// declaration's `max` metres long.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "motion/parameter.h"

namespace shaker::motion {

constexpr size_t kMaxPathPoints = 64;

// Reads `X,Z;X,Z;...` into floor points (y = 0). Throws shaker::Error naming the parameter and
// the offending point (its index from 1 and its text) when a point is not two finite numbers, or
// when there are none or more than kMaxPathPoints.
std::vector<Vec3> read_path(const ParameterDecl& decl, std::string_view text);

// The points as read_path reads them ("0,2;1.5,2").
std::string format_path(std::span<const Vec3> points);

// The length of the polyline from the actor's origin through `points`, metres.
double path_length(std::span<const Vec3> points);

// The first point outside the declaration's box (x and z of min_point..max_point), as
// "point K (X,Z)", or "" when every point lies inside.
std::string path_point_outside(const ParameterDecl& decl, std::span<const Vec3> points);

}  // namespace shaker::motion
