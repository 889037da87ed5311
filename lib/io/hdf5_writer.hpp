#pragma once
// Parallel HDF5 output of particle fields: one file per output time, written collectively with
// the MPI-IO driver. Each rank writes its owned particles as one contiguous slab; ghosts are never
// written. The file is written under `path + ".tmp"` and renamed to `path` once complete; a
// failed write (a full disk) removes the .tmp (hdf5::write_whole_file).
#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/particles.hpp"

namespace uwx {

/// Element type of a dataset, as stored in the file (native byte order).
enum class ElemType : std::uint8_t { f64, i32, i64, u8, u64 };

/// One dataset of an output file: `name` is the dataset path below "/" (no leading slash),
/// `ncomp` the number of components per particle (1: shape N, otherwise N x ncomp).
struct DatasetInfo {
  std::string name;
  int ncomp = 1;
  ElemType type = ElemType::f64;
};

/// What one call of write_fields_h5 put into the file; XdmfSeries turns it into an index.
struct H5Output {
  std::uint64_t global_n = 0;             ///< particles in the file (sum of owned counts)
  std::string geometry = "position";      ///< N x 3 float64 point coordinates
  std::string topology = "connectivity";  ///< N int64 point indices 0..N-1 (Polyvertex cells)
  std::vector<DatasetInfo> attributes;    ///< per-particle fields, in file order
};

/// Extra per-particle scalar fields (name, one value per owned particle).
using ExtraFields = std::vector<std::pair<std::string, std::vector<double>>>;

/// Write the owned particles of `ps` to the HDF5 file `path`, collectively over `comm` (every rank
/// of `comm` must call it, with the same time, step and extra field names, in the same order).
///
/// Datasets: the registry's fields with FieldOutput::always (core/particles.hpp), in its order
/// and their own type: position (N x 3 float64, padded with zeros for D < 3), velocity (N x 3
/// float64), pressure, density, mass, volume = mass/density (N float64), phase (N uint8), id
/// (N uint64); rank (N int32, the writer), connectivity (N int64, 0..N-1, the XDMF Polyvertex
/// topology); the FieldOutput::on_request fields named in `requested` (N float64, registry
/// order); then each extra field (N float64). Root attributes: time (float64), step (int64),
/// dimension (int32). Particles appear rank by rank: rank r's slab starts at the sum of the owned
/// counts of ranks < r. Throws std::runtime_error (naming file and dataset) on any HDF5 or
/// file-system failure and std::invalid_argument on inconsistent input; both are raised on every
/// rank when detected before the file is created.
template <int D>
H5Output write_fields_h5(const std::string& path, const ParticleSet<D>& ps, double time, long step,
                         MPI_Comm comm, const ExtraFields& extra = {},
                         const std::vector<std::string>& requested = {});

/// Collectively create dataset `name` in the open file `file` with global shape global_n (x ncomp
/// when ncomp > 1) and element type `type` (an HDF5 native type, used in memory and in the file),
/// and write this rank's `local_n` rows from `data` at row `offset` with a collective transfer.
/// Ranks with local_n == 0 take part with an empty selection (data may then be null). The ranks
/// of `comm` (the file's) agree on the transfer: when it fails on one (its slab did not fit on
/// the disk), all throw std::runtime_error with that rank's message, together.
void write_dataset(hid_t file, const std::string& name, std::uint64_t global_n,
                   std::uint64_t offset, std::uint64_t local_n, int ncomp, hid_t type,
                   const void* data, MPI_Comm comm);

}  // namespace uwx
