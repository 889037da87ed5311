#pragma once
// The diagnostics tables (stage/table.hpp) a stage S of dimension D can write: front.csv (dam
// front), energy.csv (the shock stage's energy budget), gauges.csv (pressure probes),
// bubble.csv (the bubble's volume, centroid, shape and gas pressure; with time.stop_at:
// rebound it ends the run) and transition.csv (the shock stage's hand-over watch; it ends the
// run when the transition fires and writes transition.json, and in 1D transition_profile.csv).
#include <fmt/core.h>
#include <mpi.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "diag/bubble.hpp"
#include "diag/dam_front.hpp"
#include "diag/gas_state.hpp"
#include "diag/gauges.hpp"
#include "diag/jet.hpp"
#include "diag/rebound.hpp"
#include "diag/transition_profile.hpp"
#include "io/case_config.hpp"
#include "io/csv.hpp"
#include "io/log.hpp"
#include "io/text_file.hpp"
#include "stage/table.hpp"
#include "stage/transition_watch.hpp"

namespace uwx {

/// front.csv: the dam-break front and column height (output.dam_front).
template <int D, class S>
class FrontTable : public Table {
 public:
  FrontTable(const S& s, const CaseConfig& cfg, MPI_Comm comm) : s_(s), cfg_(cfg), comm_(comm) {}
  std::string file_name() const override { return "front.csv"; }
  std::vector<std::string> columns() const override { return {"t", "front", "height"}; }
  std::vector<double> row() override {
    const DamFront f =
        measure_dam_front(s_.particles(), cfg_.lo[0], cfg_.lo[D - 1], 1.5 * cfg_.spacing, comm_);
    return {s_.time(), f.front, f.height};
  }

 private:
  const S& s_;
  const CaseConfig& cfg_;
  MPI_Comm comm_;
};

/// energy.csv: the shock stage's energy budget (output.energy). drift: relative to the
/// chemical energy of the charge (the total at t = 0, when v = 0 and e = 0 everywhere);
/// relative to the total when there is no explosive.
template <class S>
class EnergyTable : public Table {
 public:
  explicit EnergyTable(const S& s) : s_(s) {}
  std::string file_name() const override { return "energy.csv"; }
  std::vector<std::string> columns() const override {
    return {"t", "kinetic", "internal", "chemical_released", "total", "drift"};
  }
  std::vector<double> row() override {
    const auto e = s_.energy();  // collective
    const double ref = e.chemical_total > 0 ? e.chemical_total : 1.0;
    return {s_.time(),           e.kinetic, e.internal,
            e.chemical_released, e.total(), (e.total() - e.chemical_total) / ref};
  }

 private:
  const S& s_;
};

/// bubble_energy.csv: the bubble stage's energy budget (BubbleEnergy); its own name, as an
/// explosion run writes the shock stage's energy.csv into the same folder.
template <class S>
class BubbleEnergyTable : public Table {
 public:
  explicit BubbleEnergyTable(const S& s) : s_(s) {}
  std::string file_name() const override { return "bubble_energy.csv"; }
  std::vector<std::string> columns() const override {
    return {"t",         "liquid_kinetic", "gas_kinetic", "gas_internal", "liquid_compression",
            "potential", "total"};
  }
  std::vector<double> row() override {
    const auto e = s_.energy();  // collective
    return {s_.time(),   e.liquid_kinetic, e.gas_kinetic, e.gas_internal, e.liquid_compression,
            e.potential, e.total()};
  }

 private:
  const S& s_;
};

/// gauges.csv: the pressure at the gauges, at the time of the state they read.
template <class S>
class GaugesTable : public Table {
 public:
  GaugesTable(const S& s, const CaseConfig& cfg) : s_(s) {
    for (const GaugeConfig& g : cfg.gauges) gauges_.push_back({g.name, g.x});
  }
  std::string file_name() const override { return "gauges.csv"; }
  std::vector<std::string> columns() const override {
    std::vector<std::string> c{"t"};
    for (const GaugePoint& g : gauges_) c.push_back(g.name);
    return c;
  }
  std::vector<double> row() override {
    GaugeReading g = s_.read_pressure(gauges_);  // collective
    g.values.insert(g.values.begin(), g.t);
    return g.values;
  }

