#include "io/case_config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "eos/cavitation.hpp"
#include "io/yaml_reader.hpp"

namespace uwx {

namespace {

const char* kAxes[3] = {"x", "y", "z"};

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

WallType parse_wall(const std::string& s) {
  return s == "none" ? WallType::none : s == "no_slip" ? WallType::no_slip : WallType::free_slip;
}

KernelType parse_kernel(const std::string& s) {
  return s == "wendland_c2"    ? KernelType::wendland_c2
         : s == "cubic_spline" ? KernelType::cubic_spline
                               : KernelType::gaussian;
}

void read_domain(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node dom = r.get_map(root, "", "domain");
  const int D = c.dimension;
  c.lo = r.get_vector(dom, "domain", "lo", D, any_number("m"));
  c.hi = r.get_vector(dom, "domain", "hi", D, any_number("m"));
  for (int d = 0; d < D; ++d)
    if (!(c.hi[d] > c.lo[d]))
      r.fail(static_cast<const YAML::Node&>(dom)["hi"], "domain.hi",
             std::string("must exceed domain.lo along ") + kAxes[d]);
  YAML::Node walls = r.get_map(dom, "domain", "walls", true);
  const std::vector<std::string> kinds{"free_slip", "no_slip", "none"};
  for (int d = 0; d < D; ++d)
    for (int s = 0; s < 2; ++s) {
      const std::string face = std::string(kAxes[d]) + (s == 0 ? "_lo" : "_hi");
      c.walls[2 * d + s] =
          parse_wall(r.get_choice(walls, "domain.walls", face, kinds, "free_slip"));
    }
  // Written to the resolved case only when given, so that a planar case's config.resolved.yaml
  // does not list it.
  if (!r.has(dom, "geometry")) return;
  const std::string g =
      r.get_choice(dom, "domain", "geometry", {"planar", "cylindrical", "spherical"});
  c.geometry = g == "spherical"     ? Geometry::spherical
               : g == "cylindrical" ? Geometry::cylindrical
                                    : Geometry::planar;
  if (c.geometry == Geometry::planar) return;
  const YAML::Node& cdom = dom;
  if (D != 1 || c.stage != StageKind::shock)
    r.fail(cdom["geometry"], "domain.geometry",
           g + " needs dimension: 1 and stage: shock (the radius is the coordinate)");
  if (c.lo[0] != 0.0) r.fail(cdom["lo"], "domain.lo", g + " geometry needs the centre at lo = [0]");
  if (c.walls[0] != WallType::free_slip)
    r.fail(cdom["geometry"], "domain.walls.x_lo",
           g + " geometry needs x_lo: free_slip (the mirror at the centre)");
}

void read_particles(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node p = r.get_map(root, "", "particles");
  c.spacing = r.get_number(p, "particles", "spacing", positive("m"));
  c.kernel = parse_kernel(r.get_choice(p, "particles", "kernel",
                                       {"gaussian", "wendland_c2", "cubic_spline"}, "gaussian"));
  c.h_over_spacing = r.get_number(p, "particles", "h_over_spacing", between(0.5, 3.0, ""), 1.2);
  // Written to the resolved case only when given, so that the config.resolved.yaml of a case
  // that does not set it does not list it.
  if (r.has(p, "h_floor")) {
    if (c.stage != StageKind::shock)
      r.fail(static_cast<const YAML::Node&>(p)["h_floor"], "particles.h_floor",
             "applies to the shock stage's variable smoothing length only (stage: shock)");
    c.h_floor = r.get_number(p, "particles", "h_floor", between(0.0, 1.0, ""));
  }
  // Guard against a spacing that would make an absurd particle count (likely a unit slip).
  double cells = 1;
  for (int d = 0; d < c.dimension; ++d) cells *= (c.hi[d] - c.lo[d]) / c.spacing;
  if (cells > 2e9)
    r.fail(static_cast<const YAML::Node&>(p)["spacing"], "particles.spacing",
           "gives more than 2e9 lattice sites in the domain (check the units: metres)");
}

/// materials.<liquid>.cavitation_pressure: a number in Pa (absolute), or off. Bubble stage only;
/// on at the vapour pressure of water by default in an explosion case (a `charge:` section),
/// whose water falls to a few kPa absolute around the bubble at its maximum radius.
void read_cavitation(YamlReader& r, YAML::Node& m, const std::string& path, const CaseConfig& c,
                     bool explosion, MaterialConfig& mc) {
  const std::string key = "cavitation_pressure";
  const YAML::Node& cm = m;
  const bool given = r.has(m, key);
  if (!given && !explosion) return;  // off; written to the resolved case only when given
  if (given && c.stage == StageKind::shock)
    r.fail(cm[key], path + "." + key,
           "applies to the bubble stage's liquids (the shock stage's water is Mie-Grueneisen)");
  if (given && cm[key].IsScalar() && cm[key].Scalar() == "off") {
    r.get_choice(m, path, key, {"off"});
    return;
  }
  mc.cavitation_pressure = r.get_number(m, path, key, any_number("Pa"), kWaterVapourPressure20C);
  // The explosion default is checked after the charge: section (check_cavitation_default).
  if (given && !(mc.cavitation_pressure < mc.background_pressure))
    r.fail(cm[key], path + "." + key,
           "must be below the material's background_pressure (" + fmt_g(mc.background_pressure) +
               " Pa): the liquid at rest would be cut off (give a number below it, or off)");
}

/// An explosion case's liquids take the cut-off by default; one whose background pressure is
/// not above it (water at 0 Pa, say) would start cut off everywhere.
void check_cavitation_default(YamlReader& r, YAML::Node& root, const CaseConfig& c) {
  const YAML::Node& mats = root["materials"];
  for (const MaterialConfig& m : c.materials)
    if (std::isfinite(m.cavitation_pressure) && !(m.cavitation_pressure < m.background_pressure))
      r.fail(mats[m.name], "materials." + m.name,
             "the cavitation cut-off of an explosion case (cavitation_pressure, default " +
                 fmt_g(m.cavitation_pressure) + " Pa) is not below the material's " +
                 "background_pressure (" + fmt_g(m.background_pressure) +
                 " Pa): the water would start cut off everywhere (give the absolute pressure, "
                 "e.g. background_pressure: 101325, or cavitation_pressure: off)");
}

void read_materials(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  const bool explosion = r.has(root, "charge");
  YAML::Node mats = r.get_map(root, "", "materials");
  if (mats.size() == 0) r.fail(mats, "materials", "expected at least one material");
  for (auto it = mats.begin(); it != mats.end(); ++it) {
    const std::string name = it->first.Scalar();
    const std::string path = "materials." + name;
    YAML::Node m = r.get_map(mats, "materials", name);
    MaterialConfig mc;
    mc.name = name;
    mc.phase = r.get_choice(m, path, "phase", {"liquid", "gas"}, "liquid") == "gas"
                   ? MaterialPhase::gas
                   : MaterialPhase::liquid;
    const bool gas = mc.phase == MaterialPhase::gas;
    mc.density = r.get_number(m, path, "density", positive("kg/m^3"));
    const std::string eos = r.get_choice(
        m, path, "eos", {"tait", "polytropic", "jwl", "mie_gruneisen", "polynomial"}, "tait");
    if (eos != "tait" && eos != "polytropic" && c.stage != StageKind::shock)
      r.fail(static_cast<const YAML::Node&>(m)["eos"], path + ".eos",
             "eos: " + eos + " is a shock-stage equation of state (set stage: shock)");
    if (eos == "tait") {
      mc.gamma = r.get_number(m, path, "gamma", {1.0, 20.0, false, false, "a number in range", ""},
                              gas ? 1.4 : 7.0);
      // The Tait stiffness: sound_speed c0, or reference_pressure P0 = c0^2 rho0/gamma (2.41) --
      // a gas given the liquid's P0 has the liquid's pressure scale.
      const bool has_c = r.has(m, "sound_speed"), has_p0 = r.has(m, "reference_pressure");
      if (has_c && has_p0)
        r.fail(static_cast<const YAML::Node&>(m)["reference_pressure"],
               path + ".reference_pressure", "give sound_speed or reference_pressure, not both");
      if (has_p0) {
        const double p0 = r.get_number(m, path, "reference_pressure", positive("Pa"));
        mc.sound_speed = std::sqrt(mc.gamma * p0 / mc.density);
      } else {
        mc.sound_speed = r.get_number(m, path, "sound_speed", positive("m/s"));
      }
      mc.background_pressure = r.get_number(m, path, "background_pressure", any_number("Pa"), 0.0);
      mc.dynamic_viscosity = r.get_number(m, path, "dynamic_viscosity", non_negative("Pa s"), 0.0);
      if (!gas) read_cavitation(r, m, path, c, explosion, mc);
    } else if (eos == "polytropic") {  // p = pressure (rho/rho0)^exponent (thesis eq. 2.43)
      mc.eos = EosType::polytropic;
      PolytropicGasEos& g = mc.polytropic;
      g.rho0 = mc.density;
      g.p_ref = r.get_number(m, path, "pressure", positive("Pa"));
      g.kappa = r.get_number(m, path, "exponent",
                             {0.0, 20.0, true, false, "a number in (0, 20]", ""}, g.kappa);
      mc.gamma = g.kappa;
      mc.sound_speed = g.sound_speed(g.rho0);
      mc.dynamic_viscosity = r.get_number(m, path, "dynamic_viscosity", non_negative("Pa s"), 0.0);
    } else if (eos == "jwl") {  // defaults: TNT (docs/input.md)
      mc.eos = EosType::jwl;
      JwlEos& j = mc.jwl;
      j.rho0 = mc.density;
      j.A = r.get_number(m, path, "A", positive("Pa"), j.A);
      j.B = r.get_number(m, path, "B", any_number("Pa"), j.B);
      j.R1 = r.get_number(m, path, "R1", positive(""), j.R1);
      j.R2 = r.get_number(m, path, "R2", positive(""), j.R2);
      j.omega = r.get_number(m, path, "omega", positive(""), j.omega);
      j.e0 = r.get_number(m, path, "e0", non_negative("J/kg"), j.e0);
      j.D = r.get_number(m, path, "detonation_velocity", positive("m/s"), j.D);
    } else if (eos == "mie_gruneisen") {  // defaults: AWG water (docs/input.md)
      mc.eos = EosType::mie_gruneisen;
      MieGruneisenEos& g = mc.mie_gruneisen;
      g.rho0 = mc.density;
      g.C = r.get_number(m, path, "C", positive("m/s"), g.C);
      g.S1 = r.get_number(m, path, "S1", any_number(""), g.S1);
      g.S2 = r.get_number(m, path, "S2", any_number(""), g.S2);
      g.S3 = r.get_number(m, path, "S3", any_number(""), g.S3);
      g.gamma0 = r.get_number(m, path, "gamma0", non_negative(""), g.gamma0);
      g.a = r.get_number(m, path, "a", non_negative(""), g.a);
    } else {
      mc.eos = EosType::polynomial;
      PolynomialWaterEos& q = mc.polynomial;
      q.rho0 = mc.density;
      q.A1 = r.get_number(m, path, "A1", positive("Pa"), q.A1);
      q.A2 = r.get_number(m, path, "A2", any_number("Pa"), q.A2);
      q.A3 = r.get_number(m, path, "A3", any_number("Pa"), q.A3);
      q.B0 = r.get_number(m, path, "B0", non_negative(""), q.B0);
      q.B1 = r.get_number(m, path, "B1", any_number(""), q.B1);
    }
    c.materials.push_back(mc);
  }
  if (c.materials.size() > 250) r.fail(mats, "materials", "at most 250 materials");
}

/// fill[k] with shape circle (2D) or sphere (3D): centre, radius; it re-assigns the particles of
/// the earlier entries that lie inside it (a bubble cut out of a block).
void read_round_fill(YamlReader& r, YAML::Node& f, const std::string& path,
                     const std::string& shape, CaseConfig& c, FillConfig& fc) {
  const int D = c.dimension;
  if ((shape == "circle" && D != 2) || (shape == "sphere" && D != 3))
    r.fail(static_cast<const YAML::Node&>(f)["shape"], path + ".shape",
           shape + " needs dimension " + (shape == "circle" ? "2" : "3") + " (use " +
               (D == 3   ? "sphere"
                : D == 2 ? "circle"
                         : "block") +
               ")");
  fc.shape = shape == "circle" ? FillShape::circle : FillShape::sphere;
  fc.centre = r.get_vector(f, path, "centre", D, any_number("m"));
  fc.radius = r.get_number(f, path, "radius", positive("m"));
  bool inside_block = false;
  for (const FillConfig& b : c.fill) {
    if (b.shape != FillShape::block) continue;
    bool in = true;
    for (int d = 0; d < D; ++d) in = in && fc.centre[d] >= b.lo[d] && fc.centre[d] <= b.hi[d];
    inside_block = inside_block || in;
  }
  if (!inside_block)
    r.fail(static_cast<const YAML::Node&>(f)["centre"], path + ".centre",
           "must lie in a block of an earlier fill entry (a " + shape +
               " re-assigns the particles of earlier blocks)");
  if (r.has(f, "initial_pressure"))
    r.fail(static_cast<const YAML::Node&>(f)["initial_pressure"], path + ".initial_pressure",
           "not for a " + shape + ": it takes the pressure of the block around its centre");
  fc.inner_pressure = r.get_choice(f, path, "inner_pressure", {"equilibrium", "absolute"},
                                   "equilibrium") == "absolute"
                          ? InnerPressure::absolute
                          : InnerPressure::equilibrium;
  fc.rayleigh_pressure =
      r.get_choice(f, path, "liquid_pressure", {"uniform", "rayleigh"}, "uniform") == "rayleigh";
  if (fc.rayleigh_pressure && D != 3)
    r.fail(static_cast<const YAML::Node&>(f)["liquid_pressure"], path + ".liquid_pressure",
           "rayleigh is the field of a sphere (dimension 3)");
  c.fill.push_back(fc);
}

void read_fill(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node fill = r.get_sequence(root, "", "fill");
  const int D = c.dimension;
  for (std::size_t k = 0; k < fill.size(); ++k) {
    const std::string path = "fill[" + std::to_string(k) + "]";
    YAML::Node f = fill[k];
    if (!f.IsMap()) r.fail(f, path, "expected a map with material and lo, hi (or centre, radius)");
    r.expect_map(f, path);
    FillConfig fc;
    fc.line = f.Mark().line + 1;
    fc.material = r.get_string(f, path, "material");
    bool found = false;
    for (std::size_t m = 0; m < c.materials.size(); ++m)
      if (c.materials[m].name == fc.material) {
        fc.material_index = static_cast<int>(m);
        found = true;
      }
    if (!found)
      r.fail(static_cast<const YAML::Node&>(f)["material"], path + ".material",
             "no material named \"" + fc.material + "\" under materials");
    const std::string shape =
        r.get_choice(f, path, "shape", {"block", "circle", "sphere"}, "block");
    if (shape != "block") {
      read_round_fill(r, f, path, shape, c, fc);
      continue;
    }
    fc.lo = r.get_vector(f, path, "lo", D, any_number("m"));
    fc.hi = r.get_vector(f, path, "hi", D, any_number("m"));
    for (int d = 0; d < D; ++d) {
      if (!(fc.hi[d] > fc.lo[d]))
        r.fail(static_cast<const YAML::Node&>(f)["hi"], path + ".hi",
               std::string("must exceed ") + path + ".lo along " + kAxes[d]);
      if (fc.lo[d] < c.lo[d] || fc.hi[d] > c.hi[d])
        r.fail(static_cast<const YAML::Node&>(f)[fc.lo[d] < c.lo[d] ? "lo" : "hi"],
               path + (fc.lo[d] < c.lo[d] ? ".lo" : ".hi"),
               std::string("puts particles outside the domain along ") + kAxes[d] +
                   " (domain is [" + fmt_g(c.lo[d]) + ", " + fmt_g(c.hi[d]) + "] m)");
      if (std::llround((fc.hi[d] - fc.lo[d]) / c.spacing) < 1)
        r.fail(static_cast<const YAML::Node&>(f)["hi"], path + ".hi",
               std::string("the block is thinner than one particle spacing (") + fmt_g(c.spacing) +
                   " m) along " + kAxes[d]);
      // The last lattice site sits at lo + (n - 1/2) dx, half a spacing from hi when the extent
      // is a whole number of spacings. A half-integer extent puts it on the wall (its own mirror
      // image) or, rounded down, a whole spacing away (a gap of two between it and its image);
      // against a symmetry plane either breaks the symmetry (a 1.5 m quarter tank at
      // dx = 3/45 m, say). Other fractions leave the last site less than a spacing from hi and
      // are accepted.
      const double cells = (fc.hi[d] - fc.lo[d]) / c.spacing;
      const double last = fc.lo[d] + (static_cast<double>(std::llround(cells)) - 0.5) * c.spacing;
      const double gap = (c.hi[d] - last) / c.spacing;
      const bool on_wall = std::abs(fc.hi[d] - c.hi[d]) < 1e-6 * c.spacing;
      if (on_wall && c.walls[2 * d + 1] != WallType::none && (gap < 1e-3 || gap > 1.0 - 1e-3))
        r.fail(static_cast<const YAML::Node&>(f)["hi"], path + ".hi",
               std::string("puts its last particle along ") + kAxes[d] + " " + fmt_g(gap) +
                   " spacings from the mirror wall " + kAxes[d] +
                   "_hi instead of 1/2 (the extent, " + fmt_g(fc.hi[d] - fc.lo[d]) + " m, is " +
                   fmt_g(cells) + " spacings of " + fmt_g(c.spacing) +
                   " m): make it a whole number of spacings");
    }
    for (std::size_t k = 0; k < c.fill.size(); ++k) {
      if (c.fill[k].shape != FillShape::block) continue;
      bool overlap = true;
      for (int d = 0; d < D; ++d)
        overlap = overlap && fc.lo[d] < c.fill[k].hi[d] && c.fill[k].lo[d] < fc.hi[d];
      if (overlap)
        r.fail(f, path,
               "overlaps fill[" + std::to_string(k) + "] (line " + std::to_string(c.fill[k].line) +
                   "); fill blocks must not overlap");
    }
    fc.initial_pressure =
        r.get_choice(f, path, "initial_pressure", {"hydrostatic", "zero"}, "hydrostatic") == "zero"
            ? InitialPressure::zero
            : InitialPressure::hydrostatic;
    c.fill.push_back(fc);
  }
}

void read_physics(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node ph = r.get_map(root, "", "physics", true);
  c.gravity = r.get_vector(ph, "physics", "gravity", c.dimension, any_number("m/s^2"), {0, 0, 0});
  c.density = r.get_choice(ph, "physics", "density", {"continuity", "summation"}, "continuity") ==
                      "summation"
                  ? DensityModel::summation
                  : DensityModel::continuity;
  YAML::Node v = r.get_map(ph, "physics", "viscosity", true);
  const std::string model =
      r.get_choice(v, "physics.viscosity", "model", {"monaghan", "hu_adams", "none"}, "monaghan");
  c.viscosity = model == "hu_adams"   ? ViscosityModel::hu_adams
                : model == "monaghan" ? ViscosityModel::monaghan
                                      : ViscosityModel::none;
  // Shock stage: Monaghan alpha = 1, beta = 10, eps = 0.1 (thesis §2.3.2; docs/theory.md
  // "Shock-stage equations").
  const bool shock = c.stage == StageKind::shock;
  if (shock && c.viscosity == ViscosityModel::hu_adams)
    r.fail(static_cast<const YAML::Node&>(v)["model"], "physics.viscosity.model",
           "the shock stage takes monaghan or none");
  c.av_alpha = r.get_number(v, "physics.viscosity", "alpha", non_negative(""), shock ? 1.0 : 0.05);
  c.av_beta = r.get_number(v, "physics.viscosity", "beta", non_negative(""), shock ? 10.0 : 0.0);
  c.av_epsilon =
      r.get_number(v, "physics.viscosity", "epsilon", between(1e-6, 1.0, ""), shock ? 0.1 : 0.01);
  c.momentum_reference_pressure =
      r.get_number(ph, "physics", "momentum_reference_pressure", any_number("Pa"), 0.0);
  c.interface_sharpness =
      r.get_number(ph, "physics", "interface_sharpness", between(0, 1, ""), 0.08);
  c.surface_tension = r.get_number(ph, "physics", "surface_tension", non_negative("N/m"), 0.0);
  if (c.multiphase() && c.density != DensityModel::summation)
    r.fail(static_cast<const YAML::Node&>(ph)["density"], "physics.density",
           "a case with a liquid and a gas needs the summation density (Hu & Adams 2006, thesis "
           "eqs. 2.22-2.24): set physics.density: summation");
  if (c.surface_tension > 0 && !c.multiphase())
    r.fail(static_cast<const YAML::Node&>(ph)["surface_tension"], "physics.surface_tension",
           "needs a liquid and a gas material (materials.<name>.phase)");
}

void read_detonation(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  if (c.stage != StageKind::shock) {
    if (r.has(root, "detonation"))
      r.fail(static_cast<const YAML::Node&>(root)["detonation"], "detonation",
             "only the shock stage has a detonation (set stage: shock)");
    return;
  }
  YAML::Node d = r.get_map(root, "", "detonation", true);
  c.detonation = r.get_choice(d, "detonation", "mode", {"programmed", "instantaneous"},
                              "programmed") == "instantaneous"
                     ? DetonationMode::instantaneous
                     : DetonationMode::programmed;
  // Read in both modes (the instantaneous one ignores them), so that a case switches modes with
  // one --set.
  c.detonation_point = r.get_vector(d, "detonation", "point", c.dimension, any_number("m"), c.lo);
  for (int k = 0; k < c.dimension; ++k)
    if (c.detonation_point[k] < c.lo[k] || c.detonation_point[k] > c.hi[k])
      r.fail(static_cast<const YAML::Node&>(d)["point"], "detonation.point",
             std::string("is outside the domain along ") + kAxes[k]);
  c.burn_width = r.get_number(d, "detonation", "burn_width", positive(""), 1.5);
  c.compression_burn = r.get_bool(d, "detonation", "compression_burn", true);
}

void read_time(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node t = r.get_map(root, "", "time");
  c.t_end = r.get_number(t, "time", "end", positive("s"));
  c.cfl =
      r.get_number(t, "time", "cfl", {0.0, 2.0, true, false, "a number in range (0, 2]", ""}, 0.25);
  c.force_factor = r.get_number(t, "time", "force_factor",
                                {0.0, 2.0, true, false, "a number in range (0, 2]", ""}, 0.25);
  c.viscous_factor = r.get_number(t, "time", "viscous_factor",
                                  {0.0, 1.0, true, false, "a number in range (0, 1]", ""}, 0.125);
  c.max_steps = r.get_integer(t, "time", "max_steps", 0, 1000000000000L, 0);
  c.reorder_every = r.get_integer(t, "time", "reorder_every", 1, 1000000, 20);
  const std::string scheme = r.get_choice(
      t, "time", "scheme", {"predictor_corrector", "position_verlet"}, "predictor_corrector");
  c.stop_at_rebound = r.get_choice(t, "time", "stop_at", {"end", "rebound"}, "end") == "rebound";
  if (scheme == "position_verlet") {
    c.scheme = TimeScheme::position_verlet;
    if (c.stage != StageKind::bubble || c.density != DensityModel::summation)
      r.fail(static_cast<const YAML::Node&>(t)["scheme"], "time.scheme",
             "position_verlet needs stage: bubble and physics.density: summation (the density "
             "then follows from the positions; the continuity density needs the "
             "predictor_corrector)");
  }
}

void read_decomposition(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node m = r.get_map(root, "", "decomposition", true);
  c.rebalance_threshold =
      r.get_number(m, "decomposition", "rebalance_threshold",
                   {1.0, 1e300, true, false, "a number greater than 1", ""}, 1.1);
  c.rebalance_every = r.get_integer(m, "decomposition", "rebalance_every", 1, 1000000, 20);
  c.orb_weights = r.get_choice(m, "decomposition", "weights", {"neighbours", "uniform"},
                               "neighbours") == "neighbours"
                      ? OrbWeights::neighbours
                      : OrbWeights::uniform;
}

void read_output(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node o = r.get_map(root, "", "output", true);
  c.output_interval = r.get_number(o, "output", "interval", positive("s"), c.t_end / 10);
  c.diagnostics_interval =
      r.get_number(o, "output", "diagnostics_interval", positive("s"), c.output_interval / 10);
  c.progress_seconds = r.get_number(o, "output", "progress_seconds", positive("s"), 3.0);
  c.dam_front = r.get_bool(o, "output", "dam_front", false);
  if (c.stage == StageKind::shock) c.energy_csv = r.get_bool(o, "output", "energy", true);
  c.bubble = r.get_bool(o, "output", "bubble", c.has_gas());
  if (c.stop_at_rebound && !c.bubble)
    r.fail(static_cast<const YAML::Node&>(root)["time"]["stop_at"], "time.stop_at",
           "rebound follows the gas volume of bubble.csv: the case needs a gas and "
           "output.bubble: true");
  if (!r.has(o, "bubble_symmetry")) return;
  const YAML::Node list = r.get_sequence(o, "output", "bubble_symmetry");
  for (const YAML::Node& item : list) {
    std::string face = item.IsScalar() ? item.Scalar() : "";
    int k = -1;
    for (int d = 0; d < c.dimension; ++d)
      for (int s = 0; s < 2; ++s)
        if (face == std::string(kAxes[d]) + (s == 0 ? "_lo" : "_hi")) k = 2 * d + s;
    if (k < 0)
      r.fail(item, "output.bubble_symmetry",
             "expected a list of domain faces (x_lo, x_hi, y_lo, ...), got '" + face + "'");
    if (c.walls[k] == WallType::none)
      r.fail(item, "output.bubble_symmetry",
             face + " is open (walls: none); a symmetry plane is a mirror wall");
    if (std::find(c.bubble_symmetry.begin(), c.bubble_symmetry.end(), k) != c.bubble_symmetry.end())
      r.fail(item, "output.bubble_symmetry", face + " is listed twice");
    c.bubble_symmetry.push_back(k);
  }
}

/// The keys `transition:` and `charge:` share: depth, tolerance, k1, rmax (the sizing),
/// water_sound_speed (of Keller-Miksis), atmospheric_pressure and gravity (of
/// P_ref = P_atm + rho g D).
void read_criterion(YamlReader& r, YAML::Node& map, const std::string& path, TransitionConfig& tc) {
  tc.enabled = true;
  tc.depth = r.get_number(map, path, "depth", non_negative("m"));
  tc.tolerance = r.get_number(map, path, "tolerance",
                              {0.0, 1.0, true, true, "a number in range (0, 1)", ""}, 0.005);
  tc.k1 = r.get_number(map, path, "k1", positive("Pa (kg/m^3)^-1.25"), 1.396e5);
  const std::string rm =
      r.get_choice(map, path, "rmax", {"keller_miksis", "rayleigh_plesset", "empirical", "mean"},
                   "keller_miksis");
  tc.rmax = rm == "mean" ? 0 : rm == "rayleigh_plesset" ? 1 : rm == "empirical" ? 2 : 3;
  tc.water_sound_speed = r.get_number(map, path, "water_sound_speed", positive("m/s"), 1500.0);
  tc.atmospheric_pressure =
      r.get_number(map, path, "atmospheric_pressure", non_negative("Pa"), 101325.0);
  tc.gravity = r.get_number(map, path, "gravity", non_negative("m/s^2"), 9.81);
}

/// transition: {depth, tolerance, k1, symmetry, rmax, water_density, water_sound_speed,
/// atmospheric_pressure, gravity} (optional; the shock stage in 3D only).
void read_transition(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  if (!r.has(root, "transition")) return;
  const YAML::Node& croot = root;
  if (c.stage != StageKind::shock || !(c.dimension == 3 || c.geometry == Geometry::spherical))
    r.fail(croot["transition"], "transition",
           "the transition criterion needs stage: shock and dimension: 3 or domain.geometry: "
           "spherical (the K1 law is for a spherical bubble)");
  YAML::Node t = r.get_map(root, "", "transition", true);
  TransitionConfig& tc = c.transition;
  read_criterion(r, t, "transition", tc);
  const std::string sym = r.get_choice(t, "transition", "symmetry", {"1", "2", "4", "8"}, "1");
  tc.symmetry = std::stod(sym);
  if (c.geometry == Geometry::spherical && tc.symmetry != 1.0)
    r.fail(static_cast<const YAML::Node&>(t)["symmetry"], "transition.symmetry",
           "must be 1 with domain.geometry: spherical (the 1D sphere is the whole charge)");
  tc.water_density = r.get_number(t, "transition", "water_density", positive("kg/m^3"), 1000.0);
}

/// checkpoint.every: "<n> steps", "<t> s" (simulated time) or "off".
void read_checkpoint_every(YamlReader& r, YAML::Node& k, CaseConfig& c) {
  if (!r.has(k, "every")) k["every"] = "off";
  const std::string text = r.get_string(k, "checkpoint", "every");
  const auto bad = [&](const std::string& why) {
    r.fail(k["every"], "checkpoint.every",
           why + " (expected \"<n> steps\", \"<t> s\" of simulated time, or \"off\"; got \"" +
               text + "\")");
  };
  if (text == "off") return;
  std::istringstream in(text);
  double value = 0;
  std::string unit, rest;
  if (!(in >> value)) bad("not a number with a unit");
  if (!(in >> unit)) bad("the unit is missing");
  if (in >> rest) bad("unexpected text after the unit");
  if (!(std::isfinite(value) && value > 0)) bad("must be positive");
  if (unit == "steps" || unit == "step") {
    if (value != std::floor(value) || value > 1e12) bad("the step count must be a whole number");
    c.checkpoint_every_steps = static_cast<long>(value);
  } else if (unit == "s") {
    c.checkpoint_every_time = value;
  } else {
    bad("unknown unit \"" + unit + "\"");
  }
}

/// gauges: [{name, x}, ...] (optional): names usable as CSV columns and unique, points inside
/// the domain.
void read_gauges(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  if (!r.has(root, "gauges")) return;
  YAML::Node list = r.get_sequence(root, "", "gauges");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string path = "gauges[" + std::to_string(k) + "]";
    YAML::Node g = list[k];
    if (!g.IsMap()) r.fail(g, path, "expected a map with name and x");
    r.expect_map(g, path);
    GaugeConfig gc;
    gc.line = g.Mark().line + 1;
    gc.name = r.get_string(g, path, "name");
    const YAML::Node& cg = g;
    for (const char ch : gc.name)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
        r.fail(cg["name"], path + ".name",
               "\"" + gc.name + "\" is not a column name (letters, digits, _ - . only)");
    if (gc.name == "t") r.fail(cg["name"], path + ".name", "\"t\" is the time column");
    for (const GaugeConfig& o : c.gauges)
      if (o.name == gc.name)
        r.fail(cg["name"], path + ".name",
               "\"" + gc.name + "\" is already the name of the gauge on line " +
                   std::to_string(o.line));
    gc.x = r.get_vector(g, path, "x", c.dimension, any_number("m"));
    for (int d = 0; d < c.dimension; ++d)
      if (gc.x[d] < c.lo[d] || gc.x[d] > c.hi[d])
        r.fail(cg["x"], path + ".x",
               std::string("is outside the domain along ") + kAxes[d] + " (domain is [" +
                   fmt_g(c.lo[d]) + ", " + fmt_g(c.hi[d]) + "] m)");
    c.gauges.push_back(gc);
  }
}

/// charge: {mass, depth, centre, gas, shock_spacing, tolerance, k1, rmax, atmospheric_pressure,
/// gravity} (optional; a bubble-stage case in 2D or 3D). The water density is the first liquid's.
void read_charge(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  if (!r.has(root, "charge")) return;
  const YAML::Node& croot = root;
  if (c.stage != StageKind::bubble || c.dimension < 2)
    r.fail(croot["charge"], "charge",
           "a charge needs a bubble-stage case in 2D or 3D (its shock stage runs on its own, in 1D "
           "spherical symmetry, before the bubble stage)");
  YAML::Node q = r.get_map(root, "", "charge", true);
  const YAML::Node& cq = q;
  ChargeConfig& ch = c.charge;
  ch.enabled = true;
  ch.line = croot["charge"].Mark().line + 1;
  ch.mass = r.get_number(q, "charge", "mass", positive("kg"));
  ch.centre = r.get_vector(q, "charge", "centre", c.dimension, any_number("m"));
  for (int d = 0; d < c.dimension; ++d)
    if (ch.centre[d] < c.lo[d] || ch.centre[d] > c.hi[d])
      r.fail(cq["centre"], "charge.centre",
             std::string("is outside the domain along ") + kAxes[d] + " (domain is [" +
                 fmt_g(c.lo[d]) + ", " + fmt_g(c.hi[d]) + "] m)");
  ch.gas = r.get_string(q, "charge", "gas");
  for (std::size_t k = 0; k < c.materials.size(); ++k)
    if (c.materials[k].name == ch.gas) ch.gas_index = static_cast<int>(k);
  if (ch.gas_index < 0) r.fail(cq["gas"], "charge.gas", "no material named \"" + ch.gas + "\"");
  if (c.materials[ch.gas_index].phase != MaterialPhase::gas)
    r.fail(cq["gas"], "charge.gas", "material \"" + ch.gas + "\" is not phase: gas");
  if (r.has(q, "shock_spacing"))  // written to the resolved case only when given
    ch.shock_spacing = r.get_number(q, "charge", "shock_spacing", positive("m"));
  TransitionConfig& tc = ch.transition;
  read_criterion(r, q, "charge", tc);
  tc.water_density = 1000.0;
  for (const MaterialConfig& m : c.materials)
    if (m.phase == MaterialPhase::liquid) {
      tc.water_density = m.density;
      break;
    }
}

void read_checkpoint(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node k = r.get_map(root, "", "checkpoint", true);
  read_checkpoint_every(r, k, c);
  c.checkpoint_wall_seconds = r.get_number(k, "checkpoint", "wall_seconds", non_negative("s"), 0);
  c.checkpoint_keep = r.get_integer(k, "checkpoint", "keep", 1, 1000000, 2);
}

bool restart_may_change(const std::string& path) {
  return path == "time.end" || path == "time.max_steps" || path == "output" ||
         path.rfind("output.", 0) == 0 || path == "checkpoint" || path.rfind("checkpoint.", 0) == 0;
}

std::string scalar_text(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return n.Scalar();
  return n.IsMap() ? "a map" : "a list";
}

bool same_scalar(const YAML::Node& a, const YAML::Node& b) {
  if (a.Scalar() == b.Scalar()) return true;
  double x = 0, y = 0;
  bool p = false, q = false;
  if (YAML::convert<double>::decode(a, x) && YAML::convert<double>::decode(b, y)) return x == y;
  if (YAML::convert<bool>::decode(a, p) && YAML::convert<bool>::decode(b, q)) return p == q;
  return false;
}

/// First difference below `path` ("" at the root), or "".
std::string first_difference(const YAML::Node& a, const YAML::Node& b, const std::string& path) {
  if (restart_may_change(path)) return "";
  const auto differ = [&](const std::string& p, const YAML::Node& x, const YAML::Node& y) {
    return p + " (" + scalar_text(x) + " then, " + scalar_text(y) + " now)";
  };
  if (a.Type() != b.Type()) return differ(path, a, b);
  if (a.IsScalar()) return same_scalar(a, b) ? "" : differ(path, a, b);
  if (a.IsSequence()) {
    if (a.size() != b.size())
      return path + " (" + std::to_string(a.size()) + " entries then, " + std::to_string(b.size()) +
             " now)";
    for (std::size_t k = 0; k < a.size(); ++k) {
      const std::string d = first_difference(a[k], b[k], path + "[" + std::to_string(k) + "]");
      if (!d.empty()) return d;
    }
    return "";
  }
  if (!a.IsMap()) return "";
  std::vector<std::string> keys_a, keys_b;
  for (auto it = a.begin(); it != a.end(); ++it) keys_a.push_back(it->first.Scalar());
  for (auto it = b.begin(); it != b.end(); ++it) keys_b.push_back(it->first.Scalar());
  for (const std::string& k : keys_a) {
    const std::string p = YamlReader::join(path, k);
    const YAML::Node bk = b[k];
    if (!bk.IsDefined()) {
      if (restart_may_change(p)) continue;
      return p + " (" + scalar_text(a[k]) + " then, missing now)";
    }
    const std::string d = first_difference(a[k], bk, p);
    if (!d.empty()) return d;
  }
  for (const std::string& k : keys_b) {
    const std::string p = YamlReader::join(path, k);
    if (!a[k].IsDefined() && !restart_may_change(p))
      return p + " (missing then, " + scalar_text(b[k]) + " now)";
  }
  if (path == "materials" && keys_a != keys_b)
    return "materials (the order of the materials, which is their index, changed)";
  return "";
}

}  // namespace

