// raster/span_kernels_impl.h — the kernels of the chunk shader (span_kernels.h), compiled once
// per instruction set by span_kernels_<isa>.cpp into namespace ffr::FFR_ISA_NS (per-file flags
// in raster/CMakeLists.txt), where shade_chunk_impl.h calls them directly. Scalar loops written so the compiler vectorises
// them: structure of arrays in, no branch per fragment but the range check, which is
// accumulated and tested once per chunk. Only integer arithmetic and exact float products and
// one correctly rounded float addition: the same bytes on every ISA. No product is fused with
// a sum: the build has -ffp-contract=off, which is the guarantee (under clang the AVX-512 flags
// enable FMA; only the AVX2 file has -mno-fma; docs/datapath.md §9).
//
// Why the float arithmetic is exact. A coordinate s is a float; N and 256·N are powers of two,
// so x = s·256·N is an exact float product (no overflow below |x| < 2^22, and scaling by a power
// of two >= 1 never loses bits). For |x| < 2^22, x + 1.5·2^23 lies in [2^23, 2^24) where the
// float spacing is 1, so that one addition rounds x to the nearest integer, ties to even (the
// default rounding mode), and its low 23 mantissa bits hold round(x) + 2^22. 256·N divides
// 2^22 (N <= 16384), so those bits masked by 256·N - 1 are round(x) mod 256·N — texture.cpp's
// round_even(s·p) & (p - 1) for REPEAT. For NEAREST, ⌊x⌋ is the truncation minus one where it
// rounded up (exact: |x| < 2^22 converts to and from int32 exactly).
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "raster/fixed.h"
#include "raster/interpolate.h"
#include "raster/span_kernels.h"
#include "raster/texture.h"
#include "raster/texture_fixed.h"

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

