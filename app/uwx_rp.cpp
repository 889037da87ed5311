// uwx-rp: Rayleigh-Plesset (or Keller-Miksis) bubble from a gas state, and the empirical bubble
// formulas for a TNT charge (docs/input.md, "uwx-rp").
//   uwx-rp --P0 PA --R0 M --depth M [options]     Rayleigh-Plesset from the state (P0, R0)
//   uwx-rp --charge KG --depth M [--R0 M | --P0 PA] [options]
//                                                 empirical Rmax, period; with --R0 or --P0 also
//                                                 the Rayleigh-Plesset run from the K1-law state
// Exit codes: 0 done, 1 the integration failed, 2 bad arguments.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bubble/empirical.hpp"
#include "bubble/rayleigh_plesset.hpp"
#include "io/format_double.hpp"

using namespace uwx::bubble;

namespace {

const char* kUsage =
    "usage: uwx-rp --P0 PA --R0 M --depth M [options]\n"
    "       uwx-rp --charge KG --depth M [--R0 M | --P0 PA] [options]\n"
    "  --P0 PA              initial gas pressure (with --charge and no --R0: R0 from the K1 law)\n"
    "  --R0 M               initial bubble radius, at rest (with --charge and no --P0: P0 from\n"
    "                       the K1 law)\n"
    "  --charge KG          TNT mass: empirical Rmax, period and K1 (thesis eqs. 2.1, 2.2)\n"
    "  --depth M            depth of the charge below the free surface (required)\n"
    "  --rho KG/M3          liquid density (default 1000)\n"
    "  --patm PA            atmospheric pressure (default 101325)\n"
    "  --g M/S2             gravity (default 9.81); P_ref = patm + rho g depth\n"
    "  --gamma G            polytropic exponent of the gas (default 1.25)\n"
    "  --viscosity PAS      liquid dynamic viscosity (default 0)\n"
    "  --surface-tension NM surface tension (default 0)\n"
    "  --keller-miksis      also solve Keller-Miksis (liquid compressibility)\n"
    "  --c M/S              liquid sound speed for Keller-Miksis (default 1500)\n"
    "  --k1 K               K1 of the gas law p = K1 (W/V)^1.25 [Pa (kg/m^3)^-1.25] (1.396e5)\n"
    "  --kr K               Rmax constant K_R [m^(4/3) kg^(-1/3)] (default 3.38)\n"
    "  --kt K               period constant K_T [s m^(5/6) kg^(-1/3)] (default 2.11)\n"
    "  --rtol T             relative tolerance of the integration (default 1e-10)\n"
    "  --csv FILE           write the history t,R,Rdot,P_gas (Keller-Miksis's with\n"
    "                       --keller-miksis) to FILE\n"
    "  -h, --help           this text\n";

struct BadArgument : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Args {
  std::optional<double> p0, r0, charge, depth, c;
  RpParams rp;
  BubbleConstants constants;
  RpOptions options;
  bool keller_miksis = false, help = false;
  std::string csv;
};

// A number option: its unit for the messages and whether zero is allowed.
struct NumberOption {
  const char* unit;
  bool zero_allowed;
  double* target;
  std::optional<double>* optional_target;
};

double parse_number(const std::string& opt, const std::string& text, const NumberOption& o) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto res = std::from_chars(text.data(), end, v);
  const std::string want = std::string("expected a ") +
                           (o.zero_allowed ? "number >= 0" : "positive number") + " in " + o.unit;
  if (text.empty() || res.ec != std::errc() || res.ptr != end || !std::isfinite(v))
    throw BadArgument(opt + ": " + want + ", got \"" + text + "\"");
  if (v < 0.0 || (v == 0.0 && !o.zero_allowed))
    throw BadArgument(opt + ": " + want + ", got " + text);
  return v;
}

