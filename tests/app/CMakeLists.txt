# Runs the shaker binary from a test (tests/app, tests/style).
add_library(shaker_cli_runner STATIC run_command.cc cli_files.cc)
target_include_directories(shaker_cli_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shaker_cli_runner PRIVATE SHAKER_EXE="$<TARGET_FILE:shaker>"
  SHAKER_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(shaker_cli_runner shaker)

shaker_test(app_test
  SOURCES cli_test.cc io_cli_test.cc export_motion_cli_test.cc act_command_test.cc
  DEPS shaker_core shaker_cli_runner)
add_dependencies(app_test shaker)
# tests of the app (the shaker command line, run as a user runs it)
# In the sanitizer build, `shaker preview` ends by destroying its Vulkan instance, and the loader
# then unloads lavapipe: LSan can no longer name the module of lavapipe's leftover allocations,
# so tests/sanitizers/lsan.supp cannot match them. Leak checks stay on for the in-process render
# tests (golden images, frame writer), which cover the same renderer code.
set(_preview_env "")
if(SHAKER_SANITIZE)
  set(_preview_env PROPERTIES ENVIRONMENT "LSAN_OPTIONS=detect_leaks=0")
endif()
shaker_test(app_preview_test
  SOURCES preview_command_test.cc preview_ground_truth_test.cc run_scene_cli_test.cc
  DEPS shaker_cli_runner
  ${_preview_env})
add_dependencies(app_preview_test shaker)

# the gestures of issue 12 (part A) through the command line
shaker_test(gesture_cli_test
  SOURCES gesture_describe_test.cc
  DEPS shaker_core shaker_cli_runner)
add_dependencies(gesture_cli_test shaker)

# issue 12, part B: describe, list and act for head-shake, relief-wipe, sigh, motionless, rest
shaker_test(gestures_b_cli_test
  SOURCES gestures_b_cli_test.cc
  DEPS shaker_core shaker_cli_runner)
add_dependencies(gestures_b_cli_test shaker)

# the sandbox benchmark of issue 14 through the command line
shaker_test(bench_sandbox_test
  SOURCES bench_sandbox_test.cc
  DEPS shaker_core shaker_cli_runner)
add_dependencies(bench_sandbox_test shaker)

# the preview benchmark of issue 10 through the command line
shaker_test(bench_preview_test
  SOURCES bench_preview_test.cc
  DEPS shaker_render shaker_cli_runner)
add_dependencies(bench_preview_test shaker)