namespace {

constexpr std::uint32_t kRbMask = 0x00FF00FFu;

// Two adjacent texels as one 8-byte load (the first in the low half: little-endian x86).
inline std::uint64_t load64(const std::uint32_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}
inline std::uint32_t lo32(std::uint64_t v) { return static_cast<std::uint32_t>(v); }
inline std::uint32_t hi32(std::uint64_t v) { return static_cast<std::uint32_t>(v >> 32); }

// The bilinear filter of one footprint (weights a0 + a1 = 256, b0 + b1 = 256): Σ w·τ =
// b0·(a0·τ00 + a1·τ10) + b1·(a0·τ01 + a1·τ11), rounded once. The inner sums are at most
// 256·255 < 2^16, so two channels share a 32-bit lane (r|b and g|a) without carries.
inline std::uint32_t bilinear(std::uint32_t t00, std::uint32_t t10, std::uint32_t t01, std::uint32_t t11, std::uint32_t a0, std::uint32_t a1,
                              std::uint32_t b0, std::uint32_t b1) {
  constexpr std::uint32_t M = kRbMask;
  const std::uint32_t h0rb = (t00 & M) * a0 + (t10 & M) * a1, h1rb = (t01 & M) * a0 + (t11 & M) * a1;
  const std::uint32_t h0ga = ((t00 >> 8) & M) * a0 + ((t10 >> 8) & M) * a1, h1ga = ((t01 >> 8) & M) * a0 + ((t11 >> 8) & M) * a1;
  const std::uint32_t r = rne16(b0 * (h0rb & 0xFFFFu) + b1 * (h1rb & 0xFFFFu));
  const std::uint32_t b = rne16(b0 * (h0rb >> 16) + b1 * (h1rb >> 16));
  const std::uint32_t g = rne16(b0 * (h0ga & 0xFFFFu) + b1 * (h1ga & 0xFFFFu));
  const std::uint32_t a = rne16(b0 * (h0ga >> 16) + b1 * (h1ga >> 16));
  return r | (g << 8) | (b << 16) | (a << 24);
}

// Loops kept scalar: GCC through the function's optimize attribute, clang through a loop pragma.
#if defined(__clang__)
#define FFR_SCALAR_FUNCTION [[gnu::noinline]]
#define FFR_SCALAR_LOOP _Pragma("clang loop vectorize(disable)")
#else
#define FFR_SCALAR_FUNCTION [[gnu::noinline, gnu::optimize("no-tree-vectorize")]]
#define FFR_SCALAR_LOOP
#endif

// The texel pairs of rows j0 and j0 + 1 at indices k[i] and k[i] + stride, one pixel at a time:
// the vectorised loops around it read and write them contiguously, where a vector gather (or
// GCC's emulation of one: two inserts per element) costs more than the scalar loads.
FFR_SCALAR_FUNCTION void gather_pairs(const std::uint32_t* __restrict tex, const std::uint32_t* __restrict k, std::uint32_t stride, int n,
                                      std::uint64_t* __restrict r0, std::uint64_t* __restrict r1) {
  FFR_SCALAR_LOOP
  for (int i = 0; i < n; ++i) {
    r0[i] = load64(tex + k[i]);
    r1[i] = load64(tex + k[i] + stride);
  }
}

// The weights and texel pairs of a chunk, in the kernel's frame.
struct LinearScratch {
  std::uint32_t k[kMaxKernelSpan], us[kMaxKernelSpan], ut[kMaxKernelSpan];
  std::uint64_t r0[kMaxKernelSpan], r1[kMaxKernelSpan];
};

[[gnu::noinline]] void linear_indices(const float* __restrict s, const float* __restrict t, float ps, float pt, std::uint32_t mask_s,
                                      std::uint32_t mask_t, std::uint32_t wm, std::uint32_t hm, int wl, int n, std::uint32_t* __restrict k,
                                      std::uint32_t* __restrict us_out, std::uint32_t* __restrict ut_out) {
  for (int i = 0; i < n; ++i) {
    const std::uint32_t us = ((float_bits(s[i] * ps + kRoundMagic) & mask_s) - 128u);
    const std::uint32_t ut = ((float_bits(t[i] * pt + kRoundMagic) & mask_t) - 128u);
    const std::uint32_t i0 = (us >> 8) & wm, j0 = (ut >> 8) & hm;
    k[i] = (j0 << wl) + j0 + i0;  // rows of W + 1
    us_out[i] = us;
    ut_out[i] = ut;
  }
}

[[gnu::noinline]] void linear_filter(const std::uint32_t* __restrict us_in, const std::uint32_t* __restrict ut_in, const std::uint64_t* __restrict r0,
                                     const std::uint64_t* __restrict r1, int n, std::uint32_t* __restrict dst) {
  for (int i = 0; i < n; ++i) {
    const std::uint32_t us = us_in[i], ut = ut_in[i];
    const std::uint32_t a1 = us & 255u, a0 = 256u - a1, b1 = ut & 255u, b0 = 256u - b1;
    dst[i] = bilinear(lo32(r0[i]), hi32(r0[i]), lo32(r1[i]), hi32(r1[i]), a0, a1, b0, b1);
  }
}

// LINEAR on K levels of equal size read at the same coordinates (K = 2: a normal map and a base
// texture on one set of UVs): the texel addresses and weights are computed once. Three passes:
// the addresses and weights (vectorised), the texel pairs (scalar loads), the filter
// (vectorised).
template <int K>
[[gnu::noinline]] bool linear_repeat_pot(const RepeatPotLevel& lvl0, const Rgba8* __restrict texels0, const Rgba8* __restrict texels1,
                                         const float* __restrict s, const float* __restrict t, int n, Rgba8* __restrict out0,
                                         Rgba8* __restrict out1) {
  const RepeatPotLevel* lvl = &lvl0;
  const float ps = static_cast<float>(256 << lvl[0].w_log2), pt = static_cast<float>(256 << lvl[0].h_log2);
  int ok = 1;
  for (int i = 0; i < n; ++i) ok &= in_range(s[i] * ps) & in_range(t[i] * pt);
  if (!ok) return false;
  const std::uint32_t mask_s = (256u << lvl[0].w_log2) - 1, mask_t = (256u << lvl[0].h_log2) - 1;
  const std::uint32_t wm = (1u << lvl[0].w_log2) - 1, hm = (1u << lvl[0].h_log2) - 1;
  const int wl = lvl[0].w_log2;
  const std::uint32_t stride = (1u << wl) + 1;
  LinearScratch m;
  // u_fx mod 256·N, then x = u_fx - 128: i0 = ⌊x/256⌋ mod N, i1 = i0 + 1 mod N, α = x mod 256;
  // i1 = i0 + 1 and j1 = j0 + 1 wrap to 0 through the repeated column and row.
  linear_indices(s, t, ps, pt, mask_s, mask_t, wm, hm, wl, n, m.k, m.us, m.ut);
  gather_pairs(reinterpret_cast<const u32_alias*>(texels0), m.k, stride, n, m.r0, m.r1);
  linear_filter(m.us, m.ut, m.r0, m.r1, n, reinterpret_cast<u32_alias*>(out0));
  if constexpr (K == 2) {
    gather_pairs(reinterpret_cast<const u32_alias*>(texels1), m.k, stride, n, m.r0, m.r1);
    linear_filter(m.us, m.ut, m.r0, m.r1, n, reinterpret_cast<u32_alias*>(out1));
  }
  return true;
}

// The texels at indices k[i], one pixel at a time (as gather_pairs()).
FFR_SCALAR_FUNCTION void gather_texels(const std::uint32_t* __restrict tex, const std::uint32_t* __restrict k, int n,
                                       std::uint32_t* __restrict out) {
  FFR_SCALAR_LOOP
  for (int i = 0; i < n; ++i) out[i] = tex[k[i]];
}

[[gnu::noinline]] void nearest_indices(const float* __restrict s, const float* __restrict t, float ws, float ht, std::uint32_t wm, std::uint32_t hm,
                                       int wl, int n, std::uint32_t* __restrict k) {
  for (int i = 0; i < n; ++i) {
    // ⌊x⌋ exactly (|x| < 2^22): roundps/vrndscaleps toward -inf where the ISA has it.
    const std::int32_t is = static_cast<std::int32_t>(std::floor(s[i] * ws)), it = static_cast<std::int32_t>(std::floor(t[i] * ht));
    const std::uint32_t j = static_cast<std::uint32_t>(it) & hm;
    k[i] = (j << wl) + j + (static_cast<std::uint32_t>(is) & wm);  // rows of W + 1
  }
}

template <int K>
[[gnu::noinline]] bool nearest_repeat_pot(const RepeatPotLevel& lvl0, const Rgba8* __restrict texels0, const Rgba8* __restrict texels1,
                                          const float* __restrict s, const float* __restrict t, int n, Rgba8* __restrict out0,
                                          Rgba8* __restrict out1) {
  const RepeatPotLevel* lvl = &lvl0;
  const float ws = static_cast<float>(1 << lvl[0].w_log2), ht = static_cast<float>(1 << lvl[0].h_log2);
  int ok = 1;
  for (int i = 0; i < n; ++i) ok &= in_range(s[i] * ws) & in_range(t[i] * ht);
  if (!ok) return false;
  const std::uint32_t wm = (1u << lvl[0].w_log2) - 1, hm = (1u << lvl[0].h_log2) - 1;
  std::uint32_t k[kMaxKernelSpan];
  nearest_indices(s, t, ws, ht, wm, hm, lvl[0].w_log2, n, k);
  gather_texels(reinterpret_cast<const u32_alias*>(texels0), k, n, reinterpret_cast<u32_alias*>(out0));
  if constexpr (K == 2) gather_texels(reinterpret_cast<const u32_alias*>(texels1), k, n, reinterpret_cast<u32_alias*>(out1));
  return true;
}

}  // namespace

// Texel fetch for a level under REPEAT/REPEAT with MIN = MAG (no λ), as texture.cpp's sample()
// computes it: LINEAR u_fx = round_even(256·N·s) mod 256·N, NEAREST ⌊N·s⌋ mod N. Each returns
// false, writing nothing, when some coordinate is outside the exact range (|256·N·s| or
// |256·M·t| >= 2^22, or not finite): the caller then takes the general path. The ...2 forms
// read two levels of one size at the same coordinates (two units on one set of texture
// coordinates): the same bytes as two calls.
inline bool sample_linear_repeat_pot(const RepeatPotLevel& lvl, const float* s, const float* t, int n, Rgba8* out) {
  return linear_repeat_pot<1>(lvl, lvl.texels, nullptr, s, t, n, out, nullptr);
}

inline bool sample_nearest_repeat_pot(const RepeatPotLevel& lvl, const float* s, const float* t, int n, Rgba8* out) {
  return nearest_repeat_pot<1>(lvl, lvl.texels, nullptr, s, t, n, out, nullptr);
}

inline bool sample_linear_repeat_pot2(const RepeatPotLevel& a, const RepeatPotLevel& b, const float* s, const float* t, int n, Rgba8* out_a,
                                      Rgba8* out_b) {
  return linear_repeat_pot<2>(a, a.texels, b.texels, s, t, n, out_a, out_b);
}

