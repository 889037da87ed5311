#pragma once
// One particle as plain bytes, for halo and migration messages (every field the pair loop reads
// and the state the integrator carries).
#include <cstdint>
#include <cstring>

#include "core/particles.hpp"

namespace uwx {

template <int D>
struct PackedParticle {
  double x[D], v[D];
  double m, rho, vol, p, e, h, c;
  std::uint64_t id, key;
  std::uint32_t cost;
  std::uint8_t phase, mat;
};

template <int D>
PackedParticle<D> pack(const ParticleSet<D>& ps, std::size_t i) {
  PackedParticle<D> q;
  std::memset(&q, 0, sizeof q);  // padding bytes defined, so messages are reproducible
  for (int d = 0; d < D; ++d) {
    q.x[d] = ps.x[i][d];
    q.v[d] = ps.v[i][d];
  }
  q.m = ps.m[i];
  q.rho = ps.rho[i];
  q.vol = ps.vol[i];
  q.p = ps.p[i];
  q.e = ps.e[i];
  q.h = ps.h[i];
  q.c = ps.c[i];
  q.id = ps.id[i];
  q.key = ps.key[i];
  q.cost = ps.cost[i];
  q.phase = ps.phase[i];
  q.mat = ps.mat[i];
  return q;
}

/// Write q onto particle k of ps (which must exist).
template <int D>
void unpack(const PackedParticle<D>& q, ParticleSet<D>& ps, std::size_t k) {
  for (int d = 0; d < D; ++d) {
    ps.x[k][d] = q.x[d];
    ps.v[k][d] = q.v[d];
  }
  ps.m[k] = q.m;
  ps.rho[k] = q.rho;
  ps.vol[k] = q.vol;
  ps.p[k] = q.p;
  ps.e[k] = q.e;
  ps.h[k] = q.h;
  ps.c[k] = q.c;
  ps.id[k] = q.id;
  ps.key[k] = q.key;
  ps.cost[k] = q.cost;
  ps.phase[k] = q.phase;
  ps.mat[k] = q.mat;
}

/// The fields that change between the halo exchange and the force pass.
struct PackedRefresh {
  double rho, vol, p, c;
};

}  // namespace uwx
