#include "stage/simulation.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "io/checkpoint.hpp"
#include "io/config_error.hpp"
#include "io/csv.hpp"
#include "io/hdf5_writer.hpp"
#include "io/log.hpp"
#include "io/text_file.hpp"
#include "io/xdmf.hpp"
#include "stage/charge_cases.hpp"
#include "stage/rank_zero_run.hpp"
#include "stage/stage.hpp"
#include "stage/stop_signal.hpp"

namespace uwx {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Whether (t0, t1] holds a whole multiple of `every` (a function of the times alone, so a
/// restarted run writes its checkpoints at the same steps as the uninterrupted one).
bool crossed_multiple(double t0, double t1, double every) {
  return std::floor(t1 / every * (1 + 1e-12)) > std::floor(t0 / every * (1 + 1e-12));
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

const char* limiting(const DtLimits& l) {
  const double dt = l.dt();
  return dt == l.acoustic    ? "acoustic"
         : dt == l.force     ? "force"
         : dt == l.capillary ? "capillary"
                             : "viscous";
}

/// When the run loop writes the next field file and diagnostics row (saved in checkpoints).
struct Schedule {
  double next_out = 0.0, next_diag = 0.0;
  double last_out_t = -1.0;
  long out_index = 0;
};

/// The first of interval, 2 interval, ... (summed as the run loop sums them) after time t.
double first_after(double interval, double t) {
  double next = interval;
  while (next <= t * (1 + 1e-9)) next += interval;
  return next;
}

/// The schedule a checkpoint saved; an interval that changed since restarts its sequence.
Schedule resume_schedule(const CheckpointMeta& m, const CaseConfig& cfg) {
  Schedule s;
  s.next_out =
      cfg.output_interval == m.output_interval ? m.next_out : first_after(cfg.output_interval, m.t);
  s.next_diag = cfg.diagnostics_interval == m.diagnostics_interval
                    ? m.next_diag
                    : first_after(cfg.diagnostics_interval, m.t);
  s.last_out_t = m.last_out_t;
  s.out_index = m.out_index;
  return s;
}

/// The run loop's part of a checkpoint's metadata (the stage adds its own state).
CheckpointMeta checkpoint_meta(
    const Schedule& s, const CaseConfig& cfg, const XdmfSeries& series,
    const std::vector<std::pair<std::unique_ptr<Table>, CsvWriter>>& tables) {
  CheckpointMeta m;
  m.next_out = s.next_out;
  m.next_diag = s.next_diag;
  m.output_interval = cfg.output_interval;
  m.diagnostics_interval = cfg.diagnostics_interval;
  m.last_out_t = s.last_out_t;
  m.out_index = s.out_index;
  for (const auto& [table, csv] : tables)
    m.table_bytes[table->file_name()] = csv.bytes();  // rank 0's count is the one written
  m.config_yaml = cfg.resolved_yaml;
  m.xdmf_series = encode_xdmf_steps(series.steps());
  return m;
}

/// A restart into another folder than the checkpoint's: the field files the checkpoint's index
/// lists (`steps`, paths relative to `from_dir`) are hard-linked into `out`, so that the new
/// folder is self-contained (a link costs no space). Returns the folder the steps' paths are now
/// relative to: `out` when every file was linked (or `from_dir` is `out`), else `from_dir`, and
/// then the log says where the earlier files stay.
std::string adopt_field_files(std::vector<XdmfStep>& steps, const std::string& from_dir,
                              const fs::path& out, MPI_Comm comm) {
  std::error_code ec;
  if (steps.empty() || fs::equivalent(fs::path(from_dir.empty() ? "." : from_dir), out, ec))
    return from_dir;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string why;  // rank 0's first failure
  if (rank == 0)
    for (const XdmfStep& st : steps) {
      const fs::path f(st.h5_file);
      const fs::path src = f.is_absolute() ? f : fs::path(from_dir) / f;
      const fs::path dst = out / src.filename();
      if (!fs::exists(src, ec)) continue;  // left out by the resume, with its warning
      if (fs::exists(dst, ec) && fs::equivalent(src, dst, ec)) continue;
      fs::create_hard_link(src, dst, ec);
      if (ec) {
        why = "cannot link " + src.string() + " into " + out.string() + ": " + ec.message();
        break;
      }
    }
  int ok = why.empty() ? 1 : 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) {
    log_line(comm, "uwx: note: the index of this folder lists the " + std::to_string(steps.size()) +
                       " earlier field files in " + from_dir + " by relative path (" + why +
                       "); keep that folder next to this one, or copy them here");
    return from_dir;
  }
  for (XdmfStep& st : steps) st.h5_file = fs::path(st.h5_file).filename().string();
  log_line(comm, "uwx: the " + std::to_string(steps.size()) + " earlier field files of " +
                     from_dir + " are linked into " + out.string() +
                     " (hard links): this folder holds the whole series");
  return out.string();
}

/// Each diagnostics table with its CSV writer, in row order.
using OpenTables = std::vector<std::pair<std::unique_ptr<Table>, CsvWriter>>;

/// Open the stage's tables in `out`: new files, or with a restart's `meta` each cut to the length
/// the checkpoint recorded under its name and continued (collective).
OpenTables open_tables(Stage& stage, const fs::path& out, const CheckpointMeta* meta,
                       MPI_Comm comm) {
  OpenTables tables;
  for (std::unique_ptr<Table>& t : stage.tables(out.string(), meta != nullptr)) {
    const std::string path = (out / t->file_name()).string();
    if (!meta) {
      CsvWriter csv(path, t->columns(), comm);
      tables.emplace_back(std::move(t), std::move(csv));
      continue;
    }
    const auto kept = meta->table_bytes.find(t->file_name());
    CsvWriter csv = CsvWriter::append(path, t->columns(), comm,
                                      kept == meta->table_bytes.end() ? 0 : kept->second);
    t->resumed(path, comm);
    tables.emplace_back(std::move(t), std::move(csv));
  }
  return tables;
}

/// Whether a file name is an unfinished write: a `.tmp` (every output goes to one that is renamed
/// when complete), or a file MPI-IO keeps beside an HDF5 one while it is open
/// (`<name>.h5.tmp-<job>.lock` of Open MPI's lockedfile component, `<name>.h5.tmp.locktest.0`).
bool unfinished_write(const std::string& name) {
  return name.ends_with(".tmp") || name.find(".h5.tmp-") != std::string::npos ||
         name.find(".h5.tmp.") != std::string::npos;
}

/// Rank 0 removes the unfinished writes in `out` that a killed run left, which nothing reads; the
/// files the run rewrites replace theirs, but one it does not reach (a shorter time.end) would
/// stay for ever.
void remove_unfinished_writes(const fs::path& out, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return;
  std::string removed;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec))
    if (unfinished_write(e.path().filename().string()) && e.is_regular_file(ec) &&
        fs::remove(e.path(), ec))
      removed += (removed.empty() ? "" : ", ") + e.path().filename().string();
  if (!removed.empty())
    log_line(comm, "uwx: removed the unfinished writes of an interrupted run: " + removed);
}

