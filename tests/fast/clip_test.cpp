// Near-plane clipping (fast/src/clip.hpp) as docs/conventions.md states it: a crossing edge is
// cut from its inside end, so an edge shared by two triangles is cut at the same point in
// both, and the new vertex keeps its own depth.
#include "clip.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>

namespace shadeproof::fast::detail {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

ClipVertex corner(double x, double y, double w, int c) {
  ClipVertex v{x, y, w, {0, 0, 0}, c};
  v.beta[c] = 1;
  return v;
}

// The vertex the conventions give for edge (inside a, outside b), written out independently.
ClipVertex expected_cut(const ClipVertex& a, const ClipVertex& b, double near_plane) {
  const double s = (near_plane - a.w) / (b.w - a.w);
  ClipVertex v{a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.w + s * (b.w - a.w), {}, -1};
  for (int k = 0; k < 3; ++k) v.beta[k] = a.beta[k] + s * (b.beta[k] - a.beta[k]);
  return v;
}

// The point where `poly` (n vertices) has a made vertex, or null.
const ClipVertex* made_vertex(const ClipVertex* poly, int n, int which) {
  int seen = 0;
  for (int k = 0; k < n; ++k)
    if (poly[k].corner < 0 && seen++ == which) return &poly[k];
  return nullptr;
}

TEST(NearClip, SharedEdgeIsCutAtTheSamePointInBothTriangles) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> coord(-3.0, 3.0), inside(0.1, 50.0), outside(-5.0, 0.1);
  const double near_plane = 0.1;
  int checked = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // Edge P (inside) – Q (outside) in triangle (P, Q, R), walked P→Q, and in (Q, P, R),
    // walked Q→P as the neighbour across PQ walks it. R is inside.
    const ClipVertex P = corner(coord(rng), coord(rng), inside(rng), 0);
    const ClipVertex Q = corner(coord(rng), coord(rng), outside(rng), 1);
    if (!(Q.w < near_plane)) continue;
    const ClipVertex R = corner(coord(rng), coord(rng), inside(rng), 2);
    ClipVertex first[3] = {P, Q, R};
    const ClipVertex second[3] = {Q, P, R};  // the same edge walked the other way round
    ClipVertex out1[4], out2[4];
    const int n1 = clip_near(first, near_plane, out1);
    const int n2 = clip_near(second, near_plane, out2);
    ASSERT_EQ(n1, 4);
    ASSERT_EQ(n2, 4);
    // The cut on PQ is the first made vertex in both: (P, cut PQ, cut RQ, R) and
    // (cut PQ, P, R, cut RQ).
    const ClipVertex* cut1 = made_vertex(out1, n1, 0);
    const ClipVertex* cut2 = made_vertex(out2, n2, 0);
    ASSERT_NE(cut1, nullptr);
    ASSERT_NE(cut2, nullptr);
    const ClipVertex want = expected_cut(P, Q, near_plane);
    for (const ClipVertex* cut : {cut1, cut2}) {
      ASSERT_TRUE(same_bits(cut->x, want.x)) << "trial " << trial;
      ASSERT_TRUE(same_bits(cut->y, want.y)) << "trial " << trial;
      ASSERT_TRUE(same_bits(cut->w, want.w)) << "trial " << trial;
    }
    ASSERT_TRUE(same_bits(cut1->beta[0], want.beta[0]) && same_bits(cut1->beta[1], want.beta[1]));
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(NearClip, KeepsInsideVerticesAndDropsATriangleBehind) {
  const ClipVertex in[3] = {corner(0, 0, 1, 0), corner(1, 0, 2, 1), corner(0, 1, 3, 2)};
  ClipVertex out[4];
  ASSERT_EQ(clip_near(in, 0.5, out), 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(out[k].corner, k);
  const ClipVertex behind[3] = {corner(0, 0, -1, 0), corner(1, 0, -2, 1), corner(0, 1, 0.4, 2)};
  EXPECT_EQ(clip_near(behind, 0.5, out), 0);
}

TEST(NearClip, OneVertexInsideGivesATriangleWithTwoCuts) {
  const ClipVertex in[3] = {corner(0, 0, 2, 0), corner(1, 0, -1, 1), corner(0, 1, -2, 2)};
  ClipVertex out[4];
  ASSERT_EQ(clip_near(in, 0.5, out), 3);
  EXPECT_EQ(out[0].corner, 0);
  for (int k = 1; k < 3; ++k) {
    EXPECT_EQ(out[k].corner, -1);
    EXPECT_NEAR(out[k].w, 0.5, 1e-15);
    EXPECT_NEAR(out[k].beta[0] + out[k].beta[1] + out[k].beta[2], 1.0, 1e-15);
  }
}

}  // namespace
}  // namespace shadeproof::fast::detail
