#pragma once
// Structure-of-arrays particle storage (DESIGN.md §3). Owned particles are [0, n_owned);
// ghosts (mirror images, later halo copies) follow in [n_owned, size()).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace uwx {

enum class Phase : std::uint8_t { water = 0, gas = 1, explosive = 2, wall = 3 };

template <int D>
struct ParticleSet {
  // State and derived fields, one entry per particle.
  std::vector<Vec<D>> x;            ///< position [m]
  std::vector<Vec<D>> v;            ///< velocity [m/s]
  std::vector<double> m;            ///< mass [kg] (per unit length/area in 1D/2D)
  std::vector<double> rho;          ///< density [kg/m^D]
  std::vector<double> vol;          ///< particle volume V = m/rho [m^D]
  std::vector<double> p;            ///< pressure [Pa]
  std::vector<double> e;            ///< specific internal energy [J/kg]
  std::vector<double> h;            ///< smoothing length [m]
  std::vector<double> c;            ///< sound speed [m/s]
  std::vector<std::uint8_t> phase;  ///< Phase
  std::vector<std::uint8_t> mat;    ///< material index into the stage's material table
  std::vector<std::uint64_t> id;    ///< global id, never reused
  std::vector<std::uint64_t> key;   ///< neighbour-order key: id * 32 + image code (ghosts)
  std::vector<std::uint32_t> cost;  ///< neighbours visited in the last force pass (ORB weight)

  std::size_t n_owned = 0;  ///< particles this rank owns; the rest are ghosts

  std::size_t size() const { return x.size(); }

  /// Resize every array (new entries zeroed).
  void resize(std::size_t n) {
    x.resize(n, Vec<D>::Zero());
    v.resize(n, Vec<D>::Zero());
    m.resize(n, 0.0);
    rho.resize(n, 0.0);
    vol.resize(n, 0.0);
    p.resize(n, 0.0);
    e.resize(n, 0.0);
    h.resize(n, 0.0);
    c.resize(n, 0.0);
    phase.resize(n, 0);
    mat.resize(n, 0);
    id.resize(n, 0);
    key.resize(n, 0);
    cost.resize(n, 0);
  }

  /// Drop all ghosts, keeping the owned particles.
  void clear_ghosts() { resize(n_owned); }

  /// Append a copy of particle `src` (used to make ghosts); returns its index.
  std::size_t push_copy(std::size_t src) {
    const std::size_t k = size();
    resize(k + 1);
    copy(src, k);
    return k;
  }

  /// Copy every field of particle `src` onto particle `dst`.
  void copy(std::size_t src, std::size_t dst) {
    x[dst] = x[src];
    v[dst] = v[src];
    m[dst] = m[src];
    rho[dst] = rho[src];
    vol[dst] = vol[src];
    p[dst] = p[src];
    e[dst] = e[src];
    h[dst] = h[src];
    c[dst] = c[src];
    phase[dst] = phase[src];
    mat[dst] = mat[src];
    id[dst] = id[src];
    key[dst] = key[src];
    cost[dst] = cost[src];
  }

  /// Apply a permutation to the owned particles: new[k] = old[perm[k]].
  template <class Perm>
  void permute_owned(const Perm& perm) {
    permute(x, perm);
    permute(v, perm);
    permute(m, perm);
    permute(rho, perm);
    permute(vol, perm);
    permute(p, perm);
    permute(e, perm);
    permute(h, perm);
    permute(c, perm);
    permute(phase, perm);
    permute(mat, perm);
    permute(id, perm);
    permute(key, perm);
    permute(cost, perm);
  }

 private:
  template <class T, class Perm>
  void permute(std::vector<T>& a, const Perm& perm) {
    std::vector<T> tmp(a.size());
    for (std::size_t k = 0; k < perm.size(); ++k) tmp[k] = a[perm[k]];
    for (std::size_t k = perm.size(); k < a.size(); ++k) tmp[k] = a[k];
    a.swap(tmp);
  }
};

}  // namespace uwx
