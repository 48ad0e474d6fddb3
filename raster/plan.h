// raster/plan.h — the boundary of draw(): validate a DrawState and the vertex data, canonicalise
// them (viewport, depth range, effective texture units, attribute layout) and compile the
// fragment pipeline, once per draw. Shared by draw() and draw_reference(), so both paths start
// from the same decisions.
// In: framebuffer size, vertex arrays, indices, DrawState. Out: a DrawPlan, or
// std::invalid_argument with what GL would reject.
#pragma once

#include <span>

#include "raster/draw.h"
#include "raster/fragment.h"
#include "raster/geometry.h"

namespace ffr {

// Primitives per vertex-stage chunk: large enough to amortise the task, small enough that a few
// hundred triangles keep two threads busy.
inline constexpr std::size_t kPrimitivesPerChunk = 256;

struct DrawPlan {
  GeometryState geometry;
  ShadeState shade;
  Scissor scissor;
  std::size_t triangles = 0;  // complete primitives in the index list (triangles, points or segments)
  // Primitives per chunk of the vertex stage (raster/frame.cpp): kPrimitivesPerChunk, or all of a
  // draw whose primitives depend on earlier ones (a stippled strip).
  std::size_t per_chunk = kPrimitivesPerChunk;
  bool empty = false;         // nothing can reach the framebuffer
};

DrawPlan prepare(const Framebuffer& fb, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state);

}  // namespace ffr
