// The mass matrix of thesis 4.3.6.3, eq. 4.15: M_rs = sum over bodyparts j of
// trace(dR_j/dq_r^T tau_j dR_j/dq_s), the kinetic-energy metric on DOF velocities, from the
// per-bodypart mass tensors (eq. 4.16) accumulated up the hierarchy in one FK pass. The diagonal
// approximation (the thesis' default for IK) takes linear time; the full matrix quadratic.
#pragma once

#include <Eigen/Core>
#include <span>

#include "ik/kinematics.h"

namespace shaker::ik {

// out[s] = M_ss for every native DOF of the actor (kin must be updated with moments).
void diagonal_mass_matrix(const Kinematics& kin, std::span<double> out);
// The same for the DOFs with a solve column (columns[s] >= 0) only, the rest of `out` untouched:
// a solve holding most of the body pays for its live joints alone.
void diagonal_mass_matrix(const Kinematics& kin, std::span<double> out,
                          std::span<const int> columns);
// The full symmetric dof_count × dof_count matrix.
void full_mass_matrix(const Kinematics& kin, Eigen::Ref<Eigen::MatrixXd> out);

}  // namespace shaker::ik