/// A restart: the stage from the checkpoint, the schedule, config.resolved.yaml and the XDMF
/// index with the earlier field files (collective). Returns the checkpoint's metadata.
CheckpointMeta resume_run(Stage& stage, XdmfSeries& series, Schedule& sched, const CaseConfig& cfg,
                          const RunOptions& opt, const fs::path& out, MPI_Comm comm) {
  CheckpointMeta meta = stage.restore(opt.restart_file);
  remove_unfinished_writes(out, comm);
  std::vector<XdmfStep> steps;
  try {
    steps = decode_xdmf_steps(meta.xdmf_series);
  } catch (const std::invalid_argument& e) {
    throw CheckpointError("checkpoint '" + opt.restart_file + "': " + e.what());
  }
  sched = resume_schedule(meta, cfg);
  if (!opt.resolved_config_text.empty())
    write_text_file(out / "config.resolved.yaml", opt.resolved_config_text, comm);
  const std::string from_dir = fs::path(opt.restart_file).parent_path().string();
  const std::string recorded_dir = adopt_field_files(steps, from_dir, out, comm);
  const std::size_t left_out = series.resume(std::move(steps), recorded_dir);
  if (left_out > 0)
    log_line(comm, fmt::format("uwx: warning: {} earlier field files recorded in the checkpoint "
                               "are missing; the index lists the others",
                               left_out));
  return meta;
}

