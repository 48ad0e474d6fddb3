// raster/span_kernels.h — the specialised span kernels of the fast path, chosen once per draw
// (GL 1.5 §3.8.7-§3.8.9 texel fetch for the common samplers). In: structure-of-arrays chunks of
// per-fragment values. Out: the same bytes the general code (texture.cpp sample()) produces,
// for the cases each kernel accepts; raster/README.md ("Span kernels") states the conditions.
#pragma once

#include <cstdint>

#include "combiners/isa.h"
#include "combiners/unorm8.h"
#include "raster/texture.h"

namespace ffr {

// A 2D level with power-of-two sides W × H, read with REPEAT on s and t, in the layout of
// Texture::packed(): rows of W + 1 texels, H + 1 rows, column W and row H repeating 0.
struct RepeatPotLevel {
  const Rgba8* texels = nullptr;
  int w_log2 = 0, h_log2 = 0;
};

// Fast texel fetch for a level under REPEAT/REPEAT with MIN = MAG (no λ), as texture.cpp's
// sample() computes it: LINEAR u_fx = round_even(256·N·s) mod 256·N, NEAREST ⌊N·s⌋ mod N.
// Both return false, writing nothing, when some coordinate is outside the kernel's exact range
// (|256·N·s| or |256·M·t| >= 2^22, or not finite); the caller then uses sample_span().
// Four colour planes (r, g, b, a) and the planes of s and t, unpacked from interpolate.h's
// Plane {a0, d1, d2}.
struct ColourPlanes {
  double a0[4], d1[4], d2[4];
};
struct StPlanes {
  double a0[2], d1[2], d2[2];
};

// The planes of s, t and q (interpolate.h Plane {a0, d1, d2}) and the gradient terms of s, t
// and q (interpolate.h TexGradient gx, gy) of one unit, for the trilinear kernel.
struct TexPlanes {
  double a0[3], d1[3], d2[3];
  double gx[3], gy[3];
  bool q_constant = false;  // then 1/q is 1/a0[2] for every fragment, as in fragment.cpp
};

// The most fragments one kernel call takes (raster/fragment.h kSpanChunk is at most this).
inline constexpr int kMaxKernelSpan = 256;

struct SpanKernels {
  bool (*sample_linear_repeat_pot)(const RepeatPotLevel& lvl, const float* s, const float* t, int n, Rgba8* out);
  bool (*sample_nearest_repeat_pot)(const RepeatPotLevel& lvl, const float* s, const float* t, int n, Rgba8* out);
  // The same for two levels of equal size read at the same coordinates (two units on one set of
  // texture coordinates): texel addresses and weights computed once; the same bytes as two calls.
  bool (*sample_linear_repeat_pot2)(const RepeatPotLevel& a, const RepeatPotLevel& b, const float* s, const float* t, int n, Rgba8* out_a,
                                    Rgba8* out_b);
  bool (*sample_nearest_repeat_pot2)(const RepeatPotLevel& a, const RepeatPotLevel& b, const float* s, const float* t, int n, Rgba8* out_a,
                                     Rgba8* out_b);
  // Barycentric weights of n fragments from x: edge values e_i = E[i] + k·a[i] at fragment k
  // (exact: integers below 2^51), then interpolate.h's formulas. Affine triangles: l_j = e_j ·
  // inv_area2 (no inv_p, which only derivatives read); otherwise perspective_weights() with iw.
  void (*affine_weights)(const double* E, const double* a, double inv_area2, int n, double* l1, double* l2);
  void (*perspective_weights)(const double* E, const double* a, const double* iw, int n, double* l1, double* l2, double* inv_p);
  // LINEAR_MIPMAP_LINEAR / LINEAR under REPEAT/REPEAT on a packed POT chain: interpolate.h's
  // project_texcoord() with derivatives, then texture.cpp's sample() (λ from ρ², bias and
  // clamps, level selection, two bilinear levels and one rounding). False, writing nothing,
  // when some coordinate is outside the exact range (|256·W_base·s| or |256·H_base·t| >= 2^22);
  // the caller then uses the general path for the chunk.
  // l1, l2 and inv_p hold round_up(n, 16) (<= kMaxKernelSpan) finite-or-not values: the kernel
  // computes whole vectors and writes n results.
  bool (*sample_trilinear_repeat_pot)(const RepeatPotChain& c, const TexPlanes& p, const double* l1, const double* l2, const double* inv_p,
                                      int n, Rgba8* out);
  // The same for two chains of one layout (same_layout(): sizes, levels, LOD parameters) read
  // at the same coordinates: `a`'s and texels_b (the second chain's packed texels). The same
  // bytes as two calls; λ, levels and weights are computed once.
  bool (*sample_trilinear_repeat_pot2)(const RepeatPotChain& a, const Rgba8* texels_b, const TexPlanes& p, const double* l1, const double* l2,
                                       const double* inv_p, int n, Rgba8* out_a, Rgba8* out_b);
  // eval_colours() and eval_st() of an affine triangle with the weights formed inline,
  // l_j = (E[j] + k·a[j])·inv_area2 as affine_weights() forms them: the same bits without
  // storing and reloading the weight arrays.
  void (*eval_colours_affine)(const ColourPlanes& p, const double* E, const double* a, double inv_area2, int n, Rgba8* out);
  void (*eval_st_affine)(const StPlanes& p, double iq, const double* E, const double* a, double inv_area2, int n, float* s, float* t);
  // Both in one loop (one texture unit's coordinates and the primary colour), the same bits.
  void (*eval_colours_st_affine)(const ColourPlanes& c, const StPlanes& p, double iq, const double* E, const double* a, double inv_area2, int n,
                                 Rgba8* out, float* s, float* t);
  // interpolate.h's eval_depth() with edge values E[j] + k·a[j] (j = 1, 2) and the depth test
  // against `stored` (combiners/state.h compare()): z and live (0/1) per fragment; returns
  // whether any fragment passed. dp = {z0, g1, g2} of interpolate.h's DepthPlane.
  bool (*depth_test)(const double* dp, const double* E, const double* a, int n, CompareFunc f, const std::uint32_t* stored, std::uint32_t* z,
                     std::uint8_t* live);
  // affine_weights(), perspective_weights() and depth_test() with the edge values given per
  // fragment, e[j][k] (a chunk gathered from several rows of one triangle: fragment.h
  // shade_spans()); e[0] is read only by the perspective weights.
  void (*affine_weights_given)(const double* const* e, double inv_area2, int n, double* l1, double* l2);
  void (*perspective_weights_given)(const double* const* e, const double* iw, int n, double* l1, double* l2, double* inv_p);
  bool (*depth_test_given)(const double* dp, const double* const* e, int n, CompareFunc f, const std::uint32_t* stored, std::uint32_t* z,
                           std::uint8_t* live);
  // The edge values of a chunk gathered from `count` row pieces: piece p has len[p] fragments
  // and edge values E[3p + j] at its first; fragment k of it gets E[3p + j] + k·a[j] (exact, as
  // above) in e[j], the pieces one after another. Whole blocks of 8 per piece: up to 7 values
  // past the chunk's end are written (e[j] holds kMaxKernelSpan + 8).
  void (*fill_edges)(const double* E, const int* len, int count, const double* a, double* const* e);
  // d[k] = z[k] where passed[k] (0 or 1), else unchanged, for k < n: the depth write.
  void (*write_passed)(const std::uint8_t* passed, const std::uint32_t* z, int n, std::uint32_t* d);
  // interpolate.h's eval() + to_unorm8_interpolated() for the four colour channels.
  void (*eval_colours)(const ColourPlanes& p, const double* l1, const double* l2, int n, Rgba8* out);
  // interpolate.h's eval() + project_texcoord()'s s/q, t/q for a constant q = 1/iq.
  void (*eval_st)(const StPlanes& p, double iq, const double* l1, const double* l2, int n, float* s, float* t);
};

// The kernels for `isa` (combiners/isa.h), or nullptr when this CPU cannot run them. Isa::Auto
// never fails.
const SpanKernels* span_kernels(Isa isa);

}  // namespace ffr
