# tests of the scene module: the registry, scene files, coordination, running a scene
shaker_test(scene_test
  SOURCES registry_test.cc scene_file_test.cc run_scene_test.cc
  DEPS shaker_scene shaker_io)
