# tests of the script module: the director, its stages and the script's reserved parameters
shaker_test(script_test
  SOURCES director_test.cc director_wait_test.cc
  DEPS shaker_quality shaker_script shaker_motion)
