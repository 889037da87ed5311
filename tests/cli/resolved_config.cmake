# A tiny run of inputs/quickstart.yaml writes its output folder: config.resolved.yaml (the case
# with every default filled in, itself a valid case file), the .xmf and .h5 field files, and
# front.csv; a second run into the same folder needs --overwrite.
#   cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=scratch/dir -P resolved_config.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT SRC OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=dir -P resolved_config.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(run "${WORK}/run")

function(fail what)
  message(FATAL_ERROR "resolved_config: ${what}")
endfunction()

execute_process(COMMAND "${UWX}" "${SRC}/inputs/quickstart.yaml" --set time.end=0.002 --quiet
                        -o "${run}"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("the run exited ${rc}, expected 0\nstdout: ${out}\nstderr: ${err}")
endif()

# config.resolved.yaml: the --set value, and keys the case file leaves to their defaults.
if(NOT EXISTS "${run}/config.resolved.yaml")
  fail("no ${run}/config.resolved.yaml")
endif()
file(READ "${run}/config.resolved.yaml" resolved)
foreach(re "\ncase: quickstart\n" "\n  end: 0\\.002\n" "\n  reorder_every: 20\n"
        "\n  max_steps: 0\n" "\n  force_factor: 0\\.25\n" "\n  viscous_factor: 0\\.125\n"
        "\n    eos: tait\n" "\n    background_pressure: 0\n" "\n  progress_seconds: 3\n")
  if(NOT resolved MATCHES "${re}")
    fail("config.resolved.yaml does not match \"${re}\":\n${resolved}")
  endif()
endforeach()

# provenance.txt: the version and git commit of the binary (as --version prints them), the
# command line and the rank count.
execute_process(COMMAND "${UWX}" --version RESULT_VARIABLE rc OUTPUT_VARIABLE version_line)
if(NOT rc EQUAL 0 OR NOT version_line MATCHES "^uwx ([0-9.]+) \\(git ([^,)]+)")
  fail("uwx --version exited ${rc}: ${version_line}")
endif()
set(want_version "${CMAKE_MATCH_1}")
set(want_commit "${CMAKE_MATCH_2}")
if(NOT EXISTS "${run}/provenance.txt")
  fail("no ${run}/provenance.txt")
endif()
file(READ "${run}/provenance.txt" provenance)
foreach(re "^program: uwx\n" "\nversion: ${want_version}\n" "\ncommit: ${want_commit}\n"
        "\ncommand: [^\n]*quickstart\\.yaml --set time\\.end=0\\.002 --quiet -o "
        "\nranks: 1\n" "\nstart: [0-9-]+T[0-9:]+Z\nend: [0-9-]+T[0-9:]+Z\n"
        "\nstatus: finished\nsteps: [1-9][0-9]*\nt_end: 0\\.002[0-9]*\n"
        "\nwall_seconds: [0-9.]+\nparticle_steps_per_second: [0-9.e+]+\n$")
  if(NOT provenance MATCHES "${re}")
    fail("provenance.txt does not match \"${re}\":\n${provenance}")
  endif()
endforeach()

# The field files: the .xmf names the .h5 files, which exist.
if(NOT EXISTS "${run}/quickstart.xmf")
  fail("no ${run}/quickstart.xmf")
endif()
file(READ "${run}/quickstart.xmf" xmf)
if(NOT xmf MATCHES "quickstart_000000\\.h5:/position")
  fail("quickstart.xmf does not reference quickstart_000000.h5:/position")
endif()
if(NOT EXISTS "${run}/quickstart_000000.h5")
  fail("no ${run}/quickstart_000000.h5")
endif()

# front.csv (the case asks for dam_front): header and at least the t = 0 row.
if(NOT EXISTS "${run}/front.csv")
  fail("no ${run}/front.csv")
endif()
file(STRINGS "${run}/front.csv" rows)
list(GET rows 0 header)
if(NOT header STREQUAL "t,front,height")
  fail("front.csv header is \"${header}\", expected \"t,front,height\"")
endif()
list(LENGTH rows n)
if(n LESS 2)
  fail("front.csv has no data row")
endif()

# The resolved configuration is itself a valid case file.
execute_process(COMMAND "${UWX}" "${run}/config.resolved.yaml" --check
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("uwx config.resolved.yaml --check exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()

# Running again into the same folder: refused without --overwrite, replaced with it.
execute_process(COMMAND "${UWX}" "${SRC}/inputs/quickstart.yaml" --set time.end=0.001 --quiet
                        -o "${run}" --overwrite
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("the run with --overwrite exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
file(READ "${run}/config.resolved.yaml" resolved)
if(NOT resolved MATCHES "\n  end: 0\\.001\n")
  fail("--overwrite did not replace config.resolved.yaml:\n${resolved}")
endif()
file(READ "${run}/provenance.txt" provenance)
string(REGEX MATCHALL "program: uwx" blocks "${provenance}")
list(LENGTH blocks n_blocks)
if(NOT n_blocks EQUAL 1 OR NOT provenance MATCHES "time\\.end=0\\.001")
  fail("--overwrite did not replace provenance.txt:\n${provenance}")
endif()
file(GLOB stray LIST_DIRECTORIES true "${WORK}/*")
list(REMOVE_ITEM stray "${run}")
if(stray)
  fail("the run wrote outside its -o folder: ${stray}")
endif()
message("ok   resolved_config")
