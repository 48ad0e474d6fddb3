// raster/lines.cpp — the diamond-exit rule (see lines.h). Throughout, X and Y are window
// coordinates in 1/256 pixel, pixel p's centre is 256·p + 128, and a value n + e1·ε + e2·ε² is
// compared with 0 by its first nonzero term.
#include "raster/lines.h"

#include <algorithm>
#include <cstdlib>

#include "raster/fixed.h"

namespace ffr {
namespace {

int sign(std::int64_t v) { return (v > 0) - (v < 0); }
int lex_sign(std::int64_t n, std::int64_t e1, std::int64_t e2) { return n != 0 ? sign(n) : e1 != 0 ? sign(e1) : sign(e2); }
std::int64_t ceil_div(std::int64_t n, std::int64_t d) { return -floor_div(-n, d); }

// The line through the segment: A·X + B·Y + C = 0, A = ya − yb, B = xb − xa (so that A·X + B·Y + C
// is make_edge()'s edge function from a to b).
struct LineEquation {
  std::int64_t A, B, C;
};
LineEquation equation(const LineSegment& s) {
  const std::int64_t A = s.ya - s.yb, B = s.xb - s.xa;
  return {A, B, -(A * s.xa) - B * s.ya};
}

// The candidate's minor pixel at major pixel m, for the line A·X + B·Y + C = 0 moved by −o in
// the minor direction. x-major: the line meets the column's centre line X = 256·m + 128 at
// Y* = −(A·X + C)/B − o, and the pixel whose open vertical diagonal (Y_c ± 128) holds it is the
// candidate; the perturbation decides Y* exactly on a boundary: the moved line there is
// Y* + m'·ε − ε² (m' the slope), so the lower boundary belongs to the pixel when m' > 0 and the
// upper one when m' <= 0: r = ⌊(K − τ) / (256·|B|)⌋ with K = Y*·|B| and τ = 0 for m' > 0, else 1.
// y-major: X* = −(B·Y + C)/A − o on the row's centre line, the moved line there X* − ε + m'·ε²,
// so the right boundary always belongs to the pixel: c = ⌊(K − 1) / (256·|A|)⌋.
std::int64_t candidate(std::int64_t A, std::int64_t B, std::int64_t C, std::int64_t o, bool x_major, std::int64_t m) {
  const std::int64_t centre = m * kSubpixel + kSubpixel / 2;
  if (x_major) {
    const std::int64_t sb = sign(B), K = -sb * (A * centre + C) - o * std::abs(B);
    const std::int64_t tau = -sb * A > 0 ? 0 : 1;
    return floor_div(K - tau, kSubpixel * std::abs(B));
  }
  const std::int64_t sa = sign(A), K = -sa * (B * centre + C) - o * std::abs(A);
  return floor_div(K - 1, kSubpixel * std::abs(A));
}

}  // namespace

bool LineSegment::x_major() const { return std::abs(xb - xa) >= std::abs(yb - ya); }

LineSegment offset_segment(const LineSegment& s, int w) {
  const std::int64_t o = std::int64_t{w - 1} * (kSubpixel / 2);
  LineSegment r = s;
  if (s.x_major()) r.ya -= o, r.yb -= o;
  else r.xa -= o, r.xb -= o;
  return r;
}

bool diamond_exit(const LineSegment& s, std::int64_t px, std::int64_t py) {
  const std::int64_t cx = px * kSubpixel + kSubpixel / 2, cy = py * kSubpixel + kSubpixel / 2, h = kSubpixel / 2;
  const std::int64_t ax = s.xa - cx, ay = s.ya - cy, bx = s.xb - cx, by = s.yb - cy;
  // b − (ε, ε²) in the diamond: |bx − ε| + |by − ε²| < 1/2, where |v − δ| = |v| − sign(v)·δ for
  // v != 0 and δ for v = 0.
  if (lex_sign(std::abs(bx) + std::abs(by) - h, bx != 0 ? -sign(bx) : 1, by != 0 ? -sign(by) : 1) < 0) return false;
  const std::int64_t dx = bx - ax, dy = by - ay;
  if (dx == 0 && dy == 0) return false;
  // The closed segment misses the open diamond exactly when their projections onto one of the
  // axes (1, 1), (1, −1) and the segment's normal (−dy, dx) do not overlap. On (1, 1) the moved
  // segment is the integers shifted by −(ε + ε²), on (1, −1) by −(ε − ε²): apart when the larger
  // end is <= −1/2 or the smaller one > +1/2.
  const std::int64_t ua = ax + ay, ub = bx + by, va = ax - ay, vb = bx - by;
  if (std::max(ua, ub) <= -h || std::min(ua, ub) > h) return false;
  if (std::max(va, vb) <= -h || std::min(va, vb) > h) return false;
  // On the normal the segment is the one value k + dy·ε − dx·ε², the diamond (−w, w).
  const std::int64_t k = -dy * ax + dx * ay, w = h * std::max(std::abs(dx), std::abs(dy));
  if (lex_sign(k + w, dy, -dx) <= 0 || lex_sign(k - w, dy, -dx) >= 0) return false;
  return true;
}

std::int64_t line_candidate(const LineSegment& s, std::int64_t m) {
  const LineEquation e = equation(s);
  return candidate(e.A, e.B, e.C, 0, s.x_major(), m);
}

bool line_extent(const LineSegment& s, std::int64_t& lo, std::int64_t& hi) {
  const bool xm = s.x_major();
  const std::int64_t a = xm ? s.xa : s.ya, b = xm ? s.xb : s.yb;
  if (s.xa == s.xb && s.ya == s.yb) return false;
  // Only pixels whose diamonds reach the segment's major extent can be produced; from the fourth
  // on, a diamond lies strictly inside that extent, so the segment crosses it whole: produced.
  const std::int64_t m0 = floor_div(std::min(a, b), kSubpixel) - 1, m1 = floor_div(std::max(a, b), kSubpixel) + 1;
  const auto produced = [&](std::int64_t m) {
    const std::int64_t n = line_candidate(s, m);
    return xm ? diamond_exit(s, m, n) : diamond_exit(s, n, m);
  };
  lo = m1 + 1, hi = m0 - 1;
  if (m1 - m0 <= 5) {
    for (std::int64_t m = m0; m <= m1; ++m)
      if (produced(m)) lo = std::min(lo, m), hi = std::max(hi, m);
    return lo <= hi;
  }
  lo = m0 + 3, hi = m1 - 3;
  for (std::int64_t m = m0 + 2; m >= m0; --m)
    if (produced(m)) lo = m;
  for (std::int64_t m = m1 - 2; m <= m1; ++m)
    if (produced(m)) hi = m;
  return lo <= hi;
}

LineRow line_row(std::int64_t a, std::int64_t b, std::int64_t c, const LineCoverage& l, std::int64_t y, std::int64_t x_lo,
                 std::int64_t x_hi) {
  // The edge a·px + b·py + c = A·X + B·Y + C at pixel centres (setup.h make_edge_from()).
  const std::int64_t A = a / kSubpixel, B = b / kSubpixel, C = c - (A + B) * (kSubpixel / 2);
  const std::int64_t o = std::int64_t{l.width - 1} * (kSubpixel / 2), w = l.width;
  LineRow r;
  if (l.kind == LineKind::YMajor) {
    if (y < l.first || y > l.last) return r;
    const std::int64_t x = candidate(A, B, C, o, false, y);
    r.x0 = std::max(x, x_lo), r.x1 = std::min(x + w - 1, x_hi) + 1;
    return r;
  }
  // x-major: column m holds rows candidate(m) .. candidate(m) + w − 1, so row y takes the columns
  // whose K(m) = K0 + g·m (candidate() before its division) satisfies
  // D·(y − w + 1) + τ <= K(m) <= D·(y + 1) + τ − 1, D = 256·|B|.
  const std::int64_t sb = sign(B), D = kSubpixel * std::abs(B);
  const std::int64_t g = -sb * A * kSubpixel, K0 = -sb * (A * (kSubpixel / 2) + C) - o * std::abs(B);
  const std::int64_t tau = g > 0 ? 0 : 1;
  const std::int64_t L = D * (y - w + 1) + tau - K0, U = D * (y + 1) + tau - 1 - K0;  // L <= g·m <= U
  std::int64_t m0 = std::max<std::int64_t>(l.first, x_lo), m1 = std::min<std::int64_t>(l.last, x_hi);
  if (g > 0) {
    m0 = std::max(m0, ceil_div(L, g));
    m1 = std::min(m1, floor_div(U, g));
  } else if (g < 0) {
    m0 = std::max(m0, ceil_div(-U, -g));
    m1 = std::min(m1, floor_div(-L, -g));
  } else if (!(L <= 0 && 0 <= U)) {
    return r;
  }
  r.x0 = m0, r.x1 = m1 + 1;
  return r;
}

}  // namespace ffr
