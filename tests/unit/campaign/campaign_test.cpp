// Campaign files and folders (lib/campaign): the runs a product and zip groups give, ranges,
// line-numbered errors for bad campaign files and for a value that makes a bad case, a run's
// state read from its folder, and the figures `collect` takes from a run's tables.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../mpi_temp_dir.hpp"
#include "campaign/campaign_config.hpp"
#include "campaign/collect.hpp"
#include "campaign/expand.hpp"
#include "campaign/run_state.hpp"
#include "campaign/runner.hpp"
#include "campaign/slurm.hpp"
#include "io/config_error.hpp"

namespace uwx::campaign {

namespace {

namespace fs = std::filesystem;

const char* kBase = R"(case: tiny
dimension: 2
domain: {lo: [0.0, 0.0], hi: [1.0, 1.0]}
particles: {spacing: 0.1}
materials:
  water: {phase: liquid, density: 1000, sound_speed: 20}
fill:
  - {material: water, lo: [0.0, 0.0], hi: [1.0, 0.5]}
time: {end: 0.01}
)";

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

/// A campaign file `text` next to the base case in `dir`, read.
CampaignConfig campaign(const fs::path& dir, const std::string& text) {
  write(dir / "base.yaml", kBase);
  write(dir / "c.yaml", text);
  return read_campaign((dir / "c.yaml").string());
}

std::string error_of(const fs::path& dir, const std::string& text) {
  try {
    const CampaignConfig c = campaign(dir, text);
    for (const campaign::Run& r : expand_runs(c)) (void)make_run_case(c, r);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Campaign, AProductVariesTheLastParameterFastestAndAZipGroupTogether) {
  testing::TempDir tmp;
  const CampaignConfig c = campaign(tmp.path(), R"(campaign: sweep
base: base.yaml
parameters:
  particles.spacing: [0.1, 0.05]
  materials.water.sound_speed: [20, 40, 80]
  fill[0].hi: [[1.0, 0.5], [1.0, 0.25], [1.0, 0.75]]
zip: [[materials.water.sound_speed, "fill[0].hi"]]
)");
  const std::vector<campaign::Run> runs = expand_runs(c);
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[0].id, "run_000");
  EXPECT_EQ(runs[0].label(),
            "particles.spacing=0.1 materials.water.sound_speed=20 fill[0].hi=[1.0, 0.5]");
  EXPECT_EQ(runs[4].label(),
            "particles.spacing=0.05 materials.water.sound_speed=40 fill[0].hi=[1.0, 0.25]");
  const RunCase rc = make_run_case(c, runs[4]);
  EXPECT_DOUBLE_EQ(rc.config.spacing, 0.05);
  EXPECT_DOUBLE_EQ(rc.config.materials[0].sound_speed, 40);
  EXPECT_EQ(rc.particles, 20u * 5u);  // 1 m x 0.25 m at 0.05 m
}

TEST(Campaign, ZipPairsTheKthValuesAndRangesCountOrStep) {
  testing::TempDir tmp;
  const CampaignConfig c = campaign(tmp.path(), R"(campaign: z
base: base.yaml
combine: zip
parameters:
  time.cfl: {from: 0.1, to: 0.3, count: 3}
  particles.spacing: {from: 0.05, to: 0.1, step: 0.025}
)");
  const std::vector<campaign::Run> runs = expand_runs(c);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[1].label(), "time.cfl=0.2 particles.spacing=0.075");
  EXPECT_EQ(runs[2].label(), "time.cfl=0.3 particles.spacing=0.1");
}

