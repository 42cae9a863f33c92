# The physics world (issue 14): Bullet's double-precision build behind Shaker types; Bullet's
# headers and types stay inside this module's .cc files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet-float64)
shaker_require(BULLET_FOUND libbullet-dev "Bullet physics (double precision, bullet-float64)")
shaker_module(physics
  SOURCES physics_model.cc physics_shapes.cc physics_rules.cc build_world.cc physics_step.cc
          connections.cc body_actions.cc prop_path.cc contact.cc body_trajectory.cc event_log.cc
  DEPS shaker_skeleton shaker_core)
target_link_libraries(shaker_physics PRIVATE PkgConfig::BULLET)
