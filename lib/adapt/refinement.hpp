#pragma once
// Where particles should be refined, and when one splits or 2^D siblings merge (docs/theory.md
// "Adaptive resolution"; the volume rule of Sun, Colagrossi et al. 2021 with the refinement
// regions of Chiron et al. 2018).
//
// A place x asks for a level T(x): a region's level inside it, then bands of each coarser level
// around it, the band of level l `buffer` times as wide as a particle of level l - 1 reaches, so
// that a particle meets none more than one level apart (where it would, the summation density
// would count a particle of level L as 2^(D n) sites n levels down: 512 kernel terms at n = 3). A
// particle splits when its volume exceeds `split` times the volume V_0 / 2^(D T) of that level and
// merges (all 2^D siblings) when each is below `merge` times it: a region refines the particles
// that enter it and coarsens those that leave it, and a gas that expands refines itself. The
// merge's level is taken half a band closer to the region than the split's, so that a particle on a
// band's edge does not split and merge in turn.
#include <algorithm>
#include <cmath>

#include "adapt/particle_id.hpp"
#include "adapt/split_merge.hpp"
#include "core/vec.hpp"
#include "io/case_config.hpp"

namespace uwx::adapt {

/// Distance from x to the region (0 inside).
template <int D>
double region_distance(const RefineRegion& q, const Vec<D>& x) {
  if (q.shape != FillShape::block)
    return std::max(0.0, (x - make_vec<D>(q.centre)).norm() - q.radius);
  double s = 0.0;
  for (int d = 0; d < D; ++d) {
    const double e = std::max({0.0, q.lo[d] - x[d], x[d] - q.hi[d]});
    s += e * e;
  }
  return std::sqrt(s);
}

template <int D>
struct RefineRule {
  const RefinementConfig* cfg = nullptr;
  double v0 = 0.0;      ///< volume of a level-0 particle at rest [m^D]
  double dx0 = 0.0;     ///< lattice spacing of level 0 [m]
  double reach0 = 0.0;  ///< the farthest a level-0 particle meets another level's [m]

  /// The level of volume v0 / 2^(D L).
  double level_volume(int level) const { return std::ldexp(v0, -D * level); }
  /// The width of the band of level l >= 1 around a region [m]: `buffer` times the reach of a
  /// particle of level l - 1 to one of level l + 1, so that the two do not meet.
  double band(int level) const { return std::ldexp(cfg->buffer * reach0, 1 - level); }

  /// The level the regions ask for at x, the regions taken `closer` nearer.
  int target_level(const Vec<D>& x, double closer) const {
    int best = 0;
    for (const RefineRegion& q : cfg->regions) {
      const double d = region_distance<D>(q, x) - closer;
      int level = q.level;
      double edge = 0.0;
      while (level > 0 && d > edge) {
        --level;
        edge += band(level);
      }
      best = std::max(best, level);
    }
    return best;
  }

  bool wants_split(const Vec<D>& x, double vol, std::uint64_t id) const {
    return level_of(id) < cfg->max_level && vol > cfg->split * level_volume(target_level(x, 0.0));
  }
  bool wants_merge(const Vec<D>& x, double vol, std::uint64_t id) const {
    const int level = level_of(id);
    return level > 0 && vol < cfg->merge * level_volume(target_level(x, 0.5 * band(level)));
  }
  /// f(x, id, level) for the particles a lattice site (x, id, spacing dx, volume vol) starts
  /// as: itself, or where its place asks for a deeper level the descendants a split would make
  /// there, each asked again at its own position.
  template <class F>
  void for_each_initial_particle(const Vec<D>& x, std::uint64_t id, double dx, double vol,
                                 F&& f) const {
    if (!(vol > cfg->split * level_volume(target_level(x, 0.0)))) {
      f(x, id, level_of(id));
      return;
    }
    for (unsigned k = 0; k < kChildren<D>; ++k)
      for_each_initial_particle(child_position<D>(x, dx, k), child_id(id, k), 0.5 * dx,
                                std::ldexp(vol, -D), f);
  }

  /// The lattice spacing of a particle of volume vol (its children sit at +-spacing/4).
  double spacing(double vol) const {
    const double r = vol / v0;
    return dx0 * (D == 1 ? r : D == 2 ? std::sqrt(r) : std::cbrt(r));
  }
};

/// The farthest a level-0 particle meets one of level 2 [m]: K (h_0 + h_2)/2, the pair's
/// support; with the summation density K h_0 and sqrt(D)/2 of a spacing more, to the sites of
/// the level-0 lattice the finer particle stands for (adapt/level_lattice.hpp).
template <int D>
double level_reach(const CaseConfig& c) {
  if (c.density != DensityModel::summation) return 0.625 * c.support_radius();
  return c.support_radius() + 0.5 * std::sqrt(static_cast<double>(D)) * c.spacing;
}

}  // namespace uwx::adapt
