# tests of the app (the shaker command line, run as a user runs it)
shaker_test(app_preview_test
  SOURCES preview_command_test.cc
  DEPS)
add_dependencies(app_preview_test shaker)
