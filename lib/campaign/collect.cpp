#include "campaign/collect.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "adapt/initial_count.hpp"
#include "bubble/transition.hpp"
#include "campaign/expand.hpp"
#include "campaign/process.hpp"
#include "campaign/run_state.hpp"
#include "io/case_config.hpp"
#include "io/config_error.hpp"
#include "io/csv.hpp"
#include "io/format_double.hpp"
#include "io/yaml_reader.hpp"

namespace fs = std::filesystem;

namespace uwx::campaign {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A CSV table of numbers by column name (empty if the file is missing).
std::map<std::string, std::vector<double>> read_table(const fs::path& file,
                                                      std::vector<std::string>* names = nullptr) {
  std::map<std::string, std::vector<double>> cols;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return cols;
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  if (names) *names = header;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string v; std::getline(ls, v, ',') && k < header.size(); ++k)
      cols[header[k]].push_back(std::strtod(v.c_str(), nullptr));
  }
  return cols;
}

std::string num(double x) {
  return std::isfinite(x) ? format_double(x) : std::string();
}

std::string plot_script_path(const std::string& given) {
  if (!given.empty()) return given;
  std::error_code ec;
  const fs::path self = this_executable();
  for (const fs::path& p :
       {fs::path(UWX_TOOLS_DIR) / "plot_campaign.py",
        self.parent_path().parent_path() / "share" / "uwx" / "tools" / "plot_campaign.py"})
    if (fs::exists(p, ec)) return p.string();
  return "";
}

}  // namespace

Extrema first_minimum_and_rebound(const std::vector<double>& t, const std::vector<double>& r,
                                  double delta) {
  Extrema e{kNaN, kNaN, kNaN, kNaN};
  if (t.empty() || t.size() != r.size()) return e;
  std::size_t best = 0;
  bool want_min = true, have_min = false;
  for (std::size_t k = 1; k < r.size(); ++k) {
    if (want_min ? r[k] < r[best] : r[k] > r[best]) {
      best = k;
    } else if (want_min ? r[k] > r[best] + delta : r[k] < r[best] - delta) {
      if (want_min) {
        e.t_min = t[best];
        e.r_min = r[best];
        have_min = true;
      } else {
        e.t_rebound = t[best];
        e.r_rebound = r[best];
        return e;
      }
      want_min = !want_min;
      best = k;
    }
  }
  // A run that ended on the way back up: its largest radius since the minimum.
  if (have_min && best > 0 && r[best] > e.r_min + delta) {
    e.t_rebound = t[best];
    e.r_rebound = r[best];
  }
  return e;
}

GaugeFigures gauge_figures(const std::vector<double>& t, const std::vector<double>& p) {
  GaugeFigures g{kNaN, kNaN, 0};
  if (t.empty() || t.size() != p.size()) return {kNaN, kNaN, kNaN};
  for (std::size_t k = 0; k < p.size(); ++k)
    if (!(p[k] <= g.peak)) {  // also takes the first value over the NaN start
      g.peak = p[k];
      g.t_peak = t[k];
    }
  for (std::size_t k = 1; k < p.size(); ++k)
    g.impulse += 0.5 * (p[k] + p[k - 1] - 2 * p[0]) * (t[k] - t[k - 1]);
  return g;
}

