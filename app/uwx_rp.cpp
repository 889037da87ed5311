// uwx-rp: Rayleigh-Plesset (or Keller-Miksis) bubble from a gas state, and the empirical bubble
// formulas for a TNT charge (docs/input.md, "uwx-rp").
//   uwx-rp --P0 PA --R0 M --depth M [options]     Rayleigh-Plesset from the state (P0, R0)
//   uwx-rp --charge KG --depth M [--R0 M | --P0 PA] [options]
//                                                 empirical Rmax, period; with --R0 or --P0 also
//                                                 the Rayleigh-Plesset run from the K1-law state
// Exit codes: 0 done, 1 the integration failed, 2 bad arguments.
#include <fmt/core.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bubble/empirical.hpp"
#include "bubble/rayleigh_plesset.hpp"
#include "cli.hpp"
#include "io/format_double.hpp"

using namespace uwx::bubble;
namespace cli = uwx::cli;

namespace {

const char* kSynopsis =
    "usage: uwx-rp --P0 PA --R0 M --depth M [options]\n"
    "       uwx-rp --charge KG --depth M [--R0 M | --P0 PA] [options]";

struct Args {
  std::optional<double> p0, r0, charge, depth, c;
  std::optional<double> wall, surface, far_field;  ///< the image model's distances [m]
  RpParams rp;
  BubbleConstants constants;
  RpOptions options;
  bool keller_miksis = false;
  std::string csv;
  std::string print_and_exit;  ///< the text of --help or --version
};

// What a number option holds: its unit for the messages and whether zero is allowed.
struct Quantity {
  const char* unit;
  bool zero_allowed;
};

/// What is wrong with `text` as a value of a `q` option; "" when nothing is. Plain numbers
/// only: a unit suffix, "inf" or "nan" is refused.
std::string number_problem(const std::string& text, Quantity q) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto res = std::from_chars(text.data(), end, v);
  const std::string want = fmt::format("expected a {} in {}",
                                       q.zero_allowed ? "number >= 0" : "positive number", q.unit);
  if (text.empty() || res.ec != std::errc() || res.ptr != end || !std::isfinite(v))
    return fmt::format("{}, got \"{}\"", want, text);
  if (v < 0.0 || (v == 0.0 && !q.zero_allowed)) return fmt::format("{}, got {}", want, text);
  return "";
}

/// The value of a text that number_problem() passed. std::from_chars rounds once, to the
/// nearest double (CLI11's own conversion goes through long double).
double to_number(const std::string& text) {
  double v = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), v);
  return v;
}

/// A number option NAME (shown as NAME VALUE_NAME in the help) checked as a `q`, whose value
/// goes to `store`.
void add_number(CLI::App& app, const std::string& name, const std::string& value_name,
                const std::string& help, Quantity q, std::function<void(double)> store) {
  app.add_option_function<std::string>(
         name, [store](const std::string& text) { store(to_number(text)); }, help)
      ->type_name(value_name)
      ->check(CLI::Validator([q](std::string& text) { return number_problem(text, q); }, ""));
}

