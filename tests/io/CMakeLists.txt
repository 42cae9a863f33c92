# tests of the io module
shaker_test(io_bvh_parser_test SOURCES bvh_parser_test.cc DEPS shaker_io)
shaker_test(io_retarget_test SOURCES retarget_test.cc DEPS shaker_io_adopt)
shaker_test(io_pin_plants_test SOURCES pin_plants_test.cc cleaned_trials.cc edited_trials.cc DEPS shaker_io_adopt)
shaker_test(io_nail_ramps_test SOURCES nail_ramps_test.cc cleaned_trials.cc edited_trials.cc DEPS shaker_io_adopt)
shaker_test(io_floor_lift_test SOURCES floor_lift_test.cc cleaned_trials.cc edited_trials.cc DEPS shaker_io_adopt)
shaker_test(io_pop_repair_test SOURCES pop_repair_test.cc DEPS shaker_io_adopt)
shaker_test(io_segment_export_test SOURCES segment_export_test.cc DEPS shaker_io_adopt)
shaker_test(io_cmu_files_test SOURCES cmu_files_test.cc DEPS shaker_io_adopt)
shaker_test(io_clean_quality_test SOURCES clean_quality_test.cc DEPS shaker_io_adopt)
shaker_test(io_feet_test SOURCES feet_test.cc DEPS shaker_io)
shaker_test(io_unseen_trials_test SOURCES unseen_trials_test.cc edited_trials.cc DEPS shaker_io)
shaker_test(io_stance_test SOURCES stance_test.cc edited_trials.cc DEPS shaker_io)
shaker_test(io_import_limits_test SOURCES import_limits_test.cc edited_trials.cc DEPS shaker_io)
# Replaces operator new to count allocations: a binary of its own.
shaker_test(io_input_memory_test SOURCES input_memory_test.cc DEPS shaker_io shaker_style)
shaker_test(io_motion_export_test SOURCES motion_export_test.cc trajectory_files.cc
  DEPS shaker_io_adopt)

# MuJoCo (Debian's libmujoco-dev) loads the MJCF export. Its CMake package names a qhull include
# folder Debian does not ship, so the header and library are found directly.
find_path(SHAKER_MUJOCO_INCLUDE mujoco/mujoco.h)
find_library(SHAKER_MUJOCO_LIBRARY mujoco)
if(SHAKER_MUJOCO_INCLUDE AND SHAKER_MUJOCO_LIBRARY)
  shaker_test(io_mjcf_test SOURCES mjcf_test.cc DEPS shaker_io ${SHAKER_MUJOCO_LIBRARY})
  target_include_directories(io_mjcf_test PRIVATE ${SHAKER_MUJOCO_INCLUDE})
  # export-motion's trajectories played in MuJoCo.
  shaker_test(io_motion_mujoco_test SOURCES motion_mujoco_test.cc trajectory_files.cc
    DEPS shaker_io ${SHAKER_MUJOCO_LIBRARY})
  target_include_directories(io_motion_mujoco_test PRIVATE ${SHAKER_MUJOCO_INCLUDE})
