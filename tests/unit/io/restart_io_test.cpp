// The pieces of a restart besides the checkpoint file: the XDMF series re-opened from its step
// record, front.csv continued (cut back to the checkpoint's length, header kept), and the
// comparison of a checkpoint's case with the case of the restart.
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "../mpi_temp_dir.hpp"
#include "io/case_config.hpp"
#include "io/config_error.hpp"
#include "io/csv.hpp"
#include "io/hdf5_writer.hpp"
#include "io/xdmf.hpp"

namespace uwx {
namespace {

namespace fs = std::filesystem;

using testing::comm_rank;
using testing::comm_size;
using testing::TempDir;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Three outputs of 5 particles in dir/a, indexed by dir/a/run.xmf; returns the series' steps.
std::vector<XdmfStep> three_outputs(const fs::path& dir) {
  ParticleSet<2> ps;
  if (comm_rank() == 0) {
    ps.resize(5);
    for (std::size_t i = 0; i < 5; ++i) ps.id[i] = i;
    ps.n_owned = 5;
  }
  XdmfSeries series((dir / "a" / "run.xmf").string(), MPI_COMM_WORLD);
  const double times[3] = {0.0, 0.1, 0.30000000000000004};
  for (int k = 0; k < 3; ++k) {
    const std::string h5 = (dir / "a" / ("run_00000" + std::to_string(k) + ".h5")).string();
    series.add_step(times[k], h5, write_fields_h5<2>(h5, ps, times[k], k, MPI_COMM_WORLD));
  }
  return series.steps();
}

TEST(XdmfSeries, StepRecordRoundTrip) {
  std::vector<XdmfStep> steps(2);
  steps[0] = {1.0 / 3.0, "odd\tname,with:all%of\nthem.h5", {7, "position", "connectivity", {}}};
  steps[1] = {
      2e-300, "b.h5", {3, "g", "t", {{"velocity", 3, ElemType::f64}, {"x:y", 1, ElemType::u8}}}};
  const std::vector<XdmfStep> back = decode_xdmf_steps(encode_xdmf_steps(steps));
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back[k].time, steps[k].time);  // exact
    EXPECT_EQ(back[k].h5_file, steps[k].h5_file);
    EXPECT_EQ(back[k].content.global_n, steps[k].content.global_n);
    EXPECT_EQ(back[k].content.geometry, steps[k].content.geometry);
    EXPECT_EQ(back[k].content.topology, steps[k].content.topology);
    ASSERT_EQ(back[k].content.attributes.size(), steps[k].content.attributes.size());
    for (std::size_t a = 0; a < back[k].content.attributes.size(); ++a) {
      EXPECT_EQ(back[k].content.attributes[a].name, steps[k].content.attributes[a].name);
      EXPECT_EQ(back[k].content.attributes[a].ncomp, steps[k].content.attributes[a].ncomp);
      EXPECT_EQ(back[k].content.attributes[a].type, steps[k].content.attributes[a].type);
    }
  }
  EXPECT_TRUE(decode_xdmf_steps("").empty());
  EXPECT_THROW(decode_xdmf_steps("0.1\ta.h5\n"), std::invalid_argument);
  EXPECT_THROW(decode_xdmf_steps("x\ta.h5\t1\tg\tt\t\n"), std::invalid_argument);
}

TEST(XdmfSeries, ResumeRelistsTheRecordedSteps) {
  TempDir dir{"a", "b"};
  const std::vector<XdmfStep> steps = three_outputs(dir.path());
  const std::string record = encode_xdmf_steps(steps);
  const std::string before = read_file(dir.path() / "a" / "run.xmf");

  // The same index again, then continued.
  XdmfSeries again((dir.path() / "a" / "run.xmf").string(), MPI_COMM_WORLD);
  EXPECT_EQ(again.resume(decode_xdmf_steps(record), (dir.path() / "a").string()), 0u);
  if (comm_rank() == 0) {
    EXPECT_EQ(read_file(dir.path() / "a" / "run.xmf"), before);
  }
  EXPECT_THROW(again.add_step(0.2, (dir.path() / "a" / "run_000000.h5").string(), {}),
               std::invalid_argument);
  again.add_step(0.5, (dir.path() / "a" / "run_000000.h5").string(), steps[0].content);
  EXPECT_EQ(again.steps().size(), 4u);

  // An index in another folder refers to the recorded files from there.
  XdmfSeries other((dir.path() / "b" / "run.xmf").string(), MPI_COMM_WORLD);
  other.resume(decode_xdmf_steps(record), (dir.path() / "a").string());
  ASSERT_EQ(other.steps().size(), 3u);
  EXPECT_EQ(other.steps()[1].h5_file, "../a/run_000001.h5");

  // A recorded file that has gone is left out: the index only lists files that exist.
  MPI_Barrier(MPI_COMM_WORLD);
  if (comm_rank() == 0) fs::remove(dir.path() / "a" / "run_000001.h5");
  MPI_Barrier(MPI_COMM_WORLD);
  XdmfSeries gap((dir.path() / "a" / "run.xmf").string(), MPI_COMM_WORLD);
  EXPECT_EQ(gap.resume(decode_xdmf_steps(record), (dir.path() / "a").string()), 1u);
  ASSERT_EQ(gap.steps().size(), 2u);
  EXPECT_EQ(gap.steps()[1].time, 0.30000000000000004);
  if (comm_rank() == 0) {
    EXPECT_EQ(read_file(dir.path() / "a" / "run.xmf").find("run_000001.h5"), std::string::npos);
  }
}