TEST(Campaign, BadCampaignFilesNameTheLineAndKey) {
  testing::TempDir tmp;
  const auto err = [&](const std::string& t) { return error_of(tmp.path(), t); };
  const auto has = [](const std::string& msg, const std::string& part) {
    return msg.find(part) != std::string::npos;
  };
  const std::string head = "campaign: x\nbase: base.yaml\n";
  // An unknown key, with the line it is on.
  std::string e = err(head + "parameters: {time.cfl: [0.1]}\nrank: 2\n");
  EXPECT_TRUE(has(e, "c.yaml:4: rank")) << e;
  // A value that makes a bad case: the parameter's line and the run.
  e = err(head + "parameters:\n  time.cfl: [0.2, -1]\n");
  EXPECT_TRUE(
      has(e, "c.yaml:4: parameters.time.cfl: run_001 (time.cfl=-1) is not a valid case: time.cfl"))
      << e;
  // A key the case does not have.
  e = err(head + "parameters:\n  time.cfll: [0.2]\n");
  EXPECT_TRUE(has(e, "c.yaml:4: parameters.time.cfll: run_000")) << e;
  e = err(head + "parameters:\n  time.cfl: {from: 0.1, to: 0.2}\n");
  EXPECT_TRUE(has(e, "c.yaml:4: parameters.time.cfl: a range needs exactly one of count and step"))
      << e;
  e = err(head + "combine: zip\nparameters:\n  time.cfl: [0.1, 0.2]\n  particles.spacing: [0.1]\n");
  EXPECT_TRUE(has(e, "c.yaml:6: parameters.particles.spacing: combine: zip needs every parameter"))
      << e;
  e = err(head + "parameters: {time.cfl: [0.1]}\nzip: [[time.cfl, time.end]]\n");
  EXPECT_TRUE(has(e, "c.yaml:4: zip[0]: \"time.end\" is not one of the parameters")) << e;
  e = err("campaign: ../up\nbase: base.yaml\nparameters: {time.cfl: [0.1]}\n");
  EXPECT_TRUE(has(e, "c.yaml:1: campaign: a campaign name is its folder's")) << e;
  e = err("campaign: x\nbase: nowhere.yaml\nparameters: {time.cfl: [0.1]}\n");
  EXPECT_TRUE(has(e, "c.yaml:2: base: no case file")) << e;
  e = err(head + "parameters: {time.cfl: [0.1]}\nslurm: {time: \"1:00:00:00\"}\n");
  EXPECT_TRUE(has(e, "c.yaml:4: slurm.time: expected a time limit as sbatch takes it")) << e;
  e = err(head + "parameters: {time.cfl: [0.1]}\nslurm: {partition: \"a\\n#SBATCH --x\"}\n");
  EXPECT_TRUE(has(e, "c.yaml:4: slurm.partition: expected a Slurm name")) << e;
  e = err(head + "parameters: {case: [a, b]}\n");
  EXPECT_TRUE(has(e, "parameters.case: the case name is the base case's")) << e;
  e = err(head + "parameters: {time.cfl: [0.1]}\nranks: 2\nlocal: {launcher: direct}\n");
  EXPECT_TRUE(has(e, "local.launcher: direct starts one rank")) << e;
  e = err(head + "parameters: {time.cfl: [0.1]}\nranks: 2\nslurm: {launcher: direct}\n");
  EXPECT_TRUE(has(e, "c.yaml:5: slurm.launcher: direct starts one rank")) << e;
}

TEST(Campaign, SlurmTimeLimitsReadAsSbatchReadsThem) {
  EXPECT_EQ(slurm_time_seconds("1"), 60);
  EXPECT_EQ(slurm_time_seconds("10:30"), 630);
  EXPECT_EQ(slurm_time_seconds("02:00:00"), 7200);
  EXPECT_EQ(slurm_time_seconds("1-02"), 93600);
  EXPECT_EQ(slurm_time_seconds("1-00:00:10"), 86410);
  EXPECT_EQ(slurm_time_seconds("1h"), -1);
  EXPECT_EQ(slurm_time_seconds(""), -1);
}

