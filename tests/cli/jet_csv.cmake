# jet.csv (output.jet) of inputs/jet_wall_g2.yaml at a coarse resolution (level 1, 0.36 m): the
# header, a row at t = 0 and one per diagnostics interval, the first row's poles where the case
# puts the bubble (d -/+ Rmax on the axis, to a spacing) with one gas segment; the same bytes on
# 1 and 3 ranks, and after a restart onto 2 ranks from a checkpoint half way.
#   cmake -DUWX=uwx -DSRC=source -DWORK=scratch -DMPIEXEC=mpirun -P jet_csv.cmake
cmake_policy(VERSION 3.25)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(case "${SRC}/inputs/jet_wall_g2.yaml")
set(coarse --set refinement.max_level=1 --set "refinement.regions[0].level=1"
           --set time.end=0.01 --set output.interval=0.005 --set output.diagnostics_interval=0.001
           --quiet)

function(fail what)
  message(FATAL_ERROR "jet_csv: ${what}")
endfunction()

macro(uwx np)
  execute_process(COMMAND ${MPIEXEC} --oversubscribe -np ${np} "${UWX}" ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("uwx on ${np} rank(s) exited ${rc}\nstdout: ${out}\nstderr: ${err}")
  endif()
endmacro()

uwx(1 "${case}" ${coarse} -o "${WORK}/np1")
uwx(3 "${case}" ${coarse} -o "${WORK}/np3")
file(STRINGS "${WORK}/np1/jet.csv" lines)
list(LENGTH lines n)
list(GET lines 0 header)
if(NOT header STREQUAL
   "t,pole_lo,pole_hi,v_lo,v_hi,gas_on_axis,segments,centroid,v_centroid,radius_equiv,rho_liquid,kelvin")
  fail("header is \"${header}\"")
endif()
if(NOT n EQUAL 12)  # header, t = 0, 0.001, ..., 0.01
  fail("${n} lines, expected 12:\n${lines}")
endif()
list(GET lines 1 first)
string(REPLACE "," ";" first "${first}")
list(GET first 1 lo)
list(GET first 2 hi)
list(GET first 6 segments)
# The centre at d = 1.128 m, Rmax = 0.564 m; the lattice is 0.36 m.
if(lo LESS 0.2 OR lo GREATER 0.93 OR hi LESS 1.33 OR hi GREATER 2.05 OR NOT segments EQUAL 1)
  fail("the first row's poles are ${lo}, ${hi} with ${segments} segment(s), expected about "
       "0.564 and 1.692 with 1")
endif()
# The liquid about the bubble at the water's density; at rest, no Kelvin impulse.
list(GET first 10 rho)
list(GET first 11 kelvin)
if(rho LESS 995 OR rho GREATER 1005 OR NOT kelvin EQUAL 0)
  fail("the first row's rho_liquid is ${rho} and kelvin ${kelvin}, expected about 1000 and 0")
endif()
file(READ "${WORK}/np1/jet.csv" one)
file(READ "${WORK}/np3/jet.csv" three)
if(NOT one STREQUAL three)
  fail("jet.csv differs between 1 and 3 ranks:\n${one}\n---\n${three}")
endif()

# A restart onto 2 ranks from the checkpoint at t = 0.005 s continues jet.csv byte for byte.
uwx(1 "${case}" ${coarse} --set time.end=0.005 --set "checkpoint.every=0.005 s"
    -o "${WORK}/restart")
file(GLOB cks "${WORK}/restart/checkpoint_*.h5")
list(SORT cks)
list(GET cks -1 ck)
uwx(2 "${case}" ${coarse} --set "checkpoint.every=0.005 s" --restart "${ck}")
file(READ "${WORK}/restart/jet.csv" restarted)
if(NOT restarted STREQUAL one)
  fail("jet.csv after the restart differs from the uninterrupted run:\n${restarted}\n---\n${one}")
endif()
message("jet_csv: ${n} lines, the first poles ${lo} and ${hi}; the same on 1 and 3 ranks and "
        "after a restart onto 2")
