shaker_module(core
  SOURCES math.cc error.cc hermite.cc spherical_curve.cc statistics.cc json_text.cc text_file.cc
  DEPS glm::glm)