else()
  message(STATUS "Shaker: MuJoCo not found; io_mjcf_test and io_motion_mujoco_test report a skip (install 'libmujoco-dev')")
  foreach(_t io_mjcf_test io_motion_mujoco_test)
    add_test(NAME ${_t} COMMAND ${CMAKE_COMMAND} -E echo "MuJoCo not found: skipped")
    set_tests_properties(${_t} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endforeach()
endif()

# The glTF export's tests share their scenes (tests/io/gltf_scenes.h) and the running of their
# Node scripts (node_script.h).
add_library(shaker_gltf_test_scenes STATIC gltf_scenes.cc node_script.cc)
target_link_libraries(shaker_gltf_test_scenes PUBLIC shaker_io)
target_compile_definitions(shaker_gltf_test_scenes PRIVATE SHAKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# three.js's BVHLoader reads our BVH export under Node: the setup test installs the npm package
# `three` into the build tree (Node and npm from the PATH; scripts/install-deps.sh installs them).
find_program(SHAKER_NPM npm)
if(SHAKER_NPM)
  add_test(NAME io_three_setup
    COMMAND ${SHAKER_NPM} install three@0.187.0 --prefix ${CMAKE_CURRENT_BINARY_DIR}/node
            --no-save --no-audit --no-fund --loglevel=error)
  set_tests_properties(io_three_setup PROPERTIES FIXTURES_SETUP three TIMEOUT 300)
  shaker_test(io_three_test SOURCES three_bvh_test.cc DEPS shaker_io
    PROPERTIES FIXTURES_REQUIRED three)
  # The glTF export played by three's GLTFLoader and AnimationMixer.
  shaker_test(io_three_gltf_test SOURCES three_gltf_test.cc DEPS shaker_gltf_test_scenes
    PROPERTIES FIXTURES_REQUIRED three)
else()
  foreach(_t io_three_test io_three_gltf_test)
    add_test(NAME ${_t} COMMAND ${CMAKE_COMMAND} -E echo "npm not found: skipped")
    set_tests_properties(${_t} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endforeach()
endif()

# The glTF export (docs/gltf-export.md), read back with nlohmann/json (Debian's
# nlohmann-json3-dev, header-only).
find_package(nlohmann_json 3 CONFIG QUIET)
shaker_test(io_gltf_shape_mesh_test SOURCES gltf_shape_mesh_test.cc DEPS shaker_io)
shaker_test(io_gltf_invalid_test SOURCES gltf_invalid_test.cc DEPS shaker_gltf_test_scenes)
if(nlohmann_json_FOUND)
  shaker_test(io_gltf_writer_test SOURCES gltf_writer_test.cc
    DEPS shaker_gltf_test_scenes nlohmann_json::nlohmann_json)
else()
  message(STATUS "Shaker: nlohmann/json not found; io_gltf_writer_test reports a skip (install 'nlohmann-json3-dev')")
  add_test(NAME io_gltf_writer_test COMMAND ${CMAKE_COMMAND} -E echo "nlohmann/json not found: skipped")
  set_tests_properties(io_gltf_writer_test PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()

# The Khronos glTF validator (npm package `gltf-validator`, pinned) checks every glTF file the
# tests write; the setup test installs it into the build tree as io_three_setup does three.
if(SHAKER_NPM)
  add_test(NAME io_gltf_validator_setup
    COMMAND ${SHAKER_NPM} install gltf-validator@2.0.0-dev.3.10
            --prefix ${CMAKE_CURRENT_BINARY_DIR}/gltf-validator
            --no-save --no-audit --no-fund --loglevel=error)
  set_tests_properties(io_gltf_validator_setup PROPERTIES FIXTURES_SETUP gltf_validator TIMEOUT 300)
  shaker_test(io_gltf_validator_test SOURCES gltf_validator_test.cc
    DEPS shaker_gltf_test_scenes shaker_script PROPERTIES FIXTURES_REQUIRED gltf_validator)
  # `shaker run --gltf` on the shipped default scene: its scene.gltf passes the validator too.
  find_program(SHAKER_NODE node)
  add_test(NAME io_gltf_validator_scene
    COMMAND sh -c "$<TARGET_FILE:shaker> run ${PROJECT_SOURCE_DIR}/scenes/default.toml --no-render --gltf --out ${CMAKE_CURRENT_BINARY_DIR}/gltf/default_scene >/dev/null && ${SHAKER_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/gltf_validate.mjs ${CMAKE_CURRENT_BINARY_DIR}/gltf-validator/node_modules/gltf-validator ${CMAKE_CURRENT_BINARY_DIR}/gltf/default_scene/scene.gltf")
  set_tests_properties(io_gltf_validator_scene PROPERTIES FIXTURES_REQUIRED gltf_validator)
else()
  add_test(NAME io_gltf_validator_test COMMAND ${CMAKE_COMMAND} -E echo "npm not found: skipped")
  set_tests_properties(io_gltf_validator_test PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()

# The BVH fuzzer is tests/fuzz/bvh_fuzzer.cc (tests/fuzz/CMakeLists.txt).
