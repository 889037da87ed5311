# `uwx inputs/dam_break_2d.yaml --check` validates the case and prints the set-up (particle count,
# h, a time-step estimate) and writes nothing: neither the default out/<case> nor the -o folder.
#   cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=scratch/dir -P check.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT SRC OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=dir -P check.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

set(failures "")
function(check_run label)
  execute_process(COMMAND "${UWX}" "${SRC}/inputs/dam_break_2d.yaml" --check ${ARGN}
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  set(why "")
  if(NOT rc EQUAL 0)
    string(APPEND why "  exit code ${rc}, expected 0\n")
  endif()
  # 50 x 100 lattice sites of 0.01 m; h = 1.2 dx; an acoustic dt of order 1e-5..1e-4 s.
  foreach(re "particles: 5000[, ]" "h = 0\\.012 m" "dt estimate: [0-9.]+e[-+][0-9]+ s")
    if(NOT out MATCHES "${re}")
      string(APPEND why "  stdout does not match \"${re}\"\n")
    endif()
  endforeach()
  file(GLOB_RECURSE written LIST_DIRECTORIES true "${WORK}/*")
  if(written)
    string(APPEND why "  --check wrote: ${written}\n")
    file(REMOVE_RECURSE ${written})
  endif()
  if(why)
    message("FAIL check.${label}: uwx dam_break_2d.yaml --check ${ARGN}\n${why}"
            "  stdout: ${out}\n  stderr: ${err}")
    set(failures "${failures} ${label}" PARENT_SCOPE)
  else()
    message("ok   check.${label}")
  endif()
endfunction()

check_run(default_folder)                 # would write out/dam_break_2d under WORK
check_run(with_output_folder -o "${WORK}/run")
# A list entry by index (fill[0] and fill.0 alike; the case's own values, so 5,000 sites).
check_run(set_list_entry --set "fill[0].hi=[0.5, 1.0]" --set "fill.0.lo=[0.0, 0.0]")
if(failures)
  message(FATAL_ERROR "check: failed:${failures}")
endif()
