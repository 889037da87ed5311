// Mirror walls: positions and velocities of the images near a corner, for free-slip and no-slip
// faces, and the mirrored copy of a vector field (interface normals) onto the images.
#include "bc/mirror_walls.hpp"

#include <gtest/gtest.h>

namespace uwx {

namespace {

struct Images {
  ParticleSet<2> ps;
  std::vector<std::uint32_t> src;
  std::vector<std::uint8_t> axes;
};

Images corner_images(WallType x_wall, WallType y_wall) {
  const Box<2> box{Vec<2>(0, 0), Vec<2>(1, 1)};
  const std::array<WallType, 6> walls{x_wall, x_wall,         y_wall,
                                      y_wall, WallType::none, WallType::none};
  const MirrorWalls<2> mw(box, walls, 0.2);
  Images im;
  im.ps.resize(1);
  im.ps.n_owned = 1;
  im.ps.x[0] = Vec<2>(0.05, 0.1);
  im.ps.v[0] = Vec<2>(1.0, 2.0);
  mw.make_ghosts(im.ps, im.src, &im.axes);
  std::vector<Vec<2>> n{Vec<2>(0.6, 0.8), Vec<2>::Zero(), Vec<2>::Zero(), Vec<2>::Zero()};
  mw.refresh_vectors(n, im.src, im.axes);
  for (int k = 1; k < 4; ++k) {
    im.ps.h[k] = n[k][0];  // stash the mirrored normal for the checks
    im.ps.c[k] = n[k][1];
  }
  return im;
}

}  // namespace

// Images in mask order: across x (1), across y (2), across both (3).
TEST(MirrorWalls, FreeSlipSideNoSlipFloor) {
  const Images im = corner_images(WallType::free_slip, WallType::no_slip);
  ASSERT_EQ(im.ps.size(), 4u);
  EXPECT_EQ(im.ps.x[1], Vec<2>(-0.05, 0.1));
  EXPECT_EQ(im.ps.x[2], Vec<2>(0.05, -0.1));
  EXPECT_EQ(im.ps.x[3], Vec<2>(-0.05, -0.1));
  EXPECT_EQ(im.ps.v[1], Vec<2>(-1.0, 2.0));   // free slip: normal component reversed
  EXPECT_EQ(im.ps.v[2], Vec<2>(-1.0, -2.0));  // no slip: whole velocity reversed
  EXPECT_EQ(im.ps.v[3], Vec<2>(1.0, -2.0));   // the no-slip image of the free-slip image
  EXPECT_EQ(im.axes, (std::vector<std::uint8_t>{1, 2, 3}));
  // Normals: the components along the reflected axes change sign.
  EXPECT_EQ(Vec<2>(im.ps.h[1], im.ps.c[1]), Vec<2>(-0.6, 0.8));
  EXPECT_EQ(Vec<2>(im.ps.h[2], im.ps.c[2]), Vec<2>(0.6, -0.8));
  EXPECT_EQ(Vec<2>(im.ps.h[3], im.ps.c[3]), Vec<2>(-0.6, -0.8));
}

TEST(MirrorWalls, NoSlipCorner) {
  // Both faces no-slip: each edge image has -v; the corner image, the image of an image, has +v
  // (the velocity extended oddly across both walls, as u ~ x y vanishing on both is).
  const Images im = corner_images(WallType::no_slip, WallType::no_slip);
  ASSERT_EQ(im.ps.size(), 4u);
  EXPECT_EQ(im.ps.v[1], Vec<2>(-1.0, -2.0));
  EXPECT_EQ(im.ps.v[2], Vec<2>(-1.0, -2.0));
  EXPECT_EQ(im.ps.v[3], Vec<2>(1.0, 2.0));
}

}  // namespace uwx
