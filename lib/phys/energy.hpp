#pragma once
// Energy equation of the shock stage, volume form (thesis eq. 2.25, third line, with sigma = -p):
//   de_i/dt = 1/(2 m_i) sum_j (p_i V_i^2 + p_j V_j^2) v_ij . grad_i W_ij
// the work of the pressure force of phys/momentum.hpp (the pair sum of m_i v_i . a_i + m_i de_i/dt
// over i and j vanishes, so kinetic + internal energy is conserved by the semi-discrete form),
// and the heating by the Monaghan viscosity (2.26) that matches its force -m_j Pi_ij grad_i W_ij:
//   de_i/dt += 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
// grad_i W_ij = fac * x_ij; vx = v_ij . x_ij. Each returns one pair's term.
namespace uwx {

/// Pair term of m_i de_i/dt from pressure: pv_sum = p_i V_i^2 + p_j V_j^2.
inline double pressure_work_term(double pv_sum, double fac, double vx) {
  return 0.5 * pv_sum * fac * vx;
}

/// Pair term of de_i/dt from the Monaghan viscosity Pi_ij (phys/viscosity.hpp).
inline double viscous_heating_term(double mj, double pi, double fac, double vx) {
  return 0.5 * mj * pi * fac * vx;
}

}  // namespace uwx