TEST(Campaign, TheFolderHoldsTheRunsAndRefusesAChangedCampaign) {
  testing::TempDir tmp;
  const CampaignConfig c =
      campaign(tmp.path(), "campaign: f\nbase: base.yaml\nparameters: {time.cfl: [0.1, 0.2]}\n");
  const auto runs = expand_runs(c);
  std::vector<RunCase> cases;
  for (const campaign::Run& r : runs) cases.push_back(make_run_case(c, r));
  const fs::path dir = tmp / "out";
  write_campaign_folder(dir, c, runs, cases);
  EXPECT_TRUE(fs::exists(dir / "run_001" / "case.yaml"));
  // The folder's own campaign reads back to the same runs.
  const CampaignConfig back = read_campaign_folder(dir);
  EXPECT_EQ(expand_runs(back).size(), 2u);
  EXPECT_EQ(make_run_case(back, expand_runs(back)[1]).yaml, cases[1].yaml);
  write_campaign_folder(dir, c, runs, cases);  // the same again: kept
  const CampaignConfig other =
      campaign(tmp.path(), "campaign: f\nbase: base.yaml\nparameters: {time.cfl: [0.1, 0.3]}\n");
  std::vector<RunCase> other_cases;
  for (const campaign::Run& r : expand_runs(other)) other_cases.push_back(make_run_case(other, r));
  EXPECT_THROW(write_campaign_folder(dir, other, expand_runs(other), other_cases), ConfigError);
}

TEST(Campaign, ARunsStateComesFromItsFolder) {
  testing::TempDir tmp;
  const fs::path run = tmp / "run_000";
  fs::create_directories(run);
  EXPECT_EQ(read_run_state(run).status, RunStatus::pending);
  const std::string block = "program: uwx\nversion: 0.1.0\ncommit: abc\nranks: 1\n";
  // Killed without a word: no end, no exit line, a checkpoint on disk.
  write(run / "provenance.txt", block);
  write(run / "attempts.log",
        "2026-12-22T10:00:00Z start pid=999999999 host=elsewhere from=fresh\n");
  write(run / "checkpoint_000000010.h5", "");
  RunState s = read_run_state(run);
  EXPECT_EQ(s.status, RunStatus::interrupted);
  EXPECT_EQ(fs::path(s.checkpoint).filename(), "checkpoint_000000010.h5");
  // A live process of this host that is not the run (its number reused): not running.
  write(run / "attempts.log",
        "t start pid=" + std::to_string(::getpid()) + " host=" + host_name() + " from=fresh\n");
  EXPECT_EQ(read_run_state(run).status, RunStatus::interrupted);
  // Stopped by a signal: the checkpoint it names.
  write(run / "checkpoint_000000020.h5", "");
  write(run / "provenance.txt",
        block +
            "end: x\nstatus: stopped by signal\nsteps: 20\nt_end: 0.5\nwall_seconds: 3\n"
            "particle_steps_per_second: 100\ncheckpoint: ./checkpoint_000000020.h5\n");
  write(run / "attempts.log", "t start pid=1 host=elsewhere from=fresh\nt exit 0\n");
  s = read_run_state(run);
  EXPECT_EQ(s.status, RunStatus::interrupted);
  EXPECT_EQ(fs::path(s.checkpoint).filename(), "checkpoint_000000020.h5");
  // Finished after a restart, under another commit.
  std::ofstream(run / "provenance.txt", std::ios::app)
      << "\nprogram: uwx\nversion: 0.1.0\ncommit: def\nend: y\nstatus: finished\nsteps: 40\n"
         "t_end: 1\nwall_seconds: 4\nparticle_steps_per_second: 200\n";
  s = read_run_state(run);
  EXPECT_EQ(s.status, RunStatus::finished);
  EXPECT_EQ(s.invocations, 2);
  EXPECT_EQ(s.steps, 40);
  EXPECT_DOUBLE_EQ(s.wall_seconds, 7);
  EXPECT_EQ(s.versions.size(), 2u);
  // A non-zero exit: failed, with uwx's error line.
  write(run / "provenance.txt", block);
  write(run / "attempts.log", "t start pid=1 host=elsewhere from=fresh\nt exit 3\n");
  write(run / "uwx.log", "[bubble] step 1\nuwx: error: step 7: particle 12 has a NaN density\n");
  s = read_run_state(run);
  EXPECT_EQ(s.status, RunStatus::failed);
  EXPECT_EQ(s.last_error, "uwx: error: step 7: particle 12 has a NaN density");
}