/// The options, each writing into `a` (whose members hold the defaults the help quotes).
void add_options(CLI::App& app, Args& a) {
  const auto to = [](std::optional<double>& target) { return [&target](double v) { target = v; }; };
  const auto into = [](double& target) { return [&target](double v) { target = v; }; };
  add_number(app, "--P0", "PA",
             "initial gas pressure (with --charge and no --R0: R0 from the K1 law)", {"Pa", true},
             to(a.p0));
  add_number(app, "--R0", "M",
             "initial bubble radius, at rest (with --charge and no --P0: P0 from the K1 law)",
             {"m", false}, to(a.r0));
  add_number(app, "--charge", "KG",
             "TNT mass: empirical Rmax, period and K1 (thesis eqs. 2.1, 2.2)", {"kg", false},
             to(a.charge));
  add_number(app, "--depth", "M", "depth of the charge below the free surface (required)",
             {"m", true}, to(a.depth));
  add_number(app, "--rho", "KG/M3", fmt::format("liquid density (default {:g})", a.rp.rho),
             {"kg/m^3", false}, into(a.rp.rho));
  add_number(app, "--patm", "PA", fmt::format("atmospheric pressure (default {:g})", a.rp.p_atm),
             {"Pa", true}, into(a.rp.p_atm));
  add_number(app, "--g", "M/S2",
             fmt::format("gravity (default {:g}); P_ref = patm + rho g depth", a.rp.g),
             {"m/s^2", true}, into(a.rp.g));
  add_number(app, "--gamma", "G",
             fmt::format("polytropic exponent of the gas (default {:g})", a.rp.gamma),
             {"(no unit)", false}, into(a.rp.gamma));
  add_number(app, "--viscosity", "PAS",
             fmt::format("liquid dynamic viscosity (default {:g})", a.rp.mu), {"Pa s", true},
             into(a.rp.mu));
  add_number(app, "--surface-tension", "NM",
             fmt::format("surface tension (default {:g})", a.rp.sigma), {"N/m", true},
             into(a.rp.sigma));
  app.add_flag("--keller-miksis", a.keller_miksis,
               "also solve Keller-Miksis (liquid compressibility)")
      ->disable_flag_override();
  add_number(app, "--c", "M/S",
             fmt::format("liquid sound speed for Keller-Miksis (default {:g})", a.rp.c),
             {"m/s", false}, to(a.c));
  add_number(app, "--k1", "K",
             fmt::format("K1 of the gas law p = K1 (W/V)^1.25 [Pa (kg/m^3)^-1.25] (default {:g})",
                         a.constants.k1),
             {"Pa (kg/m^3)^-1.25", false}, into(a.constants.k1));
  add_number(app, "--kr", "K",
             fmt::format("Rmax constant K_R [m^(4/3) kg^(-1/3)] (default {:g})", a.constants.k_r),
             {"m^(4/3) kg^(-1/3)", false}, into(a.constants.k_r));
  add_number(
      app, "--kt", "K",
      fmt::format("period constant K_T [s m^(5/6) kg^(-1/3)] (default {:g})", a.constants.k_t),
      {"s m^(5/6) kg^(-1/3)", false}, into(a.constants.k_t));
  add_number(app, "--rtol", "T",
             fmt::format("relative tolerance of the integration (default {:g})", a.options.rtol),
             {"(no unit)", false}, into(a.options.rtol));
  add_number(app, "--wall-distance", "M",
             "a rigid wall at this distance from the centre: its image source in "
             "Rayleigh-Plesset (Rattray 1951; the collapse time against 1 + 0.205/gamma)",
             {"m", false}, to(a.wall));
  add_number(app, "--surface-distance", "M",
             "a free surface at this distance from the centre: its image sink in "
             "Rayleigh-Plesset (the collapse time against 1 - 0.205/gamma)",
             {"m", false}, to(a.surface));
  add_number(
      app, "--far-field", "M",
      "a constant pressure P_ref at this radius instead of infinitely far (Rayleigh-Plesset)",
      {"m", false}, to(a.far_field));
  app.add_option("--csv", a.csv,
                 "write the history t,R,Rdot,P_gas (Keller-Miksis's with "
                 "--keller-miksis) to FILE")
      ->type_name("FILE");
}

Args parse_args(int argc, char** argv) {
  Args a;
  cli::CommandLine cl("uwx-rp", kSynopsis);
  add_options(cl.app(), a);
  if (const std::optional<std::string> text = cl.parse(argc, argv)) {
    a.print_and_exit = *text;
    return a;
  }
  if (cl.app().count("--csv") > 0 && a.csv.empty())
    throw cli::UsageError("--csv: needs a file name");
  if (!a.depth) throw cl.usage_error("--depth: required");
  if (!a.charge && !(a.p0 && a.r0))
    throw cl.usage_error("give --P0 and --R0 (a gas state), or --charge");
  if (a.c && !a.keller_miksis) throw cli::UsageError("--c: only with --keller-miksis");
  if (!a.csv.empty() && !(a.p0 || a.r0))
    throw cli::UsageError("--csv: needs a Rayleigh-Plesset run (give --R0 or --P0)");
  if (a.wall && a.surface) throw cli::UsageError("--wall-distance: not with --surface-distance");
  if ((a.wall || a.surface || a.far_field) && !(a.p0 || a.r0))
    throw cli::UsageError(
        "--wall-distance, --surface-distance, --far-field: need a "
        "Rayleigh-Plesset run (give --R0 or --P0)");
  a.rp.depth = *a.depth;
  if (a.c) a.rp.c = *a.c;
  if (a.wall || a.surface) {
    a.rp.boundary = a.wall ? RpParams::Boundary::rigid_wall : RpParams::Boundary::free_surface;
    a.rp.standoff = a.wall ? *a.wall : *a.surface;
  }
  if (a.far_field) a.rp.far_field = *a.far_field;
  return a;
}

