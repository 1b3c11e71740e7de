// Edge functions and the top-left rule on hand-made cases (docs/conventions.md, step 6).
#include "edges.hpp"

#include <gtest/gtest.h>

namespace shadeproof::reference {
namespace {

// The conventions' example: v0 = (0,0), v1 = (0,256), v2 = (256,0).
TEST(Edges, ConventionsExampleOrientationAndEdges) {
  const SnappedVertex v0{0, 0}, v1{0, 256}, v2{256, 0};
  EXPECT_LT(signed_area(v0, v1, v2), 0);
  EXPECT_TRUE(is_top_left(v0, v1));   // x = 0, going down: left
  EXPECT_TRUE(is_top_left(v2, v0));   // y = 0, going left: top
  EXPECT_FALSE(is_top_left(v1, v2));  // the diagonal: neither
}

TEST(Edges, EdgeFunctionIsExactTwiceTheSignedArea) {
  const SnappedVertex a{-(kGuardBand - 1), -(kGuardBand - 1)}, b{kGuardBand - 1, -(kGuardBand - 1)};
  const SnappedVertex p{0, kGuardBand - 1};
  // (Xb − Xa)(Py − Ya) − (Yb − Ya)(Px − Xa) = (2²⁵ − 2)·(2²⁵ − 2), exactly.
  const std::int64_t side = 2 * (kGuardBand - 1);
  EXPECT_EQ(edge_function(a, b, p), side * side);
}

// A pixel centre exactly on each kind of edge of the square split by its diagonal.
// Square [0, 512]² in snapped units; pixel (0,0) centre (128,128), pixel (1,1) (384,384).
TEST(Edges, CentreOnTopEdgeIsInsideOnBottomEdgeIsNot) {
  // Triangle with a horizontal edge through y = 128 on its top: v0 = (0,128), v1 = (0,640),
  // v2 = (512,128): A < 0, edge 2→0 is top.
  const EdgeSetup below({SnappedVertex{0, 128}, SnappedVertex{0, 640}, SnappedVertex{512, 128}});
  EXPECT_TRUE(below.inside(below.at(pixel_centre(0, 0))));  // (128,128) on the top edge
  // The mirror image: horizontal edge through y = 128 at its bottom: v0 = (0,128),
  // v1 = (512,128), v2 = (512,-384); orient: check A < 0.
  const std::array<SnappedVertex, 3> up{SnappedVertex{0, 128}, SnappedVertex{512, 128},
                                        SnappedVertex{512, -384}};
  ASSERT_LT(signed_area(up[0], up[1], up[2]), 0);
  const EdgeSetup above(up);
  EXPECT_FALSE(above.inside(above.at(pixel_centre(1, 0))));  // (384,128) on the bottom edge
}

TEST(Edges, CentreOnLeftEdgeIsInsideOnRightEdgeIsNot) {
  // Vertical edge x = 128 on the left: v0 = (128,0), v1 = (128,512), v2 = (640,0).
  const std::array<SnappedVertex, 3> right_of{SnappedVertex{128, 0}, SnappedVertex{128, 512},
                                              SnappedVertex{640, 0}};
  ASSERT_LT(signed_area(right_of[0], right_of[1], right_of[2]), 0);
  const EdgeSetup r(right_of);
  EXPECT_TRUE(r.inside(r.at(pixel_centre(0, 0))));  // (128,128) on the left edge
  // Vertical edge x = 128 on the right: v0 = (128,0), v1 = (-384,0), v2 = (128,512).
  const std::array<SnappedVertex, 3> left_of{SnappedVertex{128, 0}, SnappedVertex{-384, 0},
                                             SnappedVertex{128, 512}};
  ASSERT_LT(signed_area(left_of[0], left_of[1], left_of[2]), 0);
  const EdgeSetup l(left_of);
  EXPECT_FALSE(l.inside(l.at(pixel_centre(0, 0))));  // (128,128) on the right edge
  EXPECT_TRUE(l.inside(l.at(pixel_centre(-1, 0))));  // (-128,128) strictly inside
}

// Four triangles around a shared vertex exactly on the pixel centre (128,128): exactly one of
// them covers it.
TEST(Edges, CentreOnSharedVertexIsCoveredExactlyOnce) {
  const SnappedVertex c{128, 128};
  const SnappedVertex n{128, -384}, e{640, 128}, s{128, 640}, w{-384, 128};
  const std::array<std::array<SnappedVertex, 3>, 4> fan{{{c, n, w}, {c, w, s}, {c, s, e}, {c, e, n}}};
  int covering = 0;
  for (auto tri : fan) {
    if (signed_area(tri[0], tri[1], tri[2]) > 0) std::swap(tri[1], tri[2]);
    const EdgeSetup edges(tri);
    covering += edges.inside(edges.at(pixel_centre(0, 0))) ? 1 : 0;
  }
  EXPECT_EQ(covering, 1);
}

}  // namespace
}  // namespace shadeproof::reference
