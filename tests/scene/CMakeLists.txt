# tests of the scene module: the registry, scene files, coordination, running a scene
shaker_test(scene_test
  SOURCES registry_test.cc scene_file_test.cc run_scene_test.cc moving_reference_test.cc
  DEPS shaker_scene shaker_io)
# scene files of references read in linear work (its own binary: it counts allocations)
shaker_test(scene_scaling_test
  SOURCES scene_scaling_test.cc
  DEPS shaker_scene shaker_allocation_counter)
# the physics half of a scene (issue 14)
shaker_test(scene_physics_test
  SOURCES scene_physics_test.cc
  DEPS shaker_scene shaker_physics)

# triggers (issue 14): their evaluation from frame facts and their syntax in scene files
shaker_test(trigger_test
  SOURCES trigger_test.cc trigger_file_test.cc
  DEPS shaker_scene)

# triggers carried out in a running scene: script edits at t and the actors re-synthesised
shaker_test(scene_triggers_test
  SOURCES scene_triggers_test.cc
  DEPS shaker_scene)

# issue 15: tweaks in scene files, read and honoured by a run
shaker_test(scene_tweaks_test
  SOURCES scene_tweaks_test.cc
  DEPS shaker_scene)

# the sandbox loop (issue 14): the simulation feeding the triggers, re-synthesis from their frame
shaker_test(sandbox_loop_test
  SOURCES sandbox_loop_test.cc
  DEPS shaker_scene shaker_physics)

# balls-at-a-box (issue 14): its goals, the quality bounds and the triggers it fires
shaker_test(balls_at_a_box_test
  SOURCES balls_at_a_box_test.cc
  DEPS shaker_scene shaker_physics)
