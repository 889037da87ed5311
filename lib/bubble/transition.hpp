#pragma once
// The hand-over from the shock stage to the bubble stage (thesis §2.6; docs/theory.md "Transition
// and bubble sizing"): the products' state (volume V, volume-weighted mean pressure p) is compared
// every step with the empirical gas law p = K1 (W/V)^1.25 (thesis eq. 2.1); when they agree to a
// relative tolerance the stage stops and (t*, P0 = p, R0 = (3V/4π)^(1/3)) size the bubble: Rmax
// from Rayleigh-Plesset (thesis eq. 2.44), from Keller-Miksis (1980; the liquid's compressibility)
// and from the empirical law (thesis eq. 2.2), and the gas pressure at Rmax from the adiabat
// (thesis eq. 2.43). The default is Keller-Miksis: on the resolved shock solution the criterion
// fires at ~200 MPa, where the incompressible (2.44) keeps the energy the liquid radiates as sound
// and overshoots the empirical Rmax by ~10 % (docs/validation.md "Transition point").
#include <string>

#include "bubble/empirical.hpp"
#include "bubble/rayleigh_plesset.hpp"

namespace uwx::bubble {

/// |p - K1 (W/V)^gamma_g| / (K1 (W/V)^gamma_g): how far the products are from the K1 law.
double k1_law_error(double w, double volume, double p_mean, const BubbleConstants& c = {});

/// Fires once, at the first state within `tolerance` of the K1 law.
class TransitionDetector {
 public:
  TransitionDetector(double w, double tolerance, const BubbleConstants& c = {})
      : w_(w), tolerance_(tolerance), c_(c) {}

  /// Feed the state after a step; true when the criterion is met (and at every later call).
  bool update(double volume, double p_mean) {
    last_error_ = k1_law_error(w_, volume, p_mean, c_);
    fired_ = fired_ || last_error_ < tolerance_;
    return fired_;
  }
  bool fired() const { return fired_; }
  double last_error() const { return last_error_; }

 private:
  double w_, tolerance_;
  BubbleConstants c_;
  bool fired_ = false;
  double last_error_ = 0.0;
};

/// Which maximum radius the bubble stage starts from: the mean of Rayleigh-Plesset and the
/// empirical value (the thesis), one of them, or Keller-Miksis (the default).
enum class RmaxChoice { mean, rayleigh_plesset, empirical, keller_miksis };

/// The transition state and where the charge sits.
struct TransitionState {
  double t = 0.0;       ///< t* [s]
  double p0 = 0.0;      ///< volume-weighted mean products pressure at t* [Pa]
  double volume = 0.0;  ///< products volume at t* [m^3]
  double w = 0.0;       ///< charge mass [kg]
  double depth = 0.0;   ///< charge depth below the free surface [m]
  double error = 0.0;   ///< k1_law_error at t*
};

/// Everything transition.json holds.
struct BubbleSizing {
  TransitionState state;
  double r0 = 0.0;               ///< (3 V / 4 pi)^(1/3) [m]
  double r_max_rp = 0.0;         ///< Rayleigh-Plesset (2.44) from (P0, R0) at rest [m]
  double r_max_km = 0.0;         ///< Keller-Miksis from (P0, R0) at rest [m]
  double r_max_empirical = 0.0;  ///< K_R (W / (D + 10))^(1/3) [m]
  double r_max_used = 0.0;       ///< per RmaxChoice [m]
  RmaxChoice choice = RmaxChoice::keller_miksis;
  double p_at_r_max = 0.0;             ///< P0 (R0 / Rmax_used)^(3 gamma_g) [Pa], thesis eq. 2.43
  double half_period_rp = 0.0;         ///< time from R0 to the RP maximum [s]
  double half_period_km = 0.0;         ///< time from R0 to the Keller-Miksis maximum [s]
  double half_period_empirical = 0.0;  ///< K_T W^(1/3) / (D + 10)^(5/6) / 2 [s]
  double p_ref = 0.0;                  ///< P_atm + rho g D [Pa]
  double sound_speed = 0.0;            ///< c of Keller-Miksis [m/s]

  /// The time from t* to the maximum of the model that sized r_max_used (the mean of the two
  /// half periods with RmaxChoice::mean).
  double time_to_r_max() const;
};

/// Size the bubble from the transition state. `liquid` gives rho, p_atm, g, mu, sigma and the
/// sound speed c of Keller-Miksis (its p0, r0, depth, gamma and keller_miksis are set here).
BubbleSizing size_bubble(const TransitionState& s, const RpParams& liquid, RmaxChoice choice,
                         const BubbleConstants& c = {});

/// The sizing as a JSON object (keys: t_star, P0, R0, Rmax_RP, Rmax_empirical, Rmax_used, P_Rmax,
/// half_period_RP, half_period_empirical, ...), numbers to 17 digits.
std::string transition_json(const BubbleSizing& b);

/// The sizing back from a transition.json file (ConfigError naming the file and the key when it
/// cannot be read); the numbers round-trip exactly.
BubbleSizing read_transition_json(const std::string& path);
/// The same from the file's text (tests/fuzz); `path` names the file in messages.
BubbleSizing parse_transition_json(const std::string& text, const std::string& path);

/// One log line: t*, P0, R0 and the three radii.
std::string transition_summary(const BubbleSizing& b);

}  // namespace uwx::bubble
