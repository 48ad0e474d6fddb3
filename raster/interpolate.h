// raster/interpolate.h — the declared per-fragment formulas: depth linear in window space,
// colours, texture coordinates and the fog coordinate perspective-correct (GL 1.5 §3.5.1
// eq. 3.6 and 3.7), the analytic screen-space derivatives of s/q, t/q, r/q for λ (§3.8.8), the
// 8-bit colour conversion and the fog factor (§3.10).
// In: a fragment's three exact edge values (raster/fixed.h) and per-triangle planes built here.
// Out: the values the fragment pipeline and sample() receive. The fast path (raster/fragment.cpp)
// and the reference (raster/reference.cpp) call exactly these functions, so they agree to the
// bit; raster/README.md writes the same formulas down.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "combiners/state.h"
#include "raster/fixed.h"
#include "raster/texture.h"

namespace ffr {

// ---------------------------------------------------------------------------------------------
// Which attributes a draw carries, as a flat list of doubles per vertex. Decided once per draw
// from the state: the primary colour always, the secondary colour with colour sum, the fog
// coordinate with fog, (s, t, r, q) for every enabled texture unit.
// ---------------------------------------------------------------------------------------------
inline constexpr int kMaxAttributes = 4 + 4 + 1 + 4 * kMaxTextureUnits;

struct AttributeLayout {
  int count = 4;
  int primary = 0;     // r, g, b, a
  int secondary = -1;  // r, g, b, a, or -1
  int fog = -1;        // c, or -1
  std::array<int, kMaxTextureUnits> texcoord{-1, -1, -1, -1, -1, -1, -1, -1};  // s, t, r, q, or -1
  // Gradient blocks (one per textured unit, unit order) and the unit each belongs to.
  int textured = 0;
  std::array<int, kMaxTextureUnits> gradient{-1, -1, -1, -1, -1, -1, -1, -1};
};

// ---------------------------------------------------------------------------------------------
// Barycentric weights. For a covered pixel with edge values E0, E1, E2 >= 0 (edge i opposite
// vertex i, sum 2·area > 0) and per-vertex iw_i = (1/w_i) / max_j(1/w_j) in (0, 1]:
//   p_i = E_i · iw_i,   P = (p0 + p1) + p2,   l1 = p1 / P,   l2 = p2 / P
// l1, l2 are the perspective-correct weights of vertices 1 and 2 (GL eq. 3.7 with a = E/2area);
// the edge values are exact doubles, so both paths get identical weights. iw is normalised so
// P never overflows or underflows: p_i >= 2^-960 · E_i and E_i < 2^51. When iw = (1, 1, 1) (an
// affine triangle) every p_i = E_i and P = E0 + E1 + E2 = 2·area exactly, so 1/P is the
// triangle's own 1/(2·area): the fast path hoists that division out of the loop, same bits.
// ---------------------------------------------------------------------------------------------
struct Weights {
  double l1 = 0, l2 = 0;
  double inv_p = 0;  // 1 / P, for the derivatives
};

inline Weights perspective_weights(double e0, double e1, double e2, const std::array<double, 3>& iw) {
  const double p0 = e0 * iw[0], p1 = e1 * iw[1], p2 = e2 * iw[2];
  const double inv_p = 1.0 / ((p0 + p1) + p2);
  return {p1 * inv_p, p2 * inv_p, inv_p};
}

// An attribute as a plane over the weights: value = (a0 + l1·d1) + l2·d2 with d_i = a_i - a0.
// An attribute equal at all three vertices has d1 = d2 = 0 and evaluates to exactly a0: a
// constant colour k/255 arrives as k, a constant q as exactly q.
struct Plane {
  double a0 = 0, d1 = 0, d2 = 0;
  bool constant() const { return d1 == 0.0 && d2 == 0.0; }
};

inline Plane make_plane(double v0, double v1, double v2) { return {v0, v1 - v0, v2 - v0}; }
inline double eval(const Plane& p, const Weights& w) { return (p.a0 + w.l1 * p.d1) + w.l2 * p.d2; }

// A colour's four planes at the weights, each rounded to 8 bits (a non-finite value gives 0). A
// colour equal at the three vertices (flat shading's provoking colour, or one colour given to
// all) is that colour at every fragment, whatever the weights: the fast path fills it, and a
// smooth polygon's pixel centre outside a perspective triangle can make the weights non-finite.
inline Rgba8 eval_colour(const Plane* p, const Weights& w) {
  if (p[0].constant() && p[1].constant() && p[2].constant() && p[3].constant())
    return Rgba8{to_unorm8_unit(p[0].a0), to_unorm8_unit(p[1].a0), to_unorm8_unit(p[2].a0), to_unorm8_unit(p[3].a0)};
  return Rgba8{to_unorm8_unit(eval(p[0], w)), to_unorm8_unit(eval(p[1], w)), to_unorm8_unit(eval(p[2], w)), to_unorm8_unit(eval(p[3], w))};
}

// ---------------------------------------------------------------------------------------------
// Colours of an affine triangle (its three 1/w equal, as in every 2D or orthographic draw) are
// linear in window space, and are evaluated as float planes anchored on a grid of blocks of
// kAnchorCols x kAnchorRows pixels, in units of 1/255. For pixel (x, y), with the anchor pixel
// (xb, yb) = (x and y rounded down to multiples of 256), j = x - xb,
// r = y - yb, the exact edge values E1, E2 at the anchor's centre, the edges' exact per-pixel
// steps ax_i (in x) and ay_i (in y), and 1/(2·area):
//   A  = fl(255 · eval(plane, weights E1/(2·area), E2/(2·area)))      the value at the anchor
//   Dx = fl(255 · ((d1·ax1 + d2·ax2) / (2·area))),  Dy likewise with ay_i   the plane's slopes
//   V  = fl(fl(A + fl(r·Dy)) + fl(j·Dx))                                 float arithmetic
//   k  = round_even(clamp(V, 0, 255))
// (A, Dx, Dy in double, then narrowed once; fl() a float operation, rounded to nearest). The
// anchors lie on a grid of the window, not of the triangle's spans or chunks, so a pixel's colour
// is the same whatever scissor, band or chunk it is shaded in. A constant plane gives V = A =
// round_even(255·a0) (below), as on a perspective triangle. V differs from 255 times the exact
// value by a few float roundings of numbers no larger than |A| + 255·|Dx| + 255·|Dy|; only planes
// within colours_anchored()'s slope limit are evaluated so, which keeps that below 2^-6 of an
// 8-bit step (tests/raster_interpolation_test, docs/datapath.md §7). Perspective triangles, and
// the slivers beyond the limit, keep eval().
// ---------------------------------------------------------------------------------------------
inline constexpr int kAnchorCols = 256, kAnchorRows = 256;

inline int anchor_col(int x) { return x & ~(kAnchorCols - 1); }
inline int anchor_row(int y) { return y & ~(kAnchorRows - 1); }
static_assert((kAnchorCols & (kAnchorCols - 1)) == 0 && (kAnchorRows & (kAnchorRows - 1)) == 0, "anchor blocks are powers of two");

// A (e1, e2: the edge values at the anchor's centre). A constant plane's A is its 8-bit value
// to_unorm8_unit(a0), rounded in double: fl(255·a0) would turn 255·0.3f = 76.500003 into the
// tie 76.5.
inline float colour_anchor(const Plane& p, double e1, double e2, double inv_area2) {
  if (p.constant()) return static_cast<float>(to_unorm8_unit(p.a0));
  return static_cast<float>(255.0 * ((p.a0 + (e1 * inv_area2) * p.d1) + (e2 * inv_area2) * p.d2));
}
// Dx (s1, s2: the x steps of edges 1 and 2) or Dy (their y steps).
inline float colour_slope(const Plane& p, double s1, double s2, double inv_area2) {
  return static_cast<float>(255.0 * ((p.d1 * s1 + p.d2 * s2) * inv_area2));
}
// Which colour planes are anchored: every channel's slopes, in 8-bit steps per pixel, within
// |Dx| + |Dy| <= kColourSlopeLimit (computed in double, NaN fails), i.e. a colour changing by at
// most a full range per pixel: every triangle but a sliver narrower than a pixel, whose slopes
// can be huge and whose anchors then lie far outside [0, 255]. Within the limit |A| <= 255 ·
// 257, which bounds V's error below 2^-6 of a step; beyond it the set keeps eval() in double.
inline constexpr double kColourSlopeLimit = 256.0;
inline bool colours_anchored(const Plane* p, double sx1, double sx2, double sy1, double sy2, double inv_area2) {
  for (int c = 0; c < 4; ++c) {
    const double dx = 255.0 * ((p[c].d1 * sx1 + p[c].d2 * sx2) * inv_area2), dy = 255.0 * ((p[c].d1 * sy1 + p[c].d2 * sy2) * inv_area2);
    if (!(std::fabs(dx) + std::fabs(dy) <= kColourSlopeLimit)) return false;
  }
  return true;
}

// fl(A + fl(r·Dy)): the value at the row's column xb (colours and texture coordinates).
inline float anchored_row(float anchor, float dy, int r) { return anchor + static_cast<float>(r) * dy; }
// k from the row value and Dx at column offset j. round_even_f() is exact for [0, 255].
inline std::uint8_t colour_at(float row, float dx, int j) {
  const float v = row + static_cast<float>(j) * dx;
  return static_cast<std::uint8_t>(round_even_f(v > 0.0f ? (v < 255.0f ? v : 255.0f) : 0.0f));
}

// ---------------------------------------------------------------------------------------------
// Depth, linear in window space (GL eq. 3.6 is required for depth): with vertex depths Z_i in
// 32-bit units (integers, rounded once at the vertex) and 2·area = E0 + E1 + E2,
//   Z = round_even(Z0 + E1·g1 + E2·g2),  g_i = (Z_i - Z0) / (2·area),  clamped to [0, 2^32 - 1].
// A triangle of constant depth gets exactly Z0 at every fragment; the same geometry gives the
// same depths in every pass (LEQUAL / EQUAL multi-pass).
// ---------------------------------------------------------------------------------------------
struct DepthPlane {
  double z0 = 0, g1 = 0, g2 = 0;
};

inline DepthPlane make_depth_plane(const std::array<double, 3>& z, double area2) {
  return {z[0], (z[1] - z[0]) / area2, (z[2] - z[0]) / area2};
}

// Polygon offset (GL 1.5 §3.5.5), with GL_POLYGON_OFFSET_FILL: o = m·factor + r·units added to
// every fragment's depth before the depth test, m = max(|∂Z/∂x|, |∂Z/∂y|) of the triangle's
// depth plane in window space (the approximation GL allows for the maximum slope), r = 1 (the
// 32-bit buffer's resolvable difference, in its units). With the per-pixel steps s_x, s_y of
// E1 and E2: ∂Z/∂x = g1·sx1 + g2·sx2, likewise in y; z0 becomes z0 + o, so the sum is still
// rounded once and clamped by eval_depth().
struct DepthOffset {
  bool enabled = false;
  double factor = 0, units = 0;
};

inline DepthPlane offset_depth_plane(DepthPlane p, const DepthOffset& o, double sx1, double sx2, double sy1, double sy2) {
  if (!o.enabled) return p;
  const double dx = std::fabs(p.g1 * sx1 + p.g2 * sx2), dy = std::fabs(p.g1 * sy1 + p.g2 * sy2);
  const double m = dx < dy ? dy : dx;
  p.z0 = p.z0 + (m * o.factor + o.units);
  return p;
}

inline std::uint32_t eval_depth(const DepthPlane& p, double e1, double e2) {
  const double v = round_even((p.z0 + e1 * p.g1) + e2 * p.g2);
  return static_cast<std::uint32_t>(v > 0.0 ? (v < kDepthMax ? v : kDepthMax) : 0.0);
}

// ---------------------------------------------------------------------------------------------
// Texture coordinates. Per unit: the planes of s, t, r, q, then s/q, t/q, r/q. The derivatives
// are analytic: with homogeneous sums S_h = Σ E_i iw_i s_i (so s/q = S_h / Q_h) and the exact
// per-pixel steps ax_i, ay_i of E_i in x and y,
//   gx_s = Σ ax_i·iw_i·s_i (likewise t, r, q and in y)        — constants of the triangle
//   d(s/q)/dx = (gx_s·Q_h - S_h·gx_q) / Q_h^2 = (gx_s - (s/q)·gx_q) · (1/P) / q
// using S_h = s·P and Q_h = q·P. Non-finite results (q = 0) become 0, and every value is
// clamped to ±2^24 (kTexCoordLimit) before it is narrowed to float: beyond 2^24 a float has no
// fraction bits, so REPEAT, MIRRORED_REPEAT and the clamps see the same texel.
// ---------------------------------------------------------------------------------------------
struct TexGradient {
  std::array<double, 4> gx{}, gy{};  // s, t, r, q
};

inline constexpr double kTexCoordLimit = 16777216.0;  // 2^24

inline float tex_value(double v) {
  if (!(v == v)) return 0.0f;
  return static_cast<float>(v < -kTexCoordLimit ? -kTexCoordLimit : (v > kTexCoordLimit ? kTexCoordLimit : v));
}

// kx[i] = ax_i · iw_i, ky[i] = ay_i · iw_i; v[i] = (s, t, r, q) of vertex i.
inline TexGradient make_gradient(const std::array<double, 3>& kx, const std::array<double, 3>& ky,
                                 const std::array<std::array<double, 4>, 3>& v) {
  TexGradient g;
  for (int k = 0; k < 4; ++k) {
    g.gx[k] = (kx[0] * v[0][k] + kx[1] * v[1][k]) + kx[2] * v[2][k];
    g.gy[k] = (ky[0] * v[0][k] + ky[1] * v[1][k]) + ky[2] * v[2][k];
  }
  return g;
}

// The coordinates handed to sample() from the interpolated s, t, r and iq = 1/q.
// derivatives = false leaves them 0: for a sampler whose MIN and MAG filters are the same
// non-mipmap filter the texel cannot depend on λ, so the fast path skips them there.
inline TexCoord project_texcoord(double s, double t, double r, double iq, double inv_p, const TexGradient& g, bool derivatives = true) {
  const double S = s * iq, T = t * iq, R = r * iq;
  TexCoord tc;
  tc.s = tex_value(S);
  tc.t = tex_value(T);
  tc.r = tex_value(R);
  if (!derivatives) return tc;
  const double k = inv_p * iq;
  tc.dsdx = tex_value((g.gx[0] - S * g.gx[3]) * k);
  tc.dtdx = tex_value((g.gx[1] - T * g.gx[3]) * k);
  tc.drdx = tex_value((g.gx[2] - R * g.gx[3]) * k);
  tc.dsdy = tex_value((g.gy[0] - S * g.gy[3]) * k);
  tc.dtdy = tex_value((g.gy[1] - T * g.gy[3]) * k);
  tc.drdy = tex_value((g.gy[2] - R * g.gy[3]) * k);
  return tc;
}

// Texture coordinates of an affine triangle whose q is constant and whose coordinate planes are
// within coords_anchored()'s slope limit: s/q, t/q and r/q are linear in
// window space like its colours, and are anchored float planes on the same grid (kAnchorCols x
// kAnchorRows), in texture-coordinate units, with iq = 1/q:
//   A  = tex_value(eval(plane, weights at the anchor) · iq)
//   Dx = tex_value(((d1·ax1 + d2·ax2) / (2·area)) · iq),  Dy likewise with ay_i
//   S  = clamp(fl(fl(A + fl(r·Dy)) + fl(j·Dx)), ±2^24)
// (no NaN can arise: |A|, |Dx|, |Dy| <= 2^24, so |V| < 2^33). A constant plane gives tex_value(a0·iq), as
// project_texcoord() does. The derivatives for λ stay project_texcoord()'s, from the weights.
inline float coord_anchor(const Plane& p, double iq, double e1, double e2, double inv_area2) {
  return tex_value(((p.a0 + (e1 * inv_area2) * p.d1) + (e2 * inv_area2) * p.d2) * iq);
}
inline float coord_slope(const Plane& p, double iq, double s1, double s2, double inv_area2) {
  return tex_value(((p.d1 * s1 + p.d2 * s2) * inv_area2) * iq);
}
// Which coordinate planes are anchored: q constant, and s/q, t/q, r/q each within |Dx| + |Dy| <=
// kCoordSlopeLimit per pixel (in double, NaN fails): a texture repeated at most once every 16
// pixels. Then an anchor lies within 32 of the block's covered values, and S's error stays
// below 2^-22 · (|S| + 32); steeper planes keep project_texcoord() in double.
inline constexpr double kCoordSlopeLimit = 1.0 / 16.0;
inline bool coords_anchored(const Plane* p, double sx1, double sx2, double sy1, double sy2, double inv_area2) {
  if (!p[3].constant()) return false;
  const double iq = 1.0 / p[3].a0;
  for (int k = 0; k < 3; ++k) {
    const double dx = ((p[k].d1 * sx1 + p[k].d2 * sx2) * inv_area2) * iq, dy = ((p[k].d1 * sy1 + p[k].d2 * sy2) * inv_area2) * iq;
    if (!(std::fabs(dx) + std::fabs(dy) <= kCoordSlopeLimit)) return false;
  }
  return true;
}

inline float clamp_coord(float v) {
  constexpr float kLimit = 16777216.0f;  // kTexCoordLimit
  return v < -kLimit ? -kLimit : (v > kLimit ? kLimit : v);
}
inline float coord_at(float row, float dx, int j) { return clamp_coord(row + static_cast<float>(j) * dx); }

// The anchored s/q, t/q, r/q of the affine, constant-q triangle at pixel (x, y) in tc (the
// derivatives untouched): e1, e2 the edge values at the anchor's centre, s1, s2 and u1, u2 the
// x and y steps of edges 1 and 2.
inline void anchored_texcoord(const Plane* p, double e1, double e2, double s1, double s2, double u1, double u2, double inv_area2, int j, int r,
                              TexCoord& tc) {
  const double iq = 1.0 / p[3].a0;
  float* out[3] = {&tc.s, &tc.t, &tc.r};
  for (int k = 0; k < 3; ++k)
    *out[k] = coord_at(anchored_row(coord_anchor(p[k], iq, e1, e2, inv_area2), coord_slope(p[k], iq, u1, u2, inv_area2), r),
                       coord_slope(p[k], iq, s1, s2, inv_area2), j);
}

// p points at the four planes s, t, r, q. Also returns q (for traces) through q_out if given.
inline TexCoord eval_texcoord(const Plane* p, const TexGradient& g, const Weights& w, double* q_out = nullptr) {
  const double q = eval(p[3], w);
  if (q_out) *q_out = q;
  return project_texcoord(eval(p[0], w), eval(p[1], w), eval(p[2], w), 1.0 / q, w.inv_p, g);
}

// ---------------------------------------------------------------------------------------------
// Fog (GL 1.5 §3.10), per fragment from the interpolated fog coordinate c (|z_eye| per vertex,
// or FOG_COORD): LINEAR f = (end - c)/(end - start), EXP f = exp(-density·c), EXP2
// f = exp(-(density·c)^2), in double; f clamped to [0, 1] and rounded once to 8 bits,
// f8 = round_even(255·f) — the factor the combiners' fog stage takes (255 = no fog).
// end == start (undefined in GL) is the limit step: f = 1 for c <= start, else 0.
// ---------------------------------------------------------------------------------------------
struct FogParams {
  int mode = 1;  // 0 linear, 1 exp, 2 exp2 (FogMode's order)
  double density = 1.0, start = 0.0, end = 1.0;
};

inline std::uint8_t fog_factor(const FogParams& p, double c) {
  double f;
  if (p.mode == 0) {
    f = p.end == p.start ? (c <= p.start ? 1.0 : 0.0) : (p.end - c) / (p.end - p.start);
  } else if (p.mode == 1) {
    f = std::exp(-(p.density * c));
  } else {
    const double dc = p.density * c;
    f = std::exp(-(dc * dc));
  }
  return to_unorm8_unit(f);
}

}  // namespace ffr
