// raster/feedback.cpp — a draw's feedback records (raster/feedback.h).
#include "raster/feedback.h"

#include "raster/plan.h"

namespace ffr {

FeedbackRecords feedback(int fb_width, int fb_height, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state) {
  DrawPlan plan = prepare(fb_width, fb_height, v, indices, state, PrepareFor::Feedback);
  // GL clips to the view volume; a draw's guard band planes would let the scissor do it.
  GeometryState& g = plan.geometry;
  g.planes[2] = {1, 0, 0, 1}, g.planes[3] = {-1, 0, 0, 1}, g.planes[4] = {0, 1, 0, 1}, g.planes[5] = {0, -1, 0, 1};
  FeedbackRecords out;
  if (plan.triangles > 0) process_feedback(g, v, indices, out);
  return out;
}

}  // namespace ffr
