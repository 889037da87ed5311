#pragma once
// Watches the shock stage for the hand-over to the bubble stage (thesis §2.6; docs/theory.md
// "Transition and bubble sizing"): after every step, once the whole charge has detonated, the
// products' volume V and mean pressure p (diag/gas_state.hpp, sums in id order: the same step on
// any rank count) are compared with the K1 law; the first step within the tolerance fires it, and
// bubble::size_bubble gives t*, P0, R0, Rmax and P at Rmax for transition.json.
#include <mpi.h>

#include <cmath>
#include <optional>
#include <vector>

#include "bubble/transition.hpp"
#include "core/particles.hpp"
#include "decomp/ordered_sum.hpp"
#include "diag/gas_state.hpp"
#include "io/case_config.hpp"

namespace uwx {

template <int D>
class TransitionWatch {
 public:
  /// The charge mass W: the explosive materials' particles (times transition.symmetry) at the
  /// start (collective).
  TransitionWatch(const CaseConfig& cfg, const ParticleSet<D>& ps, MPI_Comm comm)
      : cfg_(cfg.transition), comm_(comm), geometry_(D == 1 ? cfg.geometry : Geometry::planar) {
    std::vector<IdValues<1>> mass;
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      if (cfg.materials[ps.mat[i]].eos == EosType::jwl)
        mass.push_back({ps.id[i], {ps.m[i] * shell_measure(geometry_, ps.x[i][0])}});
    w_ = cfg_.symmetry * ordered_sum<1>(std::move(mass), comm)[0];
    constants_.k1 = cfg_.k1;
  }

  double charge_mass() const { return w_; }

  /// After a step at time t (collective): true from the step that meets the criterion on.
  bool check(double t, const ParticleSet<D>& ps) {
    if (sizing_) return true;
    const GasState g = measure_gas<D>(ps, comm_, geometry_);
    unsigned long long unburnt = 0;
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      unburnt += ps.phase[i] == static_cast<std::uint8_t>(Phase::explosive);
    MPI_Allreduce(MPI_IN_PLACE, &unburnt, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
    last_ = {t, cfg_.symmetry * g.volume, g.mean_pressure, std::nan(""), std::nan("")};
    if (!(w_ > 0 && g.volume > 0)) return false;
    last_.law = bubble::k1_law_pressure(w_, last_.volume, constants_);
    last_.error = bubble::k1_law_error(w_, last_.volume, last_.pressure, constants_);
    if (unburnt > 0 || !(last_.error < cfg_.tolerance)) return false;  // thesis §2.6
    bubble::TransitionState s;
    s.t = t;
    s.p0 = last_.pressure;
    s.volume = last_.volume;
    s.w = w_;
    s.depth = cfg_.depth;
    s.error = last_.error;
    bubble::RpParams water;
    water.rho = cfg_.water_density;
    water.p_atm = cfg_.atmospheric_pressure;
    water.g = cfg_.gravity;
    water.c = cfg_.water_sound_speed;
    sizing_ = bubble::size_bubble(s, water, static_cast<bubble::RmaxChoice>(cfg_.rmax), constants_);
    return true;
  }

  /// transition.csv: t, V (whole charge), R = (3V/4π)^(1/3), p, the K1-law pressure, the
  /// relative error (NaN before there are products).
  static std::vector<std::string> columns() {
    return {"t", "volume", "radius", "mean_pressure", "k1_pressure", "error"};
  }
  std::vector<double> row() const {
    return {last_.t,        last_.volume, bubble::sphere_radius(last_.volume),
            last_.pressure, last_.law,    last_.error};
  }
  /// Set once the criterion is met.
  const std::optional<bubble::BubbleSizing>& sizing() const { return sizing_; }

 private:
  struct Last {
    double t = 0, volume = 0, pressure = 0, law = std::nan(""), error = std::nan("");
  };
  TransitionConfig cfg_;
  MPI_Comm comm_;
  Geometry geometry_;
  bubble::BubbleConstants constants_;
  double w_ = 0.0;
  Last last_;
  std::optional<bubble::BubbleSizing> sizing_;
};

}  // namespace uwx
