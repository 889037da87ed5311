#include "adapt/initial_count.hpp"

#include "adapt/refinement.hpp"
#include "stage/stage_common.hpp"

namespace uwx::adapt {

namespace {

template <int D>
std::vector<std::uint64_t> counts(const CaseConfig& cfg) {
  std::vector<std::uint64_t> n(cfg.refinement.max_level + 1, 0);
  // Volumes relative to a lattice particle's: the rule compares ratios only.
  const RefineRule<D> rule{&cfg.refinement, 1.0, cfg.spacing, level_reach<D>(cfg), 0.0};
  for (const FillConfig& f : cfg.fill) {
    if (f.shape != FillShape::block) continue;
    for_each_lattice_site<D>(f, cfg.spacing, [&](const Vec<D>& x) {
      rule.for_each_initial_particle(x, 0, cfg.spacing, 1.0,
                                     [&](const Vec<D>&, std::uint64_t, int level) { ++n[level]; });
    });
  }
  return n;
}

}  // namespace

std::vector<std::uint64_t> initial_level_counts(const CaseConfig& cfg) {
  if (cfg.dimension == 3) return counts<3>(cfg);
  return counts<2>(cfg);
}

std::uint64_t initial_particle_count(const CaseConfig& cfg) {
  std::uint64_t n = 0;
  if (cfg.refinement.enabled) {
    for (const std::uint64_t k : initial_level_counts(cfg)) n += k;
    return n;
  }
  for (const FillConfig& f : cfg.fill) n += count_fill_particles(cfg, f);
  return n;
}

}  // namespace uwx::adapt
