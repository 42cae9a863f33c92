shaker_module(core
  SOURCES math.cc error.cc hermite.cc spherical_curve.cc
  DEPS glm::glm)
