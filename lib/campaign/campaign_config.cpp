#include "campaign/campaign_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "io/case_words.hpp"
#include "io/config_error.hpp"
#include "io/format_double.hpp"
#include "io/yaml_reader.hpp"

namespace fs = std::filesystem;

namespace uwx::campaign {

namespace {

/// A range's k-th value to 12 digits: 0.05 + 0.025 is 0.075, not 0.07500000000000001.
std::string range_value(double v) {
  return format_double(std::stod(fmt::format("{:.12g}", v)));
}

/// More runs than this is a campaign file's mistake (a step of 1e-9), not a study.
constexpr std::size_t kMaxValues = 100000;

std::string flow_text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetSeqFormat(YAML::Flow);
  e.SetMapFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

/// The values of one parameter: a list, a range {from, to, count} or {from, to, step}, or one
/// value.
std::vector<std::string> parameter_values(YamlReader& r, YAML::Node node, const std::string& path) {
  std::vector<std::string> values;
  if (node.IsSequence()) {
    if (node.size() == 0) r.fail(node, path, "expected a non-empty list of values");
    for (const auto& v : node) values.push_back(flow_text(v));
  } else if (node.IsMap()) {
    r.expect_map(node, path);
    const Range any{.what = "a number"};
    const double from = r.get_number(node, path, "from", any);
    const double to = r.get_number(node, path, "to", any);
    const bool has_count = r.has(node, "count"), has_step = r.has(node, "step");
    if (has_count == has_step)
      r.fail(node, path, "a range needs exactly one of count and step (with from and to)");
    if (has_count) {
      const long n = r.get_integer(node, path, "count", 1, static_cast<long>(kMaxValues));
      if (n == 1 && from != to) r.fail(node, path + ".count", "1 value cannot span from..to");
      for (long k = 0; k < n; ++k)
        values.push_back(range_value(n == 1 ? from
                                            : from + (to - from) * static_cast<double>(k) /
                                                         static_cast<double>(n - 1)));
    } else {
      const double step = r.get_number(
          node, path, "step", Range{.lo = 0, .lo_open = true, .what = "a positive number"});
      if (to < from) r.fail(node, path + ".to", "to is below from (a step range counts up)");
      const double n = std::floor((to - from) / step * (1 + 1e-12)) + 1;
      if (n > static_cast<double>(kMaxValues))
        r.fail(node, path + ".step",
               "gives " + format_double(n) + " values, more than " + std::to_string(kMaxValues));
      for (long k = 0; k < static_cast<long>(n); ++k)
        values.push_back(range_value(from + step * static_cast<double>(k)));
    }
  } else if (node.IsScalar()) {
    values.push_back(node.Scalar());
  } else {
    r.fail(node, path, "expected a list of values or a range {from, to, count}");
  }
  return values;
}

Launcher read_launcher(YamlReader& r, YAML::Node& map, const std::string& path,
                       const std::vector<std::string>& choices, const std::string& dflt) {
  const std::string s = r.get_choice(map, path, "launcher", choices, dflt);
  return s == "mpirun" ? Launcher::mpirun : s == "srun" ? Launcher::srun : Launcher::direct;
}

std::vector<std::string> string_list(YamlReader& r, YAML::Node& map, const std::string& path,
                                     const std::string& key) {
  std::vector<std::string> out;
  if (!r.has(map, key)) return out;
  const YAML::Node list = r.get_sequence(map, path, key);
  for (std::size_t k = 0; k < list.size(); ++k) {
    if (!list[k].IsScalar() || list[k].Scalar().empty())
      r.fail(list[k], YamlReader::join(path, key) + "[" + std::to_string(k) + "]",
             "expected a word, e.g. --oversubscribe");
    out.push_back(list[k].Scalar());
  }
  return out;
}

std::size_t value_count(const CampaignConfig& c, const std::string& key) {
  for (const Parameter& p : c.parameters)
    if (p.key == key) return p.values.size();
  return 0;
}

}  // namespace

bool slurm_word(const std::string& s) {
  return !s.empty() && s.size() <= 200 &&
         s.find_first_not_of(
             "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.,") ==
             std::string::npos;
}

const char* to_string(Launcher l) {
  return l == Launcher::mpirun ? "mpirun" : l == Launcher::srun ? "srun" : "direct";
}

long slurm_time_seconds(const std::string& text) {
  // sbatch --time: "M", "M:S", "H:M:S", "D-H", "D-H:M", "D-H:M:S".
  long days = 0;
  std::string rest = text;
  const auto dash = text.find('-');
  std::vector<long> f;
  auto parse = [](const std::string& s, std::vector<long>& out) {
    std::size_t start = 0;
    while (true) {
      const auto colon = s.find(':', start);
      const std::string part = s.substr(start, colon - start);
      if (part.empty() || part.size() > 6 ||
          part.find_first_not_of("0123456789") != std::string::npos)
        return false;
      out.push_back(std::stol(part));
      if (colon == std::string::npos) return true;
      start = colon + 1;
    }
  };
  if (dash != std::string::npos) {
    std::vector<long> d;
    if (!parse(text.substr(0, dash), d) || d.size() != 1) return -1;
    days = d[0];
    if (!parse(text.substr(dash + 1), f) || f.size() > 3) return -1;
    while (f.size() < 3) f.push_back(0);  // D-H, D-H:M
    return ((days * 24 + f[0]) * 60 + f[1]) * 60 + f[2];
  }
  if (!parse(rest, f) || f.size() > 3) return -1;
  if (f.size() == 1) return f[0] * 60;
  if (f.size() == 2) return f[0] * 60 + f[1];
  return (f[0] * 60 + f[1]) * 60 + f[2];
}

CampaignConfig read_campaign(const std::string& path) {
  YamlReader r = YamlReader::from_file(path, "campaign");
  YAML::Node& root = r.root();
  CampaignConfig c;
  c.file = path;
  {
    std::ifstream in(path, std::ios::binary);
    c.text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  c.name = r.get_string(root, "", "campaign");
  if (!safe_file_name(c.name))
    r.fail(root["campaign"], "campaign",
           "a campaign name is its folder's: letters, digits, _ - . only, not starting with a dot");
  const std::string base = r.get_string(root, "", "base");
  c.base = (fs::path(path).parent_path() / base).lexically_normal().string();
  {
    std::error_code ec;
    if (!fs::is_regular_file(c.base, ec))
      r.fail(root["base"], "base",
             "no case file " + c.base + " (a path relative to the campaign file)");
    std::ifstream in(c.base, std::ios::binary);
    c.base_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) r.fail(root["base"], "base", "cannot read " + c.base);
  }
  c.combine = r.get_choice(root, "", "combine", {"product", "zip"}, "product") == "zip"
                  ? Combine::zip
                  : Combine::product;
  c.ranks = r.get_integer(root, "", "ranks", 1, 100000, 1);

  YAML::Node params = r.get_map(root, "", "parameters");
  if (params.size() == 0) r.fail(params, "parameters", "expected at least one parameter");
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::string full = "parameters." + key;
    Parameter p;
    p.key = key;
    p.line = it->first.Mark().line + 1;
    if (key == "case")
      r.fail(it->first, full,
             "the case name is the base case's in every run (the runs differ by folder)");
    p.values = parameter_values(r, r.get_node(params, "parameters", key), full);
    c.parameters.push_back(std::move(p));
  }
  if (c.combine == Combine::zip)
    for (const Parameter& p : c.parameters)
      if (p.values.size() != c.parameters.front().values.size())
        r.fail(params[p.key], "parameters." + p.key,
               "combine: zip needs every parameter to have as many values (" +
                   c.parameters.front().key + " has " +
                   std::to_string(c.parameters.front().values.size()) + ", this " +
                   std::to_string(p.values.size()) + ")");