inline bool sample_nearest_repeat_pot2(const RepeatPotLevel& a, const RepeatPotLevel& b, const float* s, const float* t, int n, Rgba8* out_a,
                                       Rgba8* out_b) {
  return nearest_repeat_pot<2>(a, a.texels, b.texels, s, t, n, out_a, out_b);
}

// The edge values of fragment i of a chunk: along one row E[j] + i·a[j] (exact: integers below
// 2^51 at every covered pixel), or given per fragment (a chunk gathered from several rows of a
// triangle, fragment.h shade_spans()).
struct RowEdges {
  double E0, E1, E2, a0, a1, a2;
  RowEdges(const double* E, const double* a) : E0(E[0]), E1(E[1]), E2(E[2]), a0(a[0]), a1(a[1]), a2(a[2]) {}
  double e0(int i) const { return E0 + static_cast<double>(i) * a0; }
  double e1(int i) const { return E1 + static_cast<double>(i) * a1; }
  double e2(int i) const { return E2 + static_cast<double>(i) * a2; }
};
struct GivenEdges {
  const double* __restrict p0;
  const double* __restrict p1;
  const double* __restrict p2;
  double e0(int i) const { return p0[i]; }
  double e1(int i) const { return p1[i]; }
  double e2(int i) const { return p2[i]; }
};

// The weights exactly as interpolate.h: affine l_j = e_j · inv_area2 (inv_p, which only
// derivatives read, is then inv_area2), perspective through 1/P.
// Like the loops below, not inlined into the chunk shader: GCC honours __restrict on the
// parameters of a function it compiles on its own, and these loops vectorise only when it knows
// that their arrays (all in one SpanScratch) do not overlap.
template <class Edges>
[[gnu::noinline]] void affine_weights_loop(const Edges& e, double inv_area2, int n, double* __restrict l1, double* __restrict l2) {
  for (int i = 0; i < n; ++i) {
    l1[i] = e.e1(i) * inv_area2;
    l2[i] = e.e2(i) * inv_area2;
  }
}

template <class Edges>
[[gnu::noinline]] void perspective_weights_loop(const Edges& e, const double* iw, int n, double* __restrict l1, double* __restrict l2, double* __restrict inv_p) {
  const double w0 = iw[0], w1 = iw[1], w2 = iw[2];
  for (int i = 0; i < n; ++i) {
    const double p0 = e.e0(i) * w0, p1 = e.e1(i) * w1, p2 = e.e2(i) * w2;
    const double ip = 1.0 / ((p0 + p1) + p2);
    l1[i] = p1 * ip;
    l2[i] = p2 * ip;
    inv_p[i] = ip;
  }
}

// The nearest int in the current rounding mode (cvtsd2si/cvtpd2dq): GCC vectorises its
// __builtin_irint with -fno-math-errno; clang has no such builtin and gets lrint().
inline int irint(double x) {
#if defined(__clang__)
  return static_cast<int>(std::lrint(x));
#else
  return __builtin_irint(x);
#endif
}

// interpolate.h tex_value(): NaN -> 0, clamped to ±2^24, narrowed to float. The clamp is
// applied after the narrowing, which gives the same float: rounding to nearest is monotonic
// and ±2^24 are floats, so a double beyond them (up to ±inf after an overflowing conversion)
// narrows beyond them too, and one within them narrows within them. In float lanes the
// selects vectorise without packing 64-bit masks (GCC sinks selects on a double past the
// conversion, then packs the masks: more work than the clamp). Selects, not branches (with
// -fno-trapping-math, raster/CMakeLists.txt, they vectorise). tests/raster_isa_test
// (ClampMatchesTexValue) compares it with tex_value() through eval_st().
inline float clamp_tex(double v) {
  constexpr float kLimit = 16777216.0f;  // interpolate.h tex_value()
  float f = static_cast<float>(v);
  f = std::bit_cast<float>(std::bit_cast<std::uint32_t>(f) & (f == f ? ~std::uint32_t{0} : 0u));
  f = std::max(f, -kLimit);
  return std::min(f, kLimit);
}

// The four colour planes (r, g, b, a: interpolate.h Plane) by value: read through the planes'
// pointer inside a loop they could alias the outputs, which keeps it scalar.
struct ColourTerms {
  double a0[4], d1[4], d2[4];
  explicit ColourTerms(const Plane* p) {
    for (int c = 0; c < 4; ++c) a0[c] = p[c].a0, d1[c] = p[c].d1, d2[c] = p[c].d2;
  }
};

// The four colour planes at weights (w1, w2) as one RGBA word (interpolate.h eval() and fixed.h
// to_unorm8_interpolated(); the rounding as described at eval_colours()).
inline std::uint32_t colour_word(const ColourTerms& p, double w1, double w2) {
  std::uint32_t word = 0;
  for (int c = 0; c < 4; ++c) {
    const double v = (p.a0[c] + w1 * p.d1[c]) + w2 * p.d2[c];
    const int k = irint(v * 255.0);
    word |= static_cast<std::uint32_t>(k < 0 ? 0 : (k > 255 ? 255 : k)) << (8 * c);
  }
  return word;
}

// Colour planes to 8 bits (interpolate.h eval() then fixed.h to_unorm8_interpolated()):
// v = (a0 + l1·d1) + l2·d2, k = round_even(255·v) clamped to [0, 255]. The rounding is irint()
// in the default rounding mode (nearest, ties to even; cvtpd2dq with -fno-math-errno), equal
// to fixed.h's round_even() wherever |255·v| < 2^31: vertex colours are clamped to [0, 1] and
// the weights of a covered pixel are convex, so v stays within rounding of [0, 1].
[[gnu::noinline]] inline void eval_colours(const Plane* p, const double* __restrict l1, const double* __restrict l2, int n, Rgba8* __restrict out) {
  const ColourTerms c(p);
  std::uint32_t* __restrict dst = reinterpret_cast<std::uint32_t*>(out);
  for (int i = 0; i < n; ++i) dst[i] = colour_word(c, l1[i], l2[i]);
}

