#pragma once
// Structure-of-arrays particle storage (docs/architecture.md "Particles"). Owned particles are
// [0, n_owned); ghosts (halo copies, then mirror images) follow in [n_owned, size()).
//
// Every field is declared once, as a member and one row of fields(), which says what the field
// is for the rest of the code: resize/copy/permute, the halo and migration messages
// (decomp/particle_pack.hpp), the refresh of ghosts after the density pass, the checkpoint
// columns (io/checkpoint.cpp) and the HDF5 output (io/hdf5_writer.cpp) all iterate it. A new
// field is a member and its row.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace uwx {

enum class Phase : std::uint8_t { water = 0, gas = 1, explosive = 2, wall = 3 };

/// Which gas is "the bubble" for the diagnostics: every particle of phase gas, or those of one
/// material (output.bubble_material: a bubble below a gas layer that stands for the air).
struct BubbleGas {
  int material = -1;  ///< the material index, -1: every gas
  bool operator()(std::uint8_t phase, std::uint8_t mat) const {
    return phase == static_cast<std::uint8_t>(Phase::gas) && (material < 0 || mat == material);
  }
};

/// Whether (and how) a field is written to the HDF5 field files.
enum class FieldOutput : std::uint8_t {
  never,
  always,     ///< in every field file, in its own type
  on_request  ///< when the stage asks for it (Stage::optional_outputs), as float64
};

/// What a field of particles merged into one becomes (adapt/split_merge.hpp): the sum (mass,
/// volume), the mass-weighted mean (position, velocity, intensive fields: so mass, momentum and
/// internal energy are conserved), the common value (the merge requires it to be the same), or
/// a value the merge sets itself (density M/V, id, h, key, cost). A split copies every field
/// into the children but divides the sums among them.
enum class FieldMerge : std::uint8_t { sum, mass_mean, same, set };

/// What one particle field is, for the code that handles every field alike.
struct FieldInfo {
  const char* name;  ///< checkpoint dataset and HDF5 field name
  const char* unit;  ///< SI unit, for the docs ("m^D": per unit length/area in 1D/2D)
  /// Computed by the density/EOS pass and re-sent to halo and mirror ghosts before the force
  /// pass (every field travels with the ghost exchange and the migration).
  bool refreshed;
  bool checkpointed;  ///< part of the state a restart needs (else derived from it)
  FieldOutput output;
  FieldMerge merge;
};

/// One row of the registry: the member and its description.
template <class Set, class T>
struct FieldDesc {
  using Value = T;
  std::vector<T> Set::*member;
  FieldInfo info;
};

template <class Set, class T>
constexpr FieldDesc<Set, T> field(std::vector<T> Set::*m, FieldInfo info) {
  return {m, info};
}

/// Bytes and float64/integer components of one value of a field type.
template <class T>
struct FieldValue {
  static constexpr int components = 1;
  static const void* data(const T& v) { return &v; }
  static void* data(T& v) { return &v; }
};
template <int D>
struct FieldValue<Vec<D>> {
  static constexpr int components = D;
  static const void* data(const Vec<D>& v) { return v.data(); }
  static void* data(Vec<D>& v) { return v.data(); }
};
template <int D>
struct ParticleSet {
  std::vector<Vec<D>> x;            ///< position [m]
  std::vector<Vec<D>> v;            ///< velocity [m/s]
  std::vector<double> p;            ///< pressure [Pa]
  std::vector<double> rho;          ///< density [kg/m^D]
  std::vector<double> m;            ///< mass [kg] (per unit length/area in 1D/2D)
  std::vector<double> vol;          ///< particle volume V = m/rho [m^D]
  std::vector<std::uint8_t> phase;  ///< Phase
  std::vector<std::uint64_t> id;    ///< global id, never reused
  std::vector<double> e;            ///< specific internal energy [J/kg]
  std::vector<double> h;            ///< smoothing length [m]
  std::vector<double> c;            ///< sound speed [m/s]
  std::vector<std::uint8_t> mat;    ///< material index into the stage's material table
  std::vector<std::uint64_t> key;   ///< neighbour-order key: id * 32 + image code (ghosts)
  std::vector<std::uint32_t> cost;  ///< neighbours visited in the last force pass (ORB weight)

  std::size_t n_owned = 0;  ///< particles this rank owns; the rest are ghosts

