# tests of the physics module: determinism, resting and bouncing, proxies, contacts, grasps,
# releases, the event log and every invalid input
shaker_test(physics_test
  SOURCES world_test.cc proxy_test.cc grasp_test.cc contact_test.cc invalid_test.cc
    shapes_test.cc
  DEPS shaker_physics shaker_skeleton)