/// The text of every value uwx-rp prints (6 significant digits).
std::string num(double v) {
  return fmt::format("{:.6g}", v);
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
  fmt::print("uwx-rp: depth {} m, P_ref = patm + rho g D = {} Pa, rho {} kg/m^3, gamma {}\n",
             num(rp.depth), num(rp.p_ref()), num(rp.rho), num(rp.gamma));
  if (have_state)
    fmt::print("  initial state: P0 = {} Pa, R0 = {} m{}\n", num(rp.p0), num(rp.r0),
               a.p0 && a.r0 ? "" : (a.p0 ? " (R0 from the K1 law)" : " (P0 from the K1 law)"));
  if (a.charge) {
    fmt::print("  charge {} kg TNT: K_R = {}, K_T = {}, K1 = {}\n", num(*a.charge),
               num(a.constants.k_r), num(a.constants.k_t), num(a.constants.k1));
    if (a.p0 && a.r0)
      fmt::print("  K1 of the state: {} Pa (kg/m^3)^-1.25\n",
                 num(k1_from_state(*a.charge, rp.p0, rp.r0, a.constants.gamma_g)));
  }
  if (rp.mu > 0.0 || rp.sigma > 0.0)
    fmt::print("  viscosity {} Pa s, surface tension {} N/m\n", num(rp.mu), num(rp.sigma));

  std::vector<std::string> heads;
  std::vector<RpResult> results;
  if (have_state) {
    rp.keller_miksis = false;
    heads.push_back("Rayleigh-Plesset");
    results.push_back(solve_rayleigh_plesset(rp, a.options));
    if (a.keller_miksis) {
      rp.keller_miksis = true;
      // Keller-Miksis's liquid is unbounded: the image and far-field terms are RP's alone.
      rp.boundary = RpParams::Boundary::none;
      rp.far_field = std::numeric_limits<double>::infinity();
      heads.push_back("Keller-Miksis c=" + num(rp.c));
      results.push_back(solve_rayleigh_plesset(rp, a.options));
    }
  }
  std::optional<double> emp_rmax, emp_period;
  if (a.charge) {
    emp_rmax = max_radius(*a.charge, rp.depth, a.constants);
    emp_period = first_period(*a.charge, rp.depth, a.constants);
  }

  // A table: the quantity's name, then one right-aligned column per model.
  fmt::print("\n{:<24}", "quantity");
  for (const auto& h : heads) fmt::print(" {:>20}", h);
  if (a.charge) fmt::print(" {:>20}", "empirical");
  fmt::print("\n");
  auto row = [&](const char* name, auto of_result, std::optional<double> empirical) {
    if (results.empty() && !empirical) return;
    fmt::print("{:<24}", name);
    for (const auto& r : results) fmt::print(" {:>20}", num(of_result(r)));
    if (a.charge) fmt::print(" {:>20}", empirical ? num(*empirical) : "-");
    fmt::print("\n");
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

  if (have_state && (a.wall || a.surface || a.far_field)) {
    // A collapse from Rmax at rest: the Rayleigh time of Rmax and the prolongation factor.
    const RpResult& r = results.front();
    const double t_r = 0.915 * rp.r0 * std::sqrt(rp.rho / (rp.p_ref() - rp.p0));
    fmt::print("\nimage model (Rayleigh-Plesset row): ");
    if (a.wall || a.surface) {
      const double gamma = a.rp.standoff / rp.r0;
      fmt::print("{} at d = {} m, gamma = d / R0 = {}; ", a.wall ? "rigid wall" : "free surface",
                 num(a.rp.standoff), num(gamma));
      fmt::print("Rattray's first order k = 1 {} 0.205/gamma = {}; ", a.wall ? "+" : "-",
                 num(1.0 + (a.wall ? 0.205 : -0.205) / gamma));
    }
    if (a.far_field) fmt::print("P_ref held at {} m; ", num(*a.far_field));
    fmt::print(
        "Rayleigh time T_R = 0.915 R0 sqrt(rho / (P_ref - P0)) = {} s, k = t_min / T_R = {}\n",
        num(t_r), num(r.t_min / t_r));
    if (a.wall || a.surface) {
      // The Rayleigh-Plesset row again (rp may be Keller-Miksis's now), with its history.
      RpParams image = rp;
      image.keller_miksis = false;
      image.boundary = a.rp.boundary;
      image.far_field = a.rp.far_field;
      RpOptions o = a.options;
      o.history = true;
      o.max_step = r.t_min / 20000.0;
      const RpResult h = solve_rayleigh_plesset(image, o);
      const double impulse = image_kelvin_impulse(image, h.history, h.t_min);
      const double unit = rp.r0 * rp.r0 * rp.r0 * std::sqrt(rp.rho * (rp.p_ref() - rp.p0));
      const double gamma = a.rp.standoff / rp.r0;
      fmt::print(
          "Kelvin impulse by t_min (the image's, Blake & Cerone 1982; > 0 towards the boundary): "
          "I = {} N s = {} R0^3 sqrt(rho (P_ref - P0)); Supponen et al. 2016's collapse half "
          "of 4.789 zeta, zeta = 0.195/gamma^2: {}\n",
          num(impulse), num(impulse / unit),
          num((a.wall ? 1.0 : -1.0) * 0.5 * 4.789 * 0.195 / (gamma * gamma)));
    }
  }

  if (!a.csv.empty()) {
    // The run again, keeping its history, with at least 2000 points per period.
    RpOptions o = a.options;
    o.history = true;
    o.max_step = results.back().period / 2000.0;
    write_history(a.csv, solve_rayleigh_plesset(rp, o));
    fmt::print("\nhistory ({}) written to {}\n", heads.back(), a.csv);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  try {
    a = parse_args(argc, argv);
  } catch (const cli::UsageError& e) {
    fmt::print(stderr, "uwx-rp: {}\n", e.what());
    return 2;
  }
  if (!a.print_and_exit.empty()) {
    std::fputs(a.print_and_exit.c_str(), stdout);
    return 0;
  }
  try {
    return run(a);
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "uwx-rp: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "uwx-rp: {}\n", e.what());
    return 1;
  }
}
