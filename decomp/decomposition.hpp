#pragma once
// The domain decomposition of one stage: the ORB boxes (decomp/orb.hpp), the halo and the
// migration of particles between boxes, and the load-balance check (docs/architecture.md
// "Parallel decomposition").
// On one rank everything is a no-op: the box is the domain and there are no peers.
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "core/particles.hpp"
#include "decomp/halo.hpp"
#include "decomp/migrate.hpp"
#include "decomp/orb.hpp"

namespace uwx {

template <int D>
class Decomposition {
 public:
  /// `range`: interaction distance plus the largest drift between migrations.
  Decomposition(const Box<D>& domain, double range, double rebalance_threshold, MPI_Comm comm)
      : domain_(domain), range_(range), threshold_(rebalance_threshold), comm_(comm) {
    MPI_Comm_rank(comm, &rank_);
    MPI_Comm_size(comm, &size_);
  }

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Cut the domain for the points of every rank (collective): positions, weights, global ids.
  void partition(const std::vector<Vec<D>>& x, const std::vector<double>& w,
                 const std::vector<std::uint64_t>& id) {
    tree_ = orb_partition_mpi<D>(domain_, x, w, id, comm_);
    halo_.set_boxes(tree_.boxes(), rank_, range_);
    ++partitions_;
  }

  /// Change the halo range (a stage whose support follows a variable h calls it before each
  /// exchange); the boxes stay. Collective only in that every rank must pass the same range.
  void set_range(double range) {
    range_ = range;
    if (partitions_ > 0) halo_.set_boxes(tree_.boxes(), rank_, range_);
  }
  double range() const { return range_; }

  int owner(const Vec<D>& x) const { return tree_.owner(x); }
  const Box<D>& box() const { return tree_.boxes()[rank_]; }
  const std::vector<Box<D>>& boxes() const { return tree_.boxes(); }

  /// Send owned particles that left this rank's box to their new owner (no ghosts in ps).
  std::size_t migrate(ParticleSet<D>& ps) const {
    if (size_ == 1) return 0;
    return uwx::migrate(
        ps, [this](const Vec<D>& x) { return tree_.owner(x); }, comm_);
  }

  /// max/mean of `load` over the ranks (the same value on every rank).
  double imbalance(double load) const { return uwx::imbalance(load, comm_); }
  bool needs_rebalance(double load) const { return size_ > 1 && imbalance(load) > threshold_; }

  Halo<D>& halo() { return halo_; }
  long partitions() const { return partitions_; }

 private:
  Box<D> domain_;
  double range_, threshold_;
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  OrbTree<D> tree_;
  Halo<D> halo_;
  long partitions_ = 0;
};

}  // namespace uwx
