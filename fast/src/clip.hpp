// Near-plane clipping of one triangle in view space, before any division (docs/conventions.md,
// "Raster visibility", step 3).
#pragma once

namespace shadeproof::fast::detail {

// A polygon vertex: view-space position (x, y, w = depth) and its barycentric coordinates
// with respect to the original triangle.
struct ClipVertex {
  double x, y, w;
  double beta[3];
  int corner;  // the original vertex it is (β = e_corner), or −1 for a vertex made by clipping
};

// Sutherland–Hodgman against w ≥ near, edges walked v0→v1, v1→v2, v2→v0. A crossing edge adds
// a + s·(b − a), s = (near − w_a)/(w_b − w_a), with a its inside and b its outside end
// whichever way the walk goes, so an edge shared by two triangles (walked in opposite
// directions) is cut at the same point, bit for bit, in both; w is that point's own depth
// a.w + s·(b.w − a.w), not `near` (the two differ by a rounding, and the projection divides
// by w). Barycentrics compose the same way. Returns the vertex count (0, 3 or 4).
inline int clip_near(const ClipVertex in[3], double near_plane, ClipVertex out[4]) {
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const ClipVertex& cur = in[i];
    const ClipVertex& next = in[(i + 1) % 3];
    const bool cur_in = cur.w >= near_plane, next_in = next.w >= near_plane;
    if (cur_in) out[n++] = cur;
    if (cur_in != next_in) {
      const ClipVertex& a = cur_in ? cur : next;
      const ClipVertex& b = cur_in ? next : cur;
      const double s = (near_plane - a.w) / (b.w - a.w);
      ClipVertex& v = out[n++];
      v.x = a.x + s * (b.x - a.x);
      v.y = a.y + s * (b.y - a.y);
      v.w = a.w + s * (b.w - a.w);
      for (int k = 0; k < 3; ++k) v.beta[k] = a.beta[k] + s * (b.beta[k] - a.beta[k]);
      v.corner = -1;
    }
  }
  return n;
}

}  // namespace shadeproof::fast::detail
