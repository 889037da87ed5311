#include "io/refinement_config.hpp"

#include <cmath>
#include <string>

#include "io/case_words.hpp"
#include "io/schema_reads.hpp"

namespace uwx {

namespace {

using namespace schema;

/// refinement.regions[k]: a block (lo, hi) or a circle/sphere (centre, radius) inside the
/// domain, and its level.
RefineRegion read_region(YamlReader& r, YAML::Node& g, const std::string& path,
                         const CaseConfig& c) {
  const int D = c.dimension;
  const YAML::Node& cg = g;
  RefineRegion q;
  q.line = g.Mark().line + 1;
  const std::string shape = choice(r, g, path, "shape");
  if ((shape == "circle" && D != 2) || (shape == "sphere" && D != 3))
    r.fail(cg["shape"], path + ".shape",
           shape + " needs dimension " + (shape == "circle" ? "2" : "3"));
  const auto outside = [&](const std::array<double, 3>& x, int d) {
    return x[d] < c.lo[d] || x[d] > c.hi[d];
  };
  if (shape == "block") {
    q.lo = vector(r, g, path, "lo", D);
    q.hi = vector(r, g, path, "hi", D);
    for (int d = 0; d < D; ++d) {
      if (!(q.hi[d] > q.lo[d]))
        r.fail(cg["hi"], path + ".hi",
               std::string("must exceed ") + path + ".lo along " + axis_name(d));
      for (const char* key : {"lo", "hi"})
        if (outside(key[0] == 'l' ? q.lo : q.hi, d))
          r.fail(cg[key], path + "." + key,
                 std::string("is outside the domain along ") + axis_name(d) + " (domain is [" +
                     fmt_g(c.lo[d]) + ", " + fmt_g(c.hi[d]) + "] m)");
    }
  } else {
    q.shape = shape == "circle" ? FillShape::circle : FillShape::sphere;
    q.centre = vector(r, g, path, "centre", D);
    q.radius = number(r, g, path, "radius");
    for (int d = 0; d < D; ++d)
      if (outside(q.centre, d))
        r.fail(cg["centre"], path + ".centre",
               std::string("is outside the domain along ") + axis_name(d) + " (domain is [" +
                   fmt_g(c.lo[d]) + ", " + fmt_g(c.hi[d]) + "] m)");
  }
  q.level = static_cast<int>(integer_or(r, g, path, "level", c.refinement.max_level));
  if (q.level > c.refinement.max_level)
    r.fail(cg["level"], path + ".level",
           "is deeper than refinement.max_level (" + std::to_string(c.refinement.max_level) + ")");
  return q;
}

/// The particles the regions add at the start, at most: each region's volume in the domain at
/// its level's spacing (the bands around it add less than the region itself per level).
double region_particles(const RefineRegion& q, const CaseConfig& c) {
  const int D = c.dimension;
  double vol = 1.0;
  if (q.shape == FillShape::block) {
    for (int d = 0; d < D; ++d) vol *= q.hi[d] - q.lo[d];
  } else {
    vol = D == 2 ? M_PI * q.radius * q.radius : 4.0 / 3.0 * M_PI * std::pow(q.radius, 3);
  }
  return vol / std::pow(c.spacing / std::ldexp(1.0, q.level), D);
}

/// The particles the interface's zone holds at the start, at most: twice `width` times the
/// area of the gas fills' surfaces (a circle's perimeter, a sphere's or block's surface) at the
/// zone level's spacing (its bands add less than the zone per level, as for the regions).
double interface_particles(const RefineInterface& q, const CaseConfig& c) {
  const int D = c.dimension;
  double area = 0.0;
  for (const FillConfig& f : c.fill) {
    if (c.materials[f.material_index].phase != MaterialPhase::gas) continue;
    if (f.shape != FillShape::block) {
      area += D == 2 ? 2 * M_PI * f.radius : 4 * M_PI * f.radius * f.radius;
      continue;
    }
    const double a = f.hi[0] - f.lo[0], b = f.hi[1] - f.lo[1], h = D == 3 ? f.hi[2] - f.lo[2] : 0;
    area += D == 2 ? 2 * (a + b) : 2 * (a * b + b * h + h * a);
  }
  return 2 * q.width * area / std::pow(c.spacing / std::ldexp(1.0, q.level), D);
}

}  // namespace

void read_refinement(YamlReader& r, YAML::Node& root, CaseConfig& c) {
  if (!r.has(root, "refinement")) return;
  YAML::Node f = r.get_map(root, "", "refinement");
  const YAML::Node& cf = f;
  RefinementConfig& a = c.refinement;
  a.enabled = true;
  if (c.stage == StageKind::shock)
    r.fail(cf, "refinement", "is for the bubble stage (the shock stage's h follows its density)");
  const int D = c.dimension;
  if (D < 2) r.fail(cf, "refinement", "needs dimension 2 or 3");
  a.max_level = static_cast<int>(integer(r, f, "refinement", "max_level"));
  const double two_d = std::ldexp(1.0, D);
  a.split = number_or(r, f, "refinement", "split", std::sqrt(two_d));
  a.merge = number_or(r, f, "refinement", "merge", 1.0 / std::sqrt(two_d));
  if (!(a.split < two_d))
    r.fail(cf["split"], "refinement.split",
           "must be below 2^D = " + fmt_g(two_d) +
               ", or a region one level deeper would not split its particles");
  if (!(a.merge > 1.0 / two_d))
    r.fail(cf["merge"], "refinement.merge",
           "must be above 2^-D = " + fmt_g(1.0 / two_d) +
               ", or particles one level deeper than their place would not merge");
  if (a.merge * two_d > a.split)
    r.fail(cf[r.has(f, "merge") ? "merge" : "split"],
           r.has(f, "merge") ? "refinement.merge" : "refinement.split",
           "2^D x refinement.merge (" + fmt_g(a.merge * two_d) + ") exceeds refinement.split (" +
               fmt_g(a.split) + "): a merged particle would split again at once");
  a.buffer = number(r, f, "refinement", "buffer");
  a.every = integer(r, f, "refinement", "every");
  if (r.has(f, "interface")) {
    YAML::Node g = r.get_map(f, "refinement", "interface");
    const YAML::Node& cg = g;
    RefineInterface& q = a.at_interface;
    q.enabled = true;
    // An explosion case's bubble is filled with charge.gas when its bubble stage starts.
    if (!r.has(root, "charge") && (!c.has_gas() || !c.multiphase()))
      r.fail(cg, "refinement.interface",
             "needs a gas and a liquid material in the fill (or a charge: section)");
    q.level = static_cast<int>(integer_or(r, g, "refinement.interface", "level", a.max_level));
    if (q.level > a.max_level)
      r.fail(cg["level"], "refinement.interface.level",
             "is deeper than refinement.max_level (" + std::to_string(a.max_level) + ")");
    q.width = number(r, g, "refinement.interface", "width");
    // A coarser particle whose kernel reaches across the wall makes the level interface part of
    // it (measured: a 2D collapse with the zone half a coarse support wide gained 6 % of its
    // energy; one support wide it lost energy as the uniform run does).
    const double coarse = std::ldexp(c.support_radius(), 1 - q.level);
    if (q.width < coarse)
      r.fail(cg["width"], "refinement.interface.width",
             "must be at least the kernel support of a level-" + std::to_string(q.level - 1) +
                 " particle, " + fmt_g(coarse) +
                 " m, or the coarser particles' kernels reach across the interface");
    if (interface_particles(q, c) > 2e9)
      r.fail(cg, "refinement.interface",
             "gives more than 2e9 particles at its level (check the width, the units and the "
             "level)");
  }
  if (!r.has(f, "regions")) return;
  YAML::Node list = r.get_sequence(f, "refinement", "regions");
  double added = 0.0;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string path = "refinement.regions[" + std::to_string(k) + "]";
    YAML::Node g = list[k];
    if (!g.IsMap()) r.fail(g, path, "expected a map with lo, hi (or centre, radius) and level");
    r.expect_map(g, path);
    a.regions.push_back(read_region(r, g, path, c));
    added += region_particles(a.regions.back(), c);
    if (added > 2e9)
      r.fail(g, path, "gives more than 2e9 particles at its level (check the units and the level)");
  }
}

}  // namespace uwx
