// raster/draw.cpp — draw(): a frame of one draw (raster/frame.h): prepare the plan, run the
// vertex stage and set-up over chunks of triangles, then traverse and shade over bands of rows
// (GL 1.5 chapters 2-4). The bytes do not depend on the thread count or the schedule.
#include "raster/draw.h"

#include "raster/frame.h"

namespace ffr {

void draw(Framebuffer& fb, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
          const DrawOptions& options) {
  FrameOptions fo;
  fo.threads = options.threads;
  fo.isa = options.isa;
  fo.schedule = options.schedule;
  const bool tracing = options.trace != nullptr && options.trace_pixel.has_value();
  if (tracing) fo.trace_pixel = options.trace_pixel;
  Frame frame(fb, fo);
  SampleCounter samples{0};
  frame.draw(v, indices, state, tracing ? options.trace : nullptr, options.samples_passed ? &samples : nullptr);
  frame.flush();
  if (options.samples_passed) *options.samples_passed += samples.load();
}

}  // namespace ffr
