#pragma once
// How many particles of each level a refined case starts with (`uwx --check`), by the rule the
// bubble stage fills its lattice with (adapt/refinement.hpp, for_each_initial_particle).
#include <cstdint>
#include <vector>

#include "io/case_config.hpp"

namespace uwx::adapt {

/// Particles per level (index = level, 0 .. max_level) the block fills make at the start.
std::vector<std::uint64_t> initial_level_counts(const CaseConfig& cfg);

/// The particles a case starts with: its block fills' lattice sites, or with refinement the sum
/// of initial_level_counts (an explosion run: its bubble stage's, the larger).
std::uint64_t initial_particle_count(const CaseConfig& cfg);

}  // namespace uwx::adapt
