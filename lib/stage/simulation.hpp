#pragma once
// Drives a case from its validated configuration: builds the stage (fresh, or from a checkpoint),
// steps it to the end time, writes fields (HDF5 + XDMF), diagnostics (CSV), checkpoints, progress
// lines and the closing summary.
#include <mpi.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bubble/transition.hpp"
#include "io/case_config.hpp"

namespace uwx {

struct RunOptions {
  std::string out_dir;  ///< output folder (exists; empty of earlier output unless restarting)
  bool progress = true;
  /// Continue from this checkpoint (io/checkpoint.hpp) instead of the initial state: the XDMF
  /// index is re-opened with the outputs the checkpoint records and front.csv is continued.
  std::string restart_file;
  /// On a restart: the text written to <out_dir>/config.resolved.yaml once the checkpoint has been
  /// read (a bad checkpoint changes nothing); empty: the file is left alone.
  std::string resolved_config_text;
  /// Write a checkpoint of the end state (off for the shock stage of an explosion run, whose
  /// bubble stage writes the checkpoints of the run).
  bool final_checkpoint = true;
};

/// One stage's figures in a run (an explosion run has two).
struct StageFigures {
  std::string name;  ///< "shock stage", "bubble stage"
  std::uint64_t particles = 0;
  long steps = 0;             ///< steps of this invocation
  double wall_seconds = 0.0;  ///< of this invocation's steps
  double particle_steps_per_second = 0.0;
  double neighbour_visits_per_second = 0.0;
  int ranks = 1;  ///< the ranks the stage ran on
};

struct RunSummary {
  std::uint64_t particles = 0;
  long first_step = 0;  ///< 0, or the step of the restart checkpoint
  long steps = 0;       ///< steps of the whole run, those before a restart included
  double t_end = 0.0;
  double wall_seconds = 0.0;  ///< of this invocation; the rates below are too
  double particle_steps_per_second = 0.0;
  double neighbour_visits_per_second = 0.0;
  std::uint64_t evaluations = 0;
  std::uint64_t neighbour_visits = 0;
  std::string xmf_path;
  std::string checkpoint;          ///< the last checkpoint written (or restarted from)
  std::string refinement;          ///< refinement on: its splits and merges, in words
  bool stopped_by_signal = false;  ///< SIGTERM/SIGUSR1: checkpointed and stopped before the end
  /// The transition, if it fired (shock stage with transition:, or an explosion run).
  std::optional<bubble::BubbleSizing> transition;
  /// Each stage's figures in the order they ran (rank 0's; empty on the others where a stage
  /// ran on rank 0 alone).
  std::vector<StageFigures> stages;
};

/// Run the case; a bubble-stage case with a charge: section runs the charge's shock stage first
/// (stage/charge_cases.hpp), in the same output folder. Throws ConfigError (a CheckpointError) for
/// a restart checkpoint that cannot be read, StateError for a bad state, std::runtime_error for
/// output failures; all collective.
RunSummary run_case(const CaseConfig& cfg, const RunOptions& opt, MPI_Comm comm);

}  // namespace uwx
