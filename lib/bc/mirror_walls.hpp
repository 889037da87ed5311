#pragma once
// Mirror-particle walls on the faces of the domain box (thesis eqs. 2.31-2.32; Liu & Liu 2003).
// Every owned particle within `range` of a wall face gets an image reflected across that face;
// near an edge or a corner it also gets the images across both (all three) faces, so corners
// are filled. Images are ghosts appended after the owned particles, with the same mass, density,
// volume and pressure as their source. Free-slip: the normal velocity is reversed; no-slip:
// the whole velocity is reversed (the wall velocity is zero).
#include <array>
#include <cstdint>
#include <vector>

#include "core/particles.hpp"
#include "io/case_config.hpp"

namespace uwx {

template <int D>
class MirrorWalls {
 public:
  MirrorWalls(const Box<D>& box, const std::array<WallType, 6>& walls, double range)
      : box_(box), walls_(walls), range_(range) {}

  bool has_wall(int d, int side) const { return walls_[2 * d + side] != WallType::none; }

  /// Append the images of the owned and halo particles; src records each image's source.
  /// Two passes: count the images, grow every array once, then fill them in (the same images in
  /// the same order as appending them one at a time).
  /// `axes`, if given, records for each image the axes it was reflected across (bit d).
  void make_ghosts(ParticleSet<D>& ps, std::vector<std::uint32_t>& src,
                   std::vector<std::uint8_t>* axes = nullptr) const {
    const std::size_t n = ps.size();  // owned and halo particles
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned near = near_faces(ps.x[i], nullptr);
      if (near) count += (std::size_t{1} << __builtin_popcount(near)) - 1;
    }
    src.resize(count);
    if (axes) axes->resize(count);
    ps.resize(n + count);
    std::size_t k = n;
    for (std::size_t i = 0; i < n; ++i) {
      // Per axis: 0 = no image, 1 = image across lo, 2 = image across hi.
      std::array<int, 3> side{0, 0, 0};
      const unsigned near = near_faces(ps.x[i], &side);
      if (!near) continue;
      // Every non-empty subset of the near faces gives one image (up to 2^D - 1).
      for (unsigned mask = 1; mask < (1u << D); ++mask) {
        if (mask & ~near) continue;
        int code = 0, pow3 = 1;
        for (int d = 0; d < D; ++d, pow3 *= 3)
          if (mask & (1u << d)) code += side[d] * pow3;
        ps.copy(i, k);
        for (int d = 0; d < D; ++d) {
          if (!(mask & (1u << d))) continue;
          const double plane = side[d] == 1 ? box_.lo[d] : box_.hi[d];
          ps.x[k][d] = 2.0 * plane - ps.x[k][d];  // thesis eq. 2.31
          if (walls_[2 * d + side[d] - 1] == WallType::no_slip) {
            ps.v[k] = -ps.v[k];
          } else {
            ps.v[k][d] = -ps.v[k][d];  // thesis eq. 2.32
          }
        }
        ps.key[k] = ps.id[i] * 32 + static_cast<std::uint64_t>(code);
        src[k - n] = static_cast<std::uint32_t>(i);
        if (axes) (*axes)[k - n] = static_cast<std::uint8_t>(mask);
        ++k;
      }
    }
  }

  /// Copy the fields the density/EOS pass computed after the ghosts were made (the registry's
  /// refreshed fields) from each source onto its images.
  void refresh(ParticleSet<D>& ps, const std::vector<std::uint32_t>& src) const {
    const std::size_t first = ps.size() - src.size();  // the images are the last ghosts
    for_each_desc(field_group<D, FieldGroup::refreshed>(), [&](const auto& d) {
      auto& a = ps.*d.member;
      for (std::size_t g = 0; g < src.size(); ++g) a[first + g] = a[src[g]];
    });
  }
  /// Copy a vector field (e.g. interface normals) from each source onto its images, mirrored:
  /// the components along the axes an image was reflected across change sign.
  void refresh_vectors(std::vector<Vec<D>>& f, const std::vector<std::uint32_t>& src,
                       const std::vector<std::uint8_t>& axes) const {
    const std::size_t first = f.size() - src.size();
    for (std::size_t g = 0; g < src.size(); ++g) {
      Vec<D> a = f[src[g]];
      for (int d = 0; d < D; ++d)
        if (axes[g] & (1u << d)) a[d] = -a[d];
      f[first + g] = a;
    }
  }

  /// Put back a particle that crossed a wall face (reflect position and normal velocity).
  /// Returns how many were put back.
  std::size_t enforce(ParticleSet<D>& ps) const {
    std::size_t count = 0;
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      for (int d = 0; d < D; ++d) {
        if (has_wall(d, 0) && ps.x[i][d] < box_.lo[d]) {
          ps.x[i][d] = 2.0 * box_.lo[d] - ps.x[i][d];
          ps.v[i][d] = -ps.v[i][d];
          ++count;
        } else if (has_wall(d, 1) && ps.x[i][d] > box_.hi[d]) {
          ps.x[i][d] = 2.0 * box_.hi[d] - ps.x[i][d];
          ps.v[i][d] = -ps.v[i][d];
          ++count;
        }
      }
    return count;
  }

 private:
  /// Bit d set when x is within range of a wall across axis d (of the nearer wall when both
  /// are); side[d], if given, is then 1 for the lo face, 2 for the hi face (0: no image).
  unsigned near_faces(const Vec<D>& x, std::array<int, 3>* side) const {
    unsigned near = 0;
    for (int d = 0; d < D; ++d) {
      const double dlo = x[d] - box_.lo[d], dhi = box_.hi[d] - x[d];
      int s = 0;
      if (has_wall(d, 0) && dlo < range_ && (dlo <= dhi || !has_wall(d, 1)))
        s = 1;
      else if (has_wall(d, 1) && dhi < range_)
        s = 2;
      if (s) near |= 1u << d;
      if (side) (*side)[d] = s;
    }
    return near;
  }

  Box<D> box_;
  std::array<WallType, 6> walls_;
  double range_;
};

}  // namespace uwx
