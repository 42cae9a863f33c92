# tests of the scene module: the registry, scene files, coordination, running a scene
shaker_test(scene_test
  SOURCES registry_test.cc scene_file_test.cc run_scene_test.cc
  DEPS shaker_scene shaker_io)
# the physics half of a scene (issue 14)
shaker_test(scene_physics_test
  SOURCES scene_physics_test.cc
  DEPS shaker_scene shaker_physics)
