#pragma once
// The barotropic equations of state of the bubble stage, one per material, resolved per particle
// in the EOS pass by std::visit on a small variant (no virtual call; the pair loop only reads p
// and c): the Tait form (thesis eqs. 2.40-2.42, 2.45) and the polytropic gas (eq. 2.43).
#include <variant>

#include "eos/polytropic_gas.hpp"
#include "eos/tait.hpp"

namespace uwx {

using BubbleEos = std::variant<TaitEos, PolytropicGasEos>;

inline double pressure(const BubbleEos& eos, double rho) {
  return std::visit([rho](const auto& m) { return m.pressure(rho); }, eos);
}
inline double sound_speed(const BubbleEos& eos, double rho) {
  return std::visit([rho](const auto& m) { return m.sound_speed(rho); }, eos);
}
/// The density at pressure p (the inverse of pressure(), for the initial state).
inline double density_at(const BubbleEos& eos, double p) {
  return std::visit([p](const auto& m) { return m.density(p); }, eos);
}
inline double reference_density(const BubbleEos& eos) {
  return std::visit([](const auto& m) { return m.rho0; }, eos);
}
/// The pressure at the reference density: the Tait background p_b, the gas's P_ref.
inline double reference_state_pressure(const BubbleEos& eos) {
  return pressure(eos, reference_density(eos));
}

}  // namespace uwx