std::string restart_difference(const std::string& then, const YAML::Node& now) {
  YAML::Node old;
  try {
    old = YAML::Load(then);
  } catch (const YAML::Exception& e) {
    throw ConfigError("the recorded case is not valid YAML: " + e.msg);
  }
  return first_difference(old, now, "");
}

bool CaseConfig::has_gas() const {
  for (const FillConfig& f : fill)
    if (materials[f.material_index].phase == MaterialPhase::gas) return true;
  return false;
}

bool CaseConfig::multiphase() const {
  bool liquid = false;
  for (const FillConfig& f : fill)
    liquid = liquid || materials[f.material_index].phase == MaterialPhase::liquid;
  return liquid && has_gas();
}

std::string to_string(WallType w) {
  return w == WallType::none ? "none" : w == WallType::no_slip ? "no_slip" : "free_slip";
}

CaseConfig read_case(YamlReader& r) {
  CaseConfig c;
  c.source = r.file();
  YAML::Node& root = r.root();
  c.name = r.get_string(root, "", "case");
  c.dimension = static_cast<int>(r.get_integer(root, "", "dimension", 1, 3));
  // Written to the resolved case only when given, so that a bubble-stage case's
  // config.resolved.yaml does not list it.
  if (r.has(root, "stage"))
    c.stage = r.get_choice(root, "", "stage", {"bubble", "shock"}) == "shock" ? StageKind::shock
                                                                              : StageKind::bubble;
  read_domain(r, root, c);
  read_particles(r, root, c);
  read_materials(r, root, c);
  read_fill(r, root, c);
  read_physics(r, root, c);
  read_detonation(r, root, c);
  read_time(r, root, c);
  read_decomposition(r, root, c);
  read_output(r, root, c);
  read_gauges(r, root, c);
  read_transition(r, root, c);
  read_charge(r, root, c);
  if (c.charge.enabled) check_cavitation_default(r, root, c);
  read_checkpoint(r, root, c);
  r.finish();
  c.resolved_yaml = YAML::Dump(r.root());
  return c;
}

