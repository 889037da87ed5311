#pragma once
// StageAdapter<D, S>: a solver S (BubbleStage, ShockStage) of dimension D behind the run
// driver's interface (stage/stage.hpp), with its checkpoint I/O and its diagnostics tables.
// Instantiated in stage_adapter_<D>d.cpp, one file per dimension (they compile in parallel).
#include <fmt/format.h>
#include <mpi.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "decomp/particle_pack.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_writer.hpp"
#include "kernel/kernel.hpp"
#include "stage/bubble_stage.hpp"
#include "stage/shock_stage.hpp"
#include "stage/stage.hpp"
#include "stage/tables.hpp"

namespace uwx {

template <int D, class S>
class StageAdapter final : public Stage {
 public:
  StageAdapter(const CaseConfig& cfg, MPI_Comm comm) : cfg_(cfg), comm_(comm), s_(cfg, comm) {}

  void init() override {
    s_.init_particles();
    s_.evaluate();  // pressure and density of the initial state, for the first output
  }

  CheckpointMeta restore(const std::string& path) override {
    Checkpoint<D> ck = read_checkpoint<D>(path, comm_);
    StageState st;
    st.t = ck.meta.t;
    st.step = ck.meta.step;
    st.first_dt = ck.meta.first_dt;
    st.next_dt = ck.meta.next_dt;
    st.counters = {ck.meta.evaluations, ck.meta.neighbour_visits, ck.meta.wall_putbacks,
                   ck.meta.migrated, ck.meta.rebalances};
    s_.restore_state(std::move(ck.particles), st);
    if constexpr (requires { s_.refinement_counts(); })
      s_.set_refinement_counts(
          {ck.meta.refine_splits, ck.meta.refine_merges, ck.meta.refine_merge_dke});
    return std::move(ck.meta);
  }

  double step() override { return s_.step(); }

  H5Output write_fields(const std::string& path) const override {
    return write_fields_h5(path, s_.particles(), s_.time(), s_.steps(), comm_, s_.output_fields(),
                           s_.requested_outputs());
  }

  void write_checkpoint(const std::string& path, CheckpointMeta meta) const override {
    const StageState st = s_.save_state();  // collective
    meta.t = st.t;
    meta.step = st.step;
    meta.first_dt = st.first_dt;
    meta.next_dt = st.next_dt;
    meta.evaluations = st.counters.evaluations;
    meta.neighbour_visits = st.counters.neighbour_visits;
    meta.wall_putbacks = st.counters.wall_putbacks;
    meta.migrated = st.counters.migrated;
    meta.rebalances = st.counters.rebalances;
    if constexpr (requires { s_.refinement_counts(); }) {
      const auto& c = s_.refinement_counts();  // the same on every rank
      meta.refine_splits = c.splits;
      meta.refine_merges = c.merges;
      meta.refine_merge_dke = c.merge_dke;
    }
    uwx::write_checkpoint<D>(path, s_.particles(), meta, comm_);
  }

  std::vector<std::unique_ptr<Table>> tables(const std::string& out_dir, bool restarted) override {
    std::vector<std::unique_ptr<Table>> t;
    constexpr bool shock = requires(const S& s) {
      s.energy().chemical_total;
    };
    if constexpr (shock) {
      if (cfg_.transition.enabled) {
        std::unique_ptr<TransitionTable<D, S>> watch;
        if (restarted) {
          S fresh(cfg_, comm_);
          fresh.init_particles();
          watch =
              std::make_unique<TransitionTable<D, S>>(s_, fresh.particles(), cfg_, out_dir, comm_);
        } else {
          watch = std::make_unique<TransitionTable<D, S>>(s_, s_.particles(), cfg_, out_dir, comm_);
        }
        transition_ = watch.get();
        t.push_back(std::move(watch));
      }
    }
    if (!cfg_.gauges.empty()) t.push_back(std::make_unique<GaugesTable<S>>(s_, cfg_));
    if constexpr (shock) {
      if (cfg_.energy_csv) t.push_back(std::make_unique<EnergyTable<S>>(s_));
    } else {
      if (cfg_.energy_csv) t.push_back(std::make_unique<BubbleEnergyTable<S>>(s_));
      if (cfg_.dam_front) t.push_back(std::make_unique<FrontTable<D, S>>(s_, cfg_, comm_));
    }
    if (cfg_.bubble) t.push_back(std::make_unique<BubbleTable<D, S>>(s_, cfg_, comm_));
    if constexpr (!shock) {
      if (cfg_.jet) t.push_back(std::make_unique<JetTable<D, S>>(s_, cfg_, comm_));
    }
    return t;
  }

  std::optional<bubble::BubbleSizing> transition() const override {
    if (!transition_) return std::nullopt;
    return transition_->sizing();
  }

  double time() const override { return s_.time(); }
  long steps() const override { return s_.steps(); }
  const DtLimits& last_dt_limits() const override { return s_.last_dt_limits(); }
  const StageCounters& counters() const override { return s_.counters(); }
  const StageTimers& timers() const override { return s_.timers(); }
  std::uint64_t global_count() const override { return s_.global_count(); }
  int ranks() const override { return s_.decomposition().size(); }
  double h() const override { return s_.h(); }
  int dimension() const override { return D; }
  const char* kernel_name() const override { return S::KernelType::name; }
  std::string refinement_summary() const override {
    if constexpr (requires { s_.refinement_counts(); }) {
      if (!s_.variable_h()) return {};
      const auto& c = s_.refinement_counts();
      return fmt::format("{} splits, {} merges (their kinetic-energy change {:+.3e} J{})", c.splits,
                         c.merges, c.merge_dke,
                         D == 3   ? ""
                         : D == 2 ? "/m"
                                  : "/m^2");
    }
    return {};
  }
  const char* name() const override { return S::stage_name; }
  const char* label() const override { return S::stage_label; }
  double halo_bytes_per_ghost() const override {
    return sizeof(PackedParticle<D>) + packed_bytes<decltype(kRefreshedFields<D>)>();
  }

 private:
  const CaseConfig& cfg_;
  MPI_Comm comm_;
  S s_;
  const TransitionTable<D, S>* transition_ = nullptr;
};

/// The solver of the case in D dimensions (instantiated in stage_adapter_<D>d.cpp).
template <int D>
std::unique_ptr<Stage> make_stage_in(const CaseConfig& cfg, MPI_Comm comm) {
  return with_kernel<D>(cfg.kernel, [&](auto k) -> std::unique_ptr<Stage> {
    using K = decltype(k);
    if (cfg.stage == StageKind::shock)
      return std::make_unique<StageAdapter<D, ShockStage<D, K>>>(cfg, comm);
    return std::make_unique<StageAdapter<D, BubbleStage<D, K>>>(cfg, comm);
  });
}
extern template std::unique_ptr<Stage> make_stage_in<1>(const CaseConfig&, MPI_Comm);
extern template std::unique_ptr<Stage> make_stage_in<2>(const CaseConfig&, MPI_Comm);
extern template std::unique_ptr<Stage> make_stage_in<3>(const CaseConfig&, MPI_Comm);

}  // namespace uwx
