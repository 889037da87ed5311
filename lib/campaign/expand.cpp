#include "campaign/expand.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iterator>
#include <set>

#include "adapt/initial_count.hpp"
#include "io/config_error.hpp"
#include "io/csv.hpp"
#include "io/yaml_reader.hpp"

namespace fs = std::filesystem;

namespace uwx::campaign {

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_file(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, p);
}

/// The axes of the combination: each a list of parameter indices that vary together.
std::vector<std::vector<std::size_t>> axes(const CampaignConfig& c) {
  std::vector<std::vector<std::size_t>> out;
  auto index_of = [&](const std::string& key) {
    for (std::size_t k = 0; k < c.parameters.size(); ++k)
      if (c.parameters[k].key == key) return k;
    return c.parameters.size();
  };
  if (c.combine == Combine::zip) {
    std::vector<std::size_t> all;
    for (std::size_t k = 0; k < c.parameters.size(); ++k) all.push_back(k);
    return {all};
  }
  std::set<std::size_t> placed;
  for (std::size_t k = 0; k < c.parameters.size(); ++k) {
    if (placed.count(k)) continue;
    std::vector<std::size_t> axis{k};
    for (const auto& group : c.zip)
      if (index_of(group.front()) == k ||
          std::find(group.begin(), group.end(), c.parameters[k].key) != group.end()) {
        axis.clear();
        for (const auto& key : group) axis.push_back(index_of(key));
      }
    for (const std::size_t j : axis) placed.insert(j);
    out.push_back(axis);
  }
  return out;
}

std::string campaign_folder_text(const CampaignConfig& c) {
  YAML::Node root = YAML::Load(c.text);
  root["base"] = "base.yaml";
  return "# The campaign " + c.name + " as uwx-campaign read it (from " + c.file +
         "); base.yaml is the copy of its base case, " + c.base + ".\n" + YAML::Dump(root) + "\n";
}

}  // namespace

std::string Run::label() const {
  std::string s;
  for (const auto& [key, value] : values) s += (s.empty() ? "" : " ") + key + "=" + value;
  return s;
}

std::vector<Run> expand_runs(const CampaignConfig& c) {
  const auto ax = axes(c);
  std::size_t total = 1;
  for (const auto& a : ax) total *= c.parameters[a.front()].values.size();
  const std::size_t width = std::max<std::size_t>(3, std::to_string(total - 1).size());
  std::vector<Run> runs;
  for (std::size_t n = 0; n < total; ++n) {
    Run run;
    run.index = n;
    run.id = fmt::format("run_{:0{}}", n, width);
    // The last axis varies fastest (nested loops in file order).
    std::vector<std::size_t> pick(ax.size());
    std::size_t rest = n;
    for (std::size_t a = ax.size(); a-- > 0;) {
      const std::size_t size = c.parameters[ax[a].front()].values.size();
      pick[a] = rest % size;
      rest /= size;
    }
    for (std::size_t k = 0; k < c.parameters.size(); ++k)
      for (std::size_t a = 0; a < ax.size(); ++a)
        if (std::find(ax[a].begin(), ax[a].end(), k) != ax[a].end())
          run.values.emplace_back(c.parameters[k].key, c.parameters[k].values[pick[a]]);
    runs.push_back(std::move(run));
  }
  return runs;
}

RunCase make_run_case(const CampaignConfig& c, const Run& run) {
  auto line_of = [&](const std::string& key) {
    for (const Parameter& p : c.parameters)
      if (p.key == key) return p.line;
    return 0;
  };
  const std::string where = run.id + " (" + run.label() + ")";
  RunCase rc;
  try {
    YamlReader with = YamlReader::from_string(c.base_text, c.base);
    for (const auto& [key, value] : run.values) with.set_override(key + "=" + value);
    rc.yaml = "# " + run.id + " of the campaign " + c.name + ": its base case with " + run.label() +
              "\n" + YAML::Dump(with.root()) + "\n";
    rc.config = read_case(with);
  } catch (const ConfigError& e) {
    // "--set charge.mass: expected ..." names a parameter: point at its line.
    const std::string msg = e.what();
    const std::string set = "--set ";
    if (msg.rfind(set, 0) == 0) {
      const std::string key = msg.substr(set.size(), msg.find(':') - set.size());
      std::string param = key;
      int line = line_of(param);
      for (const auto& [k, v] : run.values)
        if (!line && (key == k || key.rfind(k + ".", 0) == 0 || key.rfind(k + "[", 0) == 0))
          line = line_of(param = k);
      throw ConfigError(fmt::format("{}:{}: parameters.{}: {} is not a valid case: {}", c.file,
                                    line, param, where, msg.substr(set.size())));
    }
    throw ConfigError(fmt::format("{}: {} is not a valid case: {}", c.file, where, msg));
  }
  // What uwx will read is the text written: read it back as the run's case file.
  YamlReader back = YamlReader::from_string(rc.yaml, run.id + "/case.yaml");
  rc.config = read_case(back);
  rc.particles = adapt::initial_particle_count(rc.config);
  return rc;
}

void write_campaign_folder(const fs::path& dir, const CampaignConfig& c,
                           const std::vector<Run>& runs, const std::vector<RunCase>& cases) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw ConfigError(dir.string() + ": exists and is not a folder");
  const bool earlier = fs::exists(dir / "campaign.yaml", ec);
  if (!earlier && fs::exists(dir, ec) && !fs::is_empty(dir, ec))
    throw ConfigError(dir.string() +
                      ": a folder that holds no campaign and is not empty; pass -o " +
                      "to choose another");
  if (earlier) {
    // Its runs must be these: a changed parameter would mix two studies in one folder.
    std::set<std::string> ids;
    for (const Run& r : runs) ids.insert(r.id);
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (e.is_directory() && name.rfind("run_", 0) == 0 && !ids.count(name))
        throw ConfigError(dir.string() + " holds " + name +
                          ", a run this campaign file does not make; pass -o for another folder");
    }
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const fs::path file = dir / runs[k].id / "case.yaml";
      if (fs::exists(file, ec) && read_file(file) != cases[k].yaml)
        throw ConfigError(file.string() + " differs from the case this campaign file makes for " +
                          runs[k].id + " (" + runs[k].label() +
                          "): the campaign changed; pass -o for another folder");
    }
  }
  fs::create_directories(dir);
  write_file(dir / "base.yaml", c.base_text);
  write_file(dir / "campaign.yaml", campaign_folder_text(c));
  std::string csv = "run,folder";
  for (const Parameter& p : c.parameters) csv.append(",").append(csv_field(p.key));
  csv += ",particles\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    csv += runs[k].id + "," + runs[k].id;
    for (const auto& [key, value] : runs[k].values) csv.append(",").append(csv_field(value));
    csv.append(",").append(std::to_string(cases[k].particles) + "\n");
    const fs::path run_dir = dir / runs[k].id;
    fs::create_directories(run_dir);
    if (!fs::exists(run_dir / "case.yaml", ec)) write_file(run_dir / "case.yaml", cases[k].yaml);
  }
  write_file(dir / "runs.csv", csv);
}

CampaignConfig read_campaign_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / "campaign.yaml", ec))
    throw ConfigError(dir.string() + ": not a campaign folder (no campaign.yaml; uwx-campaign " +
                      "CAMPAIGN.yaml makes one)");
  return read_campaign((dir / "campaign.yaml").string());
}

}  // namespace uwx::campaign
