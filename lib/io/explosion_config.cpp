#include "io/explosion_config.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "adapt/refinement.hpp"
#include "io/case_words.hpp"
#include "io/schema_reads.hpp"

namespace uwx {

double charge_radius(double mass) {
  return std::cbrt(3.0 * mass / (4.0 * std::numbers::pi * JwlEos{}.rho0));
}

namespace {

using namespace schema;

/// The keys `transition:` and `charge:` share: tolerance, k1 and rmax (the criterion and the
/// sizing).
void read_criterion(YamlReader& r, YAML::Node& map, const std::string& path, TransitionConfig& tc) {
  tc.enabled = true;
  tc.tolerance = number(r, map, path, "tolerance");
  tc.k1 = number(r, map, path, "k1");
  const std::string rm = choice(r, map, path, "rmax");
  tc.rmax = rm == "mean" ? 0 : rm == "rayleigh_plesset" ? 1 : rm == "empirical" ? 2 : 3;
}

/// The small-amplitude sound speed of a water EOS at its reference density: what Keller-Miksis
/// takes as the liquid's c.
double reference_sound_speed(const MaterialConfig& m) {
  switch (m.eos) {
    case EosType::mie_gruneisen:
      return m.mie_gruneisen.C;
    case EosType::polynomial:
      return std::sqrt(m.polynomial.A1 / m.density);
    default:
      return m.sound_speed;
  }
}

/// Keys an explosion case no longer takes, because the case states them elsewhere.
void refuse_restated(YamlReader& r, const YAML::Node& q) {
  const std::pair<const char*, const char*> restated[] = {
      {"depth",
       "the depth is the charge centre's distance below the top of the liquid block that "
       "holds it (its free surface)"},
      {"atmospheric_pressure",
       "the pressure at the free surface is the background_pressure of "
       "the liquid that holds the charge"},
      {"gravity", "g is physics.gravity's"},
      {"water_sound_speed",
       "Keller-Miksis takes the sound speed of the shock stage's water "
       "(Mie-Grueneisen C)"},
      {"shock_spacing", "give charge.shock.shells, the shells across the charge radius"}};
  for (const auto& [key, why] : restated)
    if (q[key].IsDefined())
      r.fail(q[key], std::string("charge.") + key, std::string("not a key of charge: ") + why);
}

/// The block of a liquid whose box holds the charge centre, and the depth, the surface pressure
/// and g that it and physics.gravity give: the one statement of the water the bubble sits in.
void read_charge_water(YamlReader& r, const YAML::Node& cq, CaseConfig& c) {
  const ChargeConfig& ch = c.charge;
  int axis = -1;
  for (int d = 0; d < c.dimension; ++d)
    if (c.gravity[d] != 0.0) axis = axis < 0 ? d : c.dimension;
  if (axis < 0 || axis == c.dimension)
    r.fail(cq, "charge",
           "needs physics.gravity along one axis: the charge's depth is measured along it from the "
           "top of its water");
  const FillConfig* water = nullptr;
  for (const FillConfig& f : c.fill) {
    if (f.shape != FillShape::block || c.materials[f.material_index].phase != MaterialPhase::liquid)
      continue;
    bool in = true;
    for (int d = 0; d < c.dimension; ++d)
      in = in && ch.centre[d] >= f.lo[d] && ch.centre[d] <= f.hi[d];
    if (in) water = &f;
  }
  if (!water) r.fail(cq["centre"], "charge.centre", "is not inside a block of a liquid (fill)");
  const MaterialConfig& m = c.materials[water->material_index];
  const bool down = c.gravity[axis] < 0;  // the free surface is the block's top against gravity
  TransitionConfig& tc = c.charge.transition;
  tc.depth = down ? water->hi[axis] - ch.centre[axis] : ch.centre[axis] - water->lo[axis];
  tc.gravity = std::abs(c.gravity[axis]);
  tc.atmospheric_pressure = m.background_pressure;
  tc.water_density = m.density;
  tc.water_sound_speed = MieGruneisenEos{}.C;  // the shock stage's water (stage/charge_cases.cpp)
  if (!(tc.atmospheric_pressure >= 0))
    r.fail(cq, "charge",
           "the water that holds the charge (materials." + m.name +
               ") has a negative background_pressure, which is the pressure at its free surface");
}

}  // namespace

/// transition: {depth, tolerance, k1, symmetry, rmax, atmospheric_pressure, gravity} (optional;
/// the shock stage in 3D or 1D spherical). The water of Rayleigh-Plesset, Keller-Miksis and
/// P_ref is the case's first material that is not an explosive.
void read_transition(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  if (!r.has(root, "transition")) return;
  const YAML::Node& croot = root;
  if (c.stage != StageKind::shock || !(c.dimension == 3 || c.geometry == Geometry::spherical))
    r.fail(croot["transition"], "transition",
           "the transition criterion needs stage: shock and dimension: 3 or domain.geometry: "
           "spherical (the K1 law is for a spherical bubble)");
  YAML::Node t = r.get_map(root, "", "transition", true);
  TransitionConfig& tc = c.transition;
  tc.depth = number(r, t, "transition", "depth");
  read_criterion(r, t, "transition", tc);
  tc.symmetry = std::stod(choice(r, t, "transition", "symmetry"));
  if (c.geometry == Geometry::spherical && tc.symmetry != 1.0)
    r.fail(static_cast<const YAML::Node&>(t)["symmetry"], "transition.symmetry",
           "must be 1 with domain.geometry: spherical (the 1D sphere is the whole charge)");
  tc.atmospheric_pressure = number(r, t, "transition", "atmospheric_pressure");
  tc.gravity = number(r, t, "transition", "gravity");
  const auto water = std::find_if(c.materials.begin(), c.materials.end(),
                                  [](const MaterialConfig& m) { return m.eos != EosType::jwl; });
  if (water == c.materials.end())
    r.fail(croot["transition"], "transition",
           "needs the water the products expand in (a material that is not eos: jwl)");
  tc.water_density = water->density;
  tc.water_sound_speed = reference_sound_speed(*water);
}

/// charge: {mass, centre, gas, tolerance, k1, rmax, bubble_start, shock: {...}} (optional; a
/// bubble-stage case in 2D or 3D).
void read_charge(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  if (!r.has(root, "charge")) return;
  const YAML::Node& croot = root;
  if (c.stage != StageKind::bubble || c.dimension < 2)
    r.fail(croot["charge"], "charge",
           "a charge needs a bubble-stage case in 2D or 3D (its shock stage runs on its own, in 1D "
           "spherical symmetry, before the bubble stage)");
  YAML::Node q = r.get_map(root, "", "charge", true);
  const YAML::Node& cq = q;
  refuse_restated(r, cq);
  ChargeConfig& ch = c.charge;
  ch.enabled = true;
  ch.line = croot["charge"].Mark().line + 1;
  ch.mass = number(r, q, "charge", "mass");
  ch.centre = vector(r, q, "charge", "centre", c.dimension);
  for (int d = 0; d < c.dimension; ++d)
    if (ch.centre[d] < c.lo[d] || ch.centre[d] > c.hi[d])
      r.fail(cq["centre"], "charge.centre",
             std::string("is outside the domain along ") + axis_name(d) + " (domain is [" +
                 fmt_g(c.lo[d]) + ", " + fmt_g(c.hi[d]) + "] m)");
  ch.gas_index = gas_material(r, cq, "charge", "gas", c.materials);
  ch.gas = c.materials[static_cast<std::size_t>(ch.gas_index)].name;
  read_criterion(r, q, "charge", ch.transition);
  ch.start_at_transition = choice(r, q, "charge", "bubble_start") == "transition";
  if (ch.start_at_transition && c.materials[ch.gas_index].eos != EosType::polytropic)
    r.fail(cq["bubble_start"], "charge.bubble_start",
           "transition needs the gas material \"" + ch.gas +
               "\" to be eos: polytropic (its law p = P0 (rho/rho0)^kappa is set from the "
               "transition state)");
  if (ch.start_at_transition && c.dimension != 3)
    r.fail(cq["bubble_start"], "charge.bubble_start",
           "transition maps the 1D spherical state onto a 3D bubble stage (dimension: 3)");
  if (ch.start_at_transition) {
    // The bubble starts at R0, a little larger than the charge (R0 = 1.67 charge radii for
    // TNT, docs/validation.md "Transition point"): the lattice at the centre must resolve it.
    int level = 0;
    for (const RefineRegion& q : c.refinement.regions)
      if (adapt::region_distance<3>(q, make_vec<3>(ch.centre)) == 0.0)
        level = std::max(level, q.level);
    if (c.refinement.at_interface.enabled) level = std::max(level, c.refinement.at_interface.level);
    const double finest = std::ldexp(c.spacing, -level);
    const double radius = charge_radius(ch.mass);
    if (finest > 0.5 * radius)
      r.fail(
          cq["bubble_start"], "charge.bubble_start",
          "transition needs the charge's region refined to a spacing of half the charge "
          "radius (" +
              fmt_g(0.5 * radius) + " m) or finer, R0/6 (" + fmt_g(1.67 * radius / 6) +
              " m) for a resolved start; the spacing at charge.centre is " + fmt_g(finest) +
              " m (refinement.regions: a sphere about the centre, its level " +
              std::to_string(static_cast<int>(std::ceil(std::log2(c.spacing / (0.5 * radius))))) +
              " or more)");
  }
  read_charge_water(r, cq, c);
  YAML::Node s = r.get_map(q, "charge", "shock", true);
  const std::string sp = "charge.shock";
  ch.shock_shells = integer(r, s, sp, "shells");
  ch.shock_kernel = parse_kernel(choice(r, s, sp, "kernel"));
  ch.shock_h_over_spacing = number(r, s, sp, "h_over_spacing");
  ch.shock_h_floor = number(r, s, sp, "h_floor");
  ch.shock_radius = number(r, s, sp, "radius");
  // As particles.spacing's guard: an absurd shell count (a slip of a factor) is refused, not run.
  if (static_cast<double>(ch.shock_shells) * ch.shock_radius > 2e9) {
    const YAML::Node& cs = s;
    const bool radius_given = cs["radius"].IsDefined();
    r.fail(radius_given ? cs["radius"] : cs["shells"], sp + (radius_given ? ".radius" : ".shells"),
           "gives more than 2e9 shells in the shock stage (shells x radius = " +
               fmt_g(static_cast<double>(ch.shock_shells) * ch.shock_radius) + ")");
  }
  ch.shock_cfl = number(r, s, sp, "cfl");
  ch.shock_end = number_or(r, s, sp, "end", ch.shock_end_default());
}

}  // namespace uwx
