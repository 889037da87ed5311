# uwx tests. Labels: unit, mpi, validation. Benchmarks under bench/ are built, not run as tests.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every MPI launch in CTest goes through this (root and oversubscription allowed for CI).
set(UWX_MPIEXEC ${MPIEXEC_EXECUTABLE} --oversubscribe)
# More ranks and threads than cores run here: waiting ranks yield their core (as uwx sets for
# itself) and OpenMP threads sleep (OMP_WAIT_POLICY=PASSIVE; ThreadIndependence in
# rank_independence_test) instead of spinning.
set(UWX_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1;OMP_WAIT_POLICY=PASSIVE")

# Unit tests: one executable, MPI initialised by main.cpp, one CTest entry per test.
file(GLOB_RECURSE UWX_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(uwx_unit_tests ${UWX_UNIT_TESTS} unit/main.cpp)
target_link_libraries(uwx_unit_tests PRIVATE uwx_core uwx_decomp GTest::gtest)
target_compile_definitions(uwx_unit_tests PRIVATE UWX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(uwx_unit_tests PROPERTIES LABELS unit ENVIRONMENT "${UWX_MPI_ENV}"
                     DISCOVERY_TIMEOUT 60)

# Validation tests: each its own executable (they run real cases), label "validation".
file(GLOB UWX_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*_test.cpp)
foreach(src ${UWX_VALIDATION_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} unit/main.cpp)
  target_link_libraries(${name} PRIVATE uwx_core uwx_decomp GTest::gtest)
  target_compile_definitions(${name} PRIVATE UWX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             UWX_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_test(NAME validation.${name} COMMAND ${name})
  set_tests_properties(validation.${name} PROPERTIES LABELS validation ENVIRONMENT "${UWX_MPI_ENV}"
                                                    TIMEOUT 900)
endforeach()

# MPI tests: gtest programs run under mpirun on 1, 2, 3 and 4 ranks.
file(GLOB UWX_MPI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*_test.cpp)
foreach(src ${UWX_MPI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} unit/main.cpp)
  target_link_libraries(${name} PRIVATE uwx_core uwx_decomp GTest::gtest)
  target_compile_definitions(${name} PRIVATE UWX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The CI-sized explosion run is long (~1 min): on 2 ranks only, enough to run the pipeline in
  # parallel; rank-count independence is what the rank_independence test checks.
  set(nps 1 2 3 4)
  if(name STREQUAL "explosion_ci_test")
    set(nps 2)
  endif()
  foreach(np ${nps})
    add_test(NAME mpi.${name}.np${np}
             COMMAND ${UWX_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:${name}>)
    set_tests_properties(mpi.${name}.np${np} PROPERTIES LABELS mpi ENVIRONMENT "${UWX_MPI_ENV}"
                                                        PROCESSORS ${np} TIMEOUT 600)
  endforeach()
endforeach()

# The parallel-output unit tests (collective HDF5 slabs, XDMF index) again on 1, 2 and 4 ranks.
foreach(np 1 2 4)
  add_test(NAME mpi.parallel_output.np${np}
           COMMAND ${UWX_MPIEXEC} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:uwx_unit_tests>
                   --gtest_filter=Hdf5Writer.*:XdmfSeries.*:XdmfCsvWriter.*:Checkpoint.*:RestartConfig.*)
  set_tests_properties(mpi.parallel_output.np${np} PROPERTIES LABELS mpi ENVIRONMENT "${UWX_MPI_ENV}"
                                                             PROCESSORS ${np} TIMEOUT 300)
endforeach()

# Command-line tests of the uwx executable (bad input, --check): tests/cli/*.cmake scripts.
file(GLOB UWX_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake)
list(FILTER UWX_CLI_TESTS EXCLUDE REGEX "/bad_input\\.cmake$")  # one entry per case, below
list(FILTER UWX_CLI_TESTS EXCLUDE REGEX "/uwx_rp_[^/]*\\.cmake$")  # uwx-rp's, below
list(FILTER UWX_CLI_TESTS EXCLUDE REGEX "/campaign_[^/]*\\.cmake$")  # uwx-campaign's, below
foreach(script ${UWX_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DUWX=$<TARGET_FILE:uwx> -DSRC=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${name} -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   -P ${script})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli ENVIRONMENT "${UWX_MPI_ENV}")
endforeach()
# cli/bad_input.cmake is a list of cases: cli.bad_input.<case>, each run with -DCASE=<case>.
set(UWX_BAD_INPUT_LIST_ONLY ON)
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.cmake)
unset(UWX_BAD_INPUT_LIST_ONLY)
foreach(case ${UWX_BAD_INPUT_CASES})
  add_test(NAME cli.bad_input.${case}
           COMMAND ${CMAKE_COMMAND} -DUWX=$<TARGET_FILE:uwx> -DSRC=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input -DCASE=${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input.cmake)
  set_tests_properties(cli.bad_input.${case} PROPERTIES LABELS cli ENVIRONMENT "${UWX_MPI_ENV}")
endforeach()

# Command-line tests of uwx-campaign: tests/cli/campaign_*.cmake.
file(GLOB UWX_CAMPAIGN_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/campaign_*.cmake)
foreach(script ${UWX_CAMPAIGN_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DUWX=$<TARGET_FILE:uwx> -DUWX_CAMPAIGN=$<TARGET_FILE:uwx-campaign>
                   -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${name}
                   -P ${script})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli ENVIRONMENT "${UWX_MPI_ENV}")
endforeach()

# Command-line tests of uwx-rp: tests/cli/uwx_rp_*.cmake (uwx_rp_common.cmake holds helpers).
file(GLOB UWX_RP_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/uwx_rp_*.cmake)
list(FILTER UWX_RP_CLI_TESTS EXCLUDE REGEX "/uwx_rp_common\\.cmake$")
foreach(script ${UWX_RP_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DUWX_RP=$<TARGET_FILE:uwx-rp>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${name} -P ${script})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endforeach()

# uwx-campaign on a real Slurm (slurm-wlm and munge started on this machine by the test): four
# explosion runs requeued at a one-minute limit give the bubble.csv of the runs done in one go.
# Skipped, saying why, where Slurm is not installed or its daemons cannot start. Its two runs at
# a time take both of CI's cores (PROCESSORS 2): an oversubscribed MPI test beside other busy
# processes ran 12 times slower here (mpi.rank_independence_test.np3: 215 s against 18 s; Open
# MPI polls while it waits).
add_test(NAME slurm.campaign
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_campaign.sh $<TARGET_FILE:uwx-campaign>
                 $<TARGET_FILE:uwx> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm.campaign PROPERTIES LABELS slurm ENVIRONMENT "${UWX_MPI_ENV}"
                                               SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 900)

# The output opened with ParaView's own XDMF readers (pvpython under Xvfb): skipped, saying so,
# where ParaView is not installed (scripts/install-deps --paraview installs it).
add_test(NAME paraview.xdmf_readers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraview_readers.sh $<TARGET_FILE:uwx>
                 ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paraview)
set_tests_properties(paraview.xdmf_readers PROPERTIES LABELS paraview ENVIRONMENT "${UWX_MPI_ENV}"
                                                      SKIP_RETURN_CODE 77 PROCESSORS 2 TIMEOUT 600)

# Faults on 4 ranks: a rank killed mid-run (the others stop, the run continues from its
# checkpoint), a rank that finds a bad state (all stop, one message). Both CTest slots: four
# oversubscribed ranks beside other tests slow everything many-fold.
add_test(NAME fault.dying_rank
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault/dying_rank.sh $<TARGET_FILE:uwx>
                 ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fault_dying_rank)
set_tests_properties(fault.dying_rank PROPERTIES LABELS fault ENVIRONMENT "${UWX_MPI_ENV}"
                                                 PROCESSORS 2 TIMEOUT 600)

# The soak: the CI-sized explosion run 20 times on 1-4 ranks, bitwise the same bubble.csv, to
# t = 0.05 s (past the first collapse at 0.041 s; the case's own end is 0.08 s). Label soak,
# outside the default suite (~10 min): `scripts/test --soak` runs it (CI does).
add_test(NAME soak.explosion_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault/soak.sh $<TARGET_FILE:uwx>
                 ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/soak 20 ""
                 0.05)
set_tests_properties(soak.explosion_runs PROPERTIES LABELS soak ENVIRONMENT "${UWX_MPI_ENV}"
                                                    PROCESSORS 2 TIMEOUT 3600)

# Faults during output (tests/fault/*.py, docs/reliability.md): 20 SIGKILLs at random instants
# and writes, restarted to bitwise the uninterrupted run (~25 s); a full disk (a small tmpfs,
# mounted by the test: skipped where it cannot mount) and a file size limit (~15 s). They read
# the HDF5 output with h5py: the system's python3 (Debian's python3-h5py), skipped without it.
find_program(UWX_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(UWX_SYSTEM_PYTHON3 python3)
foreach(name kill_during_output full_disk)
  add_test(NAME fault.${name}
           COMMAND ${UWX_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/fault/${name}.py
                   $<TARGET_FILE:uwx> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fault_${name})
  set_tests_properties(fault.${name} PROPERTIES LABELS fault ENVIRONMENT "${UWX_MPI_ENV}"
                                                SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()

if(UWX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