Args parse_args(int argc, char** argv) {
  Args a;
  const std::map<std::string, NumberOption> numbers = {
      {"--P0", {"Pa", true, nullptr, &a.p0}},
      {"--R0", {"m", false, nullptr, &a.r0}},
      {"--charge", {"kg", false, nullptr, &a.charge}},
      {"--depth", {"m", true, nullptr, &a.depth}},
      {"--c", {"m/s", false, nullptr, &a.c}},
      {"--rho", {"kg/m^3", false, &a.rp.rho, nullptr}},
      {"--patm", {"Pa", true, &a.rp.p_atm, nullptr}},
      {"--g", {"m/s^2", true, &a.rp.g, nullptr}},
      {"--gamma", {"(no unit)", false, &a.rp.gamma, nullptr}},
      {"--viscosity", {"Pa s", true, &a.rp.mu, nullptr}},
      {"--surface-tension", {"N/m", true, &a.rp.sigma, nullptr}},
      {"--k1", {"Pa (kg/m^3)^-1.25", false, &a.constants.k1, nullptr}},
      {"--kr", {"m^(4/3) kg^(-1/3)", false, &a.constants.k_r, nullptr}},
      {"--kt", {"s m^(5/6) kg^(-1/3)", false, &a.constants.k_t, nullptr}},
      {"--rtol", {"(no unit)", false, &a.options.rtol, nullptr}},
  };
  for (int k = 1; k < argc; ++k) {
    std::string s = argv[k];
    std::optional<std::string> inline_value;
    if (const auto eq = s.find('='); s.rfind("--", 0) == 0 && eq != std::string::npos) {
      inline_value = s.substr(eq + 1);
      s = s.substr(0, eq);
    }
    auto value = [&]() {
      if (inline_value) return *inline_value;
      if (k + 1 >= argc) throw BadArgument(s + ": needs a value");
      return std::string(argv[++k]);
    };
    if (const auto it = numbers.find(s); it != numbers.end()) {
      const double v = parse_number(s, value(), it->second);
      if (it->second.target) *it->second.target = v;
      if (it->second.optional_target) *it->second.optional_target = v;
    } else if (s == "--csv") {
      a.csv = value();
      if (a.csv.empty()) throw BadArgument("--csv: needs a file name");
    } else if (s == "--keller-miksis" && !inline_value) {
      a.keller_miksis = true;
    } else if ((s == "-h" || s == "--help") && !inline_value) {
      a.help = true;
    } else {
      throw BadArgument("unknown option " + std::string(argv[k]) + "\n" + kUsage);
    }
  }
  if (a.help) return a;
  if (!a.depth) throw BadArgument(std::string("--depth: required\n") + kUsage);
  if (!a.charge && !(a.p0 && a.r0))
    throw BadArgument(std::string("give --P0 and --R0 (a gas state), or --charge\n") + kUsage);
  if (a.c && !a.keller_miksis) throw BadArgument("--c: only with --keller-miksis");
  if (!a.csv.empty() && !(a.p0 || a.r0))
    throw BadArgument("--csv: needs a Rayleigh-Plesset run (give --R0 or --P0)");
  a.rp.depth = *a.depth;
  if (a.c) a.rp.c = *a.c;
  return a;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void write_history(const std::string& path, const RpResult& r) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "t,R,Rdot,P_gas\n";
  for (const auto& s : r.history)
    out << uwx::format_double(s.t) << ',' << uwx::format_double(s.r) << ','
        << uwx::format_double(s.rdot) << ',' << uwx::format_double(s.p_gas) << '\n';
  if (!out.flush()) throw std::runtime_error(path + ": write failed");
}

