// raster/span_kernels.h — the fragment stage of one chunk, compiled once per instruction set
// (GL 1.5 §3.8-§4.1 for a chunk of a triangle's fragments). The kernels it is built from
// (span_kernels_impl.h: weights, depth test, colour and s/t planes, texel fetch for the common
// samplers) and the chunk loop that runs a draw's span program (shade_chunk_impl.h) are compiled
// together in span_kernels_<isa>.cpp; one function per ISA is all the rest of raster/ sees.
// The bytes are those of the general code (interpolate.h, texture.cpp sample()) on every ISA;
// raster/README.md ("Span kernels") states the conditions each kernel needs.
#pragma once

#include <cstdint>

#include "combiners/isa.h"
#include "combiners/unorm8.h"

namespace ffr {

struct ShadeState;
struct TriangleSetup;
struct SetupChunk;
struct RowPiece;
struct SpanScratch;
class Framebuffer;

// A 2D level with power-of-two sides W × H, read with REPEAT on s and t, in the layout of
// Texture::packed(): rows of W + 1 texels, H + 1 rows, column W and row H repeating 0.
struct RepeatPotLevel {
  const Rgba8* texels = nullptr;
  int w_log2 = 0, h_log2 = 0;
};

// The most fragments one chunk holds (raster/fragment.h kSpanChunk is at most this).
inline constexpr int kMaxKernelSpan = 256;

// Shades one chunk of n fragments of triangle t: the pixels of `count` row pieces, in order,
// under the draw's span program `s` (fragment.h ShadeState), into fb.
using ChunkShader = void (*)(const ShadeState& s, const TriangleSetup& t, const SetupChunk& chunk, const RowPiece* pieces, int count, int n,
                             Framebuffer& fb, SpanScratch& scratch);

// The chunk shader compiled for `isa` (combiners/isa.h), or nullptr when this CPU cannot run
// it. Isa::Auto never fails.
ChunkShader chunk_shader(Isa isa);

}  // namespace ffr