TEST(Campaign, TheNextSegmentRestartsFromTheCheckpointInTheRunsFolder) {
  testing::TempDir tmp;
  CampaignConfig c = campaign(
      tmp.path(), "campaign: f\nbase: base.yaml\nparameters: {time.cfl: [0.1]}\nranks: 3\n");
  RunState s;
  s.status = RunStatus::interrupted;
  s.checkpoint = "/x/run_000/checkpoint_000000020.h5";
  const auto seg = next_segment(c, Launcher::mpirun, "/bin/uwx", s, false);
  ASSERT_TRUE(seg);
  const std::vector<std::string> want{"mpirun",   "-np",       "3",
                                      "/bin/uwx", "case.yaml", "-o",
                                      ".",        "--restart", "checkpoint_000000020.h5"};
  EXPECT_EQ(seg->argv, want);
  s.status = RunStatus::failed;
  EXPECT_FALSE(next_segment(c, Launcher::srun, "/bin/uwx", s, false));
  const auto again = next_segment(c, Launcher::srun, "/bin/uwx", s, true);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->argv.front(), "srun");
  EXPECT_EQ(again->argv.back(), "--overwrite");
  s.status = RunStatus::finished;
  EXPECT_FALSE(next_segment(c, Launcher::direct, "/bin/uwx", s, true));
}

TEST(Campaign, TheJobScriptWarnsTheShellAndRequeues) {
  testing::TempDir tmp;
  const CampaignConfig c = campaign(tmp.path(), R"(campaign: s
base: base.yaml
parameters: {time.cfl: [0.1, 0.2, 0.3, 0.4]}
ranks: 4
slurm: {time: "00:30:00", signal_seconds: 120, partition: batch, max_parallel: 2, sbatch: [--mem=4G]}
)");
  const std::string script = sbatch_script("/c", c, {0, 1, 3}, "/bin/uwx-campaign", "/bin/uwx");
  for (const char* line :
       {"#SBATCH --array=0-1,3%2\n", "#SBATCH --ntasks=4\n", "#SBATCH --time=00:30:00\n",
        "#SBATCH --signal=B:USR1@120\n", "#SBATCH --requeue\n", "#SBATCH --partition=batch\n",
        "#SBATCH --mem=4G\n", "trap 'kill -USR1 \"$task\" 2>/dev/null' USR1\n",
        "'/bin/uwx-campaign' task '/c' \"$SLURM_ARRAY_TASK_ID\" --uwx '/bin/uwx' &\n"})
    EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
}

TEST(Campaign, CollectFindsTheFirstMinimumTheReboundAndTheGaugeFigures) {
  // R(t) = 1 - 0.8 sin(pi t) on [0, 1], then back up to 0.6 by t = 1.3, with noise below delta.
  std::vector<double> t, r;
  for (int k = 0; k <= 130; ++k) {
    const double tk = k / 100.0;
    t.push_back(tk);
    r.push_back((tk <= 1 ? 1 - 0.8 * std::sin(M_PI * tk) : 1 - 0.8 * std::sin(M_PI * tk)) +
                (k % 2 ? 0.005 : -0.005));
  }
  const Extrema e = first_minimum_and_rebound(t, r, 0.02);
  EXPECT_NEAR(e.t_min, 0.5, 0.011);
  EXPECT_NEAR(e.r_min, 0.2, 0.006);
  EXPECT_NEAR(e.t_rebound, 1.3, 1e-12);  // still rising at the end: its last maximum
  // A triangle pulse of 10 Pa over 2 s on 1 Pa: peak 11 Pa, impulse 10 Pa s.
  const GaugeFigures g = gauge_figures({0, 1, 2, 3, 4}, {1, 1, 11, 1, 1});
  EXPECT_DOUBLE_EQ(g.peak, 11);
  EXPECT_DOUBLE_EQ(g.t_peak, 2);
  EXPECT_DOUBLE_EQ(g.impulse, 10);
}

}  // namespace uwx::campaign