std::vector<std::string> fill_warnings(const CaseConfig& c) {
  std::vector<std::string> out;
  const int D = c.dimension;
  const auto hydrostatic_liquid = [&](const FillConfig& f) {
    const MaterialConfig& m = c.materials[f.material_index];
    return f.shape == FillShape::block && f.initial_pressure == InitialPressure::hydrostatic &&
           m.phase == MaterialPhase::liquid && m.eos == EosType::tait;
  };
  // The block's initial pressure at x (bubble_stage_impl.hpp's lattice fill).
  const auto pressure = [&](const FillConfig& f, const std::array<double, 3>& x) {
    double p = c.materials[f.material_index].background_pressure;
    for (int d = 0; d < D; ++d) {
      const double top = c.gravity[d] < 0 ? f.hi[d] : f.lo[d];
      p += c.materials[f.material_index].density * c.gravity[d] * (x[d] - top);
    }
    return p;
  };
  for (std::size_t a = 0; a < c.fill.size(); ++a)
    for (std::size_t b = a + 1; b < c.fill.size(); ++b) {
      const FillConfig &fa = c.fill[a], &fb = c.fill[b];
      if (!hydrostatic_liquid(fa) || !hydrostatic_liquid(fb)) continue;
      for (int n = 0; n < D; ++n) {  // a face normal to axis n
        const double tol = 1e-9 * (c.hi[n] - c.lo[n]);
        double face = 0;
        if (std::abs(fa.hi[n] - fb.lo[n]) <= tol)
          face = fa.hi[n];
        else if (std::abs(fb.hi[n] - fa.lo[n]) <= tol)
          face = fa.lo[n];
        else
          continue;
        std::array<double, 3> lo{}, hi{};
        bool touch = true;
        for (int d = 0; d < D; ++d) {
          lo[d] = d == n ? face : std::max(fa.lo[d], fb.lo[d]);
          hi[d] = d == n ? face : std::min(fa.hi[d], fb.hi[d]);
          touch = touch && (d == n || hi[d] > lo[d]);
        }
        if (!touch) continue;
        // The pressures are linear in x: compare them at the corners of the shared face.
        double jump = 0;
        std::array<double, 3> at{};
        for (int k = 0; k < (1 << D); ++k) {
          std::array<double, 3> x{};
          for (int d = 0; d < D; ++d) x[d] = (k >> d) & 1 ? hi[d] : lo[d];
          const double j = pressure(fb, x) - pressure(fa, x);
          if (std::abs(j) > std::abs(jump)) jump = j, at = x;
        }
        const double scale = std::max(std::abs(pressure(fa, at)), std::abs(pressure(fb, at)));
        if (std::abs(jump) <= std::max(1.0, 1e-9 * scale)) continue;
        char fix[64];
        std::snprintf(fix, sizeof fix, "%.10g",
                      c.materials[fb.material_index].background_pressure - jump);
        out.push_back(c.source + ":" + std::to_string(fb.line) + ": fill[" + std::to_string(b) +
                      "] (" + fb.material + ") starts " + fmt_g(std::abs(jump)) + " Pa " +
                      (jump > 0 ? "above" : "below") + " fill[" + std::to_string(a) + "] (" +
                      fa.material + ") where they meet at " + kAxes[n] + " = " + fmt_g(face) +
                      " (each block's hydrostatic pressure counts from its own top): materials." +
                      fb.material + ".background_pressure = " + fix + " removes the jump");
      }
    }
  return out;
}

std::size_t count_fill_particles(const CaseConfig& cfg, const FillConfig& f) {
  if (f.shape != FillShape::block) return 0;  // re-assigns particles of the blocks
  std::size_t n = 1;
  for (int d = 0; d < cfg.dimension; ++d)
    n *= static_cast<std::size_t>(std::llround((f.hi[d] - f.lo[d]) / cfg.spacing));
  return n;
}

}  // namespace uwx