 private:
  const S& s_;
  std::vector<GaugePoint> gauges_;
};

/// The particle spacing at the bubble's wall: refined along the interface
/// (`refinement.interface`), its level's.
inline double wall_spacing(const CaseConfig& c) {
  const RefineInterface& q = c.refinement.at_interface;
  return q.enabled ? std::ldexp(c.spacing, -q.level) : c.spacing;
}

/// The mirror walls of output.bubble_symmetry as planes.
inline std::vector<MirrorPlane> symmetry_planes(const CaseConfig& c) {
  std::vector<MirrorPlane> planes;
  for (const int face : c.bubble_symmetry)
    planes.push_back({face / 2, face % 2 == 0 ? c.lo[face / 2] : c.hi[face / 2]});
  return planes;
}

/// bubble.csv: the gas region's volume, equivalent radius, centroid, rise velocity,
/// circularity, extent, mean gas pressure and the liquid particles at the cavitation cut-off.
/// With time.stop_at: rebound, the run ends past the bubble's second volume maximum.
template <int D, class S>
class BubbleTable : public Table {
 public:
  using K = typename S::KernelType;
  // The colour field is smoothed at h = 2 dx: the SPH h = 1.2 dx leaves ripples of the
  // particle lattice in the 0.5 contour that add about 1 % to its length. dx is the spacing
  // at the wall: refined along the interface (`refinement.interface`), its level's.
  BubbleTable(const S& s, const CaseConfig& cfg, MPI_Comm comm)
      : s_(s),
        cfg_(cfg),
        comm_(comm),
        dx_(wall_spacing(cfg)),
        colour_kernel_(2.0 * dx_),
        planes_(symmetry_planes(cfg)),
        gas_{cfg.bubble_material} {}
  std::string file_name() const override { return "bubble.csv"; }
  std::vector<std::string> columns() const override {
    std::vector<std::string> c{"t", "volume", "radius_equiv", "x_c"};
    if (D > 1) c.push_back("y_c");
    if (D > 2) c.push_back("z_c");
    for (const char* n : {"v_c", "circularity", "top", "bottom", "mean_gas_pressure", "cavitating"})
      c.push_back(n);
    return c;
  }
  std::vector<double> row() override {
    // Colour-field grid at half the particle spacing.
    const BubbleMetrics b =
        measure_bubble(s_.particles(), colour_kernel_, 0.5 * dx_, comm_, planes_, gas_);
    std::vector<double> r{s_.time(), b.volume, b.radius_equiv};
    for (int d = 0; d < D; ++d) r.push_back(b.centroid[d]);
    for (double x : {b.rise_velocity, b.circularity, b.top, b.bottom}) r.push_back(x);
    r.push_back(measure_gas<D>(s_.particles(), comm_, Geometry::planar, gas_).mean_pressure);
    unsigned long long cut = s_.cavitating_count();  // liquid at the cavitation cut-off
    MPI_Allreduce(MPI_IN_PLACE, &cut, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
    r.push_back(static_cast<double>(cut));
    if (cfg_.stop_at_rebound) rebound_.feed(s_.time(), b.volume);
    return r;
  }
  void resumed(const std::string& path, MPI_Comm comm) override {
    if (cfg_.stop_at_rebound)  // the volumes so far (t, volume: the first two columns)
      for (const auto& [t, v] : read_csv_columns(path, 0, 1, comm)) rebound_.feed(t, v);
  }
  std::optional<std::string> end_of_run() override {
    if (!rebound_.done()) return std::nullopt;
    const ReboundWatch::Point& lo = rebound_.minimum();
    const ReboundWatch::Point& hi = rebound_.rebound_maximum();
    return fmt::format(
        "uwx: step {}: the bubble has passed its second volume maximum "
        "(minimum {:.5g} m^3 at t = {:.5g} s, maximum {:.5g} m^3 at t = {:.5g} s); "
        "the run ends (time.stop_at: rebound)",
        s_.steps(), lo.v, lo.t, hi.v, hi.t);
  }
  /// time.stop_at: rebound: where a symmetric pulsation would have its second maximum (NaN
  /// until the volume rises from its minimum).
  std::optional<double> expected_end() const override {
    if (!cfg_.stop_at_rebound) return std::nullopt;
    return rebound_.expected_rebound_time();
  }

 private:
  const S& s_;
  const CaseConfig& cfg_;
  MPI_Comm comm_;
  double dx_;
  K colour_kernel_;
  std::vector<MirrorPlane> planes_;
  BubbleGas gas_;
  ReboundWatch rebound_;
};

/// jet.csv: the bubble on its axis of symmetry (diag/jet.hpp) with its centroid along the axis,
/// the centroid's velocity and the equivalent radius (output.jet).
template <int D, class S>
class JetTable : public Table {
 public:
  using K = typename S::KernelType;
  // The axis is sampled at a quarter of the finest gas spacing on it (refined or not);
  // measure_bubble draws no contour here, so its kernel is not used.
  JetTable(const S& s, const CaseConfig& cfg, MPI_Comm comm)
      : s_(s),
        comm_(comm),
        no_contour_(1.0),
        gas_{cfg.bubble_material},
        planes_(symmetry_planes(cfg)) {
    axis_ = symmetry_axis<D>(planes_, &through_);
  }
  std::string file_name() const override { return "jet.csv"; }
  std::vector<std::string> columns() const override {
    return {"t",        "pole_lo",  "pole_hi",    "v_lo",         "v_hi",       "gas_on_axis",
            "segments", "centroid", "v_centroid", "radius_equiv", "rho_liquid", "kelvin"};
  }
  std::vector<double> row() override {
    const JetMetrics j =
        measure_jet<D, K>(s_.particles(), planes_, axis_, through_, 0.0, comm_, gas_);
    const BubbleMetrics b = measure_bubble(s_.particles(), no_contour_, 0.0, comm_, planes_, gas_);
    return {s_.time(),
            j.pole_lo,
            j.pole_hi,
            j.v_lo,
            j.v_hi,
            j.gas_on_axis,
            static_cast<double>(j.segments),
            b.centroid[axis_],
            b.velocity[axis_],
            b.radius_equiv,
            j.rho_liquid,
            kelvin_impulse_sphere(j.rho_liquid, b.volume, b.velocity[axis_])};
  }

