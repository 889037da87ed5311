// XdmfSeries (time-series index over write_fields_h5 files) and CsvWriter.
#include "io/xdmf.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../mpi_temp_dir.hpp"
#include "io/csv.hpp"
#include "io/hdf5_writer.hpp"

namespace uwx {
namespace {

namespace fs = std::filesystem;

using testing::comm_rank;
using testing::comm_size;
using testing::TempDir;

/// `n` particles over all ranks (ids 0..n-1 dealt round robin), plus ghosts on every rank.
template <int D>
ParticleSet<D> make_particles(std::uint64_t n) {
  ParticleSet<D> ps;
  for (std::uint64_t k = static_cast<std::uint64_t>(comm_rank()); k < n;
       k += static_cast<std::uint64_t>(comm_size())) {
    const std::size_t i = ps.size();
    ps.resize(i + 1);
    for (int d = 0; d < D; ++d) ps.x[i][d] = double(k) + 0.1 * d;
    ps.p[i] = double(k);
    ps.rho[i] = 1000.0;
    ps.id[i] = k;
  }
  ps.n_owned = ps.size();
  ps.resize(ps.size() + 3);
  return ps;
}

ExtraFields energy_of(const ParticleSet<2>& ps) {
  return {{"energy", std::vector<double>(ps.n_owned, 1.5)}};
}

// ---- A tiny XML reader: enough to check the index the way a reader walks it. ----

struct Tag {
  std::string name;
  std::map<std::string, std::string> attrs;
  bool closing = false;
  bool self_closing = false;
  std::string text;  ///< character data up to the next tag, trimmed
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::vector<Tag> parse_tags(const std::string& xml) {
  std::vector<Tag> tags;
  const std::regex attr_re(R"(([A-Za-z_][\w:.-]*)\s*=\s*"([^"]*)\")");
  std::size_t pos = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) break;
    const std::string body = xml.substr(pos + 1, end - pos - 1);
    const std::size_t next = xml.find('<', end);
    pos = end + 1;
    if (body.empty() || body[0] == '?' || body[0] == '!') continue;
    Tag t;
    t.closing = body[0] == '/';
    t.self_closing = body.back() == '/';
    const std::string inner = body.substr(t.closing ? 1 : 0);
    t.name = inner.substr(0, inner.find_first_of(" \t\r\n/"));
    for (std::sregex_iterator it(inner.begin(), inner.end(), attr_re), e; it != e; ++it)
      t.attrs[(*it)[1]] = (*it)[2];
    t.text = trim(xml.substr(end + 1, (next == std::string::npos ? xml.size() : next) - end - 1));
    tags.push_back(t);
  }
  return tags;
}

/// Every element closed in order, one root <Xdmf>.
void expect_well_formed(const std::vector<Tag>& tags) {
  std::vector<std::string> stack;
  int roots = 0;
  for (const Tag& t : tags) {
    if (t.closing) {
      ASSERT_FALSE(stack.empty()) << "stray </" << t.name << ">";
      ASSERT_EQ(stack.back(), t.name) << "mismatched </" << t.name << ">";
      stack.pop_back();
      continue;
    }
    if (stack.empty()) {
      ++roots;
      EXPECT_EQ(t.name, "Xdmf");
    }
    if (!t.self_closing) stack.push_back(t.name);
  }
  EXPECT_TRUE(stack.empty()) << "unclosed <" << (stack.empty() ? "" : stack.back()) << ">";
  EXPECT_EQ(roots, 1);
}

/// Attribute `key` of `t`, or "" when absent.
std::string attr(const Tag& t, const std::string& key) {
  const auto it = t.attrs.find(key);
  return it == t.attrs.end() ? "" : it->second;
}

std::vector<hsize_t> parse_dims(const std::string& s) {
  std::vector<hsize_t> dims;
  std::istringstream in(s);
  for (hsize_t d; in >> d;) dims.push_back(d);
  return dims;
}

/// The DataItem's "file:/dataset" exists, relative to `folder`, with its Dimensions and a type
/// that its NumberType/Precision describe.
void expect_data_item_matches_file(const Tag& item, const fs::path& folder) {
  const std::string ref = item.text;
  const std::size_t colon = ref.find(":/");
  ASSERT_NE(colon, std::string::npos) << "not a file:/dataset reference: " << ref;
  EXPECT_EQ(attr(item, "Format"), "HDF");
  const fs::path file = folder / ref.substr(0, colon);
  const std::string dataset = ref.substr(colon + 1);
  ASSERT_TRUE(fs::exists(file)) << file;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0) << file;
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << ref;
  if (d >= 0) {
    const hid_t space = H5Dget_space(d);
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    EXPECT_EQ(dims, parse_dims(attr(item, "Dimensions"))) << ref;
    const hid_t type = H5Dget_type(d);
    const std::string nt = attr(item, "NumberType");
    EXPECT_EQ(H5Tget_class(type), nt == "Float" ? H5T_FLOAT : H5T_INTEGER) << ref;
    EXPECT_EQ(H5Tget_size(type), std::stoul(attr(item, "Precision"))) << ref;
    if (nt == "UChar" || nt == "UInt") {
      EXPECT_EQ(H5Tget_sign(type), H5T_SGN_NONE) << ref;
    }
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(d);
  }
  H5Fclose(f);
}

struct GridSummary {
  double time = std::nan("");
  std::uint64_t n = 0;
  std::set<std::string> attributes;
};

/// Check the index structure and every reference; returns what each time step holds.
std::vector<GridSummary> check_index(const fs::path& xmf) {
  std::ifstream in(xmf);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::vector<Tag> tags = parse_tags(ss.str());
  expect_well_formed(tags);

  std::vector<GridSummary> grids;
  int collections = 0;
  for (const Tag& t : tags) {
    if (t.closing) continue;
    if (t.name == "Xdmf") {
      EXPECT_EQ(attr(t, "Version"), "3.0");
    } else if (t.name == "Grid" && attr(t, "GridType") == "Collection") {
      ++collections;
      EXPECT_EQ(attr(t, "CollectionType"), "Temporal");
    } else if (t.name == "Grid") {
      EXPECT_EQ(attr(t, "GridType"), "Uniform");
      grids.emplace_back();
    } else if (grids.empty()) {
      if (t.name != "Domain") ADD_FAILURE() << "<" << t.name << "> outside a time step";
    } else if (t.name == "Time") {
      grids.back().time = std::stod(attr(t, "Value"));
    } else if (t.name == "Topology") {
      EXPECT_EQ(attr(t, "TopologyType"), "Polyvertex");
      EXPECT_EQ(attr(t, "NodesPerElement"), "1");
      grids.back().n = std::stoull(attr(t, "NumberOfElements"));
    } else if (t.name == "Geometry") {
      EXPECT_EQ(attr(t, "GeometryType"), "XYZ");
    } else if (t.name == "Attribute") {
      EXPECT_EQ(attr(t, "Center"), "Node");
      grids.back().attributes.insert(attr(t, "Name"));
    } else if (t.name == "DataItem") {
      expect_data_item_matches_file(t, xmf.parent_path());
      const auto dims = parse_dims(attr(t, "Dimensions"));
      EXPECT_FALSE(dims.empty());
      if (!dims.empty()) {
        EXPECT_EQ(dims[0], grids.back().n);
      }
    }
  }
  EXPECT_EQ(collections, 1);
  return grids;
}

template <int D>
void check_series(const std::vector<double>& times) {
  TempDir dir{"h5"};
  const fs::path xmf = dir.path() / "run.xmf";
  XdmfSeries series(xmf.string(), MPI_COMM_WORLD);
  for (std::size_t s = 0; s < times.size(); ++s) {
    const std::uint64_t n = 37 + s;
    const ParticleSet<D> ps = make_particles<D>(n);
    ExtraFields extra;
    if constexpr (D == 2) extra = energy_of(ps);
    const std::string h5 = (dir.path() / "h5" / ("out_" + std::to_string(s) + ".h5")).string();
    const H5Output out = write_fields_h5<D>(h5, ps, times[s], long(s), MPI_COMM_WORLD, extra);
    series.add_step(times[s], h5, out);
    EXPECT_EQ(series.steps().size(), s + 1);
    EXPECT_EQ(series.steps().back().h5_file, "h5/out_" + std::to_string(s) + ".h5");
    if (comm_rank() == 0) {
      EXPECT_FALSE(fs::exists(xmf.string() + ".tmp"));
      const std::vector<GridSummary> grids = check_index(xmf);
      ASSERT_EQ(grids.size(), s + 1) << "index not rewritten after step " << s;
      std::set<std::string> want{"velocity", "pressure", "density", "mass",
                                 "volume",   "phase",    "id",      "rank"};
      if (D == 2) want.insert("energy");
      for (std::size_t k = 0; k <= s; ++k) {
        EXPECT_EQ(grids[k].time, times[k]);
        EXPECT_EQ(grids[k].n, 37 + k);
        EXPECT_EQ(grids[k].attributes, want);
        if (k > 0) {
          EXPECT_LT(grids[k - 1].time, grids[k].time);
        }
      }
    }
  }
}

TEST(XdmfSeries, TimeSeries2D) {
  check_series<2>({0.0, 0.5, 1.25e-3 + 1.0});
}

TEST(XdmfSeries, TimeSeries3D) {
  check_series<3>({0.1, 0.2});
}

TEST(XdmfSeries, TimesMustIncrease) {
  TempDir dir{"h5"};
  XdmfSeries series((dir.path() / "t.xmf").string(), MPI_COMM_WORLD);
  H5Output content;
  content.global_n = 0;
  series.add_step(1.0, (dir.path() / "a.h5").string(), content);
  EXPECT_THROW(series.add_step(1.0, (dir.path() / "b.h5").string(), content),
               std::invalid_argument);
  EXPECT_THROW(series.add_step(0.5, (dir.path() / "b.h5").string(), content),
               std::invalid_argument);
  EXPECT_EQ(series.steps().size(), 1u);
}

TEST(XdmfSeries, DescribesTypesForParaView) {
  H5Output content;
  content.global_n = 5;
  content.attributes = {{"phase", 1, ElemType::u8},
                        {"id", 1, ElemType::u64},
                        {"rank", 1, ElemType::i32},
                        {"velocity", 3, ElemType::f64}};
  XdmfSeries series("unused.xmf", MPI_COMM_WORLD);
  // Not added: xml() of an unwritten series still renders (empty collection).
  EXPECT_NE(series.xml().find("CollectionType=\"Temporal\""), std::string::npos);
  TempDir dir{"h5"};
  XdmfSeries s2((dir.path() / "x.xmf").string(), MPI_COMM_WORLD);
  s2.add_step(0.0, (dir.path() / "f&g.h5").string(), content);
  const std::string x = s2.xml();
  EXPECT_NE(x.find(R"(NumberType="UChar" Precision="1" Format="HDF">f&amp;g.h5:/phase<)"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find(R"(NumberType="Int" Precision="8" Format="HDF">f&amp;g.h5:/id<)"),
            std::string::npos);
  EXPECT_NE(x.find(R"(NumberType="Int" Precision="4" Format="HDF">f&amp;g.h5:/rank<)"),
            std::string::npos);
  EXPECT_NE(x.find(R"(<Attribute Name="velocity" AttributeType="Vector" Center="Node">)"),
            std::string::npos);
  EXPECT_NE(x.find(R"(Dimensions="5 3")"), std::string::npos);
}

// ---- CsvWriter ----

std::vector<std::string> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST(XdmfCsvWriter, HeaderAndExactRows) {
  TempDir dir{"h5"};
  const fs::path p = dir.path() / "diag.csv";
  const double third = 1.0 / 3.0;
  {
    CsvWriter csv(p.string(), {"t", "energy", "p_max"}, MPI_COMM_WORLD);
    csv.row({0.1, 1e-300, -2.5});
    if (comm_rank() == 0) {  // flushed after each row: readable while the writer is open
      EXPECT_EQ(read_lines(p).size(), 2u);
    }
    csv.row({third, std::numeric_limits<double>::infinity(), std::nan("")});
    EXPECT_THROW(csv.row({1.0}), std::invalid_argument);
  }
  if (comm_rank() != 0) return;
  const std::vector<std::string> lines = read_lines(p);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t,energy,p_max");
  EXPECT_EQ(lines[1], "0.1,1e-300,-2.5");
  std::vector<double> row;
  std::istringstream in(lines[2]);
  for (std::string cell; std::getline(in, cell, ',');)
    row.push_back(std::strtod(cell.c_str(), nullptr));
  ASSERT_EQ(row.size(), 3u);
  EXPECT_EQ(row[0], third);  // bit-exact round trip
  EXPECT_TRUE(std::isinf(row[1]));
  EXPECT_TRUE(std::isnan(row[2]));
}

TEST(XdmfCsvWriter, ErrorsNameTheFile) {
  TempDir dir{"h5"};
  const std::string bad = (dir.path() / "missing" / "d.csv").string();
  try {
    CsvWriter csv(bad, {"t"}, MPI_COMM_WORLD);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  EXPECT_THROW(CsvWriter((dir.path() / "c.csv").string(), {"a,b"}, MPI_COMM_WORLD),
               std::invalid_argument);
  EXPECT_THROW(CsvWriter((dir.path() / "c.csv").string(), {}, MPI_COMM_WORLD),
               std::invalid_argument);
}

TEST(XdmfCsvWriter, WholeTable) {
  TempDir dir{"h5"};
  const fs::path p = dir.path() / "table.csv";
  write_csv(p.string(), {"x", "y"}, {{1, 2}, {3, 4.5}}, MPI_COMM_WORLD);
  if (comm_rank() == 0) {
    EXPECT_EQ(read_lines(p), (std::vector<std::string>{"x,y", "1,2", "3,4.5"}));
  }
}

}  // namespace
}  // namespace uwx
