shaker_module(ik
  SOURCES kinematics.cc constraint.cc position_constraints.cc orientation_constraints.cc
          joint_constraint.cc mass_matrix.cc joint_limits.cc cholesky.cc prioritized_solve.cc
          subproblem.cc solver.cc
          standard_problems.cc pose_distance.cc mass_speed.cc constraint_engine.cc
          example_motions.cc
  DEPS shaker_clip shaker_skeleton Eigen3::Eigen)
