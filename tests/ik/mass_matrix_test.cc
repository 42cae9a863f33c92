// The mass matrix of thesis eq. 4.15 against the kinetic energy of the body's points: for any
// DOF velocity q̇, q̇ᵀ M q̇ = Σ_bodyparts ∫ ρ |ẋ|², measured here by finite differences of
// the mass displacement (pose distance) along q̇.
#include "ik/mass_matrix.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <random>
#include <vector>

#include "ik/pose_distance.h"
#include "skeleton/humanoid.h"
#include "test_util.h"

namespace shaker::ik {
namespace {

const CharacterModel& H() { return humanoid(); }

// Σ ∫ρ|x(q + h q̇) − x(q − h q̇)|² / (2h)².
double kinetic_metric(const std::vector<double>& q, const std::vector<double>& qd) {
  const double h = 1e-5;
  std::vector<double> qp = q, qm = q;
  for (size_t i = 0; i < q.size(); ++i) {
    qp[i] += h * qd[i];
    qm[i] -= h * qd[i];
  }
  Kinematics kp(H()), km(H());
  kp.update(qp, false);
  km.update(qm, false);
  double e = 0.0;
  for (int b = 0; b < H().bodypart_count(); ++b) {
    const Bodypart& part = H().bodypart(b);
    const double d = bodypart_displacement(part, kp.world(b), km.world(b));
    e += d * d / part.mass;  // bodypart_displacement = sqrt(m ∫ρ|Δx|²)
  }
  return e / (4.0 * h * h);
}

TEST(MassMatrix, FullMatrixIsTheKineticEnergyMetric) {
  std::mt19937 rng(21);
  std::normal_distribution<double> g;
  const int n = H().dof_count();
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<double> q = testing::random_dofs(H(), rng, 1.0);
    Kinematics kin(H());
    kin.update(q, true);
    Eigen::MatrixXd m(n, n);
    full_mass_matrix(kin, m);
    std::vector<double> diag(n);
    diagonal_mass_matrix(kin, diag);
    EXPECT_LT((m - m.transpose()).norm(), 1e-9 * m.norm());
    for (int s = 0; s < n; ++s) EXPECT_NEAR(m(s, s), diag[s], 1e-9 * m.norm());
    for (int k = 0; k < 3; ++k) {
      std::vector<double> qd(n);
      Eigen::VectorXd v(n);
      for (int i = 0; i < n; ++i) v(i) = qd[i] = g(rng);
      const double metric = v.dot(m * v), numeric = kinetic_metric(q, qd);
      EXPECT_GT(metric, 0.0);
      EXPECT_NEAR(metric, numeric, 1e-5 * numeric);
    }
    // One DOF at a time: the diagonal alone.
    for (int s : {0, 4, H().first_dof(kRBicep) + 1, H().first_dof(kLShin)}) {
      std::vector<double> qd(n, 0.0);
      qd[s] = 1.0;
      EXPECT_NEAR(diag[s], kinetic_metric(q, qd), 1e-5 * diag[s]) << "dof " << s;
    }
  }
}

}  // namespace
}  // namespace shaker::ik
