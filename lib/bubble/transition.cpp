#include "bubble/transition.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/format_double.hpp"

namespace uwx::bubble {

double k1_law_error(double w, double volume, double p_mean, const BubbleConstants& c) {
  const double law = k1_law_pressure(w, volume, c);  // thesis eq. 2.1
  return std::abs(p_mean - law) / law;
}

BubbleSizing size_bubble(const TransitionState& s, const RpParams& liquid, RmaxChoice choice,
                         const BubbleConstants& c) {
  if (!(s.volume > 0 && s.p0 > 0 && s.w > 0 && s.depth >= 0))
    throw std::invalid_argument(
        "transition: the products state needs V > 0, P0 > 0, W > 0, D >= 0");
  BubbleSizing b;
  b.state = s;
  b.choice = choice;
  b.r0 = sphere_radius(s.volume);
  RpParams rp = liquid;
  rp.p0 = s.p0;
  rp.r0 = b.r0;
  rp.depth = s.depth;
  rp.gamma = c.gamma_g;
  rp.keller_miksis = false;
  b.p_ref = rp.p_ref();
  b.sound_speed = rp.c;
  const RpResult r = solve_rayleigh_plesset(rp);  // thesis eq. 2.44
  b.r_max_rp = r.r_max;
  b.half_period_rp = r.t_r_max;
  rp.keller_miksis = true;
  const RpResult km = solve_rayleigh_plesset(rp);  // Keller & Miksis 1980
  b.r_max_km = km.r_max;
  b.half_period_km = km.t_r_max;
  b.r_max_empirical = max_radius(s.w, s.depth, c);  // thesis eq. 2.2
  b.half_period_empirical = 0.5 * first_period(s.w, s.depth, c);
  switch (choice) {
    case RmaxChoice::mean:
      b.r_max_used = 0.5 * (b.r_max_rp + b.r_max_empirical);
      break;
    case RmaxChoice::rayleigh_plesset:
      b.r_max_used = b.r_max_rp;
      break;
    case RmaxChoice::empirical:
      b.r_max_used = b.r_max_empirical;
      break;
    case RmaxChoice::keller_miksis:
      b.r_max_used = b.r_max_km;
      break;
  }
  b.p_at_r_max = adiabatic_pressure(s.p0, b.r0, b.r_max_used, c.gamma_g);  // thesis eq. 2.43
  return b;
}

double BubbleSizing::time_to_r_max() const {
  switch (choice) {
    case RmaxChoice::rayleigh_plesset:
      return half_period_rp;
    case RmaxChoice::empirical:
      return half_period_empirical;
    case RmaxChoice::keller_miksis:
      return half_period_km;
    case RmaxChoice::mean:
      break;
  }
  return 0.5 * (half_period_rp + half_period_empirical);
}

namespace {

const char* choice_name(RmaxChoice c) {
  switch (c) {
    case RmaxChoice::rayleigh_plesset:
      return "rayleigh_plesset";
    case RmaxChoice::empirical:
      return "empirical";
    case RmaxChoice::keller_miksis:
      return "keller_miksis";
    case RmaxChoice::mean:
      break;
  }
  return "mean";
}

}  // namespace

std::string transition_json(const BubbleSizing& b) {
  const auto num = [](const char* key, double v, bool last = false) {
    return std::string("  \"") + key + "\": " + format_double(v) + (last ? "\n" : ",\n");
  };
  std::string j = "{\n";
  j += num("t_star", b.state.t);
  j += num("P0", b.state.p0);
  j += num("R0", b.r0);
  j += num("V0", b.state.volume);
  j += num("k1_law_error", b.state.error);
  j += num("charge_mass", b.state.w);
  j += num("depth", b.state.depth);
  j += num("P_ref", b.p_ref);
  j += num("sound_speed", b.sound_speed);
  j += num("Rmax_RP", b.r_max_rp);
  j += num("Rmax_KM", b.r_max_km);
  j += num("Rmax_empirical", b.r_max_empirical);
  j += num("Rmax_used", b.r_max_used);
  j += std::string("  \"Rmax_choice\": \"") + choice_name(b.choice) + "\",\n";
  j += num("P_Rmax", b.p_at_r_max);
  j += num("half_period_RP", b.half_period_rp);
  j += num("half_period_KM", b.half_period_km);
  j += num("half_period_empirical", b.half_period_empirical, true);
  return j + "}\n";
}

std::string transition_summary(const BubbleSizing& b) {
  char buf[400];
  std::snprintf(
      buf, sizeof buf,
      "transition at t* = %.4g s: P0 = %.4g Pa, R0 = %.4g m (K1-law error %.2g); "
      "Rmax: Rayleigh-Plesset %.4f m, Keller-Miksis %.4f m, empirical %.4f m, used %.4f m "
      "(%s); P at Rmax %.4g Pa",
      b.state.t, b.state.p0, b.r0, b.state.error, b.r_max_rp, b.r_max_km, b.r_max_empirical,
      b.r_max_used, choice_name(b.choice), b.p_at_r_max);
  return buf;
}

}  // namespace uwx::bubble
