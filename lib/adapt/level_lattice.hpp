#pragma once
// The lattice sites of one level seen from a particle of another (docs/theory.md "Adaptive
// resolution"): a particle of spacing dx stands for the 2^(D n) sites of the level n below it,
// at the positions its children (and theirs) would take (split_merge.hpp), and a particle of
// level L + n stands, with weight 2^(-D n), for the site of its ancestor of level L, found from
// the child indices in its id. The summation density of a particle then sums over the lattice
// of its own level, which on a refined lattice at rest is the uniform lattice's sum: no error at
// a level interface, where the kernel sum over the particles as they are is wrong by several per
// cent (7 % at a fine particle next to coarse ones, in 3D with h = 1.3 dx).
#include <cmath>
#include <cstdint>

#include "adapt/particle_id.hpp"
#include "adapt/split_merge.hpp"
#include "core/vec.hpp"

namespace uwx::adapt {

/// f(o) for the offsets o of the 2^(D n) sites n levels below a particle of spacing dx.
template <int D, class F>
void for_each_descendant_offset(int n, double dx, const Vec<D>& o, F&& f) {
  if (n == 0) {
    f(o);
    return;
  }
  for (unsigned k = 0; k < kChildren<D>; ++k)
    for_each_descendant_offset<D>(n - 1, 0.5 * dx, child_position<D>(o, dx, k), f);
}

/// The particle's position minus its ancestor's n levels up (the particle of spacing dx), in
/// the frame of the original particle; `mirrored` (bit d: reflected across axis d) turns it
/// into a mirror image's.
template <int D>
Vec<D> ancestor_offset(std::uint64_t id, int n, double dx, unsigned mirrored) {
  Vec<D> o = Vec<D>::Zero();
  for (int m = 0; m < n; ++m, dx *= 2.0, id = parent_id(id))
    o = child_position<D>(o, 2.0 * dx, child_index(id));
  for (int d = 0; d < D; ++d)
    if (mirrored & (1u << d)) o[d] = -o[d];
  return o;
}

/// The axes a ghost's key says it was mirrored across (its image code: a base-3 digit per
/// axis, bc/mirror_walls.hpp).
template <int D>
unsigned mirrored_axes(std::uint64_t key) {
  unsigned code = static_cast<unsigned>(key % 32), axes = 0;
  for (int d = 0; d < D; ++d, code /= 3)
    if (code % 3 != 0) axes |= 1u << d;
  return axes;
}

/// f(weight, s) for the sites of b's on a's level, s = x_a - site, from x_ab = x_a - x_b: b
/// itself (weight 1) on a's level, its 2^(D n) descendants' sites (1 each) n levels coarser, its
/// ancestor's site (2^(-D n)) n levels finer; b's spacing dx_b, its id and neighbour key.
template <int D, class F>
void for_each_lattice_site(int level_a, const Vec<D>& x_ab, std::uint64_t id_b, std::uint64_t key_b,
                           double dx_b, F&& f) {
  const int n = level_a - level_of(id_b);
  if (n == 0)
    f(1.0, x_ab);
  else if (n > 0)
    for_each_descendant_offset<D>(n, dx_b, Vec<D>::Zero(),
                                  [&](const Vec<D>& o) { f(1.0, Vec<D>(x_ab - o)); });
  else
    f(std::ldexp(1.0, D * n),
      Vec<D>(x_ab + ancestor_offset<D>(id_b, -n, dx_b, mirrored_axes<D>(key_b))));
}

}  // namespace uwx::adapt
