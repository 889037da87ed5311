#pragma once
// What a run will hold in memory, estimated from its case before anything is allocated, so that a
// case too large for the machine is refused with the figure instead of growing until the system
// kills it. The bytes per particle are the peak resident sizes measured on runs of each kind
// (docs/reliability.md), with a margin.
#include <cstdint>
#include <string>

#include "io/case_config.hpp"

namespace uwx {

struct MemoryEstimate {
  std::uint64_t particles = 0;
  double bytes_per_particle = 0;
  double bytes_per_rank = 0;  ///< what every rank holds besides its particles (libraries)
  /// All ranks together.
  double total(int ranks) const {
    return static_cast<double>(particles) * bytes_per_particle + ranks * bytes_per_rank;
  }
  /// The part on one machine that runs `node_ranks` of the `ranks` (the particles spread evenly).
  double on_node(int node_ranks, int ranks) const {
    return static_cast<double>(particles) * bytes_per_particle * node_ranks / ranks +
           node_ranks * bytes_per_rank;
  }
};

/// The estimate for a case that starts with `particles` particles.
MemoryEstimate estimate_memory(const CaseConfig& cfg, std::uint64_t particles);

/// The memory this machine can give a new process (MemAvailable of /proc/meminfo) [bytes];
/// negative where unknown.
double available_memory();

/// "8G", "500M", "1.5T", "2048K" or a byte count [bytes]; negative if not one of them.
double parse_memory_size(const std::string& text);

/// "1.2 GiB", "340 MiB".
std::string memory_text(double bytes);

}  // namespace uwx