// The s and t planes (p[0], p[1]) with a constant 1/q, by value, as ColourTerms. S(w1, w2) =
// eval(s)·iq as interpolate.h eval() and project_texcoord() compute it.
struct StTerms {
  double sa, s1, s2, ta, t1, t2, iq;
  StTerms(const Plane* p, double iq_) : sa(p[0].a0), s1(p[0].d1), s2(p[0].d2), ta(p[1].a0), t1(p[1].d1), t2(p[1].d2), iq(iq_) {}
  double S(double w1, double w2) const { return ((sa + w1 * s1) + w2 * s2) * iq; }
  double T(double w1, double w2) const { return ((ta + w1 * t1) + w2 * t2) * iq; }
};

// s/q and t/q for a 2D lookup without λ, q constant (interpolate.h project_texcoord() and
// tex_value()): S = eval(s)·iq, NaN -> 0, clamped to ±2^24, narrowed to float.
[[gnu::noinline]] inline void eval_st(const Plane* p, double iq, const double* __restrict l1, const double* __restrict l2, int n, float* __restrict s,
                    float* __restrict t) {
  const StTerms st(p, iq);
  for (int i = 0; i < n; ++i) {
    s[i] = clamp_tex(st.S(l1[i], l2[i]));
    t[i] = clamp_tex(st.T(l1[i], l2[i]));
  }
}

namespace {

// tex::kLog2Thresholds with +inf appended, so that a bucket's count can be advanced by
// comparisons without a bound check (m >= +inf is false).
constexpr std::array<double, 129> make_padded_thresholds() {
  std::array<double, 129> t{};
  for (std::size_t i = 0; i < 128; ++i) t[i] = tex::kLog2Thresholds[i];
  t[128] = __builtin_inf();
  return t;
}
constexpr std::array<double, 129> kThresholds = make_padded_thresholds();
// tex::kLog2Buckets widened to 64 bits: vector gathers read 32- and 64-bit elements only.
constexpr std::array<std::int64_t, 128> make_buckets() {
  std::array<std::int64_t, 128> b{};
  for (std::size_t i = 0; i < 128; ++i) b[i] = tex::kLog2Buckets[i];
  return b;
}
constexpr std::array<std::int64_t, 128> kBuckets = make_buckets();

// The level tables of a chain, copied into the kernel's frame: read through the caller's
// reference they might alias the output, which keeps the loop scalar.
struct ChainTables {
  std::uint32_t offset[Texture::kMaxPackedLevels];
  std::uint32_t w_log2[Texture::kMaxPackedLevels], h_log2[Texture::kMaxPackedLevels];
};

// Per-chunk scratch of the trilinear kernel.
struct TrilinearScratch {
  static constexpr int N = kMaxKernelSpan;
  double S[N], T[N], K[N];  // s/q, t/q and (1/P)·(1/q) per fragment
  float s[N], t[N], dsdx[N], dtdx[N], dsdy[N], dtdy[N];
  double rho2[N];
  std::int64_t lambda64[N];
  std::int32_t lambda[N], d1[N], d2[N];
  std::uint32_t f[N];
};


// Σ w·τ per channel of one bilinear footprint at level d (texture.cpp linear_sum(): weights in
// 1/65536, each sum < 2^24), for REPEAT on a POT level.
struct Sums {
  std::uint32_t r, g, b, a;
};

inline Sums level_sums(const ChainTables& c, const std::uint32_t* __restrict tex, std::int32_t d, float s, float t) {
  const std::uint32_t wl = c.w_log2[d], hl = c.h_log2[d], off = c.offset[d];
  // 256·N as a float from its exponent: exact.
  const float ps = std::bit_cast<float>((127u + 8u + wl) << 23), pt = std::bit_cast<float>((127u + 8u + hl) << 23);
  const std::uint32_t mask_s = (256u << wl) - 1, mask_t = (256u << hl) - 1;
  const std::uint32_t wm = (1u << wl) - 1, hm = (1u << hl) - 1;
  const std::uint32_t us = (float_bits(s * ps + kRoundMagic) & mask_s) - 128u;
  const std::uint32_t ut = (float_bits(t * pt + kRoundMagic) & mask_t) - 128u;
  const std::uint32_t i0 = (us >> 8) & wm, j0 = (ut >> 8) & hm;
  const std::uint32_t a1 = us & 255u, a0 = 256u - a1, b1 = ut & 255u, b0 = 256u - b1;
  const std::uint32_t k0 = off + (j0 << wl) + j0 + i0, k1 = k0 + (1u << wl) + 1u;  // rows of W + 1
  const std::uint64_t r0 = load64(tex + k0), r1 = load64(tex + k1);
  const std::uint32_t t00 = lo32(r0), t10 = hi32(r0), t01 = lo32(r1), t11 = hi32(r1);
  constexpr std::uint32_t M = 0x00FF00FFu;
  const std::uint32_t h0rb = (t00 & M) * a0 + (t10 & M) * a1, h1rb = (t01 & M) * a0 + (t11 & M) * a1;
  const std::uint32_t h0ga = ((t00 >> 8) & M) * a0 + ((t10 >> 8) & M) * a1, h1ga = ((t01 >> 8) & M) * a0 + ((t11 >> 8) & M) * a1;
  return {b0 * (h0rb & 0xFFFFu) + b1 * (h1rb & 0xFFFFu), b0 * (h0ga & 0xFFFFu) + b1 * (h1ga & 0xFFFFu), b0 * (h0rb >> 16) + b1 * (h1rb >> 16),
          b0 * (h0ga >> 16) + b1 * (h1ga >> 16)};
}

// λ_fx + bias, clamped (texture.cpp rho2(), texture_fixed.h lambda_fx_from_rho2()) of a ρ²
// that is 0 or a normal double (see the trilinear kernel). 64-bit lanes only: the tables are
// gathered with 64-bit indices.
inline std::int64_t lambda_of_rho2(double r, std::int64_t bias, std::int64_t lo, std::int64_t hi) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(r);
  const std::uint64_t mbits = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1023} << 52);
  const double mant = std::bit_cast<double>(mbits);
  std::int64_t k = kBuckets[(mbits >> 45) & 127];
  k += mant >= kThresholds[static_cast<std::uint64_t>(k)] ? 1 : 0;
  k += mant >= kThresholds[static_cast<std::uint64_t>(k)] ? 1 : 0;
  const std::int64_t e = static_cast<std::int64_t>(bits >> 52) - 1023;
  std::int64_t lambda = (r > 0.0 ? 128 * e + k : -std::int64_t{tex::kLambdaInf}) + bias;
  lambda = lambda < lo ? lo : lambda;
  return lambda > hi ? hi : lambda;
}

