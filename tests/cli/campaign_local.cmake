# uwx-campaign on this machine, with a coarse dam break (inputs/quickstart.yaml) for its base:
# --dry-run lists the runs and writes nothing (and the shipped campaigns expand); a bad campaign
# file, and a value that makes a bad case, exit 2 naming the line and write nothing; --local 1
# interrupted by SIGINT leaves the running run at a checkpoint, and the same command continues
# it and runs the rest, giving the files of an uninterrupted uwx run byte for byte; status
# reports them; collect writes the table and refuses runs of two uwx versions unless
# --mixed-versions.
#   cmake -DUWX=... -DUWX_CAMPAIGN=... -DSRC=... -DWORK=... -P campaign_local.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT UWX_CAMPAIGN OR NOT SRC OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DUWX=... -DUWX_CAMPAIGN=... -DSRC=... -DWORK=... -P campaign_local.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(fail what)
  message(FATAL_ERROR "campaign_local: ${what}")
endfunction()

# 2 runs of 0.3 s (~2,800 steps each, a few seconds).
file(WRITE "${WORK}/dam.yaml" "# two sound speeds of the quick-start dam break
campaign: dam
base: ${SRC}/inputs/quickstart.yaml
parameters:
  materials.water.sound_speed: [50, 60]
  time.end: 0.3
")
set(dir "${WORK}/out")

execute_process(COMMAND "${UWX_CAMPAIGN}" "${WORK}/dam.yaml" --dry-run -o "${dir}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "run_001 +1,250 particles  materials.water.sound_speed=60 time.end=0.3")
  fail("--dry-run: exit ${rc}\n${out}${err}")
endif()
if(EXISTS "${dir}")
  fail("--dry-run wrote ${dir}")
endif()

# The shipped campaigns expand and check.
file(GLOB shipped "${SRC}/inputs/campaigns/*.yaml")
foreach(c ${shipped})
  execute_process(COMMAND "${UWX_CAMPAIGN}" "${c}" --dry-run -o "${WORK}/shipped"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "particles in all at the start")
    fail("--dry-run ${c}: exit ${rc}\n${out}${err}")
  endif()
endforeach()

# Bad input: exit 2, the line named, nothing written.
foreach(bad "ranks: 0" "parameters_: 1" "zip: [[time.end, x]]")
  file(WRITE "${WORK}/bad.yaml" "campaign: dam\nbase: ${SRC}/inputs/quickstart.yaml\n"
             "parameters: {time.end: [0.1, 0.2]}\n${bad}\n")
  execute_process(COMMAND "${UWX_CAMPAIGN}" "${WORK}/bad.yaml" --local 1 -o "${dir}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "bad.yaml:4: ")
    fail("'${bad}': exit ${rc}, expected 2 and the line 4 named\n${out}${err}")
  endif()
endforeach()
file(WRITE "${WORK}/bad.yaml" "campaign: dam\nbase: ${SRC}/inputs/quickstart.yaml\n"
           "parameters:\n  time.end: [0.1, 0.2]\n  particles.spacing: [0.02, -0.01]\n")
execute_process(COMMAND "${UWX_CAMPAIGN}" "${WORK}/bad.yaml" --local 1 -o "${dir}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "bad.yaml:5: parameters.particles.spacing: run_001 \\(time.end=0.1 particles.spacing=-0.01\\) is not a valid case: particles.spacing: expected a positive")
  fail("a bad value: exit ${rc}\n${out}${err}")
endif()
if(EXISTS "${dir}")
  fail("a bad campaign wrote ${dir}")
endif()

# --local 1, interrupted once run_000 has written its third field file.
set(script [=[
"$0" "$1" --local 1 -o "$2" > "$3" 2>&1 &
pid=$!
n=0
while [ ! -f "$2/run_000/quickstart_000002.h5" ] && [ $n -lt 600 ]; do sleep 0.05; n=$((n + 1)); done
kill -INT $pid
timeout 60 sh -c "while kill -0 $pid 2>/dev/null; do sleep 0.1; done" || kill -KILL $pid
wait $pid
]=])
execute_process(COMMAND sh -c "${script}" "${UWX_CAMPAIGN}" "${WORK}/dam.yaml" "${dir}" "${WORK}/first.log"
                RESULT_VARIABLE rc)
file(READ "${WORK}/first.log" first)
if(NOT rc EQUAL 130 OR NOT first MATCHES "run_000 stopped at checkpoint_[0-9]+\\.h5")
  fail("the interrupted campaign: exit ${rc}, expected 130 and run_000 stopped at a checkpoint\n${first}")
endif()
execute_process(COMMAND "${UWX_CAMPAIGN}" status "${dir}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT out MATCHES "run_000  interrupted +materials.water.sound_speed=50 time.end=0.3  continues from checkpoint_"
   OR NOT out MATCHES "run_001  pending")
  fail("status after the interruption:\n${out}")
endif()
execute_process(COMMAND "${UWX_CAMPAIGN}" "${WORK}/dam.yaml" --local 2 -o "${dir}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "run_000 started \\(from checkpoint_" OR NOT out MATCHES "2 of 2 runs finished")
  fail("the continued campaign: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND "${UWX_CAMPAIGN}" status "${dir}" OUTPUT_VARIABLE out)
if(NOT out MATCHES "run_000  finished .* 2 segments" OR NOT out MATCHES "  2 finished")
  fail("status at the end:\n${out}")
endif()
# The interrupted run against the same case run in one go.
execute_process(COMMAND "${UWX}" "${dir}/run_000/case.yaml" -o "${WORK}/direct" --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("the direct run: ${out}${err}")
endif()
foreach(f front.csv gauges.csv)
  file(SHA256 "${dir}/run_000/${f}" a)
  file(SHA256 "${WORK}/direct/${f}" b)
  if(NOT a STREQUAL b)
    fail("run_000/${f} differs from the uninterrupted run's")
  endif()
endforeach()

# collect: the table, then a run of another commit refused.
execute_process(COMMAND "${UWX_CAMPAIGN}" collect "${dir}" --no-plots RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
file(STRINGS "${dir}/campaign.csv" rows)
list(LENGTH rows n)
if(NOT rc EQUAL 0 OR NOT n EQUAL 3)
  fail("collect: exit ${rc}, ${n} lines\n${out}${err}")
endif()
list(GET rows 0 header)
list(GET rows 2 row1)
if(NOT header MATCHES "^run,materials.water.sound_speed,time.end,status,.*,column_base_peak_pressure,"
   OR NOT row1 MATCHES "^run_001,60,0.3,finished,")
  fail("campaign.csv:\n${header}\n${row1}")
endif()
file(APPEND "${dir}/run_001/provenance.txt" "\nprogram: uwx\nversion: 0.0.9\ncommit: 0000000\n")
execute_process(COMMAND "${UWX_CAMPAIGN}" collect "${dir}" --no-plots RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "written by 2 versions of uwx" OR NOT err MATCHES "uwx 0.0.9 0000000: run_001")
  fail("collect of mixed versions: exit ${rc}\n${err}")
endif()
execute_process(COMMAND "${UWX_CAMPAIGN}" collect "${dir}" --no-plots --mixed-versions RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  fail("collect --mixed-versions: exit ${rc}")
endif()
message("ok   campaign_local")