int collect(const fs::path& dir, const CollectOptions& opt, std::ostream& log) {
  const CampaignConfig c = read_campaign_folder(dir);
  const std::vector<Run> runs = expand_runs(c);

  // One version of uwx for the whole table, unless asked otherwise.
  std::map<std::string, std::vector<std::string>> by_version;
  for (const Run& r : runs)
    for (const std::string& v : read_run_state(dir / r.id).versions) by_version[v].push_back(r.id);
  if (by_version.size() > 1 && !opt.mixed_versions) {
    std::string list;
    for (const auto& [v, ids] : by_version) {
      list += fmt::format("\n  uwx {}: {}", v, ids.front());
      for (std::size_t k = 1; k < ids.size(); ++k) list += ", " + ids[k];
    }
    throw ConfigError(dir.string() + ": the runs were written by " +
                      std::to_string(by_version.size()) +
                      " versions of uwx (version commit):" + list +
                      "\nrerun the odd ones, or pass --mixed-versions to table them together");
  }

  struct Row {
    std::vector<std::string> head;               // the columns before the gauges
    std::map<std::string, GaugeFigures> gauges;  // by name
    std::map<std::string, double> distance;      // gauge's distance from the charge [m]
    std::vector<std::string> tail;               // the columns after them
  };
  std::vector<Row> rows;
  std::vector<std::string> gauge_names;
  std::size_t finished = 0;
  for (const Run& r : runs) {
    const fs::path rd = dir / r.id;
    const RunState s = read_run_state(rd);
    Row row;
    for (const auto& [key, value] : r.values) row.head.push_back(value);
    row.head.push_back(to_string(s.status));
    double mass = kNaN, depth = kNaN, t_star = kNaN, p0 = kNaN, r0 = kNaN, rmax = kNaN,
           willis = kNaN, to_max = kNaN;
    std::string choice;
    std::array<double, 3> centre{kNaN, kNaN, kNaN};
    CaseConfig cfg;
    bool have_cfg = false;
    try {
      YamlReader reader = YamlReader::from_file((rd / "case.yaml").string());
      cfg = read_case(reader);
      have_cfg = true;
    } catch (const ConfigError&) {
    }
    if (have_cfg && cfg.charge.enabled) centre = cfg.charge.centre;
    std::error_code ec;
    if (fs::exists(rd / "transition.json", ec)) {
      const bubble::BubbleSizing b =
          bubble::read_transition_json((rd / "transition.json").string());
      mass = b.state.w;
      depth = b.state.depth;
      t_star = b.state.t;
      p0 = b.state.p0;
      r0 = b.r0;
      rmax = b.r_max_used;
      willis = 2 * b.half_period_empirical;
      choice = b.choice == bubble::RmaxChoice::keller_miksis      ? "keller_miksis"
               : b.choice == bubble::RmaxChoice::empirical        ? "empirical"
               : b.choice == bubble::RmaxChoice::rayleigh_plesset ? "rayleigh_plesset"
                                                                  : "mean";
      // The bubble stage's t = 0 is t* (a start from the shock stage's state) or the moment of
      // Rmax, t* + the sizing model's time from R0 to it.
      to_max = have_cfg && cfg.charge.start_at_transition ? t_star : t_star + b.time_to_r_max();
    }
    const auto bubble = read_table(rd / "bubble.csv");
    Extrema e{kNaN, kNaN, kNaN, kNaN};
    if (bubble.count("t") && bubble.count("radius_equiv") && !bubble.at("t").empty()) {
      const auto& rr = bubble.at("radius_equiv");
      e = first_minimum_and_rebound(bubble.at("t"), rr, 0.02 * rr.front());
    }
    const double period = to_max + e.t_min;
    for (const double x : {mass, depth, t_star, p0, r0, rmax}) row.head.push_back(num(x));
    row.head.push_back(choice);
    for (const double x :
         {period, willis, period / willis - 1, e.t_min, e.r_min, e.t_rebound, e.r_rebound})
      row.head.push_back(num(x));
    std::vector<std::string> names;
    const auto gauges = read_table(rd / "gauges.csv", &names);
    for (std::size_t k = 1; k < names.size() && gauges.count("t"); ++k) {
      const std::string& g = names[k];
      if (std::find(gauge_names.begin(), gauge_names.end(), g) == gauge_names.end())
        gauge_names.push_back(g);
      row.gauges[g] = gauge_figures(gauges.at("t"), gauges.at(g));
      row.distance[g] = kNaN;
      if (have_cfg)
        for (const GaugeConfig& gc : cfg.gauges)
          if (gc.name == g && std::isfinite(centre[0])) {
            double d2 = 0;
            for (int d = 0; d < cfg.dimension; ++d)
              d2 += (gc.x[d] - centre[d]) * (gc.x[d] - centre[d]);
            row.distance[g] = std::sqrt(d2);
          }
    }
    const std::string particles =
        have_cfg ? std::to_string(adapt::initial_particle_count(cfg)) : "";
    row.tail.push_back(particles);
    row.tail.push_back(have_cfg ? num(cfg.spacing) : "");
    for (const double x :
         {static_cast<double>(s.steps), s.wall_seconds, s.particle_steps_per_second})
      row.tail.push_back(s.status == RunStatus::finished ? num(x) : "");
    row.tail.push_back(std::to_string(s.invocations));
    row.tail.push_back(s.version);
    row.tail.push_back(s.commit);
    if (s.status == RunStatus::finished) ++finished;
    rows.push_back(std::move(row));
  }

  std::string csv = "run";
  for (const Parameter& p : c.parameters) csv.append(",").append(csv_field(p.key));
  csv +=
      ",status,charge_mass,depth,t_star,P0,R0,Rmax_used,Rmax_choice,first_period,willis_period,"
      "period_vs_willis,t_min,R_min,t_rebound,R_rebound";
  for (const std::string& g : gauge_names)
    csv += fmt::format(",{0}_distance,{0}_peak_pressure,{0}_t_peak,{0}_impulse", g);
  csv +=
      ",particles,spacing,steps,wall_seconds,particle_steps_per_second,segments,version,commit\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& row = rows[k];
    csv += runs[k].id;
    for (const std::string& cell : row.head) csv.append(",").append(csv_field(cell));
    for (const std::string& g : gauge_names) {
      const auto it = row.gauges.find(g);
      if (it == row.gauges.end()) {
        csv += ",,,,";
        continue;
      }
      csv += "," + num(row.distance.at(g)) + "," + num(it->second.peak) + "," +
             num(it->second.t_peak) + "," + num(it->second.impulse);
    }
    for (const std::string& cell : row.tail) csv.append(",").append(csv_field(cell));
    csv += "\n";
  }
  const fs::path table = dir / "campaign.csv";
  {
    std::ofstream out(table, std::ios::trunc);
    out << csv;
    if (!out.flush()) throw std::runtime_error(table.string() + ": cannot write");
  }
  log << fmt::format("campaign {}: {} of {} runs finished; the table: {}\n", c.name, finished,
                     runs.size(), table.string());
  if (!opt.plots) return 0;
  const std::string script = plot_script_path(opt.plot_script);
  if (script.empty() || !on_path(opt.python)) {
    log << "plots skipped: "
        << (script.empty() ? "tools/plot_campaign.py not found" : opt.python + " not found")
        << "\n";
    return 0;
  }
  const CommandResult p = run_command({opt.python, script, table.string()});
  log << p.output;
  if (p.code != 0) {
    log << "plots failed (exit " << p.code << "): the table is written\n";
    return 1;
  }
  return 0;
}

}  // namespace uwx::campaign
