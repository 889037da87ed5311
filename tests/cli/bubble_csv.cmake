# A short run of inputs/hysing_case1.yaml writes bubble.csv: the header of the 2D columns, a row
# at t = 0 and one per diagnostics interval, the initial bubble where the case puts it.
#   cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=scratch/dir -P bubble_csv.cmake
cmake_policy(VERSION 3.25)
if(NOT UWX OR NOT SRC OR NOT WORK)
  message(FATAL_ERROR "usage: cmake -DUWX=path/to/uwx -DSRC=source/dir -DWORK=dir -P bubble_csv.cmake")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${UWX}" "${SRC}/inputs/hysing_case1.yaml" --set time.end=0.02 --quiet
                        -o "${WORK}/run"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "bubble_csv: the run exited ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
file(STRINGS "${WORK}/run/bubble.csv" lines)
list(LENGTH lines n)
list(GET lines 0 header)
if(NOT header STREQUAL "t,volume,radius_equiv,x_c,y_c,v_c,circularity,top,bottom,mean_gas_pressure,cavitating")
  message(FATAL_ERROR "bubble_csv: header is \"${header}\"")
endif()
if(NOT n EQUAL 4)  # header, t = 0, 0.01, 0.02
  message(FATAL_ERROR "bubble_csv: ${n} lines, expected 4:\n${lines}")
endif()
list(GET lines 1 first)
string(REPLACE "," ";" first "${first}")
list(GET first 4 y_c)
if(NOT y_c MATCHES "^0\\.(5|49999)")
  message(FATAL_ERROR "bubble_csv: initial y_c is ${y_c}, expected 0.5")
endif()
