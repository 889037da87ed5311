#pragma once
// Dormand-Prince 5(4) Runge-Kutta step (Dormand & Prince 1980; the tableau as in Hairer, Norsett &
// Wanner, Solving ODEs I, Table 5.2): seven stages, the last the first of the next step (FSAL),
// the fifth-order solution propagated, the difference from the embedded fourth-order one as the
// error estimate; and the usual step-size controller on a mixed absolute/relative error norm.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace uwx::bubble {

template <std::size_t N>
using OdeState = std::array<double, N>;

template <std::size_t N>
struct Dopri5Step {
  OdeState<N> y;     ///< fifth-order solution at t + h
  OdeState<N> dydt;  ///< f(t + h, y): the first stage of the next step
  OdeState<N> err;   ///< fifth- minus fourth-order solution
};

/// One step of size h from (t, y) with dydt = f(t, y); f(t, y) returns OdeState<N>.
template <std::size_t N, class F>
Dopri5Step<N> dopri5_step(const F& f, double t, const OdeState<N>& y, const OdeState<N>& dydt,
                          double h) {
  constexpr double a21 = 1.0 / 5.0;
  constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
  constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
  constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                   a54 = -212.0 / 729.0;
  constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                   a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
  constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                   b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
  constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                   e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
  auto stage = [&](double c, auto&& combine) {
    OdeState<N> z;
    for (std::size_t i = 0; i < N; ++i) z[i] = y[i] + h * combine(i);
    return f(t + c * h, z);
  };
  const OdeState<N>& k1 = dydt;
  const auto k2 = stage(1.0 / 5.0, [&](std::size_t i) { return a21 * k1[i]; });
  const auto k3 = stage(3.0 / 10.0, [&](std::size_t i) { return a31 * k1[i] + a32 * k2[i]; });
  const auto k4 =
      stage(4.0 / 5.0, [&](std::size_t i) { return a41 * k1[i] + a42 * k2[i] + a43 * k3[i]; });
  const auto k5 = stage(8.0 / 9.0, [&](std::size_t i) {
    return a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i];
  });
  const auto k6 = stage(1.0, [&](std::size_t i) {
    return a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i];
  });
  Dopri5Step<N> s;
  for (std::size_t i = 0; i < N; ++i)
    s.y[i] = y[i] + h * (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
  s.dydt = f(t + h, s.y);
  for (std::size_t i = 0; i < N; ++i)
    s.err[i] =
        h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * s.dydt[i]);
  return s;
}

/// RMS of err_i / (atol_i + rtol max(|y_i|, |y_new_i|)): a step is accepted when <= 1.
template <std::size_t N>
double dopri5_error_norm(const OdeState<N>& err, const OdeState<N>& y, const OdeState<N>& y_new,
                         const OdeState<N>& atol, double rtol) {
  double sum = 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    const double sc = atol[i] + rtol * std::max(std::abs(y[i]), std::abs(y_new[i]));
    sum += (err[i] / sc) * (err[i] / sc);
  }
  return std::sqrt(sum / static_cast<double>(N));
}

/// The next step size after a step of size h with error norm en (fifth-order controller, safety
/// 0.9, growth limited to [0.2, 5]; a non-finite norm shrinks the step by 5).
inline double dopri5_next_step(double h, double en) {
  if (!std::isfinite(en)) return 0.2 * h;
  if (en <= 0.0) return 5.0 * h;
  return h * std::clamp(0.9 * std::pow(en, -0.2), 0.2, 5.0);
}

}  // namespace uwx::bubble
