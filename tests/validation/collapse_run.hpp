#pragma once
// Shared by the collapse validation tests: a case run into a folder, and the time of its
// bubble's volume minimum from the rows (t, volume) of bubble.csv.
#include <mpi.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "stage/simulation.hpp"

namespace uwx {

/// The time of the volume minimum as the vertex of the least-squares parabola through the rows
/// whose radius is within 5 % of the smallest, around row k: at 3 particles across the radius
/// the minimum is a plateau of a few ms, on which the smallest row alone moves by ~2 %.
inline double parabola_vertex(const std::vector<std::pair<double, double>>& rows, std::size_t k) {
  const auto radius = [&](std::size_t j) { return std::cbrt(rows[j].second); };
  std::size_t lo = k, hi = k;
  while (lo > 0 && radius(lo - 1) < 1.05 * radius(k)) --lo;
  while (hi + 1 < rows.size() && radius(hi + 1) < 1.05 * radius(k)) ++hi;
  if (hi - lo < 2) return rows[k].first;
  // Normal equations of v = a + b s + c s^2, s = t - t_k.
  double m[3][4] = {};
  for (std::size_t j = lo; j <= hi; ++j) {
    const double s = rows[j].first - rows[k].first, p[3] = {1.0, s, s * s};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += p[r] * p[c];
      m[r][3] += p[r] * rows[j].second;
    }
  }
  for (int c = 0; c < 3; ++c)  // Gauss-Jordan elimination (the matrix is positive definite)
    for (int r = 0; r < 3; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (int q = c; q < 4; ++q) m[r][q] -= f * m[c][q];
    }
  const double b = m[1][3] / m[1][1], c2 = m[2][3] / m[2][2];
  return c2 > 0 ? rows[k].first - b / (2 * c2) : rows[k].first;
}

/// The case file with the overrides `sets`, run into the folder `out` without progress lines
/// (collective); its configuration.
inline CaseConfig run_case_into(const std::string& file, const std::vector<std::string>& sets,
                                const std::string& out) {
  YamlReader r = YamlReader::from_file(file);
  for (const std::string& s : sets) r.set_override(s);
  const CaseConfig cfg = read_case(r);
  RunOptions opt;
  opt.out_dir = out;
  opt.progress = false;
  run_case(cfg, opt, MPI_COMM_WORLD);
  return cfg;
}

/// The index of the smallest volume among the rows (0 for none).
inline std::size_t smallest_row(const std::vector<std::pair<double, double>>& rows) {
  std::size_t k = 0;
  for (std::size_t j = 1; j < rows.size(); ++j)
    if (rows[j].second < rows[k].second) k = j;
  return k;
}

}  // namespace uwx
