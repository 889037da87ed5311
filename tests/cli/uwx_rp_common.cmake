# Helpers of the uwx-rp command-line tests (included by tests/cli/uwx_rp_*.cmake; not a test).
cmake_policy(VERSION 3.25)
if(NOT UWX_RP OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DUWX_RP=path/to/uwx-rp -DWORK=dir -P uwx_rp_<name>.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(failures "")

# uwx_rp_run(ARGS...): runs uwx-rp in WORK; sets rc, out, err in the caller.
macro(uwx_rp_run)
  execute_process(COMMAND "${UWX_RP}" ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
endmacro()

# uwx_rp_run_ok(label ARGS...): uwx_rp_run, and a failure unless the exit code is 0.
macro(uwx_rp_run_ok label)
  uwx_rp_run(${ARGN})
  if(NOT rc EQUAL 0)
    set(failures "${failures}\n  ${label}: exit code ${rc}, expected 0")
  endif()
endmacro()

# uwx_rp_value(var text row column): the column-th value (0-based) of the table row `row`.
function(uwx_rp_value var text row column)
  # `row` is a regular expression; the columns after it are separated by spaces ("-": none).
  string(REGEX MATCH "\n${row} +([^\n]*)" line "${text}")
  string(REGEX MATCHALL "[^ ]+" values "${CMAKE_MATCH_1}")
  list(LENGTH values n)
  if(column GREATER_EQUAL n)
    set(${var} "" PARENT_SCOPE)
  else()
    list(GET values ${column} v)
    set(${var} "${v}" PARENT_SCOPE)
  endif()
endfunction()

# uwx_rp_expect_in(label value lo hi): lo <= value <= hi (if() compares numbers as doubles).
function(uwx_rp_expect_in label value lo hi)
  if(value STREQUAL "" OR NOT value GREATER_EQUAL lo OR NOT value LESS_EQUAL hi)
    set(failures "${failures}\n  ${label}: \"${value}\", expected in [${lo}, ${hi}]" PARENT_SCOPE)
  else()
    message("ok   ${label}: ${value} in [${lo}, ${hi}]")
  endif()
endfunction()

macro(uwx_rp_finish name)
  if(failures)
    message(FATAL_ERROR "${name}: failed:${failures}\n  stdout: ${out}\n  stderr: ${err}")
  endif()
endmacro()
