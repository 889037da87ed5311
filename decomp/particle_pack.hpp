#pragma once
// Particles as plain bytes for halo, refresh and migration messages, made from the field
// registry (core/particles.hpp): a packed particle is the bytes of the chosen fields in registry
// order with no padding, so that messages are reproducible byte for byte.
#include <array>
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <vector>

#include "core/particles.hpp"

namespace uwx {

/// Bytes of one particle's fields of a tuple of FieldDesc.
template <class Fields>
constexpr std::size_t packed_bytes() {
  return []<class... Desc>(std::type_identity<std::tuple<Desc...>>) {
    return (sizeof(typename Desc::Value) + ... + std::size_t{0});
  }(std::type_identity<std::remove_cvref_t<Fields>>{});
}

/// Particle i's `fields` to b (packed_bytes<Fields>() bytes); returns the byte after them.
template <int D, class Fields>
std::byte* pack_fields(const ParticleSet<D>& ps, std::size_t i, const Fields& fields,
                       std::byte* b) {
  for_each_desc(fields, [&](const auto& d) {
    using T = typename std::remove_cvref_t<decltype(d)>::Value;
    std::memcpy(b, FieldValue<T>::data((ps.*d.member)[i]), sizeof(T));
    b += sizeof(T);
  });
  return b;
}

/// The bytes at b onto particle k's `fields`; returns the byte after them.
template <int D, class Fields>
const std::byte* unpack_fields(const std::byte* b, ParticleSet<D>& ps, std::size_t k,
                               const Fields& fields) {
  for_each_desc(fields, [&](const auto& d) {
    using T = typename std::remove_cvref_t<decltype(d)>::Value;
    std::memcpy(FieldValue<T>::data((ps.*d.member)[k]), b, sizeof(T));
    b += sizeof(T);
  });
  return b;
}

/// Append the `fields` of particles `idx` of ps to `out`, one particle after another.
template <int D, class Fields, class Indices>
void pack_particles(const ParticleSet<D>& ps, const Indices& idx, const Fields& fields,
                    std::vector<std::byte>& out) {
  constexpr std::size_t stride = packed_bytes<Fields>();
  std::size_t at = out.size();
  out.resize(at + stride * idx.size());
  for (const auto i : idx) {
    pack_fields(ps, i, fields, out.data() + at);
    at += stride;
  }
}

/// Every field of the registry, as halo ghosts and migrating particles carry them.
template <int D>
inline constexpr auto kAllFields = field_group<D, FieldGroup::all>();
/// The fields the density/EOS pass computes, which ghosts take again before the force pass.
template <int D>
inline constexpr auto kRefreshedFields = field_group<D, FieldGroup::refreshed>();

/// One particle with every field, as bytes (tests compare whole particles with it).
template <int D>
using PackedParticle = std::array<std::byte, packed_bytes<decltype(kAllFields<D>)>()>;

template <int D>
PackedParticle<D> pack(const ParticleSet<D>& ps, std::size_t i) {
  PackedParticle<D> q;
  pack_fields(ps, i, kAllFields<D>, q.data());
  return q;
}

/// Write q onto particle k of ps (which must exist).
template <int D>
void unpack(const PackedParticle<D>& q, ParticleSet<D>& ps, std::size_t k) {
  unpack_fields(q.data(), ps, k, kAllFields<D>);
}

/// The value of one field (`member`) of a packed particle.
template <int D, class T>
T packed_value(const PackedParticle<D>& q, std::vector<T> ParticleSet<D>::*member) {
  T value{};
  std::size_t at = 0;
  for_each_desc(kAllFields<D>, [&](const auto& d) {
    if (same_member(d.member, member))
      std::memcpy(FieldValue<T>::data(value), q.data() + at, sizeof(T));
    at += sizeof(typename std::remove_cvref_t<decltype(d)>::Value);
  });
  return value;
}

}  // namespace uwx
