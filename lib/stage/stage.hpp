#pragma once
// What the run driver (stage/simulation.cpp) sees of a stage: one step at a time, with the
// dimension and the kernel hidden behind a virtual interface (a call per step costs nothing
// measurable), so that the driver is compiled once. make_stage picks the solver of the case
// (stage/stage_adapter.hpp wraps BubbleStage and ShockStage).
#include <mpi.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bubble/transition.hpp"
#include "io/case_config.hpp"
#include "io/checkpoint.hpp"
#include "io/hdf5_writer.hpp"
#include "stage/stage_common.hpp"
#include "stage/table.hpp"
#include "time/dt_control.hpp"

namespace uwx {

class Stage {
 public:
  virtual ~Stage() = default;

  /// The initial state: the lattice, cut among the ranks, and its first evaluation (collective).
  virtual void init() = 0;
  /// Continue from the checkpoint `path` instead (collective); returns its metadata.
  virtual CheckpointMeta restore(const std::string& path) = 0;
  /// One step; returns the dt taken (collective).
  virtual double step() = 0;

  /// The field file of the current state (collective).
  virtual H5Output write_fields(const std::string& path) const = 0;
  /// A checkpoint of the current state with the run loop's `meta` (collective).
  virtual void write_checkpoint(const std::string& path, CheckpointMeta meta) const = 0;
  /// The diagnostics tables of the case, in row order (collective). `out_dir` is the output
  /// folder; `restarted`: the stage was restored.
  virtual std::vector<std::unique_ptr<Table>> tables(const std::string& out_dir,
                                                     bool restarted) = 0;
  /// The sized bubble, once a transition: section has fired.
  virtual std::optional<bubble::BubbleSizing> transition() const = 0;

  virtual double time() const = 0;
  virtual long steps() const = 0;
  virtual const DtLimits& last_dt_limits() const = 0;
  virtual const StageCounters& counters() const = 0;
  virtual const StageTimers& timers() const = 0;
  virtual std::uint64_t global_count() const = 0;
  virtual int ranks() const = 0;
  virtual double h() const = 0;
  virtual int dimension() const = 0;
  virtual const char* kernel_name() const = 0;
  virtual const char* name() const = 0;   ///< "shock stage", "bubble stage"
  virtual const char* label() const = 0;  ///< the progress line's tag
  /// Bytes a halo ghost costs per evaluation: the particle, then the refresh of its fields.
  virtual double halo_bytes_per_ghost() const = 0;
  /// Refinement on: the splits, merges and the merges' kinetic-energy change of this
  /// invocation, in words ("" otherwise).
  virtual std::string refinement_summary() const { return {}; }
};

/// The solver of the case (cfg.stage, cfg.dimension, cfg.kernel).
std::unique_ptr<Stage> make_stage(const CaseConfig& cfg, MPI_Comm comm);

}  // namespace uwx
