#pragma once
// A campaign's runs: the parameters' values combined (product or zip), each run the base case
// with its values set as `--set` would, validated as uwx reads a case, and the campaign folder
// that holds them:
//   DIR/campaign.yaml   the campaign as read, its base the copy beside it
//   DIR/base.yaml       the base case's bytes
//   DIR/runs.csv        run, folder, each parameter's value, particles at the start
//   DIR/run_000/case.yaml, run_001/case.yaml, ...   each run's case (uwx writes its output there)
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "campaign/campaign_config.hpp"
#include "io/case_config.hpp"

namespace uwx::campaign {

struct Run {
  std::size_t index = 0;
  std::string id;                                           ///< "run_003": its folder
  std::vector<std::pair<std::string, std::string>> values;  ///< key, YAML text; parameter order

  /// "charge.mass=0.035 charge.centre=[0, 3.4375, 0]"
  std::string label() const;
};

/// The runs in order: in a product the first parameter (or zip group) varies slowest.
std::vector<Run> expand_runs(const CampaignConfig& c);

struct RunCase {
  std::string yaml;  ///< the case file of the run
  CaseConfig config;
  std::uint64_t particles = 0;  ///< at the start (adapt::initial_particle_count)
};

/// The run's case: the base with its values set, read and checked as uwx would read it. A bad
/// one is a ConfigError naming the campaign file's line of the parameter and the run.
RunCase make_run_case(const CampaignConfig& c, const Run& run);

/// Write the campaign folder (the runs' case files), or check that `dir` already holds this
/// campaign's (then nothing is written and the runs' output is kept): a folder of another
/// campaign, or whose case files differ, is a ConfigError.
void write_campaign_folder(const std::filesystem::path& dir, const CampaignConfig& c,
                           const std::vector<Run>& runs, const std::vector<RunCase>& cases);

/// The campaign a folder holds (its campaign.yaml); ConfigError if it holds none.
CampaignConfig read_campaign_folder(const std::filesystem::path& dir);

}  // namespace uwx::campaign
