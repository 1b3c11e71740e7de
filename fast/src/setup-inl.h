// Triangle set-up of a batch of triangles, SIMD across the triangles (one per double lane):
// the same computation as triangle_setup.cpp's scalar path for a triangle with no vertex
// behind the near plane — cull, zero area, orientation (A < 0), pixel box, top-left flags and
// the perspective weights q_i = (E_jk/A)/w_i — each step exact or one correctly rounded
// division, so every target gives the scalar path's bits. The snapped corners are integers
// below 2^25 in magnitude (the guard band), so their differences, the doubled area and the
// edge planes' coefficients (below 2^51) are exact in double, and the pixel box is a floor of
// an exact quotient by 256. The results are the records' words per lane (SetupBatch); the
// caller writes the records of the lanes that produce a triangle.
#if defined(SHADEPROOF_FAST_SETUP_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SHADEPROOF_FAST_SETUP_INL_H_
#undef SHADEPROOF_FAST_SETUP_INL_H_
#else
#define SHADEPROOF_FAST_SETUP_INL_H_
#endif

#include "frame.hpp"
#include "hwy/highway.h"
#include "kernels-inl.h"

#include <cstddef>
#include <cstdint>
#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace shadeproof::fast::HWY_NAMESPACE {

// Sets up triangles [first, first + n) of `draw` (n ≤ kSetupBatch), whose vertices are
// projected[tri[k]]: lane k of `out` is triangle first + k.
inline void SetUpBatch(const detail::Frame& f, std::uint32_t draw_index,
                       const detail::ProjectedVertex* projected, std::uint32_t first, int n,
                       detail::SetupBatch& out) {
  using detail::kSetupBatch;
  const detail::Draw& draw = f.draws[draw_index];
  const auto& triangles = draw.object->mesh.triangles;
  const hn::ScalableTag<double> dd;
  const hn::RebindToSigned<decltype(dd)> di;
  const std::size_t N = hn::Lanes(dd);
  static_assert(kSetupBatch % 8 == 0, "a batch is whole vectors on every target");

  // Byte offsets of each corner's projected vertex; lanes past n repeat the batch's first
  // triangle (their results are masked off).
  alignas(64) std::int64_t offset[3][kSetupBatch];
  for (int k = 0; k < kSetupBatch; ++k) {
    const auto& tri = triangles[first + static_cast<std::uint32_t>(k < n ? k : 0)];
    for (int c = 0; c < 3; ++c)
      offset[c][k] = static_cast<std::int64_t>(tri[c]) *
                     static_cast<std::int64_t>(sizeof(detail::ProjectedVertex));
  }
  const auto* bytes = reinterpret_cast<const char*>(projected);
  const auto* w_base =
      reinterpret_cast<const double*>(bytes + offsetof(detail::ProjectedVertex, w));
  const auto* xy_base =
      reinterpret_cast<const std::int64_t*>(bytes + offsetof(detail::ProjectedVertex, X));
  const auto* flag_base =
      reinterpret_cast<const std::int64_t*>(bytes + offsetof(detail::ProjectedVertex, behind));
  static_assert(offsetof(detail::ProjectedVertex, Y) == offsetof(detail::ProjectedVertex, X) + 4 &&
                offsetof(detail::ProjectedVertex, outside) ==
                    offsetof(detail::ProjectedVertex, behind) + 1 &&
                sizeof(detail::ProjectedVertex) >= offsetof(detail::ProjectedVertex, behind) + 8);

  const bool cull_back = draw.object->cull == model::Cull::back;
  const bool cull_front = draw.object->cull == model::Cull::front;
  const auto zero = hn::Zero(dd);
  const auto inv256 = hn::Set(dd, 1.0 / 256);
  const auto c127 = hn::Set(dd, 127.0), c128 = hn::Set(dd, 128.0), c256 = hn::Set(dd, 256.0);
  const auto last_x = hn::Set(dd, f.width - 1.0), last_y = hn::Set(dd, f.height - 1.0);
  const auto low32 = hn::Set(di, std::int64_t{0xffffffff});
  const auto pack = [&](hn::Vec<decltype(di)> lo, hn::Vec<decltype(di)> hi) {  // lo | hi << 32
    return hn::Or(hn::And(lo, low32), hn::ShiftLeft<32>(hi));
  };
  const auto to_int = [&](hn::Vec<decltype(dd)> v) { return hn::ConvertTo(di, v); };

  out.clipped = out.emitted = out.swapped = 0;
  out.culled = out.zero_area = out.dropped = 0;
  for (std::size_t j = 0; j < static_cast<std::size_t>(kSetupBatch); j += N) {
    const auto valid =
        hn::FirstN(dd, n > static_cast<int>(j) ? static_cast<std::size_t>(n) - j : 0);
    hn::Vec<decltype(dd)> X[3], Y[3], W[3];
    auto behind = hn::Zero(di), outside = hn::Zero(di);
    for (int c = 0; c < 3; ++c) {
      const auto off = hn::Load(di, offset[c] + j);
      W[c] = hn::GatherOffset(dd, w_base, off);
      const auto xy = hn::GatherOffset(di, xy_base, off);
      X[c] = hn::ConvertTo(dd, hn::ShiftRight<32>(hn::ShiftLeft<32>(xy)));
      Y[c] = hn::ConvertTo(dd, hn::ShiftRight<32>(xy));
      const auto flags = hn::GatherOffset(di, flag_base, off);
      behind = hn::Or(behind, hn::And(flags, hn::Set(di, 0xff)));
      outside = hn::Or(outside, hn::And(flags, hn::Set(di, 0xff00)));
    }
    const auto is_clipped = hn::And(valid, hn::RebindMask(dd, hn::Ne(behind, hn::Zero(di))));
    const auto is_outside =
        hn::AndNot(is_clipped, hn::And(valid, hn::RebindMask(dd, hn::Ne(outside, hn::Zero(di)))));
    const auto simple = hn::AndNot(is_outside, hn::AndNot(is_clipped, valid));
    // The doubled signed area of the corners as given.
    const auto area = hn::Sub(hn::Mul(hn::Sub(X[1], X[0]), hn::Sub(Y[2], Y[0])),
                              hn::Mul(hn::Sub(X[2], X[0]), hn::Sub(Y[1], Y[0])));
    const auto positive = hn::Gt(area, zero), negative = hn::Lt(area, zero);
    const auto culled_here = hn::And(simple, cull_back    ? positive
                                             : cull_front ? negative
                                                          : hn::FirstN(dd, 0));
    const auto kept = hn::AndNot(culled_here, simple);
    const auto zero_here = hn::And(kept, hn::Eq(area, zero));
    const auto live = hn::AndNot(zero_here, kept);
    // Orientation A < 0: corners 1 and 2 exchanged where the area is positive.
    const auto oX1 = hn::IfThenElse(positive, X[2], X[1]),
               oX2 = hn::IfThenElse(positive, X[1], X[2]);
    const auto oY1 = hn::IfThenElse(positive, Y[2], Y[1]),
               oY2 = hn::IfThenElse(positive, Y[1], Y[2]);
    const auto oW1 = hn::IfThenElse(positive, W[2], W[1]),
               oW2 = hn::IfThenElse(positive, W[1], W[2]);
    const hn::Vec<decltype(dd)> oX[3] = {X[0], oX1, oX2}, oY[3] = {Y[0], oY1, oY2};
    const hn::Vec<decltype(dd)> oW[3] = {W[0], oW1, oW2};
    // Pixel box: first = ⌈(lo − 128)/256⌉ = ⌊(lo + 127)/256⌋, last = ⌊(hi − 128)/256⌋.
    const auto min_x = hn::Min(hn::Min(oX[0], oX[1]), oX[2]);
    const auto max_x = hn::Max(hn::Max(oX[0], oX[1]), oX[2]);
    const auto min_y = hn::Min(hn::Min(oY[0], oY[1]), oY[2]);
    const auto max_y = hn::Max(hn::Max(oY[0], oY[1]), oY[2]);
    const auto x0 = hn::Max(hn::Floor(hn::Mul(hn::Add(min_x, c127), inv256)), zero);
    const auto y0 = hn::Max(hn::Floor(hn::Mul(hn::Add(min_y, c127), inv256)), zero);
    const auto x1 = hn::Min(hn::Floor(hn::Mul(hn::Sub(max_x, c128), inv256)), last_x);
    const auto y1 = hn::Min(hn::Floor(hn::Mul(hn::Sub(max_y, c128), inv256)), last_y);
    const auto emit = hn::And(live, hn::And(hn::Le(x0, x1), hn::Le(y0, y1)));
    // Top-left: edge e = (i → j) with (dY = 0 and dX < 0) or dY > 0.
    auto top_left = hn::Zero(di);
    hn::Vec<decltype(dd)> dX[3], dY[3];
    for (int e = 0; e < 3; ++e) {
      const int i = e, k = e == 2 ? 0 : e + 1;
      dX[e] = hn::Sub(oX[k], oX[i]);
      dY[e] = hn::Sub(oY[k], oY[i]);
      const auto is =
          hn::Or(hn::And(hn::Eq(dY[e], zero), hn::Lt(dX[e], zero)), hn::Gt(dY[e], zero));
      top_left = hn::Or(top_left, hn::IfThenElseZero(hn::RebindMask(di, is), hn::Set(di, 1 << e)));
    }
    // q_i = (E/A)/w_i, plane i being edge i + 1: E = −256·dY·x + 256·dX·y + dX(128 − Yi) −
    // dY(128 − Xi). A zero coefficient is +0, as the integer's conversion gives (+ 0 turns a
    // −0 product into +0 and leaves every other value as it is): its sign reaches q.
    const auto a = hn::Neg(hn::Abs(area));
    for (int p = 0; p < 3; ++p) {
      const int e = p == 2 ? 0 : p + 1;
      const auto ax = hn::Add(hn::Neg(hn::Mul(c256, dY[e])), zero);
      const auto ay = hn::Add(hn::Mul(c256, dX[e]), zero);
      const auto c = hn::Add(
          hn::Sub(hn::Mul(dX[e], hn::Sub(c128, oY[e])), hn::Mul(dY[e], hn::Sub(c128, oX[e]))),
          zero);
      const hn::Vec<decltype(dd)> plane[3] = {ax, ay, c};
      for (int k = 0; k < 3; ++k)
        hn::Store(hn::Div(hn::Div(plane[k], a), oW[p]), dd,
                  reinterpret_cast<double*>(out.word[3 * p + k]) + j);
    }
    const auto iX0 = to_int(oX[0]), iX1 = to_int(oX[1]), iX2 = to_int(oX[2]);
    const auto iY0 = to_int(oY[0]), iY1 = to_int(oY[1]), iY2 = to_int(oY[2]);
    const auto ix0 = to_int(x0), iy0 = to_int(y0), ix1 = to_int(x1), iy1 = to_int(y1);
    std::int64_t* word9 = reinterpret_cast<std::int64_t*>(out.word[9]) + j;
    hn::Store(pack(iX0, iX1), di, word9);
    hn::Store(pack(iX2, iY0), di, reinterpret_cast<std::int64_t*>(out.word[10]) + j);
    hn::Store(pack(iY1, iY2), di, reinterpret_cast<std::int64_t*>(out.word[11]) + j);
    hn::Store(pack(ix0, iy0), di, reinterpret_cast<std::int64_t*>(out.word[12]) + j);
    hn::Store(pack(ix1, iy1), di, reinterpret_cast<std::int64_t*>(out.word[13]) + j);
    const auto id = hn::Add(hn::Iota(di, static_cast<std::int64_t>(first + j)),
                            hn::Set(di, static_cast<std::int64_t>(draw.first_id)));
    hn::Store(pack(id, hn::Set(di, static_cast<std::int64_t>(draw_index))), di,
              reinterpret_cast<std::int64_t*>(out.word[14]) + j);
    hn::Store(hn::ShiftLeft<32>(top_left), di, reinterpret_cast<std::int64_t*>(out.word[15]) + j);
    // The tile box: x0/kTileSize, … as shifts (each ≥ 0 wherever a triangle is emitted).
    static_assert(detail::kTileSize == 64);
    const auto tile = [](hn::Vec<decltype(di)> v) { return hn::ShiftRight<6>(v); };
    hn::Store(pack(tile(ix0), tile(iy0)), di, reinterpret_cast<std::int64_t*>(out.box[0]) + j);
    hn::Store(pack(tile(ix1), tile(iy1)), di, reinterpret_cast<std::int64_t*>(out.box[1]) + j);

    const auto shift = static_cast<std::uint32_t>(j);
    out.clipped |= MaskBits(dd, is_clipped) << shift;
    out.emitted |= MaskBits(dd, emit) << shift;
    out.swapped |= MaskBits(dd, positive) << shift;
    out.culled += static_cast<std::uint32_t>(hn::CountTrue(dd, culled_here));
    out.zero_area += static_cast<std::uint32_t>(hn::CountTrue(dd, zero_here));
    out.dropped += static_cast<std::uint32_t>(hn::CountTrue(dd, is_outside));
  }
}

}  // namespace shadeproof::fast::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // SHADEPROOF_FAST_SETUP_INL_H_
