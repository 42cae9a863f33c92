# tests of the ik module
shaker_test(shaker_ik_tests
  SOURCES constraint_jacobian_test.cc pose_distance_test.cc mass_speed_test.cc constraint_engine_test.cc solver_test.cc standard_problems_test.cc mass_matrix_test.cc
          key_goals_test.cc solid_floor_constraint_test.cc prioritized_solve_test.cc
  DEPS shaker_ik shaker_ik_fixtures)
