// raster/feedback.h — feedback (GL 1.5 §5.3): the records of what a draw's primitives would pass
// to rasterization, without rasterizing them.
// In: the framebuffer's size, a draw's vertex arrays, indices and DrawState. Out: the draw's
// FeedbackRecords (raster/geometry.h): points, line segments and polygons after clipping to the
// view volume and the user planes, culling and the polygon modes, each vertex with its window
// coordinates, clip w, primary colour and unit 0's texture coordinates.
//
// The vertex stage is draw()'s (the same fetch, lighting, texgen, clipping and facing), except
// that it clips x and y to the view volume where a draw clips to the guard band and lets the
// scissor cut, and that its window coordinates are not snapped. An independent triangle is one
// polygon record (GL_QUADS and GL_POLYGON reach raster as triangles, so a quad is two records, as
// in Mesa); a clipped triangle's record has the clipped polygon's vertices.
#pragma once

#include <cstdint>
#include <span>

#include "raster/draw.h"
#include "raster/geometry.h"

namespace ffr {

// std::invalid_argument where draw() would refuse the state or the indices.
FeedbackRecords feedback(int fb_width, int fb_height, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state);

}  // namespace ffr
