// raster/smooth.cpp — the smooth regions' sample rows. A region is evaluated one sample row at a
// time: each constraint is linear along the row (or the disc's a square root), so the samples
// inside form one interval of sample columns, found by exact floor divisions. The set-up's edges
// carry what the region needs, so a TriangleSetup grows by nothing for it:
//  * a smooth line is the line triangle a, b, a + (−dy, dx) (geometry.cpp): edge 1 (from vertex
//    2 to vertex 0) is (P − a)·d and edge 2 (from a to b) the cross product (P − a) × d;
//  * a smooth point is the triangle c, c + (1, 0), c + (0, 1) pixel: edges 1 and 2 hold cx and cy.
#include "raster/smooth.h"

#include <algorithm>
#include <cmath>

#include "raster/fixed.h"
#include "raster/geometry.h"
#include "raster/setup.h"

namespace ffr {
namespace {

constexpr std::int64_t kInf = std::int64_t{1} << 60;
std::int64_t ceil_div(std::int64_t n, std::int64_t d) { return -floor_div(-n, d); }

struct Abc {
  std::int64_t A, B, C;
};
// An edge's function at 1/256 coordinates, A·X + B·Y + C (setup.h make_edge_from()).
Abc abc(const EdgeSetup& e) {
  const std::int64_t A = e.a / kSubpixel, B = e.b / kSubpixel;
  return {A, B, e.c - (A + B) * (kSubpixel / 2)};
}

}  // namespace

std::int16_t smooth_width16(double w) {
  if (std::isnan(w)) w = 1.0;
  w = std::clamp(w, kMinSmoothWidth, kMaxSmoothWidth);
  return static_cast<std::int16_t>(std::floor(w * 16.0 + 0.5));
}

std::uint64_t isqrt128(U128 n) {
  if (n == 0) return 0;
  auto r = static_cast<std::uint64_t>(std::sqrt(static_cast<long double>(n)));
  while (static_cast<U128>(r) * r > n) --r;
  while (static_cast<U128>(r + 1) * (r + 1) <= n) ++r;
  return r;
}

std::int64_t smooth_pieces(std::int64_t l2) {
  std::int64_t n = static_cast<std::int64_t>(isqrt128(static_cast<U128>(l2))) / kSubpixel;
  while (std::int64_t{kSubpixel * kSubpixel} * n * n < l2) ++n;
  return n;
}

void smooth_dash_bounds(std::int64_t l2, std::int64_t first, std::int64_t last, std::int64_t& dlo, std::int64_t& dhi) {
  // ⌈m·|d|⌉ = ⌈√(m²·l2)⌉ = isqrt(m²·l2 − 1) + 1 for m·|d| > 0.
  const auto ceil_scaled = [&](std::int64_t pieces) -> std::int64_t {
    if (pieces <= 0) return 0;
    const auto m = static_cast<U128>(pieces) * kSubpixel;
    return static_cast<std::int64_t>(isqrt128(m * m * static_cast<U128>(l2) - 1)) + 1;
  };
  dlo = ceil_scaled(first);
  dhi = std::min(l2, ceil_scaled(last + 1) - 1);
}

SmoothRegion smooth_region(const TriangleSetup& t) {
  SmoothRegion r;
  r.kind = t.line.kind;
  switch (t.line.kind) {
    case LineKind::SmoothPolygon:
      r.n = 3;
      for (int k = 0; k < 3; ++k) {
        const Abc e = abc(t.edge[k]);
        r.A[k] = e.A, r.B[k] = e.B, r.C[k] = e.C, r.lo[k] = t.edge[k].t, r.hi[k] = kInf;
      }
      break;
    case LineKind::SmoothLine: {
      const Abc along = abc(t.edge[1]), across = abc(t.edge[2]);
      const std::int64_t l2 = along.A * along.A + along.B * along.B;
      const std::int64_t w = std::int64_t{t.line.width} * (kSubpixel / kSmoothSamples);
      const auto u = static_cast<std::int64_t>(isqrt128(static_cast<U128>(w * w) * static_cast<U128>(l2)) / 2);
      r.n = 2;
      r.A[0] = along.A, r.B[0] = along.B, r.C[0] = along.C;
      smooth_dash_bounds(l2, t.line.first, t.line.last, r.lo[0], r.hi[0]);
      r.A[1] = across.A, r.B[1] = across.B, r.C[1] = across.C, r.lo[1] = -u, r.hi[1] = u;
      break;
    }
    case LineKind::SmoothPoint: {
      r.cx = -abc(t.edge[1]).C / kSubpixel;
      r.cy = -abc(t.edge[2]).C / kSubpixel;
      const std::int64_t d = std::int64_t{t.line.width} * (kSubpixel / kSmoothSamples);
      r.d2 = d * d;
      break;
    }
    default: break;
  }
  return r;
}

void smooth_sample_rows(const SmoothRegion& r, int y, std::int64_t* s0, std::int64_t* s1) {
  constexpr std::int64_t S = kSubpixel / kSmoothSamples, H = S / 2;  // sample spacing and offset, 1/256 units
  for (int j = 0; j < kSmoothSamples; ++j) {
    const std::int64_t Y = std::int64_t{y} * kSubpixel + j * S + H;
    std::int64_t lo = -kInf, hi = kInf;
    if (r.kind == LineKind::SmoothPoint) {
      const std::int64_t dy = Y - r.cy, m = r.d2 - 4 * dy * dy;
      if (m < 0) {
        lo = 1, hi = 0;
      } else {
        // 4·dx² <= m  <=>  2·|dx| <= ⌊√m⌋, dx an integer.
        const auto h = static_cast<std::int64_t>(isqrt128(static_cast<U128>(m)) / 2);
        lo = ceil_div(r.cx - h - H, S), hi = floor_div(r.cx + h - H, S);
      }
    } else {
      for (int k = 0; k < r.n && lo <= hi; ++k) {
        // A·(S·s + H) + B·Y + C = α·s + β.
        const std::int64_t alpha = r.A[k] * S, beta = r.A[k] * H + r.B[k] * Y + r.C[k];
        if (alpha > 0) {
          lo = std::max(lo, ceil_div(r.lo[k] - beta, alpha));
          if (r.hi[k] < kInf) hi = std::min(hi, floor_div(r.hi[k] - beta, alpha));
        } else if (alpha < 0) {
          hi = std::min(hi, floor_div(beta - r.lo[k], -alpha));
          if (r.hi[k] < kInf) lo = std::max(lo, ceil_div(beta - r.hi[k], -alpha));
        } else if (beta < r.lo[k] || beta > r.hi[k]) {
          lo = 1, hi = 0;
        }
      }
    }
    s0[j] = lo, s1[j] = hi;
  }
}

void smooth_counts(const SmoothRegion& r, int y, int x0, int n, std::uint16_t* out) {
  std::fill_n(out, n, std::uint16_t{0});
  std::int64_t s0[kSmoothSamples], s1[kSmoothSamples];
  smooth_sample_rows(r, y, s0, s1);
  const std::int64_t first = std::int64_t{x0} * kSmoothSamples, last = (std::int64_t{x0} + n) * kSmoothSamples - 1;
  for (int j = 0; j < kSmoothSamples; ++j) {
    const std::int64_t a = std::max(s0[j], first), b = std::min(s1[j], last);
    if (a > b) continue;
    const std::int64_t pa = a / kSmoothSamples, pb = b / kSmoothSamples;  // a, b >= first >= 0
    if (pa == pb) {
      out[pa - x0] = static_cast<std::uint16_t>(out[pa - x0] + (b - a + 1));
      continue;
    }
    out[pa - x0] = static_cast<std::uint16_t>(out[pa - x0] + ((pa + 1) * kSmoothSamples - a));
    for (std::int64_t p = pa + 1; p < pb; ++p) out[p - x0] = static_cast<std::uint16_t>(out[p - x0] + kSmoothSamples);
    out[pb - x0] = static_cast<std::uint16_t>(out[pb - x0] + (b - pb * kSmoothSamples + 1));
  }
}

bool smooth_row_extent(const SmoothRegion& r, int y, std::int64_t& x0, std::int64_t& x1) {
  std::int64_t s0[kSmoothSamples], s1[kSmoothSamples];
  smooth_sample_rows(r, y, s0, s1);
  std::int64_t lo = kInf, hi = -kInf;
  for (int j = 0; j < kSmoothSamples; ++j)
    if (s0[j] <= s1[j]) lo = std::min(lo, s0[j]), hi = std::max(hi, s1[j]);
  if (lo > hi) return false;
  x0 = floor_div(lo, kSmoothSamples), x1 = floor_div(hi, kSmoothSamples);
  return true;
}

void smooth_box(const ScreenTriangle& t, std::int64_t& x0, std::int64_t& x1, std::int64_t& y0, std::int64_t& y1) {
  std::int64_t xl, xh, yl, yh, reach = 0;
  if (t.line.kind == LineKind::SmoothPoint) {
    xl = xh = t.x[0], yl = yh = t.y[0];
    reach = std::int64_t{t.line.width} * (kSubpixel / kSmoothSamples) / 2 + 1;
  } else if (t.line.kind == LineKind::SmoothLine) {
    xl = std::min(t.x[0], t.x[1]), xh = std::max(t.x[0], t.x[1]), yl = std::min(t.y[0], t.y[1]), yh = std::max(t.y[0], t.y[1]);
    reach = std::int64_t{t.line.width} * (kSubpixel / kSmoothSamples) / 2 + 1;
  } else {
    xl = std::min({t.x[0], t.x[1], t.x[2]}), xh = std::max({t.x[0], t.x[1], t.x[2]});
    yl = std::min({t.y[0], t.y[1], t.y[2]}), yh = std::max({t.y[0], t.y[1], t.y[2]});
  }
  x0 = floor_div(xl - reach, kSubpixel), x1 = floor_div(xh + reach, kSubpixel);
  y0 = floor_div(yl - reach, kSubpixel), y1 = floor_div(yh + reach, kSubpixel);
}

}  // namespace ffr
