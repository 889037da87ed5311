#pragma once
// Materials as data (DESIGN.md §3): a stage holds one Eos per material index and resolves it per
// particle in an EOS pass before the pair loop (std::visit on a small variant, no virtual call);
// the pair loop then only reads p and c.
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

}  // namespace uwx
