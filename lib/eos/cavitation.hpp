#pragma once
// The cavitation cut-off of a liquid that cannot hold tension: where the equation of state
// gives an absolute pressure below the cut-off p_c (the vapour pressure), the liquid has
// cavitated and its pressure is p_c — the one-fluid cut-off model of underwater-explosion codes
// (the bilinear fluid of Bleich & Sandler 1970, Int. J. Solids Struct. 6, 617-639: no tension,
// the density free to fall at constant pressure). The density and the sound speed stay the
// EOS's; only the pressure that the forces, gauges and outputs see is cut.
namespace uwx {

/// Saturation pressure of water at 20 degC [Pa] (IAPWS-95: 2.3393 kPa at 293.15 K).
inline constexpr double kWaterVapourPressure20C = 2339.0;

/// The cut-off pressure: max(p, p_cut); `cut` is set when p was below p_cut.
inline double cavitation_cutoff(double p, double p_cut, bool& cut) {
  cut = p < p_cut;
  return cut ? p_cut : p;
}

}  // namespace uwx