// rne(n / 2^24) for n < 2^32 - 2^23 (texture_fixed.h rne_shift with k = 24).
inline std::uint32_t rne24(std::uint32_t n) { return (n + 8388607u + ((n >> 24) & 1u)) >> 24; }

}  // namespace

// Step (3) of the trilinear kernel for one chain's texels: the levels d1, d2 and fraction f per
// fragment (m) to filtered texels.
inline void filter_levels(const ChainTables& ct, const TrilinearScratch& m, bool two_levels, int nv, int n, const Rgba8* texels, Rgba8* out) {
  const std::uint32_t* __restrict tex = reinterpret_cast<const std::uint32_t*>(texels);
  // Results through a frame-local buffer: stored straight to `out` the compiler could not rule
  // out that they feed later texel loads.
  std::uint32_t result[kMaxKernelSpan];
  if (!two_levels) {
    // One level per fragment: rne(A / 2^16), as texture.cpp single_level().
    for (int i = 0; i < nv; ++i) {
      const Sums A = level_sums(ct, tex, m.d1[i], m.s[i], m.t[i]);
      result[i] = rne16(A.r) | rne16(A.g) << 8 | rne16(A.b) << 16 | rne16(A.a) << 24;
    }
  } else {
    // The texels are read-only and never the buffer this loop writes; GCC cannot prove it
    // for the second gather and would keep the loop scalar.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC ivdep
#endif
    for (int i = 0; i < nv; ++i) {
      const std::uint32_t f = m.f[i], f1 = 256u - f;
      const Sums A = level_sums(ct, tex, m.d1[i], m.s[i], m.t[i]);
      const Sums B = level_sums(ct, tex, m.d2[i], m.s[i], m.t[i]);
      result[i] = rne24(f1 * A.r + f * B.r) | rne24(f1 * A.g + f * B.g) << 8 | rne24(f1 * A.b + f * B.b) << 16 | rne24(f1 * A.a + f * B.a) << 24;
    }
  }
  std::memcpy(out, result, static_cast<std::size_t>(n) * 4);
}