  if (r.has(root, "zip")) {
    if (c.combine == Combine::zip)
      r.fail(root["zip"], "zip",
             "zip groups are for combine: product (with combine: zip all vary together)");
    const YAML::Node groups = r.get_sequence(root, "", "zip");
    std::set<std::string> grouped;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::string gpath = "zip[" + std::to_string(g) + "]";
      if (!groups[g].IsSequence() || groups[g].size() < 2)
        r.fail(groups[g], gpath, "expected a list of two or more parameter keys");
      std::vector<std::string> keys;
      for (const auto& k : groups[g]) {
        const std::string key = k.IsScalar() ? k.Scalar() : "";
        const auto found = std::find_if(c.parameters.begin(), c.parameters.end(),
                                        [&](const Parameter& p) { return p.key == key; });
        if (found == c.parameters.end())
          r.fail(k, gpath, "\"" + key + "\" is not one of the parameters");
        if (!grouped.insert(key).second) r.fail(k, gpath, key + " is in two zip groups");
        if (!keys.empty() && found->values.size() != value_count(c, keys[0]))
          r.fail(k, gpath,
                 key + " has " + std::to_string(found->values.size()) + " values, " + keys[0] +
                     " " + std::to_string(value_count(c, keys[0])) +
                     ": a zip group varies together");
        keys.push_back(key);
      }
      c.zip.push_back(keys);
    }
  }

  const bool many_ranks = c.ranks > 1;
  if (r.has(root, "local")) {
    YAML::Node local = r.get_map(root, "", "local");
    c.local.launcher =
        read_launcher(r, local, "local", {"mpirun", "direct"}, many_ranks ? "mpirun" : "direct");
    c.local.mpirun_args = string_list(r, local, "local", "mpirun_args");
  } else {
    c.local.launcher = many_ranks ? Launcher::mpirun : Launcher::direct;
  }
  if (many_ranks && c.local.launcher == Launcher::direct)
    r.fail(root["local"], "local.launcher",
           "direct starts one rank; ranks is " + std::to_string(c.ranks));
  if (r.has(root, "slurm")) {
    YAML::Node s = r.get_map(root, "", "slurm");
    if (r.has(s, "time")) {
      c.slurm.time = r.get_string(s, "slurm", "time");
      c.slurm.time_seconds = slurm_time_seconds(c.slurm.time);
      if (c.slurm.time_seconds <= 0)
        r.fail(s["time"], "slurm.time",
               "expected a time limit as sbatch takes it (MM, HH:MM:SS, D-HH:MM:SS), got \"" +
                   c.slurm.time + "\"");
    }
    for (const char* key : {"partition", "account"}) {
      if (!r.has(s, key)) continue;
      std::string& field = std::string(key) == "partition" ? c.slurm.partition : c.slurm.account;
      field = r.get_string(s, "slurm", key);
      if (!slurm_word(field))
        r.fail(s[key], std::string("slurm.") + key,
               "expected a Slurm name (letters, digits, _ - . and commas), got \"" + field + "\"");
    }
    c.slurm.signal_seconds =
        r.get_integer(s, "slurm", "signal_seconds", 1, 65535, c.slurm.signal_seconds);
    c.slurm.max_restarts =
        r.get_integer(s, "slurm", "max_restarts", 0, 100000, c.slurm.max_restarts);
    c.slurm.max_parallel = r.get_integer(s, "slurm", "max_parallel", 0, 100000, 0);
    c.slurm.launcher = read_launcher(r, s, "slurm", {"srun", "mpirun", "direct"}, "srun");
    c.slurm.sbatch_lines = string_list(r, s, "slurm", "sbatch");
    for (std::size_t k = 0; k < c.slurm.sbatch_lines.size(); ++k)
      if (c.slurm.sbatch_lines[k].rfind("-", 0) != 0 ||
          c.slurm.sbatch_lines[k].find('\n') != std::string::npos)
        r.fail(s["sbatch"][k], "slurm.sbatch[" + std::to_string(k) + "]",
               "expected an sbatch option, e.g. --mem=4G");
    if (c.slurm.signal_seconds >= c.slurm.time_seconds)
      r.fail(s, "slurm.signal_seconds",
             "the signal would come before the job starts (time is " + c.slurm.time + ")");
  }
  if (many_ranks && c.slurm.launcher == Launcher::direct)
    r.fail(root["slurm"], "slurm.launcher",
           "direct starts one rank; ranks is " + std::to_string(c.ranks));
  r.finish();
  return c;
}

}  // namespace uwx::campaign
