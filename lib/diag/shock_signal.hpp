#pragma once
// What a gauge's pressure history says about the shock wave that passed it: the peak pressure
// Pm and its time, the arrival time (first crossing of Pm/2 before the peak) and the decay
// constant θ, the time after the peak until the pressure first falls to Pm/e (the definition of
// the exponential decay p = Pm exp(-t/θ) of Cole 1948 and of the thesis §2.1.1). Times between
// samples are interpolated linearly.
#include <cmath>
#include <cstddef>
#include <vector>

namespace uwx {

struct ShockSignal {
  double peak = std::nan("");       ///< Pm [Pa], above the ambient pressure
  double t_peak = std::nan("");     ///< [s]
  double t_arrival = std::nan("");  ///< first time p - ambient reaches Pm/2 [s]
  double theta = std::nan("");      ///< decay constant [s]; NaN if the record ends before Pm/e
};

/// `t` increasing, `p` the gauge pressure at those times, `ambient` subtracted first. Samples
/// that are NaN (a gauge in a void) are skipped.
inline ShockSignal analyse_shock(const std::vector<double>& t, const std::vector<double>& p,
                                 double ambient = 0.0) {
  ShockSignal s;
  std::size_t k_peak = t.size();
  for (std::size_t k = 0; k < t.size() && k < p.size(); ++k)
    if (!std::isnan(p[k]) && (k_peak == t.size() || p[k] - ambient > s.peak)) {
      s.peak = p[k] - ambient;
      k_peak = k;
    }
  if (k_peak == t.size() || !(s.peak > 0)) return s;
  s.t_peak = t[k_peak];
  const auto crossing = [&](std::size_t a, std::size_t b, double level) {
    const double pa = p[a] - ambient, pb = p[b] - ambient;
    return t[a] + (level - pa) / (pb - pa) * (t[b] - t[a]);
  };
  // Arrival: the last sample below Pm/2 before the peak, then the crossing after it.
  for (std::size_t k = k_peak; k-- > 0;)
    if (!std::isnan(p[k]) && p[k] - ambient < 0.5 * s.peak) {
      std::size_t b = k + 1;
      while (std::isnan(p[b])) ++b;
      s.t_arrival = crossing(k, b, 0.5 * s.peak);
      break;
    }
  // Decay: the first sample after the peak at or below Pm/e.
  const double level = s.peak / std::exp(1.0);
  std::size_t prev = k_peak;
  for (std::size_t k = k_peak + 1; k < t.size() && k < p.size(); ++k) {
    if (std::isnan(p[k])) continue;
    if (p[k] - ambient <= level) {
      s.theta = crossing(prev, k, level) - s.t_peak;
      break;
    }
    prev = k;
  }
  return s;
}

/// The positive impulse: the integral of max(p - ambient, 0) over [t_from, t_to] (trapezoids;
/// NaN samples skipped). NaN if the record ends before t_to.
inline double positive_impulse(const std::vector<double>& t, const std::vector<double>& p,
                               double t_from, double t_to, double ambient = 0.0) {
  if (t.empty() || t.back() < t_to) return std::nan("");
  double sum = 0.0;
  std::size_t prev = t.size();
  for (std::size_t k = 0; k < t.size() && k < p.size(); ++k) {
    if (std::isnan(p[k])) continue;
    if (prev != t.size() && t[k] > t_from && t[prev] < t_to) {
      const double a = std::max(t[prev], t_from), b = std::min(t[k], t_to);
      const auto at = [&](double tt) {  // linear between the two samples, clipped at 0
        const double f = (tt - t[prev]) / (t[k] - t[prev]);
        return std::max(p[prev] + f * (p[k] - p[prev]) - ambient, 0.0);
      };
      sum += 0.5 * (at(a) + at(b)) * (b - a);
    }
    prev = k;
  }
  return sum;
}

}  // namespace uwx
