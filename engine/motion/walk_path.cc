#include "motion/walk_path.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace shaker::motion {

namespace {

Vec3 forward(double heading) { return {std::sin(heading), 0.0, std::cos(heading)}; }
Vec3 left_of(double heading) { return {std::cos(heading), 0.0, -std::sin(heading)}; }

Vec3 along(const PathPiece& p, double d) {
  if (p.curvature == 0.0) return p.from + forward(p.heading) * d;
  const double r = 1.0 / p.curvature;  // signed: the centre lies to the left for r > 0
  const Vec3 centre = p.from + left_of(p.heading) * r;
  const double h = p.heading + d * p.curvature;
  return centre - left_of(h) * r;
}

class BentWalk final : public Clip {
 public:
  BentWalk(ClipPtr straight, std::shared_ptr<const FloorPath> path, PathBend bend)
      : Clip(straight->model()),
        straight_(std::move(straight)),
        path_(std::move(path)),
        bend_(bend) {}

  TimeInterval interval() const override { return straight_->interval(); }
  GroupSet defined_groups(double t, const BelowLevels* below) const override {
    return straight_->defined_groups(t, below);
  }
  void evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const override {
    const GroupSet root = group_bit(root_group(model()));
    if (!(groups & root)) {
      straight_->evaluate(t, groups, out, below);
      return;
    }
    straight_->evaluate(t, groups, out, below);
    const Vec3 r = out.root;
    const double s = bend_.stride_scale * (r.z - bend_.z_ref);
    const double h = path_->heading(s);
    out.root = path_->point(s) + left_of(h) * (r.x + bend_.lateral) + Vec3(0.0, r.y, 0.0);
    out.rotations[0] = axis_angle({0.0, 1.0, 0.0}, h) * out.rotations[0];
  }

 private:
  ClipPtr straight_;
  std::shared_ptr<const FloorPath> path_;
  PathBend bend_;
};

}  // namespace

double segment_heading(const Vec3& a, const Vec3& b) { return std::atan2(b.x - a.x, b.z - a.z); }

FloorPath::FloorPath(std::span<const Vec3> points, double radius) {
  if (points.size() < 2) throw Error("walk path: expected at least two points");
  const size_t n = points.size();
  std::vector<double> headings, lengths;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double l = std::hypot(points[i + 1].x - points[i].x, points[i + 1].z - points[i].z);
    if (l < 1e-6) throw Error("walk path: segment " + std::to_string(i + 1) + " has no length");
    lengths.push_back(l);
    headings.push_back(segment_heading(points[i], points[i + 1]));
  }
  // Each corner's turn and the tangent length its arc takes from both neighbouring segments.
  std::vector<double> turn(n, 0.0), cut(n, 0.0), r(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    turn[i] = std::remainder(headings[i] - headings[i - 1], 2.0 * kPi);
    if (std::abs(turn[i]) > kMaxRoundedTurn + 1e-9)
      throw Error("walk path: corner " + std::to_string(i) + " is too sharp to round");
    const double t = std::tan(std::abs(turn[i]) / 2.0);
    if (t < 1e-9) continue;
    const double room = 0.45 * std::min(lengths[i - 1], lengths[i]);
    r[i] = std::min(radius, room / t);
    cut[i] = r[i] * t;
  }
  for (size_t i = 0; i + 1 < n; ++i) {
    const double straight = lengths[i] - cut[i] - cut[i + 1];
    const Vec3 start = points[i] + forward(headings[i]) * cut[i];
    if (straight > 0.0) pieces_.push_back({start, headings[i], straight, 0.0});
    if (i + 2 < n && cut[i + 1] > 0.0) {
      const double k = (turn[i + 1] > 0.0 ? 1.0 : -1.0) / r[i + 1];
      pieces_.push_back({points[i + 1] - forward(headings[i]) * cut[i + 1], headings[i],
                         std::abs(turn[i + 1]) * r[i + 1], k});
    }
  }
  for (const PathPiece& p : pieces_) length_ += p.length;
}

const PathPiece& FloorPath::piece_at(double& s) const {
  if (s <= 0.0) return pieces_.front();
  for (const PathPiece& p : pieces_) {
    if (s <= p.length) return p;
    s -= p.length;
  }
  s += pieces_.back().length;
  return pieces_.back();
}

Vec3 FloorPath::point(double s) const {
  const PathPiece& p = piece_at(s);
  if (s < 0.0 || s > p.length) {  // beyond the ends: straight on along the end's heading
    const double end = s < 0.0 ? 0.0 : p.length;
    return along(p, end) + forward(p.heading + end * p.curvature) * (s - end);
  }
  return along(p, s);
}

double FloorPath::heading(double s) const {
  const PathPiece& p = piece_at(s);
  return p.heading + std::clamp(s, 0.0, p.length) * p.curvature;
}

ClipPtr make_path_bend(ClipPtr straight, std::shared_ptr<const FloorPath> path, PathBend bend) {
  if (!straight || !path) throw Error("path bend: null operand or path");
  return std::make_shared<BentWalk>(std::move(straight), std::move(path), bend);
}

}  // namespace shaker::motion
