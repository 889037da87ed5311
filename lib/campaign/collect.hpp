#pragma once
// `uwx-campaign collect`: one row per run of a campaign, its parameters and what its folder
// says: the transition (t*, P0, R0, Rmax used), the first bubble period from the detonation
// against Willis's, the first minimum and the rebound, each gauge's peak pressure and impulse,
// the run's wall time and rate, the uwx version; written to DIR/campaign.csv, then plotted by
// tools/plot_campaign.py (matplotlib) against Willis's period, the 3.38 Rmax law and Cole's peak.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace uwx::campaign {

/// The first minimum of R(t) and the maximum after it (the rebound), each confirmed once R
/// has moved `delta` away from it (the lattice's noise makes no extremum). NaN where none.
struct Extrema {
  double t_min, r_min, t_rebound, r_rebound;
};
Extrema first_minimum_and_rebound(const std::vector<double>& t, const std::vector<double>& r,
                                  double delta);

/// The peak and the impulse ∫ (p − p(t₀)) dt (trapezoid, p(t₀) the record's first value) of one
/// gauge's record.
struct GaugeFigures {
  double peak, t_peak, impulse;
};
GaugeFigures gauge_figures(const std::vector<double>& t, const std::vector<double>& p);

struct CollectOptions {
  bool mixed_versions = false;  ///< collect runs of different uwx versions / commits
  bool plots = true;
  std::string python = "/usr/bin/python3";
  std::string plot_script;  ///< default: tools/plot_campaign.py of the source tree or install
};

/// Write DIR/campaign.csv (and the plots); returns the exit code. Runs of more than one uwx
/// version are refused (ConfigError naming them) unless `mixed_versions`.
int collect(const std::filesystem::path& dir, const CollectOptions& opt, std::ostream& log);

}  // namespace uwx::campaign
