// The floor path a walk follows, and the clip that bends a straight walk onto it. A polyline's
// gentle corners (up to kMaxRoundedTurn) are rounded by circular arcs, so the walker turns along
// a curve; sharper corners are the walk model's business (it stops, turns in place and walks
// on). The bend (a path warp, thesis 5.2.2's deformation by a rigid motion per instant) maps a
// walk along +Z — its root's z the progress, its x the sway — onto the path: the progress,
// scaled by `stride_scale`, becomes arc length, the sway an offset along the path's left normal,
// and the root's rotation turns with the path's heading. Every other curve is the operand's.
#pragma once

#include <span>
#include <vector>

#include "clip/clip.h"

namespace shaker::motion {

// The largest corner a path rounds (radians); sharper ones split the walk.
constexpr double kMaxRoundedTurn = 100.0 * kPi / 180.0;

// A piece of the path: a straight line (radius 0) or a circular arc.
struct PathPiece {
  Vec3 from{0.0};          // world, on the floor
  double heading = 0.0;    // at `from`, radians about +Y (0 faces +Z)
  double length = 0.0;     // metres
  double curvature = 0.0;  // 1/m, + turning left (counter-clockwise from above)
};

class FloorPath {
 public:
  // `points` (world, on the floor) from the start; corners up to kMaxRoundedTurn rounded with
  // arcs of at most `radius` metres (smaller where the segments are short). Throws shaker::Error
  // for fewer than two points, a zero-length segment or a sharper corner.
  FloorPath(std::span<const Vec3> points, double radius);

  double length() const { return length_; }
  Vec3 point(double s) const;      // s clamped to [0, length]; beyond it, straight on
  double heading(double s) const;  // radians
  const std::vector<PathPiece>& pieces() const { return pieces_; }

 private:
  const PathPiece& piece_at(double& s) const;  // s becomes the distance into the piece
  std::vector<PathPiece> pieces_;
  double length_ = 0.0;
};

// The bend. `lateral` offsets the sway (metres, to the left); the operand's root progress z maps
// to arc length s = stride_scale * (z - z_ref). The path is extended straight beyond its ends.
struct PathBend {
  double stride_scale = 1.0;
  double z_ref = 0.0;
  double lateral = 0.0;
};

ClipPtr make_path_bend(ClipPtr straight, std::shared_ptr<const FloorPath> path, PathBend bend);

// The heading of the segment from a to b (radians about +Y, 0 along +Z).
double segment_heading(const Vec3& a, const Vec3& b);

}  // namespace shaker::motion
