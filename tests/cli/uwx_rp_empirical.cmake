# uwx-rp --charge: the empirical column for 60.2 g TNT at 3.5 m against the thesis's Table 3.3
# (Rmax 0.5571 m, half period 0.0473 s, each within 0.5 %), and the K1-law state (--R0 given).
#   cmake -DUWX_RP=path/to/uwx-rp -DWORK=scratch/dir -P uwx_rp_empirical.cmake
include(${CMAKE_CURRENT_LIST_DIR}/uwx_rp_common.cmake)

uwx_rp_run_ok(charge --charge 0.0602 --depth 3.5)
uwx_rp_value(rmax "${out}" "Rmax \\[m\\]" 0)
uwx_rp_value(thalf "${out}" "t\\(Rmax\\) = T/2 \\[s\\]" 0)
uwx_rp_value(period "${out}" "period T \\[s\\]" 0)
uwx_rp_expect_in("empirical Rmax vs thesis 0.5571 m +-0.5%" "${rmax}" 0.554314 0.559886)
uwx_rp_expect_in("empirical T/2 vs thesis 0.0473 s +-0.5%" "${thalf}" 0.0470635 0.0475365)
uwx_rp_expect_in("empirical T vs 2 x 0.0473 s +-0.5%" "${period}" 0.094127 0.095073)

# With --R0 the missing P0 comes from the K1 law; the run then has two columns.
uwx_rp_run_ok(charge_and_R0 --charge 0.0602 --depth 3.5 --R0 0.0446498)
uwx_rp_value(rp "${out}" "Rmax \\[m\\]" 0)
uwx_rp_value(emp "${out}" "Rmax \\[m\\]" 1)
# K1 = 1.396e5 gives P0 = 80.343 MPa (0.016 % above the thesis's), Rmax 0.5641 m.
uwx_rp_expect_in("K1-law state: RP Rmax" "${rp}" 0.5630 0.5650)
uwx_rp_expect_in("K1-law state: empirical Rmax" "${emp}" 0.554314 0.559886)
if(NOT out MATCHES "P0 = 8\\.034[0-9]*e\\+07 Pa")
  set(failures "${failures}\n  --R0: P0 from the K1 law not printed as 8.034e+07 Pa")
endif()
uwx_rp_finish(uwx_rp_empirical)
