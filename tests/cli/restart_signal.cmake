# SIGUSR1 (what a batch system sends before a wall-time limit) makes a run write a checkpoint and
# exit 0 with "stopped by signal; restart with --restart <file>"; the restart from that file
# then runs on. Needs a POSIX shell with kill and timeout (sh, coreutils).
#   cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=scratch/dir -P restart_signal.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT SRC OR NOT WORK)
  message(FATAL_ERROR
          "usage: cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=dir -P restart_signal.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(run "${WORK}/run")
set(case "${SRC}/inputs/quickstart.yaml")

function(fail what)
  message(FATAL_ERROR "restart_signal: ${what}")
endfunction()

# A run far longer than the test; once its first field file exists (the handlers are installed by
# then), signal it and wait for its exit code. `timeout` guards against a signal that is ignored.
set(script [=[
"$0" "$1" --set time.end=1000 --quiet -o "$2" &
pid=$!
n=0
while [ ! -f "$2/quickstart_000000.h5" ] && [ $n -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
sleep 0.3
kill -USR1 $pid
timeout 60 sh -c "while kill -0 $pid 2>/dev/null; do sleep 0.1; done" || kill -KILL $pid
wait $pid
]=])
execute_process(COMMAND sh -c "${script}" "${UWX}" "${case}" "${run}"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("the signalled run exited ${rc}, expected 0\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT out MATCHES "step ([0-9]+), t = [^:]+: stopped by signal; restart with --restart ([^\n]+)")
  fail("no 'stopped by signal' line:\n${out}")
endif()
set(step "${CMAKE_MATCH_1}")
set(ck "${CMAKE_MATCH_2}")
if(NOT EXISTS "${ck}")
  fail("the checkpoint ${ck} it names does not exist")
endif()
# provenance.txt says how the run ended and where it continues from.
file(READ "${run}/provenance.txt" provenance)
if(NOT provenance MATCHES "\nstatus: stopped by signal\nsteps: ${step}\n.*\ncheckpoint: ")
  fail("provenance.txt does not record the stop at step ${step}:\n${provenance}")
endif()
math(EXPR until "${step} + 10")
execute_process(COMMAND "${UWX}" "${case}" --set time.end=1000 --set time.max_steps=${until}
                        --restart "${ck}" --quiet
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("the restart exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT out MATCHES "done: 1250 particles, ${until} steps")
  fail("the restart did not run on to step ${until}:\n${out}")
endif()
file(READ "${run}/provenance.txt" provenance)
if(NOT provenance MATCHES "\n\nprogram: uwx\n.*\nstatus: finished\nsteps: ${until}\n")
  fail("provenance.txt does not record the restart's finish at step ${until}:\n${provenance}")
endif()
message("ok   restart_signal (stopped at step ${step})")
