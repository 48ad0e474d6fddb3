// raster/fragment.h — per-fragment work on one span: depth, interpolation, texture sampling,
// then the combiners' FragmentPipeline (texture units, colour sum, fog, alpha test, blending,
// colour mask), then the depth write (GL 1.5 §3.5-§3.10, §4.1).
// In: the per-draw ShadeState, a set-up triangle, a span. Out: the framebuffer row, updated.
// Order: the depth test (§4.1.6) is evaluated first without side effects and marks failing
// fragments not live; the pipeline runs the alpha test; depth is written only for fragments
// that passed both (FragmentSpan::passed) — the same result as GL's alpha-then-depth order.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "combiners/pipeline.h"
#include "raster/framebuffer.h"
#include "raster/interpolate.h"
#include "raster/setup.h"
#include "raster/span_kernels.h"
#include "raster/texture.h"
#include "raster/trace.h"
#include "raster/traverse.h"

namespace ffr {

// Everything the fragment stage needs, decided once per draw.
struct ShadeState {
  FragmentState fragment{};   // effective: units enabled only with a complete texture
  FragmentPipeline pipeline;  // compiled from `fragment`
  AttributeLayout layout{};
  std::array<const Texture*, kMaxTextureUnits> textures{};
  std::array<SamplerState, kMaxTextureUnits> samplers{};
  // Whether a unit's texel can depend on λ (not: MIN = MAG, both NEAREST or both LINEAR).
  std::array<bool, kMaxTextureUnits> derivatives{};
  // The texel-fetch kernel per unit, decided once per draw (raster/span_kernels.h): General
  // calls sample_span(); the others need no λ, a 2D texture, REPEAT on s and t and a base level
  // with power-of-two sides (tex_level).
  // TrilinearRepeatPot: LINEAR_MIPMAP_LINEAR / LINEAR on a packed POT chain (tex_chain).
  enum class TexKernel : std::uint8_t { General, LinearRepeatPot, NearestRepeatPot, TrilinearRepeatPot };
  std::array<TexKernel, kMaxTextureUnits> tex_kernel{};
  std::array<RepeatPotLevel, kMaxTextureUnits> tex_level{};
  std::array<RepeatPotChain, kMaxTextureUnits> tex_chain{};
  // For a LinearRepeatPot or NearestRepeatPot unit: the next textured unit with the same kernel
  // and level size; for a TrilinearRepeatPot unit: the next one with a chain of the same layout
  // (texture.h same_layout()); or -1. Where the two read the same coordinates (planes and, for
  // trilinear, gradients compared per chunk) both are sampled by one pair kernel.
  std::array<std::int8_t, kMaxTextureUnits> tex_pair{-1, -1, -1, -1, -1, -1, -1, -1};
  // The first textured unit when it takes a LinearRepeatPot or NearestRepeatPot kernel, else -1:
  // its s/q, t/q can be evaluated in the colour loop of an affine triangle.
  int first_fast_unit = -1;
  const SpanKernels* kernels = nullptr;  // the instruction set's kernels (DrawOptions::isa)
  bool needs_inv_p = false;  // some unit takes derivatives (TexKernel::General reads 1/P)
  FogParams fog{};
  bool depth_test = false;
  CompareFunc depth_func = CompareFunc::Less;
  bool depth_write = false;   // test enabled and mask on
};

// Fragments per chunk: the combiners' chunk size, so one pipeline call is one of its chunks.
// Per-chunk overhead against cache footprint: longer chunks spread the kernels' set-up and vector
// tails over more fragments, while a chunk touches only the scratch its state uses (DOT3: about
// 13 KB of the arrays below). bench/LOG.md compares 64, 128 and 256.
inline constexpr int kSpanChunk = 256;
static_assert(kSpanChunk <= kMaxKernelSpan && kSpanChunk % 16 == 0);

// Pixels [x, x + n) of row y: a piece of a span.
struct RowPiece {
  int y = 0, x = 0, n = 0;
};

// Per-chunk working storage, owned by the caller (one per band) so that nothing is allocated or
// zeroed per span. Every array is written before it is read.
struct SpanScratch {
  double l1[kSpanChunk], l2[kSpanChunk], ip[kSpanChunk];
  std::uint32_t z[kSpanChunk];
  std::uint8_t live[kSpanChunk], passed[kSpanChunk], fog[kSpanChunk];
  Rgba8 primary[kSpanChunk], secondary[kSpanChunk];
  Rgba8 texel[kMaxTextureUnits][kSpanChunk];
  TexCoord tc[kSpanChunk];
  float s[kSpanChunk], t[kSpanChunk];  // s/q, t/q for the span kernels
  // A chunk gathered from several rows (shade_spans()): edge values per fragment, and the
  // pixels' colours and stored depths, copied in and back.
  double e[3][kSpanChunk + 8];  // + 8: SpanKernels::fill_edges() writes whole blocks of 8
  Rgba8 dst[kSpanChunk];
  std::uint32_t zs[kSpanChunk];
  // The row pieces of a gathered chunk, and the span handed to the pipeline: kept here because
  // both have default member initialisers, and zeroing them per chunk (a rep stos each) cost
  // more than shading a small triangle's pixels. The span's texel pointers are the same for
  // every chunk of a draw; the other fields are set per chunk.
  RowPiece pieces[kBandRows];
  FragmentSpan span;
};

// Spans shorter than this on average are shaded in chunks gathered across rows (shade_spans()):
// per chunk, the kernels' set-up and vector tails then repeat once per up to kSpanChunk
// fragments instead of once per span.
inline constexpr int kGatherBelow = 64;

// Shades the pixels of `span` (all covered by t) into fb.
void shade_span(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span& span, Framebuffer& fb,
                SpanScratch& scratch);

// The same for the spans of one triangle in one band (at most kBandRows, from traverse()), in
// any order of its pixels: each pixel of a triangle is shaded once, from its own values only.
void shade_spans(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const Span* spans, int count, Framebuffer& fb,
                 SpanScratch& scratch);

// The same for one fragment at (x, y), recording everything into a FragmentTrace.
void shade_traced(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, int x, int y, Framebuffer& fb,
                  std::vector<FragmentTrace>& out);

}  // namespace ffr
