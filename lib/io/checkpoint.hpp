#pragma once
// Checkpoints (docs/architecture.md "Checkpoints"): one HDF5 file holding the whole state of a run,
// so that it can be continued bitwise identically, on any number of ranks, after a wall-time limit
// or a signal. The file is written collectively with MPI-IO (each rank's owned particles as one
// slab, at the exclusive scan of the counts), under `path + ".tmp"`, and renamed to `path` when
// complete.
//
// Contents: the checkpointed particle fields of the registry (core/particles.hpp) in full
// precision under their registry names (position, velocity N x D float64; the scalars N values
// of their own type), the resolved case as YAML text (config_yaml, N_chars uint8), the record of
// the XDMF series (xdmf_series, uint8 text), the diagnostics tables' lengths (tables, uint8 text:
// a line "<file name> <bytes>" per table) and the scalars of CheckpointMeta as root attributes,
// with a format version and a checksum of the particle data.
#include <mpi.h>

#include <cstdint>
#include <map>
#include <string>

#include "core/particles.hpp"
#include "io/config_error.hpp"

namespace uwx {

/// Version of the file layout; read_checkpoint reads this version only. 3: the particle datasets
/// and the checksum follow the field registry (core/particles.hpp); the tables' lengths are one
/// name -> bytes map.
inline constexpr std::int64_t kCheckpointFormat = 4;

/// A checkpoint that is missing, unreadable, corrupt or of another kind: bad input (exit code 2).
/// The message names the file.
class CheckpointError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

/// Everything in a checkpoint except the particles. write_checkpoint takes the values of rank 0.
struct CheckpointMeta {
  std::int64_t format = kCheckpointFormat;  ///< set by write_checkpoint
  std::int64_t dimension = 0;               ///< set by write_checkpoint
  std::uint64_t global_n = 0;               ///< particles in the file; set by write_checkpoint

  // The stage (BubbleStage::save_state).
  double t = 0.0;         ///< simulated time [s]
  std::int64_t step = 0;  ///< steps taken
  double first_dt = 0.0;  ///< dt of the first step (the dt-collapse guard compares with it)
  double next_dt = 0.0;   ///< position Verlet: dt of the next step (0: none; format >= 2)
  std::uint64_t evaluations = 0, neighbour_visits = 0, wall_putbacks = 0, migrated = 0,
                rebalances = 0;  ///< counters, summed over the ranks where they differ
  /// Refinement since the start of the run (format >= 4): splits, merges and the merges'
  /// kinetic-energy change [J (per m^(3-D))].
  std::uint64_t refine_splits = 0, refine_merges = 0;
  double refine_merge_dke = 0.0;

  // The run loop's output schedule.
  double next_out = 0.0, next_diag = 0.0;  ///< next field output and diagnostics times [s]
  double output_interval = 0.0, diagnostics_interval = 0.0;  ///< what they were stepped by [s]
  double last_out_t = -1.0;                                  ///< time of the last field output [s]
  std::int64_t out_index = 0;                                ///< number of the next field file
  /// Length of each diagnostics table (file name -> bytes) when the checkpoint was written.
  std::map<std::string, std::uint64_t> table_bytes;

  std::string config_yaml;  ///< the resolved case (CaseConfig::resolved_yaml)
  std::string xdmf_series;  ///< encode_xdmf_steps() of the field outputs so far
};

/// A checkpoint as read back: the metadata and this rank's share of the particles.
template <int D>
struct Checkpoint {
  CheckpointMeta meta;
  ParticleSet<D> particles;  ///< a contiguous slice of the file's particles; all owned
};

/// Write the owned particles [0, n_owned) of `ps` of every rank of `comm`, with `meta`, to `path`
/// (collective). Throws std::runtime_error on every rank (naming the file and dataset) on an HDF5
/// or file-system failure, std::invalid_argument when n_owned exceeds an array.
template <int D>
void write_checkpoint(const std::string& path, const ParticleSet<D>& ps, const CheckpointMeta& meta,
                      MPI_Comm comm);

/// Read the metadata only (collective; every rank gets it). CheckpointError on every rank when
/// the file is missing, not a uwx checkpoint, of a later format, or unreadable.
CheckpointMeta read_checkpoint_meta(const std::string& path, MPI_Comm comm);

/// Read a checkpoint written on any number of ranks (collective): rank r of P gets particles
/// [N r / P, N (r + 1) / P) of the file. CheckpointError on every rank as for
/// read_checkpoint_meta, and when the file's dimension is not D or the particle data does not
/// match its checksum.
template <int D>
Checkpoint<D> read_checkpoint(const std::string& path, MPI_Comm comm);

/// `<dir>/checkpoint_<step, 9 digits>.h5`.
std::string checkpoint_path(const std::string& dir, long step);

/// Rank 0 deletes the checkpoints in `dir` beyond the newest `keep` of those with a step up to
/// `step` (ones with a later step, left by an earlier, longer run, are not touched). Collective;
/// returns the number deleted.
std::size_t prune_checkpoints(const std::string& dir, long step, long keep, MPI_Comm comm);

}  // namespace uwx