// The trilinear kernel for one chain, or for two of the same layout (texels_b: the second
// chain's packed texels, out_b its results; nullptr for one): λ, levels and weights are then
// computed once and only the texel reads repeat. Internal linkage, like the scratch type its
// lambdas capture.
// p: the unit's planes s, t, r, q; g: their gradient terms (interpolate.h).
static inline bool trilinear(const RepeatPotChain& c, const Rgba8* texels_b, const Plane* p, const TexGradient& g, const double* __restrict l1,
                             const double* __restrict l2, const double* __restrict inv_p, const float* st_given, int n, Rgba8* __restrict out,
                             Rgba8* __restrict out_b) {
  TrilinearScratch m;
  // Every loop but the range check and the output runs over whole vectors of 16 lanes: spans of
  // small triangles are short, and scalar tails dominated. The lanes past n read the callers'
  // padding (shade_chunk_impl.h) and are never written out.
  const int nv = (n + 15) & ~15;
  // (1) project_texcoord() with derivatives: s/q, t/q and d(s/q)/dx ... in double, to float.
  // First S = s/q, T = t/q and k = (1/P)·(1/q) (kept in double), then — unless the chunk is
  // proven to magnify throughout, below — the derivatives (gx_s − S·gx_q)·k etc.
  const double gxs = g.gx[0], gxt = g.gx[1], gxq = g.gx[3], gys = g.gy[0], gyt = g.gy[1], gyq = g.gy[3];
  {
    const double sa = p[0].a0, s1 = p[0].d1, s2 = p[0].d2, ta = p[1].a0, t1 = p[1].d1, t2 = p[1].d2;
    const double qa = p[3].a0, q1 = p[3].d1, q2 = p[3].d2;
    if (p[3].constant()) {  // then 1/q is one division for the chunk, as in the general path
      const double iq = 1.0 / qa;
      for (int i = 0; i < nv; ++i) {
        const double S = ((sa + l1[i] * s1) + l2[i] * s2) * iq, T = ((ta + l1[i] * t1) + l2[i] * t2) * iq;
        m.S[i] = S, m.T[i] = T, m.K[i] = inv_p[i] * iq;
        m.s[i] = clamp_tex(S);
        m.t[i] = clamp_tex(T);
      }
    } else {
      for (int i = 0; i < nv; ++i) {
        const double iq = 1.0 / ((qa + l1[i] * q1) + l2[i] * q2);
        const double S = ((sa + l1[i] * s1) + l2[i] * s2) * iq, T = ((ta + l1[i] * t1) + l2[i] * t2) * iq;
        m.S[i] = S, m.T[i] = T, m.K[i] = inv_p[i] * iq;
        m.s[i] = clamp_tex(S);
        m.t[i] = clamp_tex(T);
      }
    }
  }
  // An affine triangle with a constant q samples at its anchored s/q, t/q (interpolate.h
  // coord_anchor(); st_given: n of each, s then t at st_given + kMaxKernelSpan), the derivatives
  // above still from the weights.
  if (st_given) {
    std::copy_n(st_given, n, m.s);
    std::copy_n(st_given + kMaxKernelSpan, n, m.t);
  }
  // The exact range of the fixed-point texel coordinates, at the base level (the largest).
  {
    const float ps = static_cast<float>(256 * c.base_w), pt = static_cast<float>(256 * c.base_h);
    int ok = 1;
    for (int i = 0; i < n; ++i) ok &= in_range(m.s[i] * ps) & in_range(m.t[i] * pt);
    if (!ok) return false;
  }
  // Magnified throughout: the single-level kernel (or its pair) on the base level at s, t, which
  // the range check above has admitted.
  const auto base_level_only = [&] {
    const std::size_t b = static_cast<std::size_t>(c.base);
    const RepeatPotLevel lvl{c.texels + c.offset[b], c.w_log2[b], c.h_log2[b]};
    if (!texels_b) return sample_linear_repeat_pot(lvl, m.s, m.t, n, out);
    const RepeatPotLevel lvl_b{texels_b + c.offset[b], c.w_log2[b], c.h_log2[b]};
    return sample_linear_repeat_pot2(lvl, lvl_b, m.s, m.t, n, out, out_b);
  };
  // A chunk proven to magnify throughout needs no derivatives: the single-level kernel on s, t.
  // Every fragment's derivative is at most (|g_s| + max|S|·|g_q|)·max|k| in magnitude, up to
  // the roundings of its evaluation (three double operations and the narrowing to float, below
  // 2^-23 relative; tex_value()'s clamp only shrinks it), so B = max over x, y of
  // (D_s·w)² + (D_t·h)², scaled by 1 + 2^-16, is at least every fragment's ρ², and λ is
  // non-decreasing in ρ²: λ(B) <= 0 means every λ <= 0 (c = 0). The maxima are taken over the
  // bits of |x| (integer maxima vectorise; a NaN's bits exceed infinity's, so a NaN or infinite
  // value gives a non-finite B, and the full path).
  {
    std::uint64_t smax = 0, tmax = 0, kmax = 0;
    constexpr std::uint64_t kAbs = ~(std::uint64_t{1} << 63);
    for (int i = 0; i < n; ++i) {
      const std::uint64_t bs = std::bit_cast<std::uint64_t>(m.S[i]) & kAbs, bt = std::bit_cast<std::uint64_t>(m.T[i]) & kAbs,
                          bk = std::bit_cast<std::uint64_t>(m.K[i]) & kAbs;
      smax = bs > smax ? bs : smax;
      tmax = bt > tmax ? bt : tmax;
      kmax = bk > kmax ? bk : kmax;
    }
    const double S = std::bit_cast<double>(smax), T = std::bit_cast<double>(tmax), K = std::bit_cast<double>(kmax);
    const double w = c.base_w, h = c.base_h;
    const double dxs = (std::fabs(gxs) + S * std::fabs(gxq)) * K * w, dxt = (std::fabs(gxt) + T * std::fabs(gxq)) * K * h;
    const double dys = (std::fabs(gys) + S * std::fabs(gyq)) * K * w, dyt = (std::fabs(gyt) + T * std::fabs(gyq)) * K * h;
    const double bx = dxs * dxs + dxt * dxt, by = dys * dys + dyt * dyt;
    const double bound = (bx < by ? by : bx) * (1.0 + 0x1p-16);
    if (bound < 0x1p1000 && lambda_of_rho2(bound, c.bias_fx, c.min_fx, c.max_fx) <= 0) {
      return base_level_only();
    }
  }
  for (int i = 0; i < nv; ++i) {
    const double S = m.S[i], T = m.T[i], k = m.K[i];
    m.dsdx[i] = clamp_tex((gxs - S * gxq) * k);
    m.dtdx[i] = clamp_tex((gxt - T * gxq) * k);
    m.dsdy[i] = clamp_tex((gys - S * gyq) * k);
    m.dtdy[i] = clamp_tex((gyt - T * gyq) * k);
  }
  // (2) λ_fx = round(128·log2 ρ²) + bias, clamped (texture.cpp rho2(), texture_fixed.h
  // lambda_fx_from_rho2()). ρ² of float derivatives times sizes >= 1 is 0 or a normal double
  // below 2^78, never subnormal or infinite, so the exponent and mantissa come straight from
  // the bits, and the bucket count advances at most twice (texture_fixed.h).
  {
    const double w = c.base_w, h = c.base_h;
    for (int i = 0; i < nv; ++i) {
      const double ux = static_cast<double>(m.dsdx[i]) * w, vx = static_cast<double>(m.dtdx[i]) * h;
      const double uy = static_cast<double>(m.dsdy[i]) * w, vy = static_cast<double>(m.dtdy[i]) * h;
      const double rx = ux * ux + vx * vx, ry = uy * uy + vy * vy;
      m.rho2[i] = rx < ry ? ry : rx;
    }
    // Chunks that magnify throughout read the base level only: the single-level kernel. λ is
    // a non-decreasing function of ρ² (the bucket count is monotonic in the mantissa and at most
    // 128, so crossing a power of two never lowers 128·e + k; the bias and clamps keep the
    // order), so the chunk's largest λ is λ of its largest ρ², and λ <= 0 there means every
    // fragment magnifies (c = 0).
    {
      // ρ² >= +0 (a sum of squares) is never NaN, so its bits order as unsigned integers: an
      // integer maximum, which vectorises (a floating-point one stays a serial chain).
      std::uint64_t rmax = 0;
      for (int i = 0; i < n; ++i) {
        const std::uint64_t b = std::bit_cast<std::uint64_t>(m.rho2[i]);
        rmax = b > rmax ? b : rmax;
      }
      if (lambda_of_rho2(std::bit_cast<double>(rmax), c.bias_fx, c.min_fx, c.max_fx) <= 0) {
        return base_level_only();
      }
    }
    for (int i = 0; i < nv; ++i) m.lambda64[i] = lambda_of_rho2(m.rho2[i], c.bias_fx, c.min_fx, c.max_fx);
    for (int i = 0; i < nv; ++i) m.lambda[i] = static_cast<std::int32_t>(m.lambda64[i]);
  }
  // (3) Levels and the fraction (texture.cpp sample_one(), c = 0): magnification reads the
  // base level; base + ⌊λ⌋ >= q reads q; otherwise levels d1 = base + ⌊λ⌋ and d1 + 1 mixed by
  // f = frac(λ) in 1/256 — f = 0 reads d1 twice, which rounds as one level does (256·A / 2^24
  // = A / 2^16). One rounding of (256 - f)·A + f·B, each sum < 2^24.
  {
    const std::int32_t base = c.base, q = c.q, span = c.q - c.base;
    ChainTables ct;
    for (int d = 0; d < Texture::kMaxPackedLevels; ++d) {
      ct.offset[d] = c.offset[static_cast<std::size_t>(d)];
      ct.w_log2[d] = static_cast<std::uint32_t>(c.w_log2[static_cast<std::size_t>(d)]);
      ct.h_log2[d] = static_cast<std::uint32_t>(c.h_log2[static_cast<std::size_t>(d)]);
    }
    std::uint32_t any_f = 0;
    for (int i = 0; i < n; ++i) any_f |= m.lambda[i] > 0 && (m.lambda[i] >> 8) < span ? static_cast<std::uint32_t>(m.lambda[i] & 255) : 0u;
    for (int i = 0; i < nv; ++i) {
      const std::int32_t lambda = m.lambda[i];
      const std::int32_t whole = lambda >> 8;
      const bool minify = lambda > 0;
      const bool top = whole >= span;
      m.d1[i] = !minify ? base : (top ? q : base + whole);
      m.f[i] = (minify && !top) ? static_cast<std::uint32_t>(lambda & 255) : 0u;
      m.d2[i] = m.d1[i] + (m.f[i] != 0 ? 1 : 0);
    }
    filter_levels(ct, m, any_f != 0, nv, n, c.texels, out);
    if (texels_b) filter_levels(ct, m, any_f != 0, nv, n, texels_b, out_b);
  }
  return true;
}

