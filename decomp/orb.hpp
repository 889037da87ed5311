#pragma once
// Orthogonal recursive bisection (docs/architecture.md "Parallel decomposition"): the domain is
// cut along the longest axis of the current box at the weighted median, the rank set split
// n/2 : n - n/2 and the weight in the same proportion, for any rank count. The boxes tile the
// domain exactly: children share the cut coordinate, the lo child is [lo, cut) and the hi child
// [cut, hi] along the cut axis (a point on a cut belongs to the hi side; points on the domain's
// hi faces to the boxes touching them).
//
// Rules that make the result a pure function of the point set (not of its order or its spread
// over ranks):
//  - candidates are sorted by (coordinate, id if given, weight, input index); the weight
//    sequence along the cut axis, and so the cut, does not depend on the input order;
//  - the cut leaves the first k sorted points below it, k chosen among the gaps between distinct
//    coordinates (and the two ends) to bring their weight nearest to W * n_lo / n, ties to the
//    smaller k (the hi side has at least as many ranks, so it takes the excess);
//  - the cut lies strictly inside the box, at the fraction n_lo / n of the chosen gap (the gap
//    is (previous point, next point], with the box faces standing in at the ends), so an empty
//    box is cut at its proportional coordinate and no box has zero width;
//  - a box whose points all have zero weight is split by count; one with no points by geometry;
//  - if all the box's points (two or more) lie on one plane across the longest axis, the longest
//    axis along which they spread is cut instead (otherwise half the ranks would get nothing);
//  - points outside the domain (or NaN) are ignored: they add no weight and own no box.
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace uwx {

/// The ORB cuts as a binary tree: owner() is O(log P), boxes()[r] is rank r's box.
template <int D>
class OrbTree {
 public:
  /// Cut `domain` for `nranks` ranks (>= 1). `w` empty means unit weights, else one finite
  /// weight >= 0 per point; `ids` (optional, one per point) break ties of equal coordinates.
  /// Throws std::invalid_argument on bad input.
  void build(const Box<D>& domain, const std::vector<Vec<D>>& x, const std::vector<double>& w,
             int nranks, const std::vector<std::uint64_t>* ids = nullptr);

  /// The rank whose box holds x, -1 outside the domain (or before build()).
  int owner(const Vec<D>& x) const;

  const std::vector<Box<D>>& boxes() const { return boxes_; }
  const Box<D>& domain() const { return domain_; }
  int nranks() const { return static_cast<int>(boxes_.size()); }

 private:
  struct Node {
    int axis = -1;  // -1: a leaf
    double cut = 0.0;
    int lo = -1, hi = -1;  // children (node indices), or rank in `lo` for a leaf
  };
  std::vector<Node> nodes_;
  std::vector<Box<D>> boxes_;
  Box<D> domain_;
  struct Builder;  // the recursion (orb.cpp)
};

/// The boxes of OrbTree::build (boxes[r] for rank r).
template <int D>
std::vector<Box<D>> orb_partition(const Box<D>& domain, const std::vector<Vec<D>>& x,
                                  const std::vector<double>& w, int nranks,
                                  const std::vector<std::uint64_t>* ids = nullptr);

/// Owner of x among boxes that tile a domain (the bounding box of them all), with the half-open
/// convention above; -1 outside. O(P); OrbTree::owner gives the same answer in O(log P).
template <int D>
int owner_of(const std::vector<Box<D>>& boxes, const Vec<D>& x);

/// Collective: the same tree on every rank of `comm`, one box per rank, for the particles of all
/// ranks (`w_local` empty: unit weights; `id_local` one global id per particle). Gathers every
/// position, weight and id on every rank (MPI_Allgatherv) and runs the serial build, so it equals
/// OrbTree::build on the gathered points bit for bit; memory (D + 2) * 8 bytes per particle per
/// rank, fine up to a few million particles. Bad input on any rank throws on every rank; so does a
/// domain that differs between ranks.
template <int D>
OrbTree<D> orb_partition_mpi(const Box<D>& domain, const std::vector<Vec<D>>& x_local,
                             const std::vector<double>& w_local,
                             const std::vector<std::uint64_t>& id_local, MPI_Comm comm);

/// Collective: max / mean of `local_load` over the ranks (1 when all loads are zero); the same
/// value on every rank (the loads are gathered and reduced in rank order).
double imbalance(double local_load, MPI_Comm comm);

}  // namespace uwx
