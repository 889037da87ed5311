# uwx-rp with bad arguments: exit 2, and stderr names the option.
#   cmake -DUWX_RP=path/to/uwx-rp -DWORK=scratch/dir -P uwx_rp_bad_args.cmake
include(${CMAKE_CURRENT_LIST_DIR}/uwx_rp_common.cmake)

# uwx_rp_bad(label EXPECT text ARGS args...)
function(uwx_rp_bad label)
  cmake_parse_arguments(PARSE_ARGV 1 A "" "EXPECT" "ARGS")
  uwx_rp_run(${A_ARGS})
  string(FIND "${err}" "${A_EXPECT}" at)
  if(NOT rc EQUAL 2 OR at EQUAL -1)
    set(failures "${failures}\n  ${label}: exit ${rc} (expected 2), stderr: ${err}" PARENT_SCOPE)
  else()
    message("ok   ${label}: ${err}")
  endif()
endfunction()

uwx_rp_bad(wall_and_surface EXPECT "--wall-distance: not with --surface-distance"
  ARGS --P0 5946.2 --R0 0.564057 --depth 3.5 --wall-distance 1.2 --surface-distance 1.2)
uwx_rp_bad(wall_without_state EXPECT "need a Rayleigh-Plesset run (give --R0 or --P0)"
  ARGS --charge 0.055 --depth 3.5 --wall-distance 1.2)
uwx_rp_bad(wall_inside_bubble EXPECT "the stand-off must be at least R0"
  ARGS --P0 5946.2 --R0 0.564057 --depth 3.5 --wall-distance 0.3)
uwx_rp_bad(unknown_option EXPECT "unknown option --frobnicate" ARGS --frobnicate)
uwx_rp_bad(empty_value EXPECT "--csv: needs a value after the =" ARGS --csv= --P0 5946.2 --R0 0.564057 --depth 3.5)
uwx_rp_bad(not_a_number EXPECT "--P0: expected a number >= 0 in Pa, got \"abc\""
           ARGS --P0 abc --R0 0.04 --depth 3.5)
uwx_rp_bad(unit_suffix EXPECT "--depth: expected a number >= 0 in m, got \"3.5m\""
           ARGS --P0 8e7 --R0 0.04 --depth 3.5m)
uwx_rp_bad(negative_radius EXPECT "--R0: expected a positive number in m, got -0.04"
           ARGS --P0 8e7 --R0 -0.04 --depth 3.5)
uwx_rp_bad(missing_value EXPECT "--rho: 1 required KG/M3 missing"
           ARGS --P0 8e7 --R0 0.04 --depth 3.5 --rho)
uwx_rp_bad(not_finite EXPECT "--depth: expected a number >= 0 in m, got \"inf\""
           ARGS --P0 8e7 --R0 0.04 --depth inf)
uwx_rp_bad(flag_with_value EXPECT "keller-miksis"
           ARGS --P0 8e7 --R0 0.04 --depth 3.5 --keller-miksis=no)
uwx_rp_bad(missing_depth EXPECT "--depth: required" ARGS --P0 8e7 --R0 0.04)
uwx_rp_bad(no_state EXPECT "give --P0 and --R0" ARGS --P0 8e7 --depth 3.5)
uwx_rp_bad(c_without_km EXPECT "--c: only with --keller-miksis"
           ARGS --P0 8e7 --R0 0.04 --depth 3.5 --c 1500)
uwx_rp_bad(equilibrium EXPECT "equilibrium" ARGS --P0 101325 --R0 0.04 --depth 0)

uwx_rp_run(--help)
if(NOT rc EQUAL 0 OR NOT out MATCHES "usage: uwx-rp" OR NOT out MATCHES "--keller-miksis")
  set(failures "${failures}\n  --help: exit ${rc}, stdout: ${out}")
endif()
uwx_rp_run(--version)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^uwx-rp [0-9.]+ \\(git [^)]+\\)\n$")
  set(failures "${failures}\n  --version: exit ${rc}, stdout: ${out}")
endif()
uwx_rp_finish(uwx_rp_bad_args)
