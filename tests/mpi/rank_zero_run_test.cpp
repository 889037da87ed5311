// run_on_rank_zero (stage/rank_zero_run.hpp): the body runs on a communicator of rank 0 alone;
// every rank gets its summary (the transition bitwise) and its errors, as the type they were.
#include "stage/rank_zero_run.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <stdexcept>
#include <string>

#include "io/config_error.hpp"
#include "stage/stage_common.hpp"

namespace uwx {

namespace {

int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

}  // namespace

TEST(RankZeroRun, RunsOnRankZeroAloneAndSharesTheSummary) {
  int calls = 0;
  const RunSummary s = run_on_rank_zero(MPI_COMM_WORLD, [&](MPI_Comm solo) {
    int size = 0;
    MPI_Comm_size(solo, &size);
    EXPECT_EQ(size, 1);
    ++calls;
    RunSummary r;
    r.particles = 4000;
    r.steps = 1433;
    r.t_end = 1.0 / 3.0;
    r.checkpoint = "out/checkpoint_000001433.h5";
    r.xmf_path = "out/case_shock.xmf";
    bubble::BubbleSizing b;
    b.state.t = 1.234567890123e-4;
    b.r_max_used = 0.5340;
    b.choice = bubble::RmaxChoice::mean;
    r.transition = b;
    return r;
  });
  EXPECT_EQ(calls, world_rank() == 0 ? 1 : 0);
  EXPECT_EQ(s.particles, 4000u);
  EXPECT_EQ(s.steps, 1433);
  EXPECT_EQ(s.t_end, 1.0 / 3.0);
  EXPECT_FALSE(s.stopped_by_signal);
  EXPECT_EQ(s.checkpoint, "out/checkpoint_000001433.h5");
  EXPECT_EQ(s.xmf_path, "out/case_shock.xmf");
  ASSERT_TRUE(s.transition.has_value());
  EXPECT_EQ(s.transition->state.t, 1.234567890123e-4);
  EXPECT_EQ(s.transition->r_max_used, 0.5340);
  EXPECT_EQ(s.transition->choice, bubble::RmaxChoice::mean);
}

TEST(RankZeroRun, NoTransitionStaysNone) {
  const RunSummary s = run_on_rank_zero(MPI_COMM_WORLD, [](MPI_Comm) {
    RunSummary r;
    r.stopped_by_signal = true;
    return r;
  });
  EXPECT_TRUE(s.stopped_by_signal);
  EXPECT_FALSE(s.transition.has_value());
}

TEST(RankZeroRun, AStateErrorIsThrownOnEveryRank) {
  try {
    run_on_rank_zero(MPI_COMM_WORLD,
                     [](MPI_Comm) -> RunSummary { throw StateError("particle id 7 is NaN"); });
    ADD_FAILURE() << "no exception";
  } catch (const StateError& e) {
    EXPECT_STREQ(e.what(), "particle id 7 is NaN");
  }
}

TEST(RankZeroRun, AConfigErrorIsThrownOnEveryRank) {
  try {
    run_on_rank_zero(MPI_COMM_WORLD,
                     [](MPI_Comm) -> RunSummary { throw ConfigError("bad checkpoint"); });
    ADD_FAILURE() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "bad checkpoint");
  }
}

TEST(RankZeroRun, OtherErrorsAreRuntimeErrorsOnEveryRank) {
  try {
    run_on_rank_zero(MPI_COMM_WORLD,
                     [](MPI_Comm) -> RunSummary { throw std::runtime_error("disk full"); });
    ADD_FAILURE() << "no exception";
  } catch (const ConfigError&) {
    ADD_FAILURE() << "not a ConfigError";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk full");
  }
}

}  // namespace uwx