TEST(XdmfCsvWriter, AppendCutsBackAndKeepsTheHeader) {
  TempDir dir{"a", "b"};
  const std::string p = (dir.path() / "front.csv").string();
  std::uint64_t at_checkpoint = 0;
  {
    CsvWriter csv(p, {"t", "front"}, MPI_COMM_WORLD);
    csv.row({0, 0.5});
    csv.row({0.1, 0.6});
    at_checkpoint = csv.bytes();
    csv.row({0.2, 0.7});  // written after the checkpoint: goes on the restart
  }
  if (comm_rank() == 0) {
    EXPECT_EQ(at_checkpoint, std::string("t,front\n0,0.5\n0.1,0.6\n").size());
  }
  MPI_Bcast(&at_checkpoint, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  {
    CsvWriter csv = CsvWriter::append(p, {"t", "front"}, MPI_COMM_WORLD, at_checkpoint);
    csv.row({0.2, 0.75});
    if (comm_rank() == 0) {
      EXPECT_EQ(csv.bytes(), fs::file_size(p));
    }
  }
  if (comm_rank() == 0) {
    EXPECT_EQ(read_file(p), "t,front\n0,0.5\n0.1,0.6\n0.2,0.75\n");
  }

  // Another header, or a file shorter than recorded: refused on every rank, naming the file.
  try {
    CsvWriter::append(p, {"t", "height"}, MPI_COMM_WORLD, at_checkpoint);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
  EXPECT_THROW(CsvWriter::append(p, {"t", "front"}, MPI_COMM_WORLD, 1 << 20), std::runtime_error);

  // A missing file (a restart into a new folder) starts a new table.
  const std::string fresh = (dir.path() / "b" / "front.csv").string();
  CsvWriter::append(fresh, {"t", "front"}, MPI_COMM_WORLD, at_checkpoint).row({1, 2});
  if (comm_rank() == 0) {
    EXPECT_EQ(read_file(fresh), "t,front\n1,2\n");
  }
}

const char* kResolved = R"(case: c
dimension: 2
materials:
  water: {density: 1000, sound_speed: 40}
  air: {density: 1.2, sound_speed: 40}
fill:
  - {material: water, lo: [0, 0], hi: [1, 1]}
time: {end: 1, cfl: 0.25, max_steps: 0}
output: {interval: 0.1}
checkpoint: {every: off, keep: 2}
)";

std::string difference(const std::string& now) {
  return restart_difference(kResolved, YAML::Load(now));
}

std::string edited(const std::string& from, const std::string& to) {
  std::string s = kResolved;
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(RestartConfig, RunLengthOutputAndCheckpointKeysMayChange) {
  EXPECT_EQ(difference(kResolved), "");
  EXPECT_EQ(difference(edited("end: 1,", "end: 2.5,")), "");
  EXPECT_EQ(difference(edited("max_steps: 0", "max_steps: 100")), "");
  EXPECT_EQ(
      difference(edited("output: {interval: 0.1}", "output: {interval: 0.2, dam_front: true}")),
      "");
  EXPECT_EQ(difference(edited("every: off, keep: 2", "wall_seconds: 60")), "");
  EXPECT_EQ(difference(edited("cfl: 0.25", "cfl: 0.250")), "");  // the same number
}

TEST(RestartConfig, NamesTheFirstDifferingKey) {
  EXPECT_EQ(difference(edited("cfl: 0.25", "cfl: 0.3")), "time.cfl (0.25 then, 0.3 now)");
  EXPECT_EQ(difference(edited("density: 1000", "density: 999")),
            "materials.water.density (1000 then, 999 now)");
  EXPECT_EQ(difference(edited("hi: [1, 1]", "hi: [1, 2]")), "fill[0].hi[1] (1 then, 2 now)");
  EXPECT_EQ(difference(edited("case: c", "case: d")), "case (c then, d now)");
  EXPECT_EQ(difference(edited(", cfl: 0.25", "")), "time.cfl (0.25 then, missing now)");
  EXPECT_EQ(difference(edited("dimension: 2\n", "dimension: 2\nphysics: {}\n")),
            "physics (missing then, a map now)");
  EXPECT_NE(
      difference(edited("  - {material: water, lo: [0, 0], hi: [1, 1]}\n",
                        "  - {material: water, lo: [0, 0], hi: [1, 1]}\n  - {material: air}\n"))
          .find("fill ("),
      std::string::npos);
  // The order of the materials is their index.
  EXPECT_NE(difference(edited("  water: {density: 1000, sound_speed: 40}\n  air: {density: 1.2, "
                              "sound_speed: 40}",
                              "  air: {density: 1.2, sound_speed: 40}\n  water: {density: 1000, "
                              "sound_speed: 40}"))
                .find("materials (the order"),
            std::string::npos);
  EXPECT_THROW(restart_difference("a: [", YAML::Load(kResolved)), ConfigError);
}

}  // namespace
}  // namespace uwx