 private:
  const S& s_;
  MPI_Comm comm_;
  K no_contour_;
  BubbleGas gas_;
  std::vector<MirrorPlane> planes_;
  int axis_ = 0;
  Vec<D> through_ = Vec<D>::Zero();
};

/// transition.csv: the shock stage's hand-over watch (transition:). Its row is due at the step
/// the transition fires; the run then ends, with the sizing in transition.json.
template <int D, class S>
class TransitionTable : public Table {
 public:
  /// `initial`: the particles of the initial state (the charge mass W; a restored state has
  /// moved them).
  TransitionTable(const S& s, const ParticleSet<D>& initial, const CaseConfig& cfg,
                  std::string out_dir, MPI_Comm comm)
      : s_(s),
        watch_(cfg, initial, comm),
        out_dir_(std::move(out_dir)),
        comm_(comm),
        geometry_(D == 1 ? cfg.geometry : Geometry::planar),
        symmetry_(cfg.transition.symmetry) {
    watch_.check(s.time(), s.particles());
    log_line(comm, fmt::format("uwx: transition watch: charge {:.6g} kg (symmetry {:g}) at depth "
                               "{:g} m, K1 = {:.6g}, tolerance {:g}",
                               watch_.charge_mass(), cfg.transition.symmetry, cfg.transition.depth,
                               cfg.transition.k1, cfg.transition.tolerance));
  }
  std::string file_name() const override { return "transition.csv"; }
  std::vector<std::string> columns() const override { return TransitionWatch<D>::columns(); }
  std::vector<double> row() override { return watch_.row(); }
  bool row_due() override { return watch_.check(s_.time(), s_.particles()); }
  std::optional<std::string> end_of_run() override {
    if (!watch_.sizing()) return std::nullopt;
    const bubble::BubbleSizing& b = *watch_.sizing();
    const std::string json = (std::filesystem::path(out_dir_) / "transition.json").string();
    write_text_file(json, bubble::transition_json(b), comm_);
    std::string line = fmt::format("uwx: step {}: {}; the shock stage ends ({})", s_.steps(),
                                   bubble::transition_summary(b), json);
    if constexpr (D == 1) line = fmt::format("{}\n{}", line, write_profile(b));
    return line;
  }
  const std::optional<bubble::BubbleSizing>& sizing() const { return watch_.sizing(); }

 private:
  /// transition_profile.csv (diag/transition_profile.hpp), and the log line of the energy at t*
  /// as fractions of the chemical energy released (collective).
  std::string write_profile(const bubble::BubbleSizing& b) const {
    const std::filesystem::path path = std::filesystem::path(out_dir_) / "transition_profile.csv";
    const bubble::RadialProfile q = transition_profile<D>(s_.particles(), geometry_, comm_);
    write_transition_profile(path.string(), q, comm_);
    const std::array<double, 2> gas = q.energies(true), water = q.energies(false);
    const double chemical = s_.energy().chemical_released;
    const double symmetry = symmetry_;  // the energies are the modelled part's
    const auto pct = [&](double x) { return 100.0 * x / chemical; };
    return fmt::format(
        "uwx: energy at t* of the {:.6g} J released: products {:.1f} % internal + {:.1f} % "
        "kinetic, water {:.1f} % internal + {:.1f} % kinetic (sum {:.2f} %); the bubble energy "
        "at Rmax, P_ref (4/3) pi Rmax^3 = {:.6g} J, is {:.1f} % ({})",
        chemical * symmetry, pct(gas[0]), pct(gas[1]), pct(water[0]), pct(water[1]),
        pct(gas[0] + gas[1] + water[0] + water[1]), bubble_energy(b.r_max_used, b.p_ref),
        100 * bubble_energy(b.r_max_used, b.p_ref) / (chemical * symmetry), path.string());
  }

  const S& s_;
  TransitionWatch<D> watch_;
  std::string out_dir_;
  MPI_Comm comm_;
  Geometry geometry_;
  double symmetry_;
};

}  // namespace uwx
