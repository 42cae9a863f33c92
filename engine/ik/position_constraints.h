// Point constraints of thesis 4.3.6.6: nail a body point to a world point or a trajectory,
// point-to-point between two body points (same or different actors), a half-plane a body point
// must stay on the positive side of (the floor), and the centre of mass of a whole actor.
#pragma once

#include "ik/constraint.h"

namespace shaker::ik {

// C = x(q) − target(t), 3 rows.
class NailConstraint final : public Constraint {
 public:
  NailConstraint(ActorPoint point, Vec3 target, int priority = 0);
  // A time-varying target: `trajectory(t)` at the solve's time.
  NailConstraint(ActorPoint point, std::function<Vec3(double)> trajectory, int priority = 0);

  int rows() const override { return 3; }
  std::string describe() const override { return "nail"; }
  void evaluate(const EvalContext& ctx, std::span<double> c, JacobianRows j) const override;
  void validate(std::span<const CharacterModel* const> models) const override;

  const ActorPoint& point() const { return point_; }
  Vec3 target(double t) const { return trajectory_ ? trajectory_(t) : target_; }

 private:
  ActorPoint point_;
  Vec3 target_;
  std::function<Vec3(double)> trajectory_;
};

// C = x_a(q) − x_b(q), 3 rows; either side may be a different actor.
class PointToPointConstraint final : public Constraint {
 public:
  PointToPointConstraint(ActorPoint a, ActorPoint b, int priority = 0);
  int rows() const override { return 3; }
  std::string describe() const override { return "point-to-point"; }
  void evaluate(const EvalContext& ctx, std::span<double> c, JacobianRows j) const override;
  void validate(std::span<const CharacterModel* const> models) const override;

 private:
  ActorPoint a_, b_;
};

// n · x(q) − offset >= 0 (n unit): an inequality, 1 row, active only while the point is below
// `margin` above the plane; then C = min(0, n · x − offset), so the point is pushed back onto
// the plane and may not approach it further.
class HalfPlaneConstraint final : public Constraint {
 public:
  HalfPlaneConstraint(ActorPoint point, Vec3 normal, double offset, int priority = 0,
                      double margin = 1e-3);
  int rows() const override { return 1; }
  std::string describe() const override { return "half-plane"; }
  void evaluate(const EvalContext& ctx, std::span<double> c, JacobianRows j) const override;
  void validate(std::span<const CharacterModel* const> models) const override;

 private:
  ActorPoint point_;
  Vec3 normal_;
  double offset_, margin_;
};

// The whole actor's centre of mass at a point (3 rows) or on the vertical line through it
// (2 rows: x and z).
class CentreOfMassConstraint final : public Constraint {
 public:
  CentreOfMassConstraint(int actor, Vec3 target, bool vertical_line, int priority = 0);
  int rows() const override { return vertical_line_ ? 2 : 3; }
  std::string describe() const override { return "centre-of-mass"; }
  bool needs_moments() const override { return true; }
  void evaluate(const EvalContext& ctx, std::span<double> c, JacobianRows j) const override;
  void validate(std::span<const CharacterModel* const> models) const override;

 private:
  int actor_;
  Vec3 target_;
  bool vertical_line_;
};

}  // namespace shaker::ik