// LINEAR_MIPMAP_LINEAR / LINEAR under REPEAT/REPEAT on a packed POT chain: interpolate.h's
// project_texcoord() with derivatives, then texture.cpp's sample() (λ from ρ², bias and clamps,
// level selection, two bilinear levels and one rounding). False, writing nothing, when some
// coordinate is outside the exact range (|256·W_base·s| or |256·H_base·t| >= 2^22): the caller
// then takes the general path for the chunk. l1, l2 and inv_p hold round_up(n, 16) finite-or-not
// values: the kernel computes whole vectors and writes n results.
inline bool sample_trilinear_repeat_pot(const RepeatPotChain& c, const Plane* p, const TexGradient& g, const double* l1, const double* l2,
                                        const double* inv_p, const float* st_given, int n, Rgba8* out) {
  return trilinear(c, nullptr, p, g, l1, l2, inv_p, st_given, n, out, nullptr);
}

// The same for two chains of one layout (same_layout(): sizes, levels, LOD parameters) read at
// the same coordinates: `a`'s and texels_b (the second chain's packed texels). The same bytes as
// two calls; λ, levels and weights are computed once.
inline bool sample_trilinear_repeat_pot2(const RepeatPotChain& a, const Rgba8* texels_b, const Plane* p, const TexGradient& g, const double* l1,
                                         const double* l2, const double* inv_p, const float* st_given, int n, Rgba8* out_a, Rgba8* out_b) {
  return trilinear(a, texels_b, p, g, l1, l2, inv_p, st_given, n, out_a, out_b);
}

// The colours of an affine triangle (interpolate.h anchored_row(), colour_at()): per channel the
// row value fl(A + fl(r·Dy)) and Dx; a chunk of one row has one row value per channel, a chunk
// gathered from several rows one per fragment (AnchoredGiven).
struct ColourSlopes {
  float dx[4];
};

namespace {

// 0, 1, 2, ... as T (exact): the step counts or column offsets along a row piece, without an
// integer conversion in the loops.
template <class T>
constexpr std::array<T, kMaxKernelSpan> make_steps() {
  std::array<T, kMaxKernelSpan> k{};
  for (int i = 0; i < kMaxKernelSpan; ++i) k[static_cast<std::size_t>(i)] = static_cast<T>(i);
  return k;
}
alignas(64) constexpr std::array<float, kMaxKernelSpan> kStepsF = make_steps<float>();
alignas(64) constexpr std::array<double, kMaxKernelSpan> kSteps = make_steps<double>();

// The nearest int of a float in the current rounding mode (cvtps2dq), as irint() for doubles.
inline int irintf(float x) {
#if defined(__clang__)
  return static_cast<int>(std::lrintf(x));
#else
  return __builtin_irintf(x);
#endif
}

// colour_at() of four channels as one RGBA word: the clamp to [0, 255] first, so the
// conversion rounds to nearest, ties to even, exactly as round_even_f() (|v| < 2^22). The clamp
// is taken on the bit patterns as int32 (two integer min/max, where GCC turns the float selects
// into five mask operations): a float >= +0 orders like its bits, a negative one has negative
// bits. That is colour_at()'s clamp for every finite v, and v is finite: vertex colours lie in
// [0, 1] and the weights at an anchor in [-2^51, 2^51], so |A| < 2^60, |Dx|, |Dy| < 2^42 and
// |V| < 2^61, far below float's range.
inline std::uint32_t anchored_word(const float* row, const float* dx, float j) {
  constexpr std::int32_t k255 = 0x437F0000;  // 255.0f
  std::uint32_t word = 0;
  for (int c = 0; c < 4; ++c) {
    const float v = row[c] + j * dx[c];
    std::int32_t b = std::bit_cast<std::int32_t>(v);
    b = b > 0 ? b : 0;
    b = b < k255 ? b : k255;
    word |= static_cast<std::uint32_t>(irintf(std::bit_cast<float>(b))) << (8 * c);
  }
  return word;
}

}  // namespace

// A chunk of one row: row values `row`, column offset j0 + i of fragment i.
[[gnu::noinline]] inline void anchored_colours_row(const float* row_, const ColourSlopes& s, float j0, int n, Rgba8* __restrict out) {
  const float row[4] = {row_[0], row_[1], row_[2], row_[3]};
  const float dx[4] = {s.dx[0], s.dx[1], s.dx[2], s.dx[3]};
  std::uint32_t* __restrict dst = reinterpret_cast<std::uint32_t*>(out);
  for (int i = 0; i < n; ++i) dst[i] = anchored_word(row, dx, j0 + kStepsF[static_cast<std::size_t>(i)]);
}

// A gathered chunk in one anchor block: anchor values A, column and row offsets j, r per
// fragment, the row value fl(A + fl(r·Dy)) formed per fragment.
[[gnu::noinline]] inline void anchored_colours_block(const float* A_, const float* dy_, const ColourSlopes& s, const float* __restrict j,
                                                     const float* __restrict r, int n, Rgba8* __restrict out) {
  const float A[4] = {A_[0], A_[1], A_[2], A_[3]};
  const float dy[4] = {dy_[0], dy_[1], dy_[2], dy_[3]};
  const float dx[4] = {s.dx[0], s.dx[1], s.dx[2], s.dx[3]};
  std::uint32_t* __restrict dst = reinterpret_cast<std::uint32_t*>(out);
  for (int i = 0; i < n; ++i) {
    const float row[4] = {A[0] + r[i] * dy[0], A[1] + r[i] * dy[1], A[2] + r[i] * dy[2], A[3] + r[i] * dy[3]};
    dst[i] = anchored_word(row, dx, j[i]);
  }
}

// A gathered chunk: row values r0..r3 and column offsets j per fragment.
[[gnu::noinline]] inline void anchored_colours_given(const float* __restrict r0, const float* __restrict r1, const float* __restrict r2,
                                                     const float* __restrict r3, const ColourSlopes& s, const float* __restrict j, int n,
                                                     Rgba8* __restrict out) {
  const float dx[4] = {s.dx[0], s.dx[1], s.dx[2], s.dx[3]};
  std::uint32_t* __restrict dst = reinterpret_cast<std::uint32_t*>(out);
  for (int i = 0; i < n; ++i) {
    const float row[4] = {r0[i], r1[i], r2[i], r3[i]};
    dst[i] = anchored_word(row, dx, j[i]);
  }
}

