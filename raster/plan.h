// raster/plan.h — the boundary of draw(): validate a DrawState and the vertex data, canonicalise
// them (viewport, depth range, effective texture units, attribute layout) and compile the
// fragment pipeline, once per draw. Shared by draw() and draw_reference(), so both paths start
// from the same decisions.
// In: framebuffer size, vertex arrays, indices, DrawState. Out: a DrawPlan, or
// std::invalid_argument with what GL would reject.
#pragma once

#include <cstdint>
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

// What the plan is for: a draw, or feedback (raster/feedback.h), whose vertex stage also carries
// unit 0's texture coordinates when the unit is off, as GL reports them.
enum class PrepareFor : std::uint8_t { Draw, Feedback };

DrawPlan prepare(int fb_width, int fb_height, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
                 PrepareFor purpose = PrepareFor::Draw);
inline DrawPlan prepare(const Framebuffer& fb, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state) {
  return prepare(fb.width(), fb.height(), v, indices, state);
}

}  // namespace ffr
