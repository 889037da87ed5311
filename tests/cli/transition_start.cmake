# charge.bubble_start: transition (inputs/tnt55g_ci.yaml with the charge's region refined to
# level 5): the bubble stage from the shock stage's state at t* is the same on 1 and 2 ranks
# (bubble.csv byte for byte), and a restart from a checkpoint of its bubble stage, onto 3 ranks,
# continues it byte for byte (bubble.csv, energy.csv, transition.csv/json and the profile it maps,
# transition_profile.csv, which the restart reads next to the checkpoint), also into another
# folder, where the profile is copied.
#   cmake -DUWX=uwx -DSRC=source -DWORK=scratch -DMPIEXEC=mpirun -P transition_start.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT SRC OR NOT WORK OR NOT MPIEXEC)
  message(FATAL_ERROR "usage: cmake -DUWX=uwx -DSRC=src -DWORK=dir -DMPIEXEC=mpirun -P transition_start.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(start --set charge.bubble_start=transition --set refinement.max_level=5
    "--set=refinement.regions=[{shape: sphere, centre: [0.0, 3.4375, 0.0], radius: 0.1, level: 5}]"
    --set output.diagnostics_interval=5e-6 --set output.interval=1e-5)

function(fail what)
  message(FATAL_ERROR "transition_start: ${what}")
endfunction()

macro(uwx np)
  execute_process(COMMAND ${MPIEXEC} --oversubscribe -np ${np} "${UWX}"
                          "${SRC}/inputs/tnt55g_ci.yaml" ${start} ${ARGN} --quiet
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("uwx on ${np} ranks ${ARGN} exited ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
endmacro()

function(expect_same dir label files)
  foreach(f ${files})
    file(READ "${WORK}/full/${f}" a)
    file(READ "${dir}/${f}" b)
    if(NOT a STREQUAL b)
      fail("${label}: ${f} differs from the uninterrupted 2-rank run's")
    endif()
  endforeach()
endfunction()

uwx(2 --set time.end=4e-5 -o full)
if(NOT out MATCHES "state at t\\* mapped onto")
  fail("the bubble stage did not start from the transition's state:\n${out}")
endif()
uwx(1 --set time.end=4e-5 -o one)
expect_same("${WORK}/one" "1 rank" "bubble.csv;transition_profile.csv")
message("ok   1 and 2 ranks")
uwx(2 --set time.end=2e-5 -o part)
if(NOT out MATCHES "to continue: --restart ([^\n]+)")
  fail("the first part names no checkpoint:\n${out}")
endif()
set(ck "${CMAKE_MATCH_1}")
uwx(3 --set time.end=4e-5 --restart "${ck}")
if(NOT out MATCHES "restart in stage 2 of 2, the bubble stage")
  fail("the restart did not continue the bubble stage:\n${out}")
endif()
expect_same("${WORK}/part" "restart onto 3 ranks"
            "bubble.csv;energy.csv;transition.csv;transition.json;transition_profile.csv")
message("ok   restart of the bubble stage onto 3 ranks")
# Into another folder: the profile next to the checkpoint is read and copied there.
uwx(2 --set time.end=4e-5 --restart "${ck}" -o moved)
expect_same("${WORK}/moved" "restart into another folder" "transition.json;transition_profile.csv")
message("ok   restart into another folder")
