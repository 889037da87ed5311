# Run a fuzz target once on each file of DIR (libFuzzer runs the files given and stops): every
# input that once crashed, hung or leaked must now pass.
#   cmake -DTARGET=path/to/fuzz_target -DDIR=regressions/<target> [-DLSAN_SUPP=file]
#         [-DASAN=asan_options] -P run_regressions.cmake
cmake_policy(VERSION 3.25)
file(GLOB inputs LIST_DIRECTORIES false ${DIR}/*)
list(FILTER inputs EXCLUDE REGEX "/README[^/]*$")
if(NOT inputs)
  message(STATUS "no regression inputs in ${DIR}")
  return()
endif()
if(NOT DEFINED ASAN)
  set(ASAN "allocator_may_return_null=1")
endif()
set(ENV{ASAN_OPTIONS} "${ASAN}")  # as scripts/fuzz runs them
if(LSAN_SUPP)
  set(ENV{LSAN_OPTIONS} "suppressions=${LSAN_SUPP}:print_suppressions=0")
endif()
execute_process(COMMAND ${TARGET} -timeout=10 -rss_limit_mb=2048 ${inputs}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
list(LENGTH inputs n)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${TARGET} failed (exit ${rc}) on the regression inputs of ${DIR}:\n${out}")
endif()
message(STATUS "${n} regression inputs passed")
