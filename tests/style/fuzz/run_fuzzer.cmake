# Runs the style parser fuzzer for a bounded number of inputs (cmake -P, from CTest). New
# inputs go to a scratch corpus in the build tree, never into the source tree's seed corpus.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
execute_process(
  COMMAND ${FUZZER} -runs=${RUNS} -max_len=4096 -seed=1 -timeout=10 -rss_limit_mb=2048
          -dict=${DICT} -artifact_prefix=${WORK}/ ${WORK}/corpus ${SEEDS}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE out)
string(REGEX MATCH "Done [0-9]+ runs in [0-9]+ second" done "${out}")
if(NOT rc EQUAL 0)
  message("${out}")
  message(FATAL_ERROR "style_parser_fuzzer failed (exit ${rc}); the crashing input is in ${WORK}")
endif()
message("style_parser_fuzzer: ${done}(s), no crash")