int run(const Args& a) {
  RpParams rp = a.rp;
  const bool have_state = a.p0 || a.r0;
  if (have_state) {
    // A missing half of the state comes from the K1 law of the charge.
    rp.p0 = a.p0 ? *a.p0 : k1_law_pressure(*a.charge, sphere_volume(*a.r0), a.constants);
    rp.r0 = a.r0 ? *a.r0 : sphere_radius(k1_law_volume(*a.charge, *a.p0, a.constants));
  }
  std::printf("uwx-rp: depth %s m, P_ref = patm + rho g D = %s Pa, rho %s kg/m^3, gamma %s\n",
              num(rp.depth).c_str(), num(rp.p_ref()).c_str(), num(rp.rho).c_str(),
              num(rp.gamma).c_str());
  if (have_state)
    std::printf("  initial state: P0 = %s Pa, R0 = %s m%s\n", num(rp.p0).c_str(),
                num(rp.r0).c_str(),
                a.p0 && a.r0 ? "" : (a.p0 ? " (R0 from the K1 law)" : " (P0 from the K1 law)"));
  if (a.charge) {
    std::printf("  charge %s kg TNT: K_R = %s, K_T = %s, K1 = %s\n", num(*a.charge).c_str(),
                num(a.constants.k_r).c_str(), num(a.constants.k_t).c_str(),
                num(a.constants.k1).c_str());
    if (a.p0 && a.r0)
      std::printf("  K1 of the state: %s Pa (kg/m^3)^-1.25\n",
                  num(k1_from_state(*a.charge, rp.p0, rp.r0, a.constants.gamma_g)).c_str());
  }
  if (rp.mu > 0.0 || rp.sigma > 0.0)
    std::printf("  viscosity %s Pa s, surface tension %s N/m\n", num(rp.mu).c_str(),
                num(rp.sigma).c_str());

  std::vector<std::string> heads;
  std::vector<RpResult> results;
  if (have_state) {
    rp.keller_miksis = false;
    heads.push_back("Rayleigh-Plesset");
    results.push_back(solve_rayleigh_plesset(rp, a.options));
    if (a.keller_miksis) {
      rp.keller_miksis = true;
      heads.push_back("Keller-Miksis c=" + num(rp.c));
      results.push_back(solve_rayleigh_plesset(rp, a.options));
    }
  }
  std::optional<double> emp_rmax, emp_period;
  if (a.charge) {
    emp_rmax = max_radius(*a.charge, rp.depth, a.constants);
    emp_period = first_period(*a.charge, rp.depth, a.constants);
  }

  std::printf("\n%-24s", "quantity");
  for (const auto& h : heads) std::printf(" %20s", h.c_str());
  if (a.charge) std::printf(" %20s", "empirical");
  std::printf("\n");
  auto row = [&](const char* name, auto of_result, std::optional<double> empirical) {
    if (results.empty() && !empirical) return;
    std::printf("%-24s", name);
    for (const auto& r : results) std::printf(" %20s", num(of_result(r)).c_str());
    if (a.charge) std::printf(" %20s", empirical ? num(*empirical).c_str() : "-");
    std::printf("\n");
  };
  std::optional<double> emp_half, emp_p;
  if (emp_period) emp_half = 0.5 * *emp_period;
  // Gas pressure at the empirical Rmax: eq. 2.43 from the state, or else the K1 law (itself an
  // adiabat, p V^1.25 = K1 W^1.25, so the two agree for a state on it).
  if (emp_rmax)
    emp_p = have_state ? adiabatic_pressure(rp.p0, rp.r0, *emp_rmax, rp.gamma)
                       : k1_law_pressure(*a.charge, sphere_volume(*emp_rmax), a.constants);
  row(
      "Rmax [m]", [](const RpResult& r) { return r.r_max; }, emp_rmax);
  row(
      "t(Rmax) = T/2 [s]", [](const RpResult& r) { return r.t_r_max; }, emp_half);
  row(
      "t_min [s]", [](const RpResult& r) { return r.t_min; }, std::nullopt);
  row(
      "R_min [m]", [](const RpResult& r) { return r.r_min; }, std::nullopt);
  row(
      "period T [s]", [](const RpResult& r) { return r.period; }, emp_period);
  row(
      "P at Rmax [Pa]", [](const RpResult& r) { return r.p_at_r_max; }, emp_p);
  row(
      "steps", [](const RpResult& r) { return static_cast<double>(r.steps); }, std::nullopt);

  if (!a.csv.empty()) {
    // The run again, keeping its history, with at least 2000 points per period.
    RpOptions o = a.options;
    o.history = true;
    o.max_step = results.back().period / 2000.0;
    write_history(a.csv, solve_rayleigh_plesset(rp, o));
    std::printf("\nhistory (%s) written to %s\n", heads.back().c_str(), a.csv.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  try {
    a = parse_args(argc, argv);
  } catch (const BadArgument& e) {
    std::fprintf(stderr, "uwx-rp: %s\n", e.what());
    return 2;
  }
  if (a.help) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  try {
    return run(a);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "uwx-rp: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uwx-rp: %s\n", e.what());
    return 1;
  }
}
