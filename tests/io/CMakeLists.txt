# tests of the io module
shaker_test(io_bvh_parser_test SOURCES bvh_parser_test.cc DEPS shaker_io)
shaker_test(io_retarget_test SOURCES retarget_test.cc DEPS shaker_io_adopt)
shaker_test(io_pin_plants_test SOURCES pin_plants_test.cc DEPS shaker_io_adopt)
shaker_test(io_segment_export_test SOURCES segment_export_test.cc DEPS shaker_io_adopt)
shaker_test(io_cmu_files_test SOURCES cmu_files_test.cc DEPS shaker_io_adopt)
shaker_test(io_clean_quality_test SOURCES clean_quality_test.cc DEPS shaker_io_adopt)
shaker_test(io_feet_test SOURCES feet_test.cc DEPS shaker_io)
shaker_test(io_unseen_trials_test SOURCES unseen_trials_test.cc edited_trials.cc DEPS shaker_io)
shaker_test(io_stance_test SOURCES stance_test.cc edited_trials.cc DEPS shaker_io)
shaker_test(io_import_limits_test SOURCES import_limits_test.cc edited_trials.cc DEPS shaker_io)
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
else()
  add_test(NAME io_three_test COMMAND ${CMAKE_COMMAND} -E echo "npm not found: skipped")
  set_tests_properties(io_three_test PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()

# The BVH parser's libFuzzer target, built with clang (the default build uses g++) over the
# sources of the modules it runs, and a bounded run of it as a test; a skip without clang.
if(SHAKER_CLANGXX)
  set(_fuzz_sources ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/bvh_fuzzer.cc)
  foreach(_lib shaker_io shaker_clip shaker_skeleton shaker_core)
    get_target_property(_srcs ${_lib} SOURCES)
    get_target_property(_dir ${_lib} SOURCE_DIR)
    foreach(_s ${_srcs})
      list(APPEND _fuzz_sources ${_dir}/${_s})
    endforeach()
  endforeach()
  set(_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/bvh_fuzzer)
  add_custom_command(OUTPUT ${_fuzzer}
    COMMAND ${SHAKER_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/engine ${_fuzz_sources}
            -o ${_fuzzer}
    DEPENDS ${_fuzz_sources}
    COMMENT "Building the BVH fuzzer with ${SHAKER_CLANGXX}"
    VERBATIM)
  add_custom_target(io_bvh_fuzzer ALL DEPENDS ${_fuzzer})
  # libFuzzer adds what it finds to the first corpus folder: emptied before each run, so every
  # run starts from the seeds alone and does the same work.
  set(_corpus ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  add_test(NAME io_bvh_fuzz
    COMMAND sh -c "rm -rf '${_corpus}' && mkdir -p '${_corpus}' && exec '${_fuzzer}' -runs=30000 -max_len=4096 -timeout=10 -seed=1 '${_corpus}' '${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds'")
  set_tests_properties(io_bvh_fuzz PROPERTIES TIMEOUT 120)
else()
  add_test(NAME io_bvh_fuzz COMMAND ${CMAKE_COMMAND} -E echo "clang++ not found: fuzzing skipped")
  set_tests_properties(io_bvh_fuzz PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()
