# Checkpoint and restart from the command line: inputs/quickstart.yaml run to t = 0.05 s with a
# checkpoint every 100 steps, then `--restart` from the newest checkpoint to t = 0.1 s into the
# same folder. The restarted run continues the .xmf (outputs before and after 0.05 s) and
# front.csv (one header line), keeps the earlier field files, and gives the same front.csv and
# .xmf as one uninterrupted run to 0.1 s. Bad restarts exit 2 naming the checkpoint or the key,
# and change nothing.
#   cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=scratch/dir -P restart.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT SRC OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=dir -P restart.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(run "${WORK}/run")
set(case "${SRC}/inputs/quickstart.yaml")

function(fail what)
  message(FATAL_ERROR "restart: ${what}")
endfunction()

# uwx ARGS...; sets rc, out, err in the caller.
macro(uwx)
  execute_process(COMMAND "${UWX}" ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
endmacro()

function(newest_checkpoint dir outvar)
  file(GLOB cks "${dir}/checkpoint_*.h5")
  list(SORT cks)
  list(LENGTH cks n)
  if(n EQUAL 0)
    fail("no checkpoint_*.h5 in ${dir}")
  endif()
  list(GET cks -1 last)
  set(${outvar} "${last}" PARENT_SCOPE)
endfunction()

# 1. The first part of the run.
uwx("${case}" --set time.end=0.05 --set "checkpoint.every=100 steps" --quiet -o "${run}")
if(NOT rc EQUAL 0)
  fail("the first run exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
newest_checkpoint("${run}" ck)
if(NOT out MATCHES "to continue: --restart ${ck}")
  fail("the summary does not name the last checkpoint ${ck}:\n${out}")
endif()
file(GLOB cks "${run}/checkpoint_*.h5")
list(LENGTH cks n)
if(NOT n EQUAL 2)
  fail("checkpoint.keep defaults to 2, found ${n}: ${cks}")
endif()
file(GLOB tmps "${run}/*.tmp")
if(tmps)
  fail("temporary files left: ${tmps}")
endif()
file(READ "${run}/quickstart.xmf" xmf_before)
file(READ "${run}/front.csv" csv_before)

# 2. Bad restarts: exit 2, the message names the file or the key, nothing changes.
function(expect_refused label regex)
  uwx(${ARGN})
  if(NOT rc EQUAL 2)
    fail("${label}: exited ${rc}, expected 2\nstdout: ${out}\nstderr: ${err}")
  endif()
  if(NOT err MATCHES "${regex}")
    fail("${label}: stderr does not match \"${regex}\": ${err}")
  endif()
  file(READ "${run}/quickstart.xmf" xmf)
  file(READ "${run}/front.csv" csv)
  if(NOT xmf STREQUAL xmf_before OR NOT csv STREQUAL csv_before)
    fail("${label}: the refused restart changed the output folder")
  endif()
  message("ok   restart refused: ${label}")
endfunction()
expect_refused(missing_checkpoint "checkpoint '${run}/nope\\.h5': no such file"
               "${case}" --restart "${run}/nope.h5" --quiet)
expect_refused(field_file_not_checkpoint "quickstart_000000\\.h5'?: not a uwx checkpoint"
               "${case}" --restart "${run}/quickstart_000000.h5" --quiet)
expect_refused(other_case "differs from the checkpoint's at time\\.cfl \\(0\\.25 then, 0\\.3 now\\)"
               "${case}" --set time.cfl=0.3 --restart "${ck}" --quiet)
expect_refused(with_overwrite "--overwrite and --restart"
               "${case}" --restart "${ck}" --overwrite --quiet)
expect_refused(bad_keep "checkpoint\\.keep"
               "${case}" --set checkpoint.keep=0 --restart "${ck}" --quiet)
file(WRITE "${WORK}/corrupt.h5" "not an HDF5 file\n")
expect_refused(corrupt "checkpoint '${WORK}/corrupt\\.h5'"
               "${case}" --restart "${WORK}/corrupt.h5" -o "${run}" --quiet)
# A real checkpoint cut to half its size (a copy that ran out of disk or time).
file(SIZE "${ck}" ck_bytes)
math(EXPR half "${ck_bytes} / 2")
file(COPY_FILE "${ck}" "${WORK}/truncated.h5")
execute_process(COMMAND truncate -s ${half} "${WORK}/truncated.h5")
expect_refused(truncated "checkpoint '${WORK}/truncated\\.h5'"
               "${case}" --restart "${WORK}/truncated.h5" -o "${run}" --quiet)
# The checkpoint of another case file (a 2D dam break of other sizes and materials).
expect_refused(another_case_file "differs from the checkpoint's at "
               "${SRC}/inputs/dam_break_2d.yaml" --restart "${ck}" --quiet)

# 3. The restart, into the checkpoint's folder (the default) without --overwrite.
uwx("${case}" --set time.end=0.1 --set "checkpoint.every=100 steps" --restart "${ck}" --quiet)
if(NOT rc EQUAL 0)
  fail("the restart exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT out MATCHES "restarted from ${ck}: step [0-9]+, t = 0\\.05")
  fail("no 'restarted from' line:\n${out}")
endif()
foreach(f quickstart_000000.h5 quickstart_000001.h5 quickstart_000002.h5)
  if(NOT EXISTS "${run}/${f}")
    fail("${f} is missing after the restart")
  endif()
endforeach()
file(READ "${run}/quickstart.xmf" xmf)
string(REGEX MATCHALL "<Time Value=\"[^\"]+\"" times "${xmf}")
set(before 0)
set(after 0)
foreach(t ${times})
  string(REGEX REPLACE "<Time Value=\"([^\"]+)\"" "\\1" t "${t}")
  if(t LESS 0.05)
    math(EXPR before "${before} + 1")
  elseif(t GREATER 0.0501)
    math(EXPR after "${after} + 1")
  endif()
endforeach()
if(before LESS 1 OR after LESS 1)
  fail("the .xmf does not list times before and after 0.05 s: ${times}")
endif()
file(STRINGS "${run}/front.csv" rows)
list(FILTER rows INCLUDE REGEX "^t,")
list(LENGTH rows headers)
if(NOT headers EQUAL 1)
  fail("front.csv has ${headers} header lines")
endif()
file(READ "${run}/config.resolved.yaml" resolved)
if(NOT resolved MATCHES "\n  end: 0\\.1\n")
  fail("config.resolved.yaml was not updated to the restarted case:\n${resolved}")
endif()
# provenance.txt: the first run's block, then the restart's.
file(READ "${run}/provenance.txt" provenance)
if(NOT provenance MATCHES "^program: uwx\n.*time\\.end=0\\.05.*\n\nprogram: uwx\n.*--restart")
  fail("provenance.txt does not hold the first run's block and then the restart's:\n${provenance}")
endif()

# 4. One uninterrupted run to 0.1 s gives the same diagnostics and index, byte for byte.
uwx("${case}" --set time.end=0.1 --quiet -o "${WORK}/straight")
if(NOT rc EQUAL 0)
  fail("the uninterrupted run exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
foreach(f front.csv gauges.csv quickstart.xmf)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${run}/${f}" "${WORK}/straight/${f}"
                  RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    fail("${f} of the restarted run differs from the uninterrupted run's")
  endif()
endforeach()

# 5. --check with --restart checks the checkpoint too, and writes nothing.
newest_checkpoint("${run}" ck)
file(GLOB listing_before "${run}/*")
file(READ "${run}/config.resolved.yaml" resolved_before)
uwx("${case}" --set time.end=0.2 --restart "${ck}" --check)
file(GLOB listing_after "${run}/*")
file(READ "${run}/config.resolved.yaml" resolved_after)
if(NOT listing_before STREQUAL listing_after OR NOT resolved_before STREQUAL resolved_after)
  fail("--check --restart changed the output folder")
endif()
if(NOT rc EQUAL 0 OR NOT out MATCHES "restart from ${ck}: step [0-9]+, t = 0\\.1")
  fail("--check --restart exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()

# 6. checkpoint.wall_seconds: a tiny interval checkpoints after every step; keep 2 leaves the
# last two steps' checkpoints.
uwx("${case}" --set time.end=0.002 --set checkpoint.wall_seconds=1e-9 --quiet -o "${WORK}/wall")
if(NOT rc EQUAL 0)
  fail("the wall_seconds run exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
file(GLOB cks RELATIVE "${WORK}/wall" "${WORK}/wall/checkpoint_*.h5")
list(SORT cks)
list(LENGTH cks n)
if(NOT n EQUAL 2)
  fail("checkpoint.wall_seconds: expected 2 checkpoints, found ${cks}")
endif()
string(REGEX REPLACE "checkpoint_0*([0-9]+)\\.h5;checkpoint_0*([0-9]+)\\.h5" "\\1;\\2" steps
       "${cks}")
list(GET steps 0 s0)
list(GET steps 1 s1)
math(EXPR next "${s0} + 1")
if(NOT next EQUAL s1)
  fail("checkpoint.wall_seconds: the checkpoints are not of consecutive steps: ${cks}")
endif()

# 7. checkpoint.every in simulated time: one checkpoint after the step that crosses each multiple
# of 0.01 s (0.01, 0.02; the one at the end is the final checkpoint), none in between.
uwx("${case}" --set time.end=0.03 --set "checkpoint.every=0.01 s" --set checkpoint.keep=100
    --quiet -o "${WORK}/every")
if(NOT rc EQUAL 0)
  fail("the checkpoint.every run exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
file(GLOB cks RELATIVE "${WORK}/every" "${WORK}/every/checkpoint_*.h5")
list(LENGTH cks n)
if(NOT n EQUAL 3)
  fail("checkpoint.every=0.01 s to t = 0.03 s: expected 3 checkpoints, found ${cks}")
endif()
message("ok   restart")
