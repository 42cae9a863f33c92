# One fuzz test (cmake -P, from CTest). MODE=run: a few seconds of fuzzing from the corpus
# (CORPUS, read-only; what the run finds goes to a scratch folder WORK). MODE=replay: every file
# of REGRESSIONS once. Either fails on a crash, a sanitizer report, an input slower than 5 s or
# over 2 GB of memory; the offending input is left in WORK.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
set(limits -timeout=5 -rss_limit_mb=2048 -artifact_prefix=${WORK}/)
if(MODE STREQUAL "replay")
  file(GLOB inputs ${REGRESSIONS}/*)
  if(NOT inputs)
    message("no past inputs in ${REGRESSIONS}")
    return()
  endif()
  set(command ${FUZZER} ${limits} ${inputs})
else()
  set(dict)
  if(EXISTS ${DICT})
    set(dict -dict=${DICT})
  endif()
  set(command ${FUZZER} ${limits} -max_len=65536 -seed=1 -runs=100000 -max_total_time=6
              ${dict} ${WORK}/corpus ${CORPUS})
endif()
execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second" done "${out}")
if(NOT rc EQUAL 0)
  message("${out}")
  message(FATAL_ERROR "${FUZZER} failed (exit ${rc}); the input is in ${WORK}")
endif()
message("${FUZZER}: ${done}(s), no crash, no slow input")
