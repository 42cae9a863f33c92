# Fuzzing as a kept practice (docs/fuzzing.md): one libFuzzer target per input the engine reads,
# a corpus per target in corpus/NAME (seeds, merged and minimised by scripts/fuzz.sh), and the
# past crash and slow inputs in regressions/NAME, replayed by a test. Built with clang in its own
# project (project/CMakeLists.txt); without clang every test reports a skip.
set(SHAKER_FUZZERS style bvh cleanup style_export mjcf cli_options scene)

if(NOT SHAKER_CLANGXX)
  foreach(f ${SHAKER_FUZZERS})
    add_test(NAME fuzz_${f}
      COMMAND ${CMAKE_COMMAND} -E echo "fuzz_${f} SKIPPED: clang++ not found (install 'clang')")
    set_tests_properties(fuzz_${f} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
  endforeach()
  return()
endif()

include(ExternalProject)
string(REPLACE ";" "|" _fuzzers "${SHAKER_FUZZERS}")
ExternalProject_Add(shaker_fuzzers
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/project
  BINARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/project
  LIST_SEPARATOR |
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${SHAKER_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
             -DSHAKER_ENGINE_DIR=${PROJECT_SOURCE_DIR}/engine
             -DSHAKER_FUZZ_DIR=${CMAKE_CURRENT_SOURCE_DIR}
             -DSHAKER_FUZZERS=${_fuzzers}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON
  USES_TERMINAL_BUILD OFF)

# Per target: a short run from its corpus (inputs up to 64 KiB, each input that takes over 5 s
# is a failure, as is a crash, a sanitizer report or more than 2 GB), and the replay of its past
# crash and slow inputs.
foreach(f ${SHAKER_FUZZERS})
  set(_args -DFUZZER=${CMAKE_CURRENT_BINARY_DIR}/project/${f}_fuzzer
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run/${f}
            -DCORPUS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${f}
            -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${f}
            -DDICT=${CMAKE_CURRENT_SOURCE_DIR}/dict/${f}.dict)
  add_test(NAME fuzz_${f} COMMAND ${CMAKE_COMMAND} ${_args} -DMODE=run
                                  -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  add_test(NAME fuzz_${f}_regressions COMMAND ${CMAKE_COMMAND} ${_args} -DMODE=replay
                                              -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz_${f} fuzz_${f}_regressions PROPERTIES TIMEOUT 120)
endforeach()
