#pragma once
// One refinement pass over the owned particles (collective; docs/architecture.md "Adaptive
// resolution"): merges, then splits, then the migration of the particles they moved.
//
// The result does not depend on the number of ranks. A split is a function of the particle
// alone. A merge needs its 2^D siblings together: every rank takes the halo of the current
// positions, and a group merges when all its members want to and lie within d_max of the first
// child (child 0), d_max = min(parent spacing, 0.45 halo range). The rank that owns child 0
// merges the group into it from its copies of the siblings, and the ranks that own the others
// drop them; each decides from the same bytes of the same particles, which it holds: all are
// within d_max of child 0 and so within 2 d_max < halo range of its box. The distance to the
// gas-liquid interface (`refinement.interface`) is taken from the positions at the start of the
// pass, gathered from every rank (adapt/interface_distance.hpp).
#include <mpi.h>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "adapt/interface_distance.hpp"
#include "adapt/refinement.hpp"
#include "adapt/split_merge.hpp"
#include "core/particles.hpp"
#include "decomp/decomposition.hpp"

namespace uwx::adapt {

/// What a pass did, summed over the ranks.
struct RefineCounts {
  std::uint64_t splits = 0;
  std::uint64_t merges = 0;
  double merge_dke = 0.0;  ///< kinetic-energy change of the merges [J (per m^(3-D))], <= 0
};

template <int D>
RefineCounts refine_particles(ParticleSet<D>& ps, Decomposition<D>& decomp,
                              const RefineRule<D>& rule, MPI_Comm comm) {
  constexpr unsigned K = kChildren<D>;
  ps.clear_ghosts();
  decomp.halo().exchange(ps, comm);
  const bool at_interface = rule.cfg->at_interface.enabled;
  const InterfaceDistance<D> iface =
      at_interface ? InterfaceDistance<D>(ps, rule.support0, rule.interface_reach(), comm)
                   : InterfaceDistance<D>();
  const auto d_if = [&](std::size_t i) {
    return at_interface ? iface(ps.x[i], ps.phase[i]) : kNoInterface;
  };
  const std::size_t n = ps.n_owned, all = ps.size();
  std::vector<bool> merging(all);
  std::unordered_map<std::uint64_t, std::uint32_t> index;
  index.reserve(all);
  for (std::size_t i = 0; i < all; ++i) {
    merging[i] = rule.wants_merge(ps.x[i], ps.vol[i], ps.id[i], d_if(i));
    if (merging[i]) index.emplace(ps.id[i], static_cast<std::uint32_t>(i));
  }
  const double range = decomp.range();
  using Group = std::array<std::size_t, K>;
  // The group whose child 0 is c0, if it merges.
  const auto group_of = [&](std::size_t c0, Group& g) {
    const std::uint64_t parent = parent_id(ps.id[c0]);
    const double d_max = std::min(2.0 * rule.spacing(ps.vol[c0]), 0.45 * range);
    for (unsigned k = 0; k < K; ++k) {
      const auto it = index.find(child_id(parent, k));
      if (it == index.end()) return false;
      g[k] = it->second;
      if ((ps.x[g[k]] - ps.x[c0]).squaredNorm() > d_max * d_max) return false;
    }
    return can_merge<D>(ps, g);
  };
  std::vector<Group> groups;
  std::vector<bool> drop(n, false);
  Group g;
  for (std::size_t i = 0; i < n; ++i) {
    if (!merging[i]) continue;
    if (child_index(ps.id[i]) == 0) {
      if (group_of(i, g)) groups.push_back(g);
      continue;
    }
    const auto c0 = index.find(child_id(parent_id(ps.id[i]), 0));
    drop[i] = c0 != index.end() && group_of(c0->second, g);
  }
  RefineCounts local;
  for (const Group& m : groups) local.merge_dke += merge<D>(ps, m);
  local.merges = groups.size();
  ps.clear_ghosts();
  remove_owned(ps, drop);
  const std::size_t kept = ps.n_owned;
  for (std::size_t i = 0; i < kept; ++i)
    if (rule.wants_split(ps.x[i], ps.vol[i], ps.id[i], d_if(i))) {
      split<D>(ps, i, rule.spacing(ps.vol[i]));
      ++local.splits;
    }
  decomp.migrate(ps);
  double in[3] = {static_cast<double>(local.splits), static_cast<double>(local.merges),
                  local.merge_dke};
  double out[3];
  MPI_Allreduce(in, out, 3, MPI_DOUBLE, MPI_SUM, comm);
  return {static_cast<std::uint64_t>(out[0]), static_cast<std::uint64_t>(out[1]), out[2]};
}

}  // namespace uwx::adapt