/// The progress line: step, time, dt and its limit, the rate since the last line, and the
/// expected time left (to time.end, or to where a table ends the run: time.stop_at: rebound).
std::string progress_line(const Stage& stage, const OpenTables& tables, const CaseConfig& cfg,
                          double dt, double steps_per_s, double sim_rate) {
  std::string eta = format_duration((cfg.t_end - stage.time()) / sim_rate);
  for (const auto& [table, csv] : tables)
    if (const std::optional<double> t_end = table->expected_end()) {
      if (std::isnan(*t_end)) {
        eta.insert(0, "<= ");  // not known yet: at most to time.end
      } else {
        const double left = std::max(0.0, std::min(*t_end, cfg.t_end) - stage.time());
        eta = fmt::format("~{} (rebound)", format_duration(left / sim_rate));
      }
    }
  return fmt::format(
      "{} step {:7}  t = {:.6e} s  dt = {:.3e} s ({})  N = {}  {:.3e} "
      "particle-steps/s  ETA {}",
      stage.label(), stage.steps(), stage.time(), dt, limiting(stage.last_dt_limits()),
      stage.global_count(), steps_per_s * static_cast<double>(stage.global_count()), eta);
}

/// The run's figures (collective), and the log lines of its end: reflected wall crossings, and
/// on several ranks the exchange/compute split and the halo size (per-rank means and maxima).
RunSummary summarise(const Stage& stage, long first_step, double wall_seconds,
                     unsigned long long visits0, MPI_Comm comm) {
  RunSummary s;
  s.particles = stage.global_count();
  s.first_step = first_step;
  s.steps = stage.steps();
  s.t_end = stage.time();
  s.wall_seconds = wall_seconds;
  const double wall = std::max(s.wall_seconds, 1e-9);
  s.particle_steps_per_second = (s.steps - first_step) * static_cast<double>(s.particles) / wall;
  s.evaluations = stage.counters().evaluations;
  unsigned long long visits[2] = {stage.counters().neighbour_visits,
                                  stage.counters().neighbour_visits - visits0};
  unsigned long long total_visits[2] = {0, 0};
  MPI_Allreduce(visits, total_visits, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  s.neighbour_visits = total_visits[0];
  s.neighbour_visits_per_second = total_visits[1] / wall;
  s.refinement = stage.refinement_summary();
  s.transition = stage.transition();
  s.stages.push_back(StageFigures{stage.name(), s.particles, s.steps - first_step, s.wall_seconds,
                                  s.particle_steps_per_second, s.neighbour_visits_per_second,
                                  stage.ranks()});
  unsigned long long counts[3] = {stage.counters().wall_putbacks, stage.counters().migrated, 0};
  unsigned long long totals[3] = {0, 0, 0};
  MPI_Allreduce(counts, totals, 3, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  if (totals[0] > 0)
    log_line(comm, fmt::format("uwx: warning: {} particle crossings of a wall were reflected back",
                               totals[0]));
  if (stage.ranks() > 1) {
    const StageTimers& tm = stage.timers();
    const double evals = std::max<double>(1.0, static_cast<double>(stage.counters().evaluations));
    double local[3] = {tm.exchange_seconds, tm.compute_seconds, tm.halo_ghosts / evals};
    double sum[3], mx[3];
    MPI_Allreduce(local, sum, 3, MPI_DOUBLE, MPI_SUM, comm);
    MPI_Allreduce(local, mx, 3, MPI_DOUBLE, MPI_MAX, comm);
    const int P = stage.ranks();
    log_line(comm, fmt::format("uwx: {} ranks: {} particle migrations, {} rebalances; per rank: "
                               "exchange {:.2f} s (max {:.2f}), compute {:.2f} s (max {:.2f}), "
                               "{:.0f} halo ghosts per evaluation (max {:.0f}, {:.2f} MB received)",
                               P, totals[1], stage.counters().rebalances, sum[0] / P, mx[0],
                               sum[1] / P, mx[1], sum[2] / P, mx[2],
                               sum[2] / P * stage.halo_bytes_per_ghost() * 1e-6));
  }
  return s;
}

RunSummary run_stage(const CaseConfig& cfg, const RunOptions& opt, MPI_Comm comm) {
  const fs::path out(opt.out_dir);
  const StopSignals signals;  // SIGTERM / SIGUSR1: checkpoint and stop (docs/input.md "--restart")
  const bool restart = !opt.restart_file.empty();
  const std::unique_ptr<Stage> stage = make_stage(cfg, comm);
  XdmfSeries series((out / (cfg.name + ".xmf")).string(), comm);
  Schedule sched{cfg.output_interval, cfg.diagnostics_interval};
  OpenTables tables;
  if (restart) {
    const CheckpointMeta meta = resume_run(*stage, series, sched, cfg, opt, out, comm);
    tables = open_tables(*stage, out, &meta, comm);
  } else {
    stage->init();
    tables = open_tables(*stage, out, nullptr, comm);
  }
  const long first_step = stage->steps();
  log_line(comm, fmt::format("uwx: {}: {} particles, {}D, kernel {}, h = {:.4g} m, {}, {} rank(s)",
                             cfg.name, stage->global_count(), stage->dimension(),
                             stage->kernel_name(), stage->h(), stage->name(), stage->ranks()));
  if (restart)
    log_line(comm, fmt::format("uwx: restarted from {}: step {}, t = {:.6g} s", opt.restart_file,
                               first_step, stage->time()));

  auto write_output = [&]() {
    const std::string h5 = (out / fmt::format("{}_{:06}.h5", cfg.name, sched.out_index++)).string();
    series.add_step(stage->time(), h5, stage->write_fields(h5));
    sched.last_out_t = stage->time();
  };
  auto write_diagnostics = [&]() {
    for (auto& [table, csv] : tables) csv.row(table->row());  // collective
  };
  std::string checkpoint = opt.restart_file;
  long ckpt_step = restart ? first_step : -1, ckpt_out_index = restart ? sched.out_index : -1;
  auto last_ckpt_wall = Clock::now();
  auto write_ckpt = [&]() {
    if (stage->steps() == ckpt_step && sched.out_index == ckpt_out_index) return;  // no news
    checkpoint = checkpoint_path(out.string(), stage->steps());
    stage->write_checkpoint(checkpoint, checkpoint_meta(sched, cfg, series, tables));
    prune_checkpoints(out.string(), stage->steps(), cfg.checkpoint_keep, comm);
    ckpt_step = stage->steps();
    ckpt_out_index = sched.out_index;
    last_ckpt_wall = Clock::now();
    if (opt.progress)
      log_line(comm, fmt::format("uwx: step {}: checkpoint {}", ckpt_step, checkpoint));
  };

  if (!restart) {
    write_output();
    write_diagnostics();
  }
  const auto t0 = Clock::now();
  auto last_progress = t0;
  long last_steps = first_step;
  double last_t = stage->time();
  const unsigned long long visits0 = stage->counters().neighbour_visits;
  bool stopped = false, mach_warned = false;
  while (stage->time() < cfg.t_end * (1 - 1e-12) &&
         (cfg.max_steps == 0 || stage->steps() < cfg.max_steps)) {
    const double t_before = stage->time();
    const double dt = stage->step();
    // Weakly compressible SPH holds while |u| << c (Ma <= 0.1 keeps the density within ~1 %,
    // Monaghan 1994); a bubble stage past Ma 0.3 has usually gone unstable (a time step beyond
    // the scheme's limit: no NaN, just a gas at hundreds of m/s) or has too low a sound speed.
    // (The shock stage's limits carry no Mach number: it is compressible.)
    if (!mach_warned && stage->last_dt_limits().mach > 0.3) {
      mach_warned = true;
      log_line(comm, fmt::format("uwx: warning: step {}, t = {:.6g} s: a particle moves at Mach "
                                 "{:.2f} of the largest sound speed; weakly compressible SPH "
                                 "needs Mach <= 0.1: if this is not the flow, lower time.cfl (an "
                                 "unstable step) or raise the sound speeds",
                                 stage->steps(), stage->time(), stage->last_dt_limits().mach));
    }
    bool row_due = false;  // every table is asked (collective)
    for (auto& [table, csv] : tables) row_due = table->row_due() || row_due;
    if (row_due || stage->time() >= sched.next_diag * (1 - 1e-9)) {
      write_diagnostics();
      while (sched.next_diag <= stage->time() * (1 + 1e-9))
        sched.next_diag += cfg.diagnostics_interval;
    }
    if (stage->time() >= sched.next_out * (1 - 1e-9)) {
      write_output();
      while (sched.next_out <= stage->time() * (1 + 1e-9)) sched.next_out += cfg.output_interval;
    }
    // A signal or the wall-clock interval on any rank counts for all (one small reduction).
    int flags[2] = {stop_requested() ? 1 : 0,
                    cfg.checkpoint_wall_seconds > 0 &&
                        seconds_since(last_ckpt_wall) >= cfg.checkpoint_wall_seconds};
    MPI_Allreduce(MPI_IN_PLACE, flags, 2, MPI_INT, MPI_MAX, comm);
    const bool every =
        (cfg.checkpoint_every_steps > 0 && stage->steps() % cfg.checkpoint_every_steps == 0) ||
        (cfg.checkpoint_every_time > 0 &&
         crossed_multiple(t_before, stage->time(), cfg.checkpoint_every_time));
    if (flags[0] || flags[1] || every) write_ckpt();
    if (flags[0]) {
      stopped = true;
      break;
    }
    std::optional<std::string> ended;
    for (auto& [table, csv] : tables)
      if (!ended) ended = table->end_of_run();
    if (ended) {
      log_line(comm, *ended);
      break;
    }
    if (opt.progress && seconds_since(last_progress) >= cfg.progress_seconds) {
      const double wall = seconds_since(last_progress);
      log_line(comm, progress_line(*stage, tables, cfg, dt, (stage->steps() - last_steps) / wall,
                                   (stage->time() - last_t) / wall));
      last_progress = Clock::now();
      last_steps = stage->steps();
      last_t = stage->time();
    }
  }
  if (!stopped) {
    if (sched.last_out_t < stage->time()) write_output();
    if (opt.final_checkpoint) write_ckpt();  // the end state, to continue with a later time.end
  }

  RunSummary s = summarise(*stage, first_step, seconds_since(t0), visits0, comm);
  s.xmf_path = series.path();
  s.checkpoint = checkpoint;
  s.stopped_by_signal = stopped;
  return s;
}

RunSummary run_one(const CaseConfig& cfg, const RunOptions& opt, MPI_Comm comm) {
  return run_stage(cfg, opt, comm);
}

/// On several ranks, the words that say a 1D stage runs on rank 0 alone; else empty.
std::string alone_note(MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1) return "";
  return fmt::format(
      "; on rank 0 alone, the other {} waiting (it is too small to share: its "
      "halo exchange would cost more than its compute)",
      size - 1);
}

/// An explosion run: the charge's shock stage (1D spherical) until the transition, then the
/// bubble stage from the sized bubble, both in the output folder. A restart continues the stage
/// its checkpoint holds: the shock stage's (1D), then the bubble stage from the start; or the
/// bubble stage's, with the bubble sized by the transition.json next to the checkpoint.
RunSummary run_explosion(const CaseConfig& cfg, const RunOptions& opt, MPI_Comm comm) {
  const fs::path out(opt.out_dir);
  const bool restart = !opt.restart_file.empty();
  const bool restart_bubble =
      restart && read_checkpoint_meta(opt.restart_file, comm).dimension == cfg.dimension;
  std::optional<bubble::BubbleSizing> sizing;
  std::vector<StageFigures> shock_figures;
  // charge.bubble_start: transition: the shock stage's state at t*, which the bubble stage maps.
  std::shared_ptr<const bubble::RadialProfile> profile;
  const auto read_profile = [&](const fs::path& dir) {
    if (cfg.charge.start_at_transition)
      profile = std::make_shared<const bubble::RadialProfile>(
          bubble::read_radial_profile((dir / "transition_profile.csv").string(), comm));
  };
  if (restart_bubble) {
    // The sizing the checkpoint's run wrote next to it; a restart into another folder gets a copy.
    const fs::path dir = fs::path(opt.restart_file).parent_path();
    const fs::path from = dir / "transition.json";
    const std::string json = from.string();
    sizing = bubble::read_transition_json(json);
    read_profile(dir);
    std::error_code ec;
    if (!fs::equivalent(from, out / "transition.json", ec)) {
      write_text_file(out / "transition.json", bubble::transition_json(*sizing), comm);
      if (cfg.charge.start_at_transition)
        write_text_file(out / "transition_profile.csv",
                        read_text_file(dir / "transition_profile.csv", comm), comm);
    }
    log_line(comm, fmt::format("uwx: restart in stage 2 of 2, the bubble stage: Rmax = {:.4g} m, "
                               "gas at P(Rmax) = {:.5g} Pa from {}",
                               sizing->r_max_used, sizing->p_at_r_max, json));
  } else {
    const CaseConfig shock = shock_case(cfg);
    log_line(comm, fmt::format("uwx: stage 1 of 2: the shock stage of {:.6g} kg of TNT (radius "
                               "{:.4g} m) at {:g} m depth, 1D spherical ({} shells across the "
                               "charge, out to {:.4g} m), until the transition{}",
                               cfg.charge.mass, charge_radius(cfg.charge.mass),
                               cfg.charge.transition.depth, cfg.charge.shock_shells, shock.hi[0],
                               alone_note(comm)));
    RunOptions shock_opt = opt;
    shock_opt.final_checkpoint = false;
    const RunSummary first =
        run_on_rank_zero(comm, [&](MPI_Comm solo) { return run_one(shock, shock_opt, solo); });
    if (first.stopped_by_signal) return first;
    if (!first.transition)
      throw std::runtime_error(fmt::format(
          "the shock stage of the charge reached t = {:.6g} s without the transition (the "
          "products' pressure never came within {:g} of the K1 law; see {})",
          first.t_end, cfg.charge.transition.tolerance, (out / "transition.csv").string()));
    sizing = first.transition;
    shock_figures = first.stages;
    read_profile(out);
    if (profile)
      log_line(comm, fmt::format("uwx: stage 2 of 2: the bubble stage, because the transition "
                                 "fired at t* = {:.4g} s: from the shock stage's state "
                                 "(transition_profile.csv), a bubble of R0 = {:.4g} m, gas at "
                                 "P0 = {:.5g} Pa on average; its t = 0 is t* after the detonation",
                                 sizing->state.t, sizing->r0, sizing->state.p0));
    else
      log_line(comm, fmt::format("uwx: stage 2 of 2: the bubble stage, because the transition "
                                 "fired at t* = {:.4g} s: a bubble of Rmax = {:.4g} m at rest, gas "
                                 "at P(Rmax) = {:.5g} Pa; its t = 0 is t* + {:.4g} s after the "
                                 "detonation (the time to Rmax)",
                                 sizing->state.t, sizing->r_max_used, sizing->p_at_r_max,
                                 sizing->time_to_r_max()));
  }
  const CaseConfig bubble_case = bubble_case_with(cfg, *sizing, profile);
  RunOptions bubble_opt = opt;
  if (!restart_bubble) bubble_opt.restart_file.clear();  // the bubble stage starts afresh
  RunSummary second = run_one(bubble_case, bubble_opt, comm);
  second.transition = sizing;
  if (!restart_bubble)
    second.stages.insert(second.stages.begin(), shock_figures.begin(), shock_figures.end());
  return second;
}

}  // namespace

RunSummary run_case(const CaseConfig& cfg, const RunOptions& opt, MPI_Comm comm) {
  if (cfg.charge.enabled) return run_explosion(cfg, opt, comm);
  if (cfg.dimension == 1) {
    if (const std::string note = alone_note(comm); !note.empty())
      log_line(comm, "uwx: a 1D case" + note);
    return run_on_rank_zero(comm, [&](MPI_Comm solo) { return run_one(cfg, opt, solo); });
  }
  return run_one(cfg, opt, comm);
}

}  // namespace uwx