// s/q and t/q of an affine triangle with a constant q (interpolate.h coord_at()): the row values
// rs, rt and slopes dxs, dxt, column offset j0 + i of fragment i (a chunk of one row) ...
[[gnu::noinline]] inline void anchored_st_row(float rs, float rt, float dxs, float dxt, float j0, int n, float* __restrict s, float* __restrict t) {
  for (int i = 0; i < n; ++i) {
    const float j = j0 + kStepsF[static_cast<std::size_t>(i)];
    s[i] = clamp_coord(rs + j * dxs);
    t[i] = clamp_coord(rt + j * dxt);
  }
}

// ... or, a gathered chunk in one anchor block, from the anchor values and per fragment offsets ...
[[gnu::noinline]] inline void anchored_st_block(float as, float at, float dys, float dyt, float dxs, float dxt, const float* __restrict j,
                                                const float* __restrict r, int n, float* __restrict s, float* __restrict t) {
  for (int i = 0; i < n; ++i) {
    s[i] = clamp_coord((as + r[i] * dys) + j[i] * dxs);
    t[i] = clamp_coord((at + r[i] * dyt) + j[i] * dxt);
  }
}

// ... or row values and column offsets per fragment (a gathered chunk in several blocks).
[[gnu::noinline]] inline void anchored_st_given(const float* __restrict rs, const float* __restrict rt, float dxs, float dxt, const float* __restrict j,
                                                int n, float* __restrict s, float* __restrict t) {
  for (int i = 0; i < n; ++i) {
    s[i] = clamp_coord(rs[i] + j[i] * dxs);
    t[i] = clamp_coord(rt[i] + j[i] * dxt);
  }
}

namespace {

template <CompareFunc F, class Edges>
bool depth_loop(const double* dp, const Edges& e, int n, const std::uint32_t* __restrict stored, std::uint32_t* __restrict z,
                std::uint8_t* __restrict live) {
  constexpr double kMax = 4294967295.0;  // fixed.h kDepthMax
  const double z0 = dp[0], g1 = dp[1], g2 = dp[2];
  std::uint32_t any = 0;
  for (int i = 0; i < n; ++i) {
    // interpolate.h eval_depth(): round_even((z0 + e1·g1) + e2·g2), clamped to [0, 2^32 - 1].
    const double v = round_even((z0 + e.e1(i) * g1) + e.e2(i) * g2);
    const double c = v > 0.0 ? (v < kMax ? v : kMax) : 0.0;
    // c is an integer in [0, 2^32 - 1]: c - 2^31 is exact and fits int32, so the signed
    // conversion (one instruction per vector below AVX-512) plus the sign flip is the uint32.
    const std::uint32_t zi = static_cast<std::uint32_t>(static_cast<std::int32_t>(c - 2147483648.0)) ^ 0x80000000u;
    const std::uint32_t pass = compare(F, zi, stored[i]) ? 1u : 0u;
    z[i] = zi;
    live[i] = static_cast<std::uint8_t>(pass);
    any |= pass;
  }
  return any != 0;
}

}  // namespace

// interpolate.h's eval_depth() at edge values e1, e2 and the depth test against `stored`
// (combiners/state.h compare()): z and live (0/1) per fragment; returns whether any fragment
// passed. dp = {z0, g1, g2} of interpolate.h's DepthPlane.
template <class Edges>
bool depth_test(const double* dp, const Edges& e, int n, CompareFunc f, const std::uint32_t* stored, std::uint32_t* z, std::uint8_t* live) {
  switch (f) {
    case CompareFunc::Never: return depth_loop<CompareFunc::Never>(dp, e, n, stored, z, live);
    case CompareFunc::Less: return depth_loop<CompareFunc::Less>(dp, e, n, stored, z, live);
    case CompareFunc::Equal: return depth_loop<CompareFunc::Equal>(dp, e, n, stored, z, live);
    case CompareFunc::Lequal: return depth_loop<CompareFunc::Lequal>(dp, e, n, stored, z, live);
    case CompareFunc::Greater: return depth_loop<CompareFunc::Greater>(dp, e, n, stored, z, live);
    case CompareFunc::Notequal: return depth_loop<CompareFunc::Notequal>(dp, e, n, stored, z, live);
    case CompareFunc::Gequal: return depth_loop<CompareFunc::Gequal>(dp, e, n, stored, z, live);
    case CompareFunc::Always: return depth_loop<CompareFunc::Always>(dp, e, n, stored, z, live);
  }
  return true;
}

// out[k] = E + k·a for k < n (a multiple of 8).
inline void fill_row(double E, double a, int n, double* __restrict out) {
  // Blocks of a fixed 8: straight-line vector code, no prologue or epilogue per row.
  for (int k0 = 0; k0 < n; k0 += 8)
    for (int k = k0; k < k0 + 8; ++k) out[k] = E + kSteps[static_cast<std::size_t>(k)] * a;
}

// The edge values of a chunk gathered from `count` row pieces: piece p has len[p] fragments and
// edge values E[3p + j] at its first; fragment k of it gets E[3p + j] + k·a[j] (exact, as
// above) in e[j], the pieces one after another. Whole blocks of 8 per piece: up to 7 values
// past the chunk's end are written (e[j] holds kMaxKernelSpan + 8). Edges j0..2 only: an affine
// triangle's weights, depth and planes read e1 and e2.
[[gnu::noinline]] inline void fill_edges(const double* E, const int* len, int count, const double* a, int j0, double* const* e) {
  int o = 0;
  for (int p = 0; p < count; ++p) {
    // Whole blocks of 8, so the loop has no scalar tail: the values past the piece land where
    // the next piece (or the caller's padding) is written next.
    const int n8 = (len[p] + 7) & ~7;
    for (int j = j0; j < 3; ++j) fill_row(E[3 * p + j], a[j], n8, e[j] + o);
    o += len[p];
  }
}

// d[k] = z[k] where passed[k] (0 or 1), else unchanged, for k < n: the depth write.
[[gnu::noinline]] inline void write_passed(const std::uint8_t* __restrict passed, const std::uint32_t* __restrict z, int n, std::uint32_t* __restrict d) {
  for (int i = 0; i < n; ++i) d[i] ^= (d[i] ^ z[i]) & (0u - static_cast<std::uint32_t>(passed[i]));
}

}  // namespace ffr::FFR_ISA_NS

#undef FFR_SCALAR_FUNCTION
#undef FFR_SCALAR_LOOP
