#pragma once
// Splitting a particle into the 2^D children of the next refinement level and merging the 2^D
// children back into one, conserving mass and momentum (Vacondio et al. 2013 conserve both in
// their split and coalescing): a split exactly (the children carry 1/2^D of the mass, a power of
// two), a merge to the rounding of its sums, which are pairwise in child order (exact for equal
// children). The merge also conserves mass-weighted internal energy and returns the
// kinetic-energy change, which a merge of unequal velocities makes negative. Levels have spacing
// ratio 2: a particle of spacing dx splits into children at its position +-dx/4 along each axis,
// which are the sites of the lattice of spacing dx/2 that its lattice cell holds, each with 1/2^D
// of its mass and volume, its velocity and density, and h/2 (h follows V^(1/D)). Every field
// follows its registry row's FieldMerge rule (core/particles.hpp), so a new field needs no code
// here. Ids follow adapt/particle_id.hpp: a merge of the 2^D children restores the parent's id, and
// sums run in child order, so the result does not depend on where the particles sit in memory.
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "adapt/particle_id.hpp"
#include "core/particles.hpp"

namespace uwx::adapt {

template <int D>
inline constexpr unsigned kChildren = 1u << D;

/// sum_k f(k) over the 2^D children, added in pairs (k, k + 1), then pairs of pairs: the same
/// order on every rank, and exact for equal terms (each level doubles).
template <int D, class F>
auto pairwise_sum(F&& f) {
  using T = decltype(f(0u));
  std::array<T, kChildren<D>> s;
  for (unsigned k = 0; k < kChildren<D>; ++k) s[k] = f(k);
  for (unsigned width = 1; width < kChildren<D>; width *= 2)
    for (unsigned k = 0; k + width < kChildren<D>; k += 2 * width) s[k] = s[k] + s[k + width];
  return s[0];
}

/// Where child k of a particle at x of spacing dx sits: x +- dx/4 along axis d by bit d of k.
template <int D>
Vec<D> child_position(const Vec<D>& x, double dx, unsigned k) {
  Vec<D> c = x;
  for (int d = 0; d < D; ++d) c[d] += ((k >> d) & 1u ? 0.25 : -0.25) * dx;
  return c;
}

/// Split owned particle i (of lattice spacing dx) into its 2^D children: child 0 takes its
/// place, the others are appended to the owned particles. The set holds no ghosts.
template <int D>
void split(ParticleSet<D>& ps, std::size_t i, double dx) {
  if (ps.size() != ps.n_owned) throw std::logic_error("split: the particle set holds ghosts");
  if (level_of(ps.id[i]) >= kMaxLevel) throw std::logic_error("split: past the deepest level");
  const std::size_t first = ps.size();
  ps.resize(first + kChildren<D> - 1);
  for (unsigned k = 1; k < kChildren<D>; ++k) ps.copy(i, first + k - 1);
  const Vec<D> x = ps.x[i];
  const std::uint64_t id = ps.id[i];
  const double h = ps.h[i];
  for (unsigned k = 0; k < kChildren<D>; ++k) {
    const std::size_t c = k == 0 ? i : first + k - 1;
    ParticleSet<D>::for_each_field([&](const auto& d) {
      if (d.info.merge != FieldMerge::sum) return;
      auto& a = ps.*d.member;
      using T = typename std::remove_cvref_t<decltype(a)>::value_type;
      if constexpr (std::is_floating_point_v<T> || std::is_same_v<T, Vec<D>>)
        a[c] /= kChildren<D>;  // a power of two: exact
    });
    ps.x[c] = child_position<D>(x, dx, k);
    ps.id[c] = child_id(id, k);
    ps.key[c] = ps.id[c] * 32;
    ps.h[c] = 0.5 * h;
    ps.cost[c] = 0;
  }
  ps.n_owned = ps.size();
}

/// Whether the particles of `group` (indices, in child order) may merge: the 2^D children of
/// one parent, equal in every FieldMerge::same field (phase, material).
template <int D>
bool can_merge(const ParticleSet<D>& ps, const std::array<std::size_t, kChildren<D>>& group) {
  const std::uint64_t first = ps.id[group[0]];
  if (level_of(first) == 0) return false;
  for (unsigned k = 0; k < kChildren<D>; ++k) {
    const std::uint64_t id = ps.id[group[k]];
    if (child_index(id) != k || parent_id(id) != parent_id(first)) return false;
  }
  bool same = true;
  ParticleSet<D>::for_each_field([&](const auto& d) {
    if (d.info.merge != FieldMerge::same) return;
    const auto& a = ps.*d.member;
    for (unsigned k = 1; k < kChildren<D>; ++k) same = same && a[group[k]] == a[group[0]];
  });
  return same;
}

/// Merge the 2^D children `group` (in child order; can_merge) into one particle, written at
/// group[0] (the others are left for the caller to remove). Returns the kinetic-energy change,
/// 1/2 M |V|^2 - sum 1/2 m_k |v_k|^2 <= 0.
template <int D>
double merge(ParticleSet<D>& ps, const std::array<std::size_t, kChildren<D>>& group) {
  std::array<double, kChildren<D>> mk;  // the masses before the merge writes their sum
  for (unsigned k = 0; k < kChildren<D>; ++k) mk[k] = ps.m[group[k]];
  const double mass = pairwise_sum<D>([&](unsigned k) { return mk[k]; });
  const double ke_before =
      pairwise_sum<D>([&](unsigned k) { return 0.5 * mk[k] * ps.v[group[k]].squaredNorm(); });
  const std::size_t to = group[0];
  const std::uint64_t id = ps.id[to];
  const double h = ps.h[to];
  ParticleSet<D>::for_each_field([&](const auto& d) {
    auto& a = ps.*d.member;
    using T = typename std::remove_cvref_t<decltype(a)>::value_type;
    if constexpr (std::is_floating_point_v<T> || std::is_same_v<T, Vec<D>>) {
      if (d.info.merge == FieldMerge::sum)
        a[to] = pairwise_sum<D>([&](unsigned k) -> T { return a[group[k]]; });
      else if (d.info.merge == FieldMerge::mass_mean)
        a[to] = pairwise_sum<D>([&](unsigned k) -> T { return mk[k] * a[group[k]]; }) / mass;
    }
  });
  ps.rho[to] = ps.m[to] / ps.vol[to];
  ps.id[to] = parent_id(id);
  ps.key[to] = ps.id[to] * 32;
  ps.h[to] = 2.0 * h;
  ps.cost[to] = 0;
  return 0.5 * mass * ps.v[to].squaredNorm() - ke_before;
}

/// Remove the owned particles whose `drop` flag is set, keeping the others in their order.
template <int D>
void remove_owned(ParticleSet<D>& ps, const std::vector<bool>& drop) {
  std::size_t to = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    if (!drop[i]) {
      if (to != i) ps.copy(i, to);
      ++to;
    }
  ps.n_owned = to;
  ps.resize(to);
}

}  // namespace uwx::adapt
