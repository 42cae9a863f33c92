# tests of the render module (lavapipe, with the Khronos validation layer on)
shaker_test(render_golden_test
  SOURCES render_fixture.cc golden_test.cc validation_lifetime_test.cc
  DEPS shaker_render)
shaker_test(render_sphere_mesh_test
  SOURCES sphere_mesh_test.cc
  DEPS shaker_render)
shaker_test(render_output_test
  SOURCES render_fixture.cc frame_writer_test.cc
  DEPS shaker_render)
shaker_test(render_ground_truth_test
  SOURCES render_fixture.cc json_reader.cc ground_truth_test.cc ground_truth_files_test.cc
  DEPS shaker_render)
shaker_test(render_viewer_test
  SOURCES render_fixture.cc viewer_test.cc
  DEPS shaker_render)
# Regenerates tests/render/golden/*.png from the current renderer.
add_custom_target(render_golden_update
  COMMAND ${CMAKE_COMMAND} -E env SHAKER_UPDATE_GOLDEN=1 $<TARGET_FILE:render_golden_test>
          --gtest_filter=Golden.RestPose:Golden.ArmRaised:Golden.SeveralActors:Golden.Shadows
  DEPENDS render_golden_test
  COMMENT "regenerating the render golden images in tests/render/golden/")
