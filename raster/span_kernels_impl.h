// raster/span_kernels_impl.h — the bodies of the specialised span kernels (span_kernels.h),
// compiled once per instruction set by span_kernels_<isa>.cpp into namespace ffr::FFR_ISA_NS
// (per-file flags in raster/CMakeLists.txt). Scalar loops written so the compiler vectorises
// them: structure of arrays in, no branch per fragment but the range check, which is
// accumulated and tested once per chunk. Only integer arithmetic and exact float products and
// one correctly rounded float addition: the same bytes on every ISA (no FMA is involved: the
// build has -ffp-contract=off and the ISA flags do not enable FMA).
//
// Why the float arithmetic is exact. A coordinate s is a float; N and 256·N are powers of two,
// so x = s·256·N is an exact float product (no overflow below |x| < 2^22, and scaling by a power
// of two >= 1 never loses bits). For |x| < 2^22, x + 1.5·2^23 lies in [2^23, 2^24) where the
// float spacing is 1, so that one addition rounds x to the nearest integer, ties to even (the
// default rounding mode), and its low 23 mantissa bits hold round(x) + 2^22. 256·N divides
// 2^22 (N <= 16384), so those bits masked by 256·N - 1 are round(x) mod 256·N — texture.cpp's
// round_even(s·p) & (p - 1) for REPEAT. For NEAREST, ⌊x⌋ is the truncation minus one where it
// rounded up (exact: |x| < 2^22 converts to and from int32 exactly).
#include <bit>
#include <cstdint>

#include "raster/span_kernels.h"

#ifndef FFR_ISA_NS
#error "span_kernels_impl.h is included by span_kernels_<isa>.cpp, which define FFR_ISA_NS"
#endif

