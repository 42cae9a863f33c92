# tests of the render module (lavapipe, with the Khronos validation layer on)
shaker_test(render_golden_test
  SOURCES render_fixture.cc golden_test.cc light_test.cc validation_lifetime_test.cc
  DEPS shaker_render)
shaker_test(render_sphere_mesh_test
  SOURCES sphere_mesh_test.cc shadow_fit_test.cc
  DEPS shaker_render)
shaker_test(render_output_test
  SOURCES render_fixture.cc frame_writer_test.cc background_writer_test.cc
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

# A CI-sized preview under synchronisation validation and best practices (VK_LAYER_ENABLES turns
# them on in the Khronos layer): --validate exits 1 on any message, from the instance's creation
# to its destruction; the best-practices advisories accepted are listed with their reasons in
# engine/render/validation.cc.
add_test(NAME render_preview_sync_validation
  COMMAND shaker preview ${PROJECT_SOURCE_DIR}/styles/check-watch/default.style
          --out ${CMAKE_CURRENT_BINARY_DIR}/preview-sync --validate --device lavapipe
          --size 160x120 --every 30 --no-video --ground-truth)
set_tests_properties(render_preview_sync_validation PROPERTIES
  ENVIRONMENT "VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT:VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT"
  FAIL_REGULAR_EXPRESSION "validation:"
  TIMEOUT 120)

# --validate fails the command when the layer reports anything: the layer's ARM-specific best
# practices (not accepted here) report the samplers, so the preview must exit 1 after printing
# them.
add_test(NAME render_preview_validate_exits_nonzero
  COMMAND sh -c "\"$0\" preview \"$1\" --out \"$2\" --validate --device lavapipe --size 160x120 --every 30 --no-video 2>&1; echo \"exit=$?\""
          $<TARGET_FILE:shaker> ${PROJECT_SOURCE_DIR}/styles/check-watch/default.style
          ${CMAKE_CURRENT_BINARY_DIR}/preview-arm)
set_tests_properties(render_preview_validate_exits_nonzero PROPERTIES
  ENVIRONMENT "VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT:VALIDATION_CHECK_ENABLE_VENDOR_SPECIFIC_ARM"
  PASS_REGULAR_EXPRESSION "validation: warning: \\[UNASSIGNED-BestPractices-vkCreateSampler[^\n]*\n.*Vulkan validation message\\(s\\)\nexit=1"
  TIMEOUT 120)
