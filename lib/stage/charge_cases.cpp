#include "stage/charge_cases.hpp"

#include <cmath>
#include <numbers>

#include "io/case_schema.hpp"
#include "io/config_error.hpp"
#include "io/format_double.hpp"

namespace uwx {

namespace {

const double kTntDensity = JwlEos{}.rho0;  // TNT (the JWL defaults are TNT's)

}  // namespace

CaseConfig shock_case(const CaseConfig& c) {
  const ChargeConfig& q = c.charge;
  const double rc = charge_radius(q.mass);
  const double outer = q.shock_radius * rc;
  CaseConfig s;  // the member defaults are the keys' defaults (io/case_schema.cpp)
  s.source = c.source;
  s.name = c.name + "_shock";
  s.dimension = 1;
  s.stage = StageKind::shock;
  s.lo = {0, 0, 0};
  s.hi = {outer, 0, 0};
  s.geometry = Geometry::spherical;
  s.walls = {WallType::free_slip, WallType::free_slip};
  // dx = rc / N: the charge's edge falls between two shells, and its lattice mass is the
  // charge's to -1/(4 N^2) (midpoint rule of 4 pi r^2 dr).
  s.spacing = rc / static_cast<double>(q.shock_shells);
  s.kernel = q.shock_kernel;
  s.h_over_spacing = q.shock_h_over_spacing;
  s.h_floor = q.shock_h_floor;

  MaterialConfig tnt;  // JwlEos's defaults are TNT's
  tnt.name = "tnt";
  tnt.eos = EosType::jwl;
  tnt.density = kTntDensity;
  tnt.jwl.rho0 = kTntDensity;
  MaterialConfig water;  // the case's water, Mie-Grueneisen (its defaults: AWG water)
  water.name = "water";
  water.eos = EosType::mie_gruneisen;
  water.density = q.transition.water_density;
  water.mie_gruneisen.rho0 = water.density;
  s.materials = {tnt, water};
  FillConfig charge, around;
  charge.material = "tnt";
  charge.material_index = 0;
  charge.lo = {0, 0, 0};
  charge.hi = {rc, 0, 0};
  around.material = "water";
  around.material_index = 1;
  around.lo = {rc, 0, 0};
  around.hi = {outer, 0, 0};
  charge.line = around.line = q.line;
  s.fill = {charge, around};

  // The shock stage's viscosity (thesis §2.3.2): the schema's shock-stage defaults.
  s.density = DensityModel::continuity;
  s.viscosity = ViscosityModel::monaghan;
  s.av_alpha = key_spec("physics.viscosity.alpha").alt;
  s.av_beta = key_spec("physics.viscosity.beta").alt;
  s.av_epsilon = key_spec("physics.viscosity.epsilon").alt;
  s.detonation = DetonationMode::programmed;
  s.detonation_point = {0, 0, 0};

  s.t_end = q.shock_end > 0 ? q.shock_end : q.shock_end_default();
  s.cfl = q.shock_cfl;
  s.output_interval = s.t_end / 20;
  s.diagnostics_interval = 1e-6 * q.time_scale();
  s.progress_seconds = c.progress_seconds;
  s.energy_csv = true;
  s.transition = q.transition;
  s.transition.enabled = true;
  // Its checkpoints and restart check hold the explosion case: it makes this one.
  s.resolved_yaml = c.resolved_yaml;
  return s;
}

CaseConfig bubble_case_with(const CaseConfig& c, const bubble::BubbleSizing& s,
                            std::shared_ptr<const bubble::RadialProfile> profile) {
  CaseConfig b = c;
  const ChargeConfig& q = c.charge;
  const double r = s.r_max_used;
  // The bubble must stay inside the domain, except across a face through its centre (a mirror
  // wall there is a symmetry plane: an octant or half of the bubble is modelled).
  for (int d = 0; d < c.dimension; ++d) {
    const double tol = 1e-9 * (c.hi[d] - c.lo[d]);
    const bool on_lo = std::abs(q.centre[d] - c.lo[d]) <= tol;
    const bool on_hi = std::abs(q.centre[d] - c.hi[d]) <= tol;
    if ((!on_lo && q.centre[d] - r < c.lo[d]) || (!on_hi && q.centre[d] + r > c.hi[d]))
      throw ConfigError(c.source + ":" + std::to_string(q.line) +
                        ": charge: the sized bubble (Rmax = " + format_double(r) +
                        " m) does not fit in the domain along " + std::string(1, "xyz"[d]));
  }
  FillConfig fill;
  fill.material = q.gas;
  fill.material_index = q.gas_index;
  fill.shape = c.dimension == 3 ? FillShape::sphere : FillShape::circle;
  fill.centre = q.centre;
  fill.radius = r;
  fill.line = q.line;
  // The gas at its absolute P(Rmax), not in balance with the water's P_atm + rho g D; the
  // liquid in the field of the bubble at rest about it.
  fill.inner_pressure = InnerPressure::absolute;
  fill.rayleigh_pressure = c.dimension == 3;
  MaterialConfig& gas = b.materials[q.gas_index];
  if (q.start_at_transition) {
    if (!profile) throw std::logic_error("bubble_case_with: the transition start needs a profile");
    // The bubble of R0 at t*, its gas on the polytropic law through the transition state,
    // p = P0 (rho / rho0)^kappa, rho0 = W / V0 the products' mean density (the law Keller-Miksis
    // sizes the bubble with, thesis eq. 2.43); the gas and the water in the state of the shock
    // stage (BubbleStage::add_profile_state).
    fill.radius = s.r0;
    fill.rayleigh_pressure = false;
    fill.profile = std::move(profile);
    b.fill.push_back(fill);
    gas.density = s.state.w / s.state.volume;
    gas.polytropic.rho0 = gas.density;
    gas.polytropic.p_ref = s.state.p0;
    gas.sound_speed = gas.polytropic.sound_speed(gas.polytropic.rho0);
    return b;
  }
  b.fill.push_back(fill);
  if (gas.eos == EosType::polytropic) {
    // p = P(Rmax) (rho/rho0)^kappa (thesis eq. 2.43 in density form).
    gas.polytropic.p_ref = s.p_at_r_max;
    gas.sound_speed = gas.polytropic.sound_speed(gas.polytropic.rho0);
  } else {
    // The thesis's form (2.45): Tait with P0 = P(Rmax), c0 = sqrt(gamma P0 / rho0); its
    // background_pressure stays as given.
    gas.sound_speed = std::sqrt(gas.gamma * s.p_at_r_max / gas.density);
  }
  return b;
}

}  // namespace uwx
