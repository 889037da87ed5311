# A bubble stage that goes unstable without a NaN is reported: the bubble-collapse case at
# dx = 0.18 m with position Verlet at a Courant number of 0.4 puts its gas at hundreds of m/s
# within 3 ms (docs/validation.md "Bubble pulsation"), and uwx warns once that a particle moves
# past Mach 0.3; at the case's own 0.25 it does not warn.
#   cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=scratch/dir -P mach_warning.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT SRC OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=dir -P mach_warning.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(common "${SRC}/inputs/bubble_collapse_rp.yaml" --set particles.spacing=0.18
    --set time.end=0.005 --set output.interval=0.005 --set time.scheme=position_verlet)
foreach(cfl 0.4 0.25)
  execute_process(COMMAND "${UWX}" ${common} --set time.cfl=${cfl} -o "${WORK}/c${cfl}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mach_warning: cfl ${cfl}: exit ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
  string(REGEX MATCHALL "warning: step [0-9]+, t = [^:]*: a particle moves at Mach" hits "${out}${err}")
  list(LENGTH hits n)
  if(cfl STREQUAL "0.4" AND NOT n EQUAL 1)
    message(FATAL_ERROR "mach_warning: cfl 0.4: ${n} Mach warnings, expected one\n${out}${err}")
  endif()
  if(cfl STREQUAL "0.25" AND NOT n EQUAL 0)
    message(FATAL_ERROR "mach_warning: cfl 0.25: ${n} Mach warnings, expected none\n${out}${err}")
  endif()
endforeach()
message("ok   mach_warning: one warning at cfl 0.4, none at 0.25")
