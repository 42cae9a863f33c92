shaker_module(core
  SOURCES math.cc error.cc hermite.cc spherical_curve.cc statistics.cc
  DEPS glm::glm)
