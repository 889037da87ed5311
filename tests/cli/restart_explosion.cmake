# Restart of an explosion run (a case with charge:, here inputs/tnt55g_ci.yaml to t = 0.01 s of
# the bubble stage): from a checkpoint of the bubble stage (the bubble sized by the folder's
# transition.json), and from one of the shock stage (written on SIGUSR1; the bubble stage then
# starts afresh). Both give bubble.csv, transition.csv/json and energy.csv byte for byte as one
# uninterrupted run. A bubble-stage restart without transition.json exits 2 naming it and
# changes nothing; one into another folder (-o) copies transition.json there.
#   cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=scratch/dir -P restart_explosion.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT SRC OR NOT WORK)
  message(FATAL_ERROR
          "usage: cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=dir -P restart_explosion.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(case "${SRC}/inputs/tnt55g_ci.yaml")

function(fail what)
  message(FATAL_ERROR "restart_explosion: ${what}")
endfunction()

macro(uwx)
  execute_process(COMMAND "${UWX}" "${case}" ${ARGN} --quiet WORKING_DIRECTORY "${WORK}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
endmacro()

function(expect_same dir label)
  foreach(f bubble.csv transition.csv transition.json energy.csv)
    file(READ "${WORK}/full/${f}" a)
    file(READ "${dir}/${f}" b)
    if(NOT a STREQUAL b)
      fail("${label}: ${f} differs from the uninterrupted run's")
    endif()
  endforeach()
endfunction()

# 1. The uninterrupted run.
uwx(--set time.end=0.01 -o full)
if(NOT rc EQUAL 0)
  fail("the uninterrupted run exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()

# 2. Bubble stage: to t = 0.005 s, then on to 0.01 s from its last checkpoint.
uwx(--set time.end=0.005 -o part)
if(NOT rc EQUAL 0 OR NOT out MATCHES "to continue: --restart ([^\n]+)")
  fail("the first part exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
set(ck "${CMAKE_MATCH_1}")
file(COPY "${WORK}/part/" DESTINATION "${WORK}/nojson")
file(REMOVE "${WORK}/nojson/transition.json")
file(READ "${WORK}/nojson/bubble.csv" before)
get_filename_component(ck_name "${ck}" NAME)
uwx(--set time.end=0.01 --restart "nojson/${ck_name}")
file(READ "${WORK}/nojson/bubble.csv" after)
if(NOT rc EQUAL 2 OR NOT err MATCHES "nojson/transition\\.json: cannot be read"
   OR NOT before STREQUAL after)
  fail("a restart without transition.json: exit ${rc} (expected 2), stderr: ${err}")
endif()
uwx(--set time.end=0.01 --restart "${ck}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "restart in stage 2 of 2, the bubble stage")
  fail("the bubble-stage restart exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
expect_same("${WORK}/part" "bubble-stage restart")
message("ok   bubble-stage restart (${ck_name})")
# Into another folder: the sizing next to the checkpoint is used and copied there.
if(NOT out MATCHES "to continue: --restart ([^\n]+)")
  fail("the bubble-stage restart names no checkpoint:\n${out}")
endif()
uwx(--set time.end=0.012 --restart "${CMAKE_MATCH_1}" -o moved)
file(READ "${WORK}/full/transition.json" a)
file(READ "${WORK}/moved/transition.json" b)
if(NOT rc EQUAL 0 OR NOT a STREQUAL b)
  fail("a restart into another folder: exit ${rc}, transition.json copied: ${b}\n${err}")
endif()
# The new folder holds the whole series: the earlier field files are linked into it, and its
# index names files of its own only.
file(READ "${WORK}/moved/tnt55g_ci.xmf" xmf)
string(REGEX MATCHALL ">([^<>:]+\\.h5):/position<" refs "${xmf}")
list(LENGTH refs n_refs)
if(xmf MATCHES "\\.\\./" OR n_refs LESS 2 OR NOT out MATCHES "are linked into")
  fail("a restart into another folder: its index is not self-contained (${n_refs} steps):\n${xmf}\n${out}")
endif()
foreach(r ${refs})
  string(REGEX REPLACE "^>|:/position<$" "" f "${r}")
  if(NOT EXISTS "${WORK}/moved/${f}")
    fail("a restart into another folder: ${f} of its index is not in the folder")
  endif()
endforeach()
message("ok   bubble-stage restart into another folder (${n_refs} field files, self-contained)")

# 3. Shock stage: SIGUSR1 once its first field file exists.
set(script [=[
"$0" "$1" --set time.end=0.01 --quiet -o "$2" &
pid=$!
n=0
while [ ! -f "$2/tnt55g_ci_shock_000000.h5" ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n + 1)); done
kill -USR1 $pid
timeout 120 sh -c "while kill -0 $pid 2>/dev/null; do sleep 0.1; done" || kill -KILL $pid
wait $pid
]=])
execute_process(COMMAND sh -c "${script}" "${UWX}" "${case}" "${WORK}/sig"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "stopped by signal; restart with --restart ([^\n]+)")
  fail("the signalled run exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
set(ck "${CMAKE_MATCH_1}")
if(EXISTS "${WORK}/sig/bubble.csv")
  # The machine was too slow to catch the shock stage (it lasts a few seconds): the bubble
  # stage's checkpoint is restarted instead.
  set(stage "bubble")
else()
  set(stage "shock")
endif()
uwx(--set time.end=0.01 --restart "${ck}")
if(NOT rc EQUAL 0)
  fail("the ${stage}-stage restart exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(stage STREQUAL "shock" AND NOT out MATCHES "stage 2 of 2: the bubble stage, because")
  fail("the shock-stage restart did not go on to the bubble stage:\n${out}")
endif()
expect_same("${WORK}/sig" "${stage}-stage restart")
message("ok   ${stage}-stage restart after SIGUSR1")