namespace ffr::FFR_ISA_NS {
namespace {

constexpr float kFastLimit = 4194304.0f;      // 2^22
constexpr float kRoundMagic = 12582912.0f;    // 1.5 · 2^23

// Texels and outputs are read and written as one 32-bit word per Rgba8 (r in the low byte):
// these files are compiled with -fno-strict-aliasing (raster/CMakeLists.txt), so the word
// access is defined; a may_alias type would keep GCC from vectorising the gathers.
using u32_alias = std::uint32_t;

inline std::uint32_t float_bits(float f) { return std::bit_cast<std::uint32_t>(f); }

inline int in_range(float x) { return static_cast<int>(x < kFastLimit) & static_cast<int>(x > -kFastLimit); }

// rne(n / 2^16), n < 2^24 (texture_fixed.h's rne_shift with k = 16).
inline std::uint32_t rne16(std::uint32_t n) { return (n + 32767u + ((n >> 16) & 1u)) >> 16; }

}  // namespace

inline bool sample_linear_repeat_pot(const RepeatPotLevel& lvl, const float* __restrict s, const float* __restrict t, int n, Rgba8* __restrict out) {
  const float ps = static_cast<float>(256 << lvl.w_log2), pt = static_cast<float>(256 << lvl.h_log2);
  int ok = 1;
  for (int i = 0; i < n; ++i) ok &= in_range(s[i] * ps) & in_range(t[i] * pt);
  if (!ok) return false;
  const std::uint32_t mask_s = (256u << lvl.w_log2) - 1, mask_t = (256u << lvl.h_log2) - 1;
  const std::uint32_t wm = (1u << lvl.w_log2) - 1, hm = (1u << lvl.h_log2) - 1;
  const int wl = lvl.w_log2;
  const u32_alias* __restrict tex = reinterpret_cast<const u32_alias*>(lvl.texels);
  u32_alias* __restrict dst = reinterpret_cast<u32_alias*>(out);
  constexpr std::uint32_t M = 0x00FF00FFu;
  for (int i = 0; i < n; ++i) {
    // u_fx mod 256·N, then x = u_fx - 128: i0 = ⌊x/256⌋ mod N, i1 = i0 + 1 mod N, α = x mod 256.
    const std::uint32_t us = ((float_bits(s[i] * ps + kRoundMagic) & mask_s) - 128u);
    const std::uint32_t ut = ((float_bits(t[i] * pt + kRoundMagic) & mask_t) - 128u);
    const std::uint32_t i0 = (us >> 8) & wm, i1 = (i0 + 1) & wm, j0 = (ut >> 8) & hm, j1 = (j0 + 1) & hm;
    const std::uint32_t a1 = us & 255u, a0 = 256u - a1, b1 = ut & 255u, b0 = 256u - b1;
    const std::uint32_t t00 = tex[(j0 << wl) | i0], t10 = tex[(j0 << wl) | i1];
    const std::uint32_t t01 = tex[(j1 << wl) | i0], t11 = tex[(j1 << wl) | i1];
    // Σ w·τ = b0·(a0·τ00 + a1·τ10) + b1·(a0·τ01 + a1·τ11). The inner sums are at most
    // 256·255 < 2^16, so two channels share a 32-bit lane (r|b and g|a) without carries.
    const std::uint32_t h0rb = (t00 & M) * a0 + (t10 & M) * a1, h1rb = (t01 & M) * a0 + (t11 & M) * a1;
    const std::uint32_t h0ga = ((t00 >> 8) & M) * a0 + ((t10 >> 8) & M) * a1, h1ga = ((t01 >> 8) & M) * a0 + ((t11 >> 8) & M) * a1;
    const std::uint32_t r = rne16(b0 * (h0rb & 0xFFFFu) + b1 * (h1rb & 0xFFFFu));
    const std::uint32_t b = rne16(b0 * (h0rb >> 16) + b1 * (h1rb >> 16));
    const std::uint32_t g = rne16(b0 * (h0ga & 0xFFFFu) + b1 * (h1ga & 0xFFFFu));
    const std::uint32_t a = rne16(b0 * (h0ga >> 16) + b1 * (h1ga >> 16));
    dst[i] = r | (g << 8) | (b << 16) | (a << 24);
  }
  return true;
}

inline bool sample_nearest_repeat_pot(const RepeatPotLevel& lvl, const float* __restrict s, const float* __restrict t, int n, Rgba8* __restrict out) {
  const float ws = static_cast<float>(1 << lvl.w_log2), ht = static_cast<float>(1 << lvl.h_log2);
  int ok = 1;
  for (int i = 0; i < n; ++i) ok &= in_range(s[i] * ws) & in_range(t[i] * ht);
  if (!ok) return false;
  const std::uint32_t wm = (1u << lvl.w_log2) - 1, hm = (1u << lvl.h_log2) - 1;
  const int wl = lvl.w_log2;
  const u32_alias* __restrict tex = reinterpret_cast<const u32_alias*>(lvl.texels);
  u32_alias* __restrict dst = reinterpret_cast<u32_alias*>(out);
  for (int i = 0; i < n; ++i) {
    const float xs = s[i] * ws, xt = t[i] * ht;
    const std::int32_t fs = static_cast<std::int32_t>(xs), ft = static_cast<std::int32_t>(xt);
    const std::int32_t is = fs - (static_cast<float>(fs) > xs ? 1 : 0), it = ft - (static_cast<float>(ft) > xt ? 1 : 0);
    dst[i] = tex[((static_cast<std::uint32_t>(it) & hm) << wl) | (static_cast<std::uint32_t>(is) & wm)];
  }
  return true;
}

// Edge values by k·a (exact, see span_kernels.h), then the weights exactly as interpolate.h.
inline void affine_weights(const double* E, const double* a, double inv_area2, int n, double* __restrict l1, double* __restrict l2) {
  const double E1 = E[1], E2 = E[2], a1 = a[1], a2 = a[2];
  for (int i = 0; i < n; ++i) {
    const double k = i;
    l1[i] = (E1 + k * a1) * inv_area2;
    l2[i] = (E2 + k * a2) * inv_area2;
  }
}

inline void perspective_weights(const double* E, const double* a, const double* iw, int n, double* __restrict l1, double* __restrict l2,
                                double* __restrict inv_p) {
  const double E0 = E[0], E1 = E[1], E2 = E[2], a0 = a[0], a1 = a[1], a2 = a[2], w0 = iw[0], w1 = iw[1], w2 = iw[2];
  for (int i = 0; i < n; ++i) {
    const double k = i;
    const double p0 = (E0 + k * a0) * w0, p1 = (E1 + k * a1) * w1, p2 = (E2 + k * a2) * w2;
    const double ip = 1.0 / ((p0 + p1) + p2);
    l1[i] = p1 * ip;
    l2[i] = p2 * ip;
    inv_p[i] = ip;
  }
}

// Colour planes to 8 bits (interpolate.h eval() then fixed.h to_unorm8_interpolated()):
// v = (a0 + l1·d1) + l2·d2, k = round_even(255·v) clamped to [0, 255]. The rounding is the
// add-and-subtract of 1.5·2^52 (|255·v| < 2^51 for the convex combinations it is given).
inline void eval_colours(const ColourPlanes& p, const double* __restrict l1, const double* __restrict l2, int n, Rgba8* __restrict out) {
  constexpr double kMagic = 6755399441055744.0;  // 1.5 · 2^52
  std::uint32_t* __restrict dst = reinterpret_cast<std::uint32_t*>(out);
  for (int i = 0; i < n; ++i) {
    std::uint32_t word = 0;
    for (int c = 0; c < 4; ++c) {
      const double v = (p.a0[c] + l1[i] * p.d1[c]) + l2[i] * p.d2[c];
      const int k = static_cast<int>(((v * 255.0) + kMagic) - kMagic);
      word |= static_cast<std::uint32_t>(k < 0 ? 0 : (k > 255 ? 255 : k)) << (8 * c);
    }
    dst[i] = word;
  }
}

// s/q and t/q for a 2D lookup without λ, q constant (interpolate.h project_texcoord() and
// tex_value()): S = eval(s)·iq, NaN -> 0, clamped to ±2^24, narrowed to float.
inline void eval_st(const StPlanes& p, double iq, const double* __restrict l1, const double* __restrict l2, int n, float* __restrict s,
                    float* __restrict t) {
  constexpr double kLimit = 16777216.0;  // 2^24, interpolate.h kTexCoordLimit
  // Plane terms in locals: read through `p` inside the loop they could alias the outputs.
  const double sa = p.a0[0], s1 = p.d1[0], s2 = p.d2[0], ta = p.a0[1], t1 = p.d1[1], t2 = p.d2[1];
  for (int i = 0; i < n; ++i) {
    double S = ((sa + l1[i] * s1) + l2[i] * s2) * iq;
    double T = ((ta + l1[i] * t1) + l2[i] * t2) * iq;
    // Selects, not branches (with -fno-trapping-math, raster/CMakeLists.txt, they vectorise).
    S = S == S ? S : 0.0;
    T = T == T ? T : 0.0;
    S = S < -kLimit ? -kLimit : S;
    S = S > kLimit ? kLimit : S;
    T = T < -kLimit ? -kLimit : T;
    T = T > kLimit ? kLimit : T;
    s[i] = static_cast<float>(S);
    t[i] = static_cast<float>(T);
  }
}

extern const SpanKernels kKernels;
const SpanKernels kKernels{sample_linear_repeat_pot, sample_nearest_repeat_pot, affine_weights, perspective_weights, eval_colours, eval_st};

}  // namespace ffr::FFR_ISA_NS
