# uwx-rp from the thesis's CASE 1 transition state (§3.4: P0 = 80.330 MPa, R0 = 4.46498 cm at
# 3.5 m): Rmax within 0.5 % of the thesis's 0.5640 m, the time to Rmax within 2 % of 0.04565 s;
# with --keller-miksis a second column that is smaller (acoustic radiation).
#   cmake -DUWX_RP=path/to/uwx-rp -DWORK=scratch/dir -P uwx_rp_case1.cmake
include(${CMAKE_CURRENT_LIST_DIR}/uwx_rp_common.cmake)

uwx_rp_run_ok(case1 --P0 80.330e6 --R0 0.0446498 --depth 3.5)
uwx_rp_value(rmax "${out}" "Rmax \\[m\\]" 0)
uwx_rp_value(thalf "${out}" "t\\(Rmax\\) = T/2 \\[s\\]" 0)
uwx_rp_value(pmax "${out}" "P at Rmax \\[Pa\\]" 0)
uwx_rp_expect_in("case1 Rmax vs thesis 0.5640 m +-0.5%" "${rmax}" 0.561180 0.566820)
uwx_rp_expect_in("case1 t(Rmax) vs thesis 0.04565 s +-2%" "${thalf}" 0.044737 0.046563)
# P at Rmax = 80.330e6 (0.0446498/0.564057)^3.75 = 5946 Pa.
uwx_rp_expect_in("case1 P at Rmax" "${pmax}" 5940 5952)

uwx_rp_run_ok(keller_miksis --P0 80.330e6 --R0 0.0446498 --depth 3.5 --keller-miksis --c 1500)
uwx_rp_value(rp "${out}" "Rmax \\[m\\]" 0)
uwx_rp_value(km "${out}" "Rmax \\[m\\]" 1)
uwx_rp_expect_in("case1 Rmax (Rayleigh-Plesset column)" "${rp}" 0.561180 0.566820)
uwx_rp_expect_in("case1 Rmax (Keller-Miksis, c = 1500 m/s) below RP" "${km}" 0.45 "${rp}")
uwx_rp_finish(uwx_rp_case1)
