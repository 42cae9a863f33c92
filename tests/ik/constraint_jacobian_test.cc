// Every constraint's analytic Jacobian against central finite differences at random poses.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/error.h"
#include "ik/joint_constraint.h"
#include "ik/orientation_constraints.h"
#include "ik/position_constraints.h"
#include "skeleton/humanoid.h"
#include "test_util.h"

namespace shaker::ik {
namespace {

using testing::random_dofs;
using testing::SingleActor;

// Largest |analytic − numeric| over every entry, relative to the Jacobian's largest entry.
double jacobian_error(const Constraint& c, std::mt19937& rng, double scale = 1.0) {
  const CharacterModel& m = humanoid();
  SingleActor sa(m);
  const std::vector<double> q = random_dofs(m, rng, scale);
  std::vector<double> v0, jac, vp, vm;
  sa.eval(c, q, v0, &jac);
  const int n = m.dof_count(), k = c.rows();
  double worst = 0.0, biggest = 1e-12;
  const double h = 1e-6;
  for (int s = 0; s < n; ++s) {
    std::vector<double> qp = q, qm = q;
    qp[s] += h;
    qm[s] -= h;
    sa.eval(c, qp, vp, nullptr);
    sa.eval(c, qm, vm, nullptr);
    for (int i = 0; i < k; ++i) {
      const double num = (vp[i] - vm[i]) / (2 * h);
      const double ana = jac[size_t(i) * n + s];
      worst = std::max(worst, std::fabs(num - ana));
      biggest = std::max(biggest, std::fabs(ana));
    }
  }
  return worst / biggest;
}

const CharacterModel& H() { return humanoid(); }

TEST(ConstraintJacobian, NailMatchesFiniteDifferences) {
  std::mt19937 rng(1);
  const NailConstraint c(actor_point(H(), "R_Hand.palm"), Vec3(0.3, 1.2, 0.4));
  for (int trial = 0; trial < 10; ++trial) EXPECT_LT(jacobian_error(c, rng), 1e-6);
}

TEST(ConstraintJacobian, NailOnTrajectoryUsesTheTime) {
  const NailConstraint c(actor_point(H(), "L_Foot.heel"),
                         std::function<Vec3(double)>([](double t) { return Vec3(t, 0, 0); }));
  SingleActor sa(H());
  sa.kin.update(std::vector<double>(H().dof_count(), 0.0), true);
  std::vector<double> v(3), j(3 * H().dof_count());
  std::vector<double> rest(H().dof_count(), 0.0);
  rest[1] = 1.0;
  sa.kin.update(rest, true);
  c.evaluate(sa.ctx(2.0), v, JacobianRows{j.data(), H().dof_count()});
  const Vec3 heel = sa.kin.point(kLFoot, Vec3(0, -0.05, -0.05));
  EXPECT_NEAR(v[0], heel.x - 2.0, 1e-12);
  std::mt19937 rng(2);
  EXPECT_LT(jacobian_error(c, rng), 1e-6);
}

TEST(ConstraintJacobian, PointToPointMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  const PointToPointConstraint c(actor_point(H(), "R_Hand.palm"), actor_point(H(), "L_Hand.palm"));
  for (int trial = 0; trial < 10; ++trial) EXPECT_LT(jacobian_error(c, rng), 1e-6);
}

TEST(ConstraintJacobian, OrientationToQuaternionMatchesFiniteDifferences) {
  std::mt19937 rng(4);
  const OrientationConstraint c(BodyFrame{0, kRHand}, quat_exp(Vec3(0.3, -0.2, 0.5)));
  for (int trial = 0; trial < 10; ++trial) EXPECT_LT(jacobian_error(c, rng), 1e-6);
}

TEST(ConstraintJacobian, OrientationToBodypartMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  const OrientationConstraint c(BodyFrame{0, kRHand}, BodyFrame{0, kLFoot},
                                quat_exp(Vec3(0.1, 0.2, -0.3)));
  for (int trial = 0; trial < 10; ++trial) EXPECT_LT(jacobian_error(c, rng), 1e-6);
}

TEST(ConstraintJacobian, AimAtPointMatchesFiniteDifferences) {
  std::mt19937 rng(6);
  const AimConstraint c(actor_point(H(), "Head.eyes"), Vec3(0, 0, 1), Vec3(0.2, 1.5, 2.0));
  for (int trial = 0; trial < 10; ++trial) EXPECT_LT(jacobian_error(c, rng, 0.5), 1e-6);
}

TEST(ConstraintJacobian, AimAtHandleMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  const AimConstraint c(actor_point(H(), "Head.eyes"), Vec3(0, 0, 1),
                        actor_point(H(), "R_Hand.fingertip"));
  for (int trial = 0; trial < 10; ++trial) EXPECT_LT(jacobian_error(c, rng, 0.5), 1e-6);
}

TEST(ConstraintJacobian, HalfPlaneMatchesFiniteDifferencesWhenActive) {
  std::mt19937 rng(8);
  // A plane well above the hand: always violated, so always active.
  const HalfPlaneConstraint c(actor_point(H(), "R_Hand.palm"), Vec3(0, 1, 0), 3.0);
  for (int trial = 0; trial < 10; ++trial) EXPECT_LT(jacobian_error(c, rng), 1e-6);
}

TEST(ConstraintJacobian, HalfPlaneIsInactiveAboveTheMargin) {
  const HalfPlaneConstraint c(actor_point(H(), "R_Hand.palm"), Vec3(0, 1, 0), 0.0);
  SingleActor sa(H());
  std::vector<double> q(H().dof_count(), 0.0), v, j;
  q[1] = 1.0;
  sa.eval(c, q, v, &j);
  EXPECT_EQ(v[0], 0.0);
  for (double x : j) EXPECT_EQ(x, 0.0);
}

TEST(ConstraintJacobian, CentreOfMassMatchesFiniteDifferences) {
  std::mt19937 rng(9);
  const CentreOfMassConstraint point(0, Vec3(0, 1, 0), false);
  const CentreOfMassConstraint line(0, Vec3(0, 1, 0), true);
  for (int trial = 0; trial < 10; ++trial) {
    EXPECT_LT(jacobian_error(point, rng), 1e-6);
    EXPECT_LT(jacobian_error(line, rng), 1e-6);
  }
}

TEST(ConstraintJacobian, JointValueMatchesFiniteDifferences) {
  std::mt19937 rng(10);
  const JointValueConstraint one(0, H().first_dof(kRShin), 0.5);
  const JointValueConstraint whole(H(), 0, kRBicep, quat_exp(Vec3(0.2, 0.1, -0.3)));
  for (int trial = 0; trial < 5; ++trial) {
    EXPECT_LT(jacobian_error(one, rng), 1e-6);
    EXPECT_LT(jacobian_error(whole, rng), 1e-6);
  }
}

// Constraints between two actors of one state vector (actor 0's DOFs in columns 0..n-1, actor
// 1's in n..2n-1): the Jacobian covers both sides.
double two_actor_jacobian_error(const Constraint& c, std::mt19937& rng) {
  const CharacterModel& m = humanoid();
  const int n = m.dof_count(), k = c.rows();
  Kinematics kin0(m), kin1(m);
  std::vector<int> cols0(n), cols1(n);
  for (int i = 0; i < n; ++i) {
    cols0[i] = i;
    cols1[i] = n + i;
  }
  const Kinematics* kp[] = {&kin0, &kin1};
  const int* cp[] = {cols0.data(), cols1.data()};
  std::vector<double> q = random_dofs(m, rng, 1.0), q1 = random_dofs(m, rng, 1.0);
  q1[2] += 0.8;  // the second actor stands in front of the first
  q.insert(q.end(), q1.begin(), q1.end());
  auto eval = [&](const std::vector<double>& x, std::vector<double>& v, std::vector<double>* j) {
    kin0.update(std::span<const double>(x.data(), n), true);
    kin1.update(std::span<const double>(x.data() + n, n), true);
    v.assign(k, 0.0);
    std::vector<double> dummy;
    std::vector<double>& jj = j ? *j : dummy;
    jj.assign(size_t(k) * 2 * n, 0.0);
    c.evaluate(EvalContext{kp, cp, 0.0}, v, JacobianRows{jj.data(), 2 * n});
  };
  std::vector<double> v0, jac, vp, vm;
  eval(q, v0, &jac);
  double worst = 0.0, biggest = 1e-12;
  const double h = 1e-6;
  bool both_sides[2] = {false, false};
  for (int s = 0; s < 2 * n; ++s) {
    std::vector<double> qp = q, qm = q;
    qp[s] += h;
    qm[s] -= h;
    eval(qp, vp, nullptr);
    eval(qm, vm, nullptr);
    for (int i = 0; i < k; ++i) {
      const double num = (vp[i] - vm[i]) / (2 * h);
      const double ana = jac[size_t(i) * 2 * n + s];
      worst = std::max(worst, std::fabs(num - ana));
      biggest = std::max(biggest, std::fabs(ana));
      if (std::fabs(ana) > 1e-3) both_sides[s >= n] = true;
    }
  }
  EXPECT_TRUE(both_sides[0] && both_sides[1]);
  return worst / biggest;
}

TEST(ConstraintJacobian, TwoActorConstraintsMatchFiniteDifferences) {
  std::mt19937 rng(14);
  const PointToPointConstraint p2p(actor_point(H(), "R_Hand.palm", 0),
                                   actor_point(H(), "L_Hand.palm", 1));
  const AimConstraint aim(actor_point(H(), "Head.eyes", 0), Vec3(0, 0, 1),
                          actor_point(H(), "Head.eyes", 1));
  const OrientationConstraint orient(BodyFrame{0, kRHand}, BodyFrame{1, kLHand},
                                     quat_exp(Vec3(0.1, -0.2, 0.3)));
  for (int trial = 0; trial < 5; ++trial) {
    EXPECT_LT(two_actor_jacobian_error(p2p, rng), 1e-6);
    EXPECT_LT(two_actor_jacobian_error(aim, rng), 1e-6);
    EXPECT_LT(two_actor_jacobian_error(orient, rng), 1e-6);
  }
}

TEST(ConstraintJacobian, ExpMapLeftJacobianMatchesFiniteDifferences) {
  const Vec3 v(0.4, -0.7, 0.2);
  const Mat3 jl = exp_map_left_jacobian(v);
  for (int k = 0; k < 3; ++k) {
    const double h = 1e-6;
    Vec3 dv(0.0);
    dv[k] = h;
    // omega = log(exp(v + dv) exp(v)^-1) / h.
    const Vec3 w = quat_log(quat_exp(v + dv) * glm::conjugate(quat_exp(v))) / h;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(w[i], jl[k][i], 1e-5);
  }
}

TEST(ConstraintValidation, RejectsBadInput) {
  EXPECT_THROW(NailConstraint(ActorPoint{}, Vec3(NAN, 0, 0)), Error);
  EXPECT_THROW(NailConstraint(ActorPoint{}, std::function<Vec3(double)>()), Error);
  EXPECT_THROW(HalfPlaneConstraint(ActorPoint{}, Vec3(0.0), 0.0), Error);
  EXPECT_THROW(OrientationConstraint(BodyFrame{}, Quat(2, 0, 0, 0)), Error);
  EXPECT_THROW(AimConstraint(ActorPoint{}, Vec3(0.0), Vec3(1, 0, 0)), Error);
  EXPECT_THROW(JointValueConstraint(0, 0, INFINITY), Error);
  EXPECT_THROW(JointValueConstraint(H(), 0, 99, identity_quat()), Error);
  EXPECT_THROW(actor_point(H(), "R_Hand.plam"), Error);
  const CharacterModel* models[] = {&H()};
  EXPECT_THROW(NailConstraint(ActorPoint{1, 0, Vec3(0.0)}, Vec3(0.0)).validate(models), Error);
  EXPECT_THROW(NailConstraint(ActorPoint{0, 40, Vec3(0.0)}, Vec3(0.0)).validate(models), Error);
  EXPECT_THROW(JointValueConstraint(0, 49, 0.0).validate(models), Error);
}

}  // namespace
}  // namespace shaker::ik
