// A bad state found on one rank stops every rank with one message: each rank throws the same
// StateError (the worst rank's message, naming it), so none is left waiting in a collective for
// one that stopped, and rank 0 alone reports it. Run on 1 to 4 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <limits>
#include <string>

#include "stage/stage_common.hpp"

namespace uwx {

namespace {

int comm_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int comm_size() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

/// The message every rank throws, or "" if none.
std::string agreed(const std::string& local, double severity) {
  try {
    throw_agreed_state_error(local, severity, MPI_COMM_WORLD);
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}

std::string prefix(int rank) {
  return comm_size() > 1
             ? "rank " + std::to_string(rank) + " of " + std::to_string(comm_size()) + ": "
             : "";
}

}  // namespace

TEST(AgreedStateError, NoProblemThrowsNothing) {
  EXPECT_EQ(agreed("", 0.0), "");
}

TEST(AgreedStateError, OneRanksProblemReachesEveryRank) {
  const int last = comm_size() - 1;
  const std::string local = comm_rank() == last ? "particle id 7 has a non-finite density" : "";
  EXPECT_EQ(agreed(local, 1.0), prefix(last) + "particle id 7 has a non-finite density");
}

TEST(AgreedStateError, TheWorstThenTheLowestRankIsReported) {
  // Every rank finds one; the severities rise to the middle rank, so it is the one reported.
  const int r = comm_rank(), mid = comm_size() / 2;
  const std::string local = "problem on rank " + std::to_string(r);
  EXPECT_EQ(agreed(local, -std::abs(double(r - mid))),
            prefix(mid) + "problem on rank " + std::to_string(mid));
  // Equal severities: the lowest rank.
  EXPECT_EQ(agreed(local, 1.0), prefix(0) + "problem on rank 0");
}

TEST(AgreedStateError, ANanOnOneRankStopsAll) {
  // Four particles a rank, on the rank's own strip of the unit square; one NaN density on the
  // last rank. check_particles throws on every rank with that particle's id.
  const int r = comm_rank(), n = comm_size();
  ParticleSet<2> ps;
  ps.resize(4);
  ps.n_owned = 4;
  for (std::size_t i = 0; i < 4; ++i) {
    ps.id[i] = 4 * static_cast<std::uint64_t>(r) + i;
    ps.x[i] = Vec<2>((r + 0.5) / n, 0.2 * (i + 1));
    ps.rho[i] = 1000.0;
  }
  if (r == n - 1) ps.rho[2] = std::numeric_limits<double>::quiet_NaN();
  const Box<2> domain{Vec<2>(0.0, 0.0), Vec<2>(1.0, 1.0)};
  std::array<WallType, 6> walls;
  walls.fill(WallType::free_slip);
  const MirrorWalls<2> mirror(domain, walls, 0.1);
  std::string what;
  try {
    check_particles(ps, ps.x, domain, mirror, 12, 0.5, MPI_COMM_WORLD);
  } catch (const StateError& e) {
    what = e.what();
  }
  const std::string id = std::to_string(4 * (n - 1) + 2);
  EXPECT_EQ(what.rfind(prefix(n - 1) + "step 12 (t = 0.500000 s): particle id " + id +
                           " has a non-finite density",
                       0),
            0u)
      << what;
}

}  // namespace uwx
