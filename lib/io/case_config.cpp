#include "io/case_config.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "eos/cavitation.hpp"
#include "io/case_schema.hpp"
#include "io/case_words.hpp"
#include "io/explosion_config.hpp"
#include "io/refinement_config.hpp"
#include "io/schema_reads.hpp"
#include "io/yaml_reader.hpp"

namespace uwx {

namespace {

using namespace schema;

WallType parse_wall(const std::string& s) {
  return s == "none" ? WallType::none : s == "no_slip" ? WallType::no_slip : WallType::free_slip;
}

void read_domain(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node dom = r.get_map(root, "", "domain");
  const int D = c.dimension;
  c.lo = vector(r, dom, "domain", "lo", D);
  c.hi = vector(r, dom, "domain", "hi", D);
  for (int d = 0; d < D; ++d)
    if (!(c.hi[d] > c.lo[d]))
      r.fail(static_cast<const YAML::Node&>(dom)["hi"], "domain.hi",
             std::string("must exceed domain.lo along ") + axis_name(d));
  YAML::Node walls = r.get_map(dom, "domain", "walls", true);
  for (int d = 0; d < D; ++d)
    for (int s = 0; s < 2; ++s) {
      const std::string face = std::string(axis_name(d)) + (s == 0 ? "_lo" : "_hi");
      c.walls[2 * d + s] = parse_wall(choice(r, walls, "domain.walls", face));
    }
  // Written to the resolved case only when given, so that a planar case's config.resolved.yaml
  // does not list it.
  if (!r.has(dom, "geometry")) return;
  const std::string g = choice(r, dom, "domain", "geometry");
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
  c.spacing = number(r, p, "particles", "spacing");
  c.kernel = parse_kernel(choice(r, p, "particles", "kernel"));
  c.h_over_spacing = number(r, p, "particles", "h_over_spacing");
  // Written to the resolved case only when given, so that the config.resolved.yaml of a case
  // that does not set it does not list it.
  if (r.has(p, "h_floor")) {
    if (c.stage != StageKind::shock)
      r.fail(static_cast<const YAML::Node&>(p)["h_floor"], "particles.h_floor",
             "applies to the shock stage's variable smoothing length only (stage: shock)");
    c.h_floor = number(r, p, "particles", "h_floor");
  }
  // Guard against a domain over spacing that would make an absurd lattice (likely a unit slip in
  // either): the neighbour grid and the fills count their sites in it.
  double cells = 1;
  std::string extent;
  for (int d = 0; d < c.dimension; ++d) {
    cells *= (c.hi[d] - c.lo[d]) / c.spacing;
    extent.append(d ? " x " : "").append(fmt_g(c.hi[d] - c.lo[d]));
  }
  if (cells > 2e9) {
    const YAML::Node& cp = p;
    const YAML::Node& croot = root;
    r.fail(croot["domain"]["hi"], "domain",
           "the domain (" + extent + " m) holds " + fmt_g(cells) +
               " lattice sites at particles.spacing = " + fmt_g(c.spacing) + " m (line " +
               std::to_string(cp["spacing"].Mark().line + 1) +
               "), more than 2e9: check both for a unit slip (metres)");
  }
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
  const KeySpec& s = spec(path, key, KeyType::number_or_off);
  if (given && cm[key].IsScalar() && cm[key].Scalar() == "off") {
    r.get_choice(m, path, key, {"off"});
    return;
  }
  mc.cavitation_pressure = r.get_number(m, path, key, range(s), s.dflt);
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
    // The name is one part of its keys' paths (materials.<name>.density): one word.
    if (!it->first.IsScalar() || name.empty() || name.find_first_of(".[]") != std::string::npos)
      r.fail(it->first, "materials",
             "a material's name is one part of its keys' paths (materials.<name>.density): not "
             "empty, without . [ ]; got " +
                 (it->first.IsScalar() ? "\"" + shown_bytes(name) + "\""
                                       : std::string("a list or map")));
    const std::string path = "materials." + name;
    YAML::Node m = r.get_map(mats, "materials", name);
    MaterialConfig mc;
    mc.name = name;
    mc.phase = choice(r, m, path, "phase") == "gas" ? MaterialPhase::gas : MaterialPhase::liquid;
    const bool gas = mc.phase == MaterialPhase::gas;
    mc.density = number(r, m, path, "density");
    const std::string eos = choice(r, m, path, "eos");
    if (eos != "tait" && eos != "polytropic" && c.stage != StageKind::shock)
      r.fail(static_cast<const YAML::Node&>(m)["eos"], path + ".eos",
             "eos: " + eos + " is a shock-stage equation of state (set stage: shock)");
    if (eos == "tait") {
      mc.gamma = number_alt(r, m, path, "gamma", gas);
      // The Tait stiffness: sound_speed c0, or reference_pressure P0 = c0^2 rho0/gamma (2.41) --
      // a gas given the liquid's P0 has the liquid's pressure scale.
      const bool has_c = r.has(m, "sound_speed"), has_p0 = r.has(m, "reference_pressure");
      if (has_c && has_p0)
        r.fail(static_cast<const YAML::Node&>(m)["reference_pressure"],
               path + ".reference_pressure", "give sound_speed or reference_pressure, not both");
      if (has_p0) {
        const double p0 = number(r, m, path, "reference_pressure");
        mc.sound_speed = std::sqrt(mc.gamma * p0 / mc.density);
      } else {
        mc.sound_speed = number(r, m, path, "sound_speed");
      }
      mc.background_pressure = number(r, m, path, "background_pressure");
      mc.dynamic_viscosity = number(r, m, path, "dynamic_viscosity");
      if (!gas) read_cavitation(r, m, path, c, explosion, mc);
    } else if (eos == "polytropic") {  // p = pressure (rho/rho0)^exponent (thesis eq. 2.43)
      mc.eos = EosType::polytropic;
      PolytropicGasEos& g = mc.polytropic;
      g.rho0 = mc.density;
      g.p_ref = number(r, m, path, "pressure");
      g.kappa = number(r, m, path, "exponent");
      mc.gamma = g.kappa;
      mc.sound_speed = g.sound_speed(g.rho0);
      mc.dynamic_viscosity = number(r, m, path, "dynamic_viscosity");
    } else if (eos == "jwl") {  // defaults: TNT (docs/input.md)
      mc.eos = EosType::jwl;
      JwlEos& j = mc.jwl;
      j.rho0 = mc.density;
      j.A = number(r, m, path, "A");
      j.B = number(r, m, path, "B");
      j.R1 = number(r, m, path, "R1");
      j.R2 = number(r, m, path, "R2");
      j.omega = number(r, m, path, "omega");
      j.e0 = number(r, m, path, "e0");
      j.D = number(r, m, path, "detonation_velocity");
    } else if (eos == "mie_gruneisen") {  // defaults: AWG water (docs/input.md)
      mc.eos = EosType::mie_gruneisen;
      MieGruneisenEos& g = mc.mie_gruneisen;
      g.rho0 = mc.density;
      g.C = number(r, m, path, "C");
      g.S1 = number(r, m, path, "S1");
      g.S2 = number(r, m, path, "S2");
      g.S3 = number(r, m, path, "S3");
      g.gamma0 = number(r, m, path, "gamma0");
      g.a = number(r, m, path, "a");
    } else {
      mc.eos = EosType::polynomial;
      PolynomialWaterEos& q = mc.polynomial;
      q.rho0 = mc.density;
      q.A1 = number(r, m, path, "A1");
      q.A2 = number(r, m, path, "A2");
      q.A3 = number(r, m, path, "A3");
      q.B0 = number(r, m, path, "B0");
      q.B1 = number(r, m, path, "B1");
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
  fc.centre = vector(r, f, path, "centre", D);
  fc.radius = number(r, f, path, "radius");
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
  fc.inner_pressure = choice(r, f, path, "inner_pressure") == "absolute"
                          ? InnerPressure::absolute
                          : InnerPressure::equilibrium;
  fc.rayleigh_pressure = choice(r, f, path, "liquid_pressure") == "rayleigh";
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
    fc.material = name(r, f, path, "material");
    bool found = false;
    for (std::size_t m = 0; m < c.materials.size(); ++m)
      if (c.materials[m].name == fc.material) {
        fc.material_index = static_cast<int>(m);
        found = true;
      }
    if (!found)
      r.fail(static_cast<const YAML::Node&>(f)["material"], path + ".material",
             "no material named \"" + fc.material + "\" under materials");
    const std::string shape = choice(r, f, path, "shape");
    if (shape != "block") {
      read_round_fill(r, f, path, shape, c, fc);
      continue;
    }
    fc.lo = vector(r, f, path, "lo", D);
    fc.hi = vector(r, f, path, "hi", D);
    for (int d = 0; d < D; ++d) {
      if (!(fc.hi[d] > fc.lo[d]))
        r.fail(static_cast<const YAML::Node&>(f)["hi"], path + ".hi",
               std::string("must exceed ") + path + ".lo along " + axis_name(d));
      if (fc.lo[d] < c.lo[d] || fc.hi[d] > c.hi[d])
        r.fail(static_cast<const YAML::Node&>(f)[fc.lo[d] < c.lo[d] ? "lo" : "hi"],
               path + (fc.lo[d] < c.lo[d] ? ".lo" : ".hi"),
               std::string("puts particles outside the domain along ") + axis_name(d) +
                   " (domain is [" + fmt_g(c.lo[d]) + ", " + fmt_g(c.hi[d]) + "] m)");
      if (std::llround((fc.hi[d] - fc.lo[d]) / c.spacing) < 1)
        r.fail(static_cast<const YAML::Node&>(f)["hi"], path + ".hi",
               std::string("the block is thinner than one particle spacing (") + fmt_g(c.spacing) +
                   " m) along " + axis_name(d));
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
               std::string("puts its last particle along ") + axis_name(d) + " " + fmt_g(gap) +
                   " spacings from the mirror wall " + axis_name(d) +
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
    fc.initial_pressure = choice(r, f, path, "initial_pressure") == "zero"
                              ? InitialPressure::zero
                              : InitialPressure::hydrostatic;
    c.fill.push_back(fc);
  }
}

void read_physics(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node ph = r.get_map(root, "", "physics", true);
  c.gravity = vector_or(r, ph, "physics", "gravity", c.dimension, {0, 0, 0});
  c.density = choice(r, ph, "physics", "density") == "summation" ? DensityModel::summation
                                                                 : DensityModel::continuity;
  YAML::Node v = r.get_map(ph, "physics", "viscosity", true);
  const std::string model = choice(r, v, "physics.viscosity", "model");
  c.viscosity = model == "hu_adams"   ? ViscosityModel::hu_adams
                : model == "monaghan" ? ViscosityModel::monaghan
                                      : ViscosityModel::none;
  // Shock stage: Monaghan alpha = 1, beta = 10, eps = 0.1 (thesis §2.3.2; docs/theory.md
  // "Shock-stage equations").
  const bool shock = c.stage == StageKind::shock;
  if (shock && c.viscosity == ViscosityModel::hu_adams)
    r.fail(static_cast<const YAML::Node&>(v)["model"], "physics.viscosity.model",
           "the shock stage takes monaghan or none");
  c.av_alpha = number_alt(r, v, "physics.viscosity", "alpha", shock);
  c.av_beta = number_alt(r, v, "physics.viscosity", "beta", shock);
  c.av_epsilon = number_alt(r, v, "physics.viscosity", "epsilon", shock);
  c.momentum_reference_pressure = number(r, ph, "physics", "momentum_reference_pressure");
  c.interface_sharpness = number(r, ph, "physics", "interface_sharpness");
  c.surface_tension = number(r, ph, "physics", "surface_tension");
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
  c.detonation = choice(r, d, "detonation", "mode") == "instantaneous"
                     ? DetonationMode::instantaneous
                     : DetonationMode::programmed;
  // Read in both modes (the instantaneous one ignores them), so that a case switches modes with
  // one --set.
  c.detonation_point = vector_or(r, d, "detonation", "point", c.dimension, c.lo);
  for (int k = 0; k < c.dimension; ++k)
    if (c.detonation_point[k] < c.lo[k] || c.detonation_point[k] > c.hi[k])
      r.fail(static_cast<const YAML::Node&>(d)["point"], "detonation.point",
             std::string("is outside the domain along ") + axis_name(k));
  c.burn_width = number(r, d, "detonation", "burn_width");
  c.compression_burn = boolean(r, d, "detonation", "compression_burn");
}

void read_time(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node t = r.get_map(root, "", "time");
  c.t_end = number(r, t, "time", "end");
  c.cfl = number(r, t, "time", "cfl");
  c.force_factor = number(r, t, "time", "force_factor");
  c.viscous_factor = number(r, t, "time", "viscous_factor");
  c.max_steps = integer(r, t, "time", "max_steps");
  c.reorder_every = integer(r, t, "time", "reorder_every");
  const std::string scheme = choice(r, t, "time", "scheme");
  c.stop_at_rebound = choice(r, t, "time", "stop_at") == "rebound";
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
  c.rebalance_threshold = number(r, m, "decomposition", "rebalance_threshold");
  c.rebalance_every = integer(r, m, "decomposition", "rebalance_every");
  c.orb_weights = choice(r, m, "decomposition", "weights") == "neighbours" ? OrbWeights::neighbours
                                                                           : OrbWeights::uniform;
}

void read_bubble_symmetry(YamlReader& r, YAML::Node& o, CaseConfig& c) {
  (void)spec("output", "bubble_symmetry", KeyType::faces);
  const YAML::Node list = r.get_sequence(o, "output", "bubble_symmetry");
  for (const YAML::Node& item : list) {
    std::string face = item.IsScalar() ? item.Scalar() : "";
    int k = -1;
    for (int d = 0; d < c.dimension; ++d)
      for (int s = 0; s < 2; ++s)
        if (face == std::string(axis_name(d)) + (s == 0 ? "_lo" : "_hi")) k = 2 * d + s;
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

void read_output(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node o = r.get_map(root, "", "output", true);
  c.output_interval = number_or(r, o, "output", "interval", c.t_end / 10);
  c.diagnostics_interval =
      number_or(r, o, "output", "diagnostics_interval", c.output_interval / 10);
  // An interval below time.end / 10^7 is a typing mistake (and one below the time's rounding
  // would never advance the schedule).
  for (const auto& [key, value] : {std::pair{"interval", c.output_interval},
                                   std::pair{"diagnostics_interval", c.diagnostics_interval}})
    if (value < c.t_end * 1e-7)
      r.fail(o[key], std::string("output.") + key,
             fmt::format("{:g} s would write more than 10^7 rows or files up to time.end = {:g} s; "
                         "at least {:g} s",
                         value, c.t_end, c.t_end * 1e-7));
  c.progress_seconds = number(r, o, "output", "progress_seconds");
  c.dam_front = boolean(r, o, "output", "dam_front");
  c.energy_csv = boolean_or(r, o, "output", "energy", c.stage == StageKind::shock);
  c.bubble = boolean_or(r, o, "output", "bubble", c.has_gas());
  if (c.stop_at_rebound && !c.bubble)
    r.fail(static_cast<const YAML::Node&>(root)["time"]["stop_at"], "time.stop_at",
           "rebound follows the gas volume of bubble.csv: the case needs a gas and "
           "output.bubble: true");
  if (r.has(o, "bubble_material"))
    c.bubble_material = gas_material(r, o, "output", "bubble_material", c.materials);
  c.jet = boolean(r, o, "output", "jet");
  if (r.has(o, "bubble_symmetry")) read_bubble_symmetry(r, o, c);
}

/// output.jet's needs, once the charge (whose bubble stage makes the gas) is read.
void check_jet(YamlReader& r, YAML::Node& root, const CaseConfig& c) {
  if (!c.jet) return;
  const YAML::Node o = static_cast<const YAML::Node&>(root)["output"];
  if (!c.has_gas() && !c.charge.enabled)
    r.fail(o["jet"], "output.jet", "jet.csv follows the gas: the case has none");
  // The axis is where the symmetry planes meet: D - 1 planes normal to distinct coordinates.
  std::vector<bool> normal(static_cast<std::size_t>(c.dimension), false);
  for (const int face : c.bubble_symmetry) normal[static_cast<std::size_t>(face / 2)] = true;
  if (c.dimension == 1 || static_cast<int>(c.bubble_symmetry.size()) != c.dimension - 1 ||
      std::count(normal.begin(), normal.end(), true) != c.dimension - 1)
    r.fail(o["jet"], "output.jet",
           fmt::format("jet.csv is taken on the bubble's axis of symmetry, where the planes of "
                       "output.bubble_symmetry meet: it needs {} (e.g. {} for an axis along y), "
                       "got {} face(s)",
                       c.dimension == 3 ? "two planes normal to different axes" : "one plane",
                       c.dimension == 3 ? "[x_lo, z_lo]" : "[x_lo]", c.bubble_symmetry.size()));
}

/// checkpoint.every: "<n> steps", "<t> s" (simulated time) or "off".
void read_checkpoint_every(YamlReader& r, YAML::Node& k, CaseConfig& c) {
  if (!r.has(k, "every")) k["every"] = "off";
  (void)spec("checkpoint", "every", KeyType::text);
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
    gc.name = name(r, g, path, "name");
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
    gc.x = vector(r, g, path, "x", c.dimension);
    for (int d = 0; d < c.dimension; ++d)
      if (gc.x[d] < c.lo[d] || gc.x[d] > c.hi[d])
        r.fail(cg["x"], path + ".x",
               std::string("is outside the domain along ") + axis_name(d) + " (domain is [" +
                   fmt_g(c.lo[d]) + ", " + fmt_g(c.hi[d]) + "] m)");
    c.gauges.push_back(gc);
  }
}

void read_checkpoint(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  YAML::Node k = r.get_map(root, "", "checkpoint", true);
  read_checkpoint_every(r, k, c);
  c.checkpoint_wall_seconds = number(r, k, "checkpoint", "wall_seconds");
  c.checkpoint_keep = integer(r, k, "checkpoint", "keep");
}

}  // namespace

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

namespace {

/// The case name makes the output's file names (<case>.xmf, <case>_NNNNNN.h5) inside the output
/// folder: a path separator, a leading dot or a byte outside the safe set could write elsewhere
/// or make names ParaView's XML index cannot hold.
void check_case_name(YamlReader& r, const YAML::Node& root, const std::string& name) {
  if (safe_file_name(name)) return;
  r.fail(root["case"], "case",
         "the case name makes the output's file names (<case>.xmf, <case>_NNNNNN.h5): letters, "
         "digits, _ - . only, not starting with a dot, at most 100 characters; got \"" +
             shown_bytes(name) + "\"");
}

}  // namespace

CaseConfig read_case(YamlReader& r) {
  CaseConfig c;
  c.source = r.file();
  YAML::Node& root = r.root();
  c.name = name(r, root, "", "case");
  check_case_name(r, root, c.name);
  c.dimension = static_cast<int>(integer(r, root, "", "dimension"));
  // Written to the resolved case only when given, so that a bubble-stage case's
  // config.resolved.yaml does not list it.
  if (r.has(root, "stage"))
    c.stage = choice(r, root, "", "stage") == "shock" ? StageKind::shock : StageKind::bubble;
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
  read_refinement(r, root, c);
  read_transition(r, root, c);
  read_charge(r, root, c);
  check_jet(r, root, c);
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
                      fa.material + ") where they meet at " + axis_name(n) + " = " + fmt_g(face) +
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
