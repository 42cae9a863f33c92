add_executable(shaker
  main.cc commands.cc skeleton_command.cc demo_command.cc
  bench_command.cc bench_timing.cc bench_clip.cc bench_ik.cc bench_cleanup.cc bench_render.cc bench_ground_truth.cc bench_preview.cc
  bench_import_bvh.cc validate_command.cc preview_command.cc preview_motions.cc
  import_bvh_command.cc export_mjcf_command.cc export_motion_command.cc cli_options.cc
  bench_export_motion.cc bench_parse.cc act_command.cc describe_command.cc data_paths.cc
  bench_library.cc bench_script.cc run_command.cc scene_frames.cc bench_scene.cc frame_command.cc
  bench_sandbox.cc)
target_include_directories(shaker PRIVATE ${PROJECT_SOURCE_DIR}/engine)
target_compile_definitions(shaker PRIVATE SHAKER_VERSION="${PROJECT_VERSION}"
                                          SHAKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(shaker PRIVATE shaker_engine shaker_clip_fixtures shaker_ik_fixtures)
