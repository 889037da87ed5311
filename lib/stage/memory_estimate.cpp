#include "stage/memory_estimate.hpp"

#include <fmt/format.h>

#include <cctype>
#include <fstream>
#include <sstream>

namespace uwx {

MemoryEstimate estimate_memory(const CaseConfig& cfg, std::uint64_t particles) {
  // Peak resident set over the particles, measured (one rank, double precision): 0.40 KB a
  // particle for a uniform 3D lattice with the continuity density (dam_break_3d, 593k),
  // 0.78 KB with the two-phase summation density (bubble_collapse_rp, 47k-157k), 3.05 KB with
  // refinement (jet_wall_g2 at level 5, 188k); 29 MB for the libraries. Each with ~40 % margin.
  MemoryEstimate m;
  m.particles = particles;
  const bool summation = cfg.density == DensityModel::summation || cfg.has_gas() ||
                         cfg.stage == StageKind::shock || cfg.charge.enabled;
  m.bytes_per_particle = cfg.refinement.enabled ? 4300.0 : summation ? 1100.0 : 560.0;
  m.bytes_per_rank = 40.0 * 1024 * 1024;
  return m;
}

double available_memory() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string key;
    double kb = 0;
    if (ls >> key >> kb && key == "MemAvailable:") return kb * 1024.0;
  }
  return -1;
}

double parse_memory_size(const std::string& text) {
  if (text.empty()) return -1;
  std::size_t pos = 0;
  double v = 0;
  try {
    v = std::stod(text, &pos);
  } catch (...) {
    return -1;
  }
  if (!(v > 0)) return -1;
  std::string unit = text.substr(pos);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  if (unit.empty()) return v;
  if (unit.size() != 1) return -1;
  switch (std::toupper(static_cast<unsigned char>(unit[0]))) {
    case 'K':
      return v * 1024.0;
    case 'M':
      return v * 1024.0 * 1024;
    case 'G':
      return v * 1024.0 * 1024 * 1024;
    case 'T':
      return v * 1024.0 * 1024 * 1024 * 1024;
    default:
      return -1;
  }
}

std::string memory_text(double bytes) {
  const double mib = bytes / (1024.0 * 1024);
  return mib < 1024 ? fmt::format("{:.0f} MiB", mib) : fmt::format("{:.1f} GiB", mib / 1024);
}

}  // namespace uwx
