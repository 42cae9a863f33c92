# The scene: an ECS registry, scene files (TOML through toml++), coordination across actors and
# the stages that run a scene into its state.
find_package(tomlplusplus REQUIRED)
shaker_module(scene
  SOURCES scene_model.cc scene_toml.cc scene_file.cc scene_script_file.cc scene_tweaks_file.cc after.cc
          coordination.cc scene_world.cc run_scene.cc scene_metrics.cc scene_text.cc
          scene_physics.cc scene_connections.cc scene_triggers_file.cc trigger_eval.cc scene_triggers.cc trigger_loop.cc
          sandbox_loop.cc loop_body_actions.cc loop_events.cc sandbox_metrics.cc
  DEPS shaker_physics shaker_quality shaker_script shaker_motion shaker_skeleton tomlplusplus::tomlplusplus)
