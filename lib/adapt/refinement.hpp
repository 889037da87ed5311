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
// band's edge does not split and merge in turn. `refinement.interface` is one more region, the
// places within `width` of the gas-liquid interface (adapt/interface_distance.hpp), which moves
// with it; a particle in it does not merge by volume, so that a gas compressed next to the
// liquid stays as fine as the liquid (a merged particle would be counted by its level, as 2^D
// sites of a cell it no longer fills).
#include <algorithm>
#include <cmath>
#include <limits>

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

/// The distance to the interface where `refinement.interface` is off or no interface is near.
inline constexpr double kNoInterface = std::numeric_limits<double>::infinity();

template <int D>
struct RefineRule {
  const RefinementConfig* cfg = nullptr;
  double v0 = 0.0;        ///< volume of a level-0 particle at rest [m^D]
  double dx0 = 0.0;       ///< lattice spacing of level 0 [m]
  double reach0 = 0.0;    ///< the farthest a level-0 particle meets another level's [m]
  double support0 = 0.0;  ///< kernel support K h_0 of a level-0 particle [m]

  /// The level of volume v0 / 2^(D L).
  double level_volume(int level) const { return std::ldexp(v0, -D * level); }
  /// The width of the band of level l >= 1 around a region [m]: `buffer` times the reach of a
  /// particle of level l - 1 to one of level l + 1, so that the two do not meet.
  double band(int level) const { return std::ldexp(cfg->buffer * reach0, 1 - level); }

  /// The level a region of `level` asks for at distance d from it (0 inside).
  int level_at(double d, int level) const {
    double edge = 0.0;
    while (level > 0 && d > edge) {
      --level;
      edge += band(level);
    }
    return level;
  }

  /// The farthest from the interface that `refinement.interface` asks for a level above 0 [m],
  /// with the merge's half band (beyond it InterfaceDistance reports infinity).
  double interface_reach() const {
    const RefineInterface& q = cfg->at_interface;
    double r = q.width + band(1);
    for (int l = 1; l < q.level; ++l) r += band(l);
    return r;
  }

  /// The level the regions ask for at x, d_if from the gas-liquid interface (infinite when
  /// `refinement.interface` is off), the regions taken `closer` nearer.
  int target_level(const Vec<D>& x, double closer, double d_if = kNoInterface) const {
    int best = 0;
    for (const RefineRegion& q : cfg->regions)
      best = std::max(best, level_at(region_distance<D>(q, x) - closer, q.level));
    if (cfg->at_interface.enabled && d_if < std::numeric_limits<double>::infinity())
      best = std::max(best, level_at(std::max(0.0, d_if - cfg->at_interface.width) - closer,
                                     cfg->at_interface.level));
    return best;
  }

  bool wants_split(const Vec<D>& x, double vol, std::uint64_t id,
                   double d_if = kNoInterface) const {
    return level_of(id) < cfg->max_level &&
           vol > cfg->split * level_volume(target_level(x, 0.0, d_if));
  }
  bool wants_merge(const Vec<D>& x, double vol, std::uint64_t id,
                   double d_if = kNoInterface) const {
    const int level = level_of(id);
    if (level == 0) return false;
    if (d_if <= cfg->at_interface.width && level <= cfg->at_interface.level) return false;
    return vol < cfg->merge * level_volume(target_level(x, 0.5 * band(level), d_if));
  }
  /// f(x, id, level) for the particles a lattice site (x, id, spacing dx, volume vol) starts
  /// as: itself, or where its place asks for a deeper level the descendants a split would make
  /// there, each asked again at its own position.
  /// split_also(id): refine that one as well (the interface's refinement at the start).
  template <class F, class Split>
  void for_each_initial_particle(const Vec<D>& x, std::uint64_t id, double dx, double vol, F&& f,
                                 const Split& split_also) const {
    if (!(vol > cfg->split * level_volume(target_level(x, 0.0))) && !split_also(id)) {
      f(x, id, level_of(id));
      return;
    }
    for (unsigned k = 0; k < kChildren<D>; ++k)
      for_each_initial_particle(child_position<D>(x, dx, k), child_id(id, k), 0.5 * dx,
                                std::ldexp(vol, -D), f, split_also);
  }
  template <class F>
  void for_each_initial_particle(const Vec<D>& x, std::uint64_t id, double dx, double vol,
                                 F&& f) const {
    for_each_initial_particle(x, id, dx, vol, f, [](std::uint64_t) { return false; });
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
