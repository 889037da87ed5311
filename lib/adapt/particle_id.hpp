#pragma once
// Particle ids that survive splitting and merging without any rank handing out numbers, so that
// a refined run is the same on any number of ranks and after a restart.
//
// A lattice particle has level 0 and its id is its lattice id (< 2^32), as before refinement.
// A particle of level L >= 1 is a child of a particle of level L - 1:
//   id = (L << 56) | (root << 3 L) | path,
// `root` the level-0 ancestor's id and `path` the 3 L bits of the child indices (0 .. 2^D - 1)
// from the root down. So a child's id is a function of its parent's alone, a parent's of any
// child's, and merging the 2^D children gives the parent's id back. Up to kMaxLevel = 7 levels
// the ids stay below 2^59, so the neighbour-order key id * 32 + image code (core/particles.hpp)
// does not overflow.
#include <cstdint>

namespace uwx::adapt {

inline constexpr int kMaxLevel = 7;
inline constexpr std::uint64_t kMaxRoot = std::uint64_t{1} << 32;  ///< lattice ids below it
inline constexpr int kLevelShift = 56;

constexpr int level_of(std::uint64_t id) {
  return static_cast<int>(id >> kLevelShift);
}

/// The id of child k (0 .. 7) of the particle `id` (level < kMaxLevel).
constexpr std::uint64_t child_id(std::uint64_t id, unsigned k) {
  const std::uint64_t level = static_cast<std::uint64_t>(level_of(id)) + 1;
  const std::uint64_t body = id & ((std::uint64_t{1} << kLevelShift) - 1);
  return (level << kLevelShift) | (body << 3) | k;
}

/// The id of the parent of `id` (level >= 1).
constexpr std::uint64_t parent_id(std::uint64_t id) {
  const std::uint64_t level = static_cast<std::uint64_t>(level_of(id)) - 1;
  const std::uint64_t body = id & ((std::uint64_t{1} << kLevelShift) - 1);
  return (level << kLevelShift) | (body >> 3);
}

/// Which child of its parent `id` is (level >= 1).
constexpr unsigned child_index(std::uint64_t id) {
  return static_cast<unsigned>(id & 7);
}

// The deepest id of the largest root fits the neighbour-order key.
static_assert(level_of(child_id(child_id(kMaxRoot - 1, 7), 7)) == 2);
static_assert(parent_id(child_id(kMaxRoot - 1, 5)) == kMaxRoot - 1);
static_assert(((std::uint64_t{kMaxLevel} << kLevelShift) | ((kMaxRoot - 1) << (3 * kMaxLevel)) |
               ((std::uint64_t{1} << (3 * kMaxLevel)) - 1)) < (std::uint64_t{1} << 59));

}  // namespace uwx::adapt
