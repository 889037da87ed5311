#include "bubble/radial_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "io/csv.hpp"

namespace uwx::bubble {

RadialProfile::State RadialProfile::average(double a, double b, bool of_gas) const {
  const auto first = std::lower_bound(r.begin(), r.end(), a) - r.begin();
  double m = 0.0, vol = 0.0, pv = 0.0, mv = 0.0;
  for (auto k = static_cast<std::size_t>(first); k < r.size() && r[k] <= b; ++k) {
    if (gas[k] != of_gas) continue;
    const double vk = mass[k] / rho[k];
    m += mass[k];
    vol += vk;
    pv += p[k] * vk;
    mv += mass[k] * v[k];
  }
  if (m > 0.0) return {m / vol, pv / vol, mv / m};
  // No shell of the phase in [a, b] (a particle finer than the shells, or past the profile's
  // end): the nearest one's, searched outwards from (a + b)/2.
  const double mid = 0.5 * (a + b);
  const auto at = static_cast<std::size_t>(std::lower_bound(r.begin(), r.end(), mid) - r.begin());
  std::size_t best = r.size();
  for (std::size_t up = at, down = at; up < r.size() || down > 0;) {
    if (up < r.size() && gas[up] == of_gas &&
        (best == r.size() || std::abs(r[up] - mid) < std::abs(r[best] - mid)))
      best = up;
    if (down > 0 && gas[down - 1] == of_gas &&
        (best == r.size() || std::abs(r[down - 1] - mid) < std::abs(r[best] - mid)))
      best = down - 1;
    if (best != r.size()) break;
    if (up < r.size()) ++up;
    if (down > 0) --down;
  }
  if (best == r.size()) throw std::logic_error("RadialProfile: no shell of the phase");
  return {rho[best], p[best], v[best]};
}

double RadialProfile::gas_mass() const {
  double s = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k)
    if (gas[k]) s += mass[k];
  return s;
}

double RadialProfile::total_mass() const {
  double s = 0.0;
  for (const double m : mass) s += m;
  return s;
}

std::array<double, 2> RadialProfile::energies(bool of_gas) const {
  std::array<double, 2> s{0.0, 0.0};
  for (std::size_t k = 0; k < r.size(); ++k)
    if (gas[k] == of_gas) {
      s[0] += mass[k] * e[k];
      s[1] += 0.5 * mass[k] * v[k] * v[k];
    }
  return s;
}

RadialProfile read_radial_profile(const std::string& path, MPI_Comm comm) {
  // Columns of diag/transition_profile.hpp: r, phase, mass, density, pressure, e, velocity.
  const auto r_phase = read_csv_columns(path, 0, 1, comm);
  const auto mass_rho = read_csv_columns(path, 2, 3, comm);
  const auto p_e = read_csv_columns(path, 4, 5, comm);
  const auto v = read_csv_columns(path, 6, 6, comm);
  RadialProfile q;
  bool gas_seen = false, ok = r_phase.size() >= 2;
  for (std::size_t k = 0; ok && k < r_phase.size(); ++k) {
    const auto [r, phase] = r_phase[k];
    const auto [m, rho] = mass_rho[k];
    ok = (phase == 0.0 || phase == 1.0) && m > 0.0 && rho > 0.0 && (k == 0 || r >= q.r.back());
    q.r.push_back(r);
    q.gas.push_back(phase == 1.0);
    q.mass.push_back(m);
    q.rho.push_back(rho);
    q.p.push_back(p_e[k].first);
    q.e.push_back(p_e[k].second);
    q.v.push_back(v[k].first);
    gas_seen = gas_seen || phase == 1.0;
  }
  if (!ok || !gas_seen)
    throw std::runtime_error(path +
                             ": not a transition profile (rows of r, phase 0 or 1, mass > 0, "
                             "density > 0 in order of radius, with products)");
  return q;
}

}  // namespace uwx::bubble