  /// The registry, in the order of the HDF5 field files (then the checkpoint's).
  static constexpr auto fields() {
    using S = ParticleSet;
    using O = FieldOutput;
    using M = FieldMerge;
    return std::make_tuple(
        field(&S::x, {"position", "m", false, true, O::always, M::mass_mean}),
        field(&S::v, {"velocity", "m/s", false, true, O::always, M::mass_mean}),
        field(&S::p, {"pressure", "Pa", true, true, O::always, M::mass_mean}),
        field(&S::rho, {"density", "kg/m^D", true, true, O::always, M::set}),
        field(&S::m, {"mass", "kg", false, true, O::always, M::sum}),
        field(&S::vol, {"volume", "m^D", true, true, O::always, M::sum}),
        field(&S::phase, {"phase", "-", false, true, O::always, M::same}),
        field(&S::id, {"id", "-", false, true, O::always, M::set}),
        field(&S::e, {"internal_energy", "J/kg", false, true, O::on_request, M::mass_mean}),
        field(&S::h, {"smoothing_length", "m", false, true, O::on_request, M::set}),
        field(&S::c, {"sound_speed", "m/s", true, true, O::on_request, M::mass_mean}),
        field(&S::mat, {"material", "-", false, true, O::on_request, M::same}),
        field(&S::key, {"key", "-", false, true, O::never, M::set}),
        field(&S::cost, {"cost", "-", false, false, O::never, M::set}));
  }
  static constexpr std::size_t field_count = std::tuple_size_v<decltype(fields())>;

  /// f(desc) for every row of the registry, in its order.
  template <class F>
  static constexpr void for_each_field(F&& f) {
    std::apply([&](const auto&... d) { (f(d), ...); }, fields());
  }

  std::size_t size() const { return x.size(); }

  /// Resize every array (new entries zeroed).
  void resize(std::size_t n) {
    for_each_field([&](const auto& d) { (this->*d.member).resize(n, zero<decltype(d)>()); });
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
    for_each_field([&](const auto& d) {
      auto& a = this->*d.member;
      a[dst] = a[src];
    });
  }

  /// Apply a permutation to the owned particles: new[k] = old[perm[k]].
  template <class Perm>
  void permute_owned(const Perm& perm) {
    for_each_field([&](const auto& d) { permute(this->*d.member, perm); });
  }

 private:
  template <class Desc>
  static auto zero() {
    using T = typename std::remove_cvref_t<Desc>::Value;
    if constexpr (std::is_same_v<T, Vec<D>>)
      return Vec<D>::Zero().eval();
    else
      return T{0};
  }

  template <class T, class Perm>
  static void permute(std::vector<T>& a, const Perm& perm) {
    std::vector<T> tmp(a.size());
    for (std::size_t k = 0; k < perm.size(); ++k) tmp[k] = a[perm[k]];
    for (std::size_t k = perm.size(); k < a.size(); ++k) tmp[k] = a[k];
    a.swap(tmp);
  }
};

// Every member is a row of the registry (a member left out of fields() fails here).
static_assert(sizeof(ParticleSet<3>) ==
              ParticleSet<3>::field_count * sizeof(std::vector<double>) + sizeof(std::size_t));

/// Whether two member pointers name the same member (false for members of different types).
template <class A, class B>
constexpr bool same_member(A a, B b) {
  if constexpr (std::is_same_v<A, B>)
    return a == b;
  else
    return false;
}

/// Groups of registry rows that code handles alike.
enum class FieldGroup : std::uint8_t { all, refreshed, checkpointed };

constexpr bool in_group(const FieldInfo& f, FieldGroup g) {
  return g == FieldGroup::all || (g == FieldGroup::refreshed && f.refreshed) ||
         (g == FieldGroup::checkpointed && f.checkpointed);
}

namespace detail {
template <int D>
inline constexpr auto kFields = ParticleSet<D>::fields();

template <int D, FieldGroup G, std::size_t I>
constexpr auto pick_field() {
  constexpr const auto& d = std::get<I>(kFields<D>);
  if constexpr (in_group(d.info, G))
    return std::make_tuple(d);
  else
    return std::tuple<>{};
}
}  // namespace detail

/// The registry rows of group G, in registry order, as a tuple of FieldDesc.
template <int D, FieldGroup G>
constexpr auto field_group() {
  return []<std::size_t... I>(std::index_sequence<I...>) {
    return std::tuple_cat(detail::pick_field<D, G, I>()...);
  }
  (std::make_index_sequence<ParticleSet<D>::field_count>{});
}

/// f(desc) for every row of a tuple of FieldDesc.
template <class Fields, class F>
constexpr void for_each_desc(const Fields& fields, F&& f) {
  std::apply([&](const auto&... d) { (f(d), ...); }, fields);
}

}  // namespace uwx
