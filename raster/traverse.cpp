// raster/traverse.cpp — exact edge walkers. For each edge, with M(py) = (c - t) + b·py, a
// pixel of row py satisfies E >= t exactly when
//   a > 0 (left edge):   a·px >= -M   <=>  px >= -floor(M / a)
//   a < 0 (right edge):  |a|·px <= M  <=>  px <= floor(M / |a|)
//   a = 0 (horizontal):  M >= 0       (the whole row or none of it)
// floor(M / D) is walked down the rows as quotient and remainder: M grows by b per row, so the
// quotient grows by floor(b / D) plus a carry when the remainder wraps — additions and one
// comparison per edge and row, no division after the walker's start.
#include "raster/traverse.h"

#include <algorithm>

#include "raster/smooth.h"

namespace ffr {
namespace {

struct Walker {
  int kind = 0;  // +1 left, -1 right, 0 horizontal
  std::int64_t q = 0, r = 0;    // M = q·D + r, 0 <= r < D (or M itself when horizontal)
  std::int64_t dq = 0, dr = 0;  // b = dq·D + dr
  std::int64_t d = 1;
};

Walker start(const EdgeSetup& e, int y) {
  Walker w;
  const std::int64_t m = (e.c - e.t) + e.b * y;
  if (e.a == 0) {
    w.q = m;
    w.dq = e.b;
    return w;
  }
  w.kind = e.a > 0 ? 1 : -1;
  w.d = e.a > 0 ? e.a : -e.a;
  w.q = floor_div(m, w.d);
  w.r = m - w.q * w.d;
  w.dq = floor_div(e.b, w.d);
  w.dr = e.b - w.dq * w.d;
  return w;
}

void step(Walker& w) {
  w.q += w.dq;
  if (w.kind == 0) return;
  // The carry without a branch: it follows the edge's slope, which a predictor cannot, and a
  // mispredicted carry per edge and row is a large share of a small triangle's rows.
  w.r += w.dr;
  const std::int64_t carry = w.r >= w.d ? 1 : 0;
  w.q += carry;
  w.r -= carry * w.d;
}

// The spans of a narrow triangle by the definition: E >= t for each edge at each pixel centre
// of the box, the edge values stepped by a along the row (exact integers). The covered pixels
// of a row are contiguous (three half-planes meet a line in an interval), so its first and last
// covered pixel bound its span. For a box this narrow that costs less than the walkers' six
// divisions.
int traverse_direct(const TriangleSetup& t, int y0, int y1, Span* out) {
  const EdgeSetup &e0 = t.edge[0], &e1 = t.edge[1], &e2 = t.edge[2];
  int count = 0;
  for (int y = y0; y <= y1; ++y) {
    std::int64_t v0 = e0.at(t.x_min, y), v1 = e1.at(t.x_min, y), v2 = e2.at(t.x_min, y);
    int lo = t.x_max + 1, hi = t.x_min - 1;
    for (int x = t.x_min; x <= t.x_max; ++x) {
      // Selects, not branches: whether a pixel is covered is as unpredictable as the triangles.
      const bool in = (v0 >= e0.t) & (v1 >= e1.t) & (v2 >= e2.t);
      lo = in & (x < lo) ? x : lo;
      hi = in ? x : hi;
      v0 += e0.a, v1 += e1.a, v2 += e2.a;
    }
    if (lo <= hi) out[count++] = {y, lo, hi + 1};
  }
  return count;
}

// The spans of a line: one per row, raster/lines.h line_row() (its pixels of a row are
// contiguous).
[[gnu::noinline]] int traverse_line(const TriangleSetup& t, int y0, int y1, Span* out) {
  const EdgeSetup& e = t.edge[2];
  int count = 0;
  if (smooth_kind(t.line.kind)) {
    // A smooth primitive's row: from its first to its last pixel with a sample inside; the
    // shader leaves out the pixels between without one (fragment.cpp).
    const SmoothRegion r = smooth_region(t);
    for (int y = y0; y <= y1; ++y) {
      std::int64_t a, b;
      if (!smooth_row_extent(r, y, a, b)) continue;
      a = std::max<std::int64_t>(a, t.x_min), b = std::min<std::int64_t>(b, t.x_max);
      if (a <= b) out[count++] = {y, static_cast<int>(a), static_cast<int>(b) + 1};
    }
    return count;
  }
  for (int y = y0; y <= y1; ++y) {
    const LineRow r = line_row(e.a, e.b, e.c, t.line, y, t.x_min, t.x_max);
    if (r.x0 < r.x1) out[count++] = {y, static_cast<int>(r.x0), static_cast<int>(r.x1)};
  }
  return count;
}

}  // namespace

int traverse(const TriangleSetup& t, int y_begin, int y_end, Span* out) {
  const int y0 = std::max(y_begin, t.y_min), y1 = std::min(y_end - 1, t.y_max);
  if (y0 > y1) return 0;
  if (t.line.kind != LineKind::None) return traverse_line(t, y0, y1, out);
  if (t.x_max - t.x_min < kDirectWidth) return traverse_direct(t, y0, y1, out);
  return traverse_walkers(t, y_begin, y_end, out);
}

int traverse_walkers(const TriangleSetup& t, int y_begin, int y_end, Span* out) {
  const int y0 = std::max(y_begin, t.y_min), y1 = std::min(y_end - 1, t.y_max);
  if (y0 > y1) return 0;
  if (t.line.kind != LineKind::None) return traverse_line(t, y0, y1, out);
  Walker w[3] = {start(t.edge[0], y0), start(t.edge[1], y0), start(t.edge[2], y0)};
  int count = 0;
  for (int y = y0; y <= y1; ++y) {
    std::int64_t lo = t.x_min, hi = t.x_max;
    bool rows_ok = true;
    for (const Walker& e : w) {
      if (e.kind > 0) lo = std::max(lo, -e.q);
      else if (e.kind < 0) hi = std::min(hi, e.q);
      else rows_ok = rows_ok && e.q >= 0;
    }
    if (rows_ok && lo <= hi) out[count++] = {y, static_cast<int>(lo), static_cast<int>(hi) + 1};
    for (Walker& e : w) step(e);
  }
  return count;
}

}  // namespace ffr
