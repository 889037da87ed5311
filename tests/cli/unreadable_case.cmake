# A case file the user may not read: exit 2 with the system's reason, nothing written. As root
# (CI) permissions do not stop reads, so the test runs uwx as the user nobody (setpriv), from a
# copy in a fresh folder under /tmp; it is skipped, saying why, where setpriv is missing.
#
#   cmake -DUWX=path/to/uwx -DWORK=scratch/dir -P unreadable_case.cmake

cmake_policy(VERSION 3.25)

if(NOT UWX OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DUWX=path/to/uwx -DWORK=dir -P unreadable_case.cmake")
endif()
execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(uid STREQUAL "0")
  find_program(SETPRIV setpriv)
  if(NOT SETPRIV)
    message("skipped: running as root and setpriv (util-linux) is not installed")
    return()
  endif()
  # WORK may sit below folders nobody cannot enter (/root): a fresh folder under /tmp.
  execute_process(COMMAND mktemp -d /tmp/uwx_unreadable_XXXXXX OUTPUT_VARIABLE dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  file(COPY "${UWX}" DESTINATION "${dir}")
  get_filename_component(exe "${UWX}" NAME)
  set(run ${SETPRIV} --reuid=65534 --regid=65534 --clear-groups "${dir}/${exe}")
  file(CHMOD "${dir}" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
             WORLD_READ WORLD_WRITE WORLD_EXECUTE)
else()
  set(dir "${WORK}")
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}")
  set(run "${UWX}")
endif()

file(WRITE "${dir}/case.yaml" "case: tiny\n")
file(CHMOD "${dir}/case.yaml" PERMISSIONS OWNER_WRITE)
execute_process(COMMAND ${run} case.yaml -o out WORKING_DIRECTORY "${dir}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(GLOB left RELATIVE "${dir}" "${dir}/*")
if(uid STREQUAL "0")
  file(REMOVE_RECURSE "${dir}")
endif()
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "unreadable_case: exit ${rc}, expected 2\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "case\\.yaml: cannot open the case file: Permission denied")
  message(FATAL_ERROR "unreadable_case: stderr lacks the reason: ${err}")
endif()
if("out" IN_LIST left)
  message(FATAL_ERROR "unreadable_case: an output folder was made")
endif()
message("ok   unreadable case file: ${err}")
