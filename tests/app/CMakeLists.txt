shaker_test(app_test
  SOURCES cli_test.cc io_cli_test.cc run_command.cc
  DEPS shaker_core)
target_compile_definitions(app_test PRIVATE SHAKER_EXE="$<TARGET_FILE:shaker>")
add_dependencies(app_test shaker)
# tests of the app (the shaker command line, run as a user runs it)
shaker_test(app_preview_test
  SOURCES preview_command_test.cc
  DEPS)
add_dependencies(app_preview_test shaker)
