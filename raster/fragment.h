// raster/fragment.h — per-fragment work on one span: depth, interpolation, texture sampling,
// then the combiners' FragmentPipeline (texture units, colour sum, fog, alpha test, blending,
// colour mask), then the depth write (GL 1.5 §3.5-§3.10, §4.1).
// In: the draw's span program (ShadeState), a set-up triangle, a span. Out: the framebuffer
// row, updated. The work itself is the chunk shader's (span_kernels.h, shade_chunk_impl.h).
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
#include "raster/stencil.h"
#include "raster/texture.h"
#include "raster/trace.h"
#include "raster/traverse.h"

namespace ffr {

// How a texture unit's texels are fetched, decided once per draw (plan.cpp). Linear and
// Nearest: MIN = MAG (no λ), a 2D texture, REPEAT on s and t, a base level with power-of-two
// sides (ShadeState::tex_level); Trilinear: LINEAR_MIPMAP_LINEAR / LINEAR on a packed POT chain
// (tex_chain); General: sample_span(), everything else. The first three fall back to General
// for a chunk whose coordinates leave their exact range (raster/README.md, "The span program
// and the chunk shader").
enum class TexFetch : std::uint8_t { General, Linear, Nearest, Trilinear };

// One step of a draw's span program: the fetch of one enabled unit's texels.
struct TexStep {
  std::int8_t unit = 0;
  TexFetch fetch = TexFetch::General;
  // The next step's unit when both are sampled by one pair kernel: the same fetch, the same
  // level size (Linear, Nearest) or chain layout (Trilinear, texture.h same_layout()), and the
  // same coordinates; else -1. A pair that cannot take a chunk leaves each to its own step.
  std::int8_t pair = -1;
  // Linear or Nearest: this unit's coordinates are those of the previous Linear or Nearest
  // step, whose s/q, t/q the scratch still holds (a normal map and a base texture on one set of
  // UVs, as in DOT3 bump mapping).
  bool st_held = false;
};

// The span program of a draw: everything the fragment stage needs, decided once per draw
// (plan.cpp prepare()). The chunk shader (span_kernels.h) runs it; only what depends on the
// triangle (affine or perspective, constant planes) is decided per chunk.
struct ShadeState {
  FragmentState fragment{};   // effective: units enabled only with a complete texture
  FragmentPipeline pipeline;  // compiled from `fragment`
  AttributeLayout layout{};
  std::array<const Texture*, kMaxTextureUnits> textures{};
  std::array<SamplerState, kMaxTextureUnits> samplers{};
  // Whether a unit's texel can depend on λ (not: MIN = MAG, both NEAREST or both LINEAR).
  std::array<bool, kMaxTextureUnits> derivatives{};
  std::array<RepeatPotLevel, kMaxTextureUnits> tex_level{};
  std::array<RepeatPotChain, kMaxTextureUnits> tex_chain{};
  // The enabled units' fetches in unit order.
  std::array<TexStep, kMaxTextureUnits> steps{};
  int step_count = 0;
  bool needs_inv_p = false;  // some step reads 1/P (General takes derivatives, Trilinear)
  // No depth test and a pipeline that writes the primary colour unchanged (Gouraud fill): the
  // colours are written in place and the pipeline is not run.
  bool writes_primary = false;
  ChunkShader shade_chunk = nullptr;  // the instruction set's chunk shader (DrawOptions::isa)
  FogParams fog{};
  bool depth_test = false;
  CompareFunc depth_func = CompareFunc::Less;
  bool depth_write = false;   // test enabled and mask on
  // The stencil test and operations (raster/stencil.h), when the test is enabled; `probe`: the
  // alpha test decides whether a fragment failing the stencil or depth test still updates the
  // buffer, so the pipeline runs once more to learn it (only with the alpha test on and a fail
  // or depth-fail operation that is not KEEP).
  bool stencil = false;
  StencilState stencil_state{};
  bool stencil_probe = false;
  // The polygon stipple (DrawState::polygon_stipple) of filled polygons' fragments.
  bool stipple = false;
  std::array<std::uint32_t, 32> stipple_rows{};
  // The polygon stipple or smooth primitives (raster/smooth.h): spans are cut into the runs of
  // pixels that make fragments (fragment.cpp), one test per span call for every other draw.
  bool cut_spans = false;
  // Occlusion queries (GL 1.5 §4.1.6A): the fragments that pass the alpha, stencil and depth
  // tests are counted (SpanScratch::samples), one sample each (no multisample buffers).
  bool count_samples = false;
  bool stippled_out(const TriangleSetup& t, int x, int y) const {
    return stipple && t.filled && ((stipple_rows[static_cast<std::size_t>(y & 31)] >> (x & 31)) & 1u) == 0;
  }
};

// Fragments per chunk: the combiners' chunk size, so one pipeline call is one of its chunks.
// Per-chunk overhead against cache footprint: longer chunks spread the kernels' set-up and vector
// tails over more fragments, while a chunk touches only the scratch its state uses (DOT3: about
// 13 KB of the arrays below). bench/LOG.md compares 64, 128 and 256.
inline constexpr int kSpanChunk = 256;
static_assert(kSpanChunk <= kMaxKernelSpan && kSpanChunk % 16 == 0);

// Pixels [x, x + n) of row y: a piece of a span, within one anchor block of columns
// (interpolate.h kAnchorCols).
struct RowPiece {
  int y = 0, x = 0, n = 0;
};

// The pieces of a chunk: up to two per span of a band (one may cross a block's edge).
inline constexpr int kMaxPieces = 2 * kBandRows;
static_assert(kSpanChunk == kAnchorCols, "a row chunk lies in one anchor block");
static_assert(kSpanChunk == kMaxKernelSpan, "the trilinear kernel reads t/q a kMaxKernelSpan after s/q");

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
  // An affine triangle's gathered chunk: per fragment its column and row offsets in its anchor
  // block, and (pieces in several blocks) the planes' row values; rowc[2], rowc[3] also hold
  // the anchored s/q, t/q of a Trilinear step.
  float rowc[4][kSpanChunk], col[kSpanChunk + 16], rowr[kSpanChunk + 16];  // + 16: filled in blocks of 16
  // A chunk gathered from several rows (shade_spans()): edge values per fragment, and the
  // pixels' colours and stored depths, copied in and back.
  double e[3][kSpanChunk + 8];  // + 8: fill_edges() writes whole blocks of 8
  Rgba8 dst[kSpanChunk];
  std::uint32_t zs[kSpanChunk];
  // Stencil: the stored values (gathered, like zs), the stencil and depth test results, the
  // alpha test's (probe), and the probe's scratch colours.
  std::uint8_t ss[kSpanChunk], spass[kSpanChunk], zpass[kSpanChunk], apass[kSpanChunk];
  Rgba8 probe[kSpanChunk];
  // The row pieces of a gathered chunk, and the span handed to the pipeline: kept here because
  // both have default member initialisers, and zeroing them per chunk (a rep stos each) cost
  // more than shading a small triangle's pixels. The span's texel pointers are the same for
  // every chunk of a draw; the other fields are set per chunk.
  RowPiece pieces[kMaxPieces];
  FragmentSpan span;
  // The samples the chunks shaded with this scratch passed (ShadeState::count_samples); the
  // caller collects and resets it.
  std::uint64_t samples = 0;
  // The coverage of a chunk's fragments in a draw with smooth primitives (fragment.cpp).
  std::uint8_t cov[kSpanChunk];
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
