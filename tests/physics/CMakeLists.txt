# tests of the physics module: determinism, resting and bouncing, proxies, contacts, grasps,
# releases, the event log and every invalid input
shaker_test(physics_test
  SOURCES world_test.cc proxy_test.cc grasp_test.cc contact_test.cc invalid_test.cc
    shapes_test.cc
  DEPS shaker_physics shaker_skeleton)

# throws through the director, the final-cut and Bullet (issue 14): every style over 3..12 m,
# directions, both arcs: the released velocity within 2% of the plan, landing within 10 cm
shaker_test(throw_flight_test
  SOURCES throw_flight_test.cc
  DEPS shaker_physics shaker_script shaker_motion shaker_skeleton)
