#pragma once
// Materials as data (docs/architecture.md "Decisions"): a stage holds one Eos per material index
// and resolves it per particle in an EOS pass before the pair loop (std::visit on a small variant,
// no virtual call); the pair loop then only reads p and c. Both stages use this one set: the
// shock stage all of it, the bubble stage the barotropic forms (Tait, polytropic gas; the
// configuration refuses the others there).
#include <stdexcept>
#include <variant>

#include "eos/jwl.hpp"
#include "eos/mie_gruneisen.hpp"
#include "eos/polytropic_gas.hpp"
#include "eos/tait.hpp"

namespace uwx {

using Eos = std::variant<TaitEos, JwlEos, MieGruneisenEos, PolynomialWaterEos, PolytropicGasEos>;

struct EosState {
  double p = 0.0;  ///< pressure [Pa]
  double c = 0.0;  ///< sound speed [m/s]
};

/// Pressure and sound speed at density rho [kg/m^3] and specific internal energy e [J/kg]
/// (the barotropic Tait and polytropic forms ignore e).
inline EosState evaluate_eos(const Eos& eos, double rho, double e) {
  return std::visit(
      [&](const auto& m) -> EosState {
        if constexpr (requires { m.pressure(rho); })
          return {m.pressure(rho), m.sound_speed(rho)};
        else
          return {m.pressure(rho, e), m.sound_speed(rho, e)};
      },
      eos);
}

/// Reference density of a material.
inline double reference_density(const Eos& eos) {
  return std::visit([](const auto& m) { return m.rho0; }, eos);
}

/// The pressure at the reference density (e = 0): the Tait background p_b, the gas's P_ref.
inline double reference_state_pressure(const Eos& eos) {
  return evaluate_eos(eos, reference_density(eos), 0.0).p;
}

/// The energy per unit mass a barotropic form stores at density rho (TaitEos::energy,
/// PolytropicGasEos::energy) [J/kg].
inline double barotropic_energy(const Eos& eos, double rho) {
  return std::visit(
      [rho](const auto& m) -> double {
        if constexpr (requires { m.energy(rho); })
          return m.energy(rho);
        else
          throw std::logic_error("barotropic_energy: the EOS is not barotropic");
      },
      eos);
}

/// The density at pressure p of a barotropic form (the initial state of the bubble stage).
inline double density_at(const Eos& eos, double p) {
  return std::visit(
      [p](const auto& m) -> double {
        if constexpr (requires { m.density(p); })
          return m.density(p);
        else
          throw std::logic_error("density_at: the EOS is not barotropic");
      },
      eos);
}

}  // namespace uwx
