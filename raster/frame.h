// raster/frame.h — a frame of draws and clears, recorded and then executed band by band: the
// vertex stage and set-up of a draw run when it is recorded; at flush() every band of rows
// replays the frame's operations in submission order while its colour and depth rows stay in
// cache, the bands shared among the threads. On one thread a frame executes each draw and
// clear as it is made, shading each chunk of 256 triangles right after its set-up: keeping
// set-ups for later costs one thread more (streaming them through memory) than the bands'
// locality saves it (bench/LOG.md). On several, a draw of many small triangles is executed as
// it is made too, by owners of stripes of rows (draw.h Schedule).
// In: draws (vertex arrays, indices, DrawState) and clears, in GL order. Out: the framebuffer
// bytes a sequence of draw() and Framebuffer clears would produce, for any thread count.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "raster/draw.h"
#include "raster/framebuffer.h"

namespace ffr {

struct DrawPlan;  // raster/plan.h

// Where a draw's passed samples are added (occlusion queries): by every thread shading it, so an
// atomic integer; the sum does not depend on the order.
using SampleCounter = std::atomic<std::uint64_t>;

// How a frame runs; none of it changes the output bytes.
struct FrameOptions {
  int threads = 0;      // as DrawOptions::threads: 0 = OpenMP's default, 1 = serial
  Isa isa = Isa::Auto;  // as DrawOptions::isa
  Schedule schedule = Schedule::Auto;  // as DrawOptions::schedule
  // The pixel trace: a draw recorded with a trace vector appends one record per fragment that
  // reaches this pixel (window x, y), in submission order, when the frame is flushed.
  std::optional<std::array<int, 2>> trace_pixel;
};

class Frame {
 public:
  explicit Frame(Framebuffer& fb, FrameOptions options = {});
  ~Frame();
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  // Records independent triangles, as draw(): validates (std::invalid_argument and nothing is
  // recorded when draw() would throw), runs the vertex stage and set-up now, and keeps their
  // result; the arrays and indices are not needed after the call. A frame whose set-ups outgrow
  // their budget (512 KiB) executes what it holds early, within a draw if need be: the same
  // bytes, in cache-sized slices. The textures of state must
  // stay alive and unchanged until flush(). trace, when set, receives the fragments reaching
  // FrameOptions::trace_pixel. samples, when set, has the draw's passed samples added (GL's
  // SAMPLES_PASSED: fragments through the alpha, stencil and depth tests) by flush().
  void draw(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
            std::vector<FragmentTrace>* trace = nullptr, SampleCounter* samples = nullptr);

  // Records Framebuffer::clear_color / clear_depth of the pixels x0 <= x < x1, y0 <= y < y1
  // (clipped to the buffer). With nothing recorded before them they run at once.
  void clear_color(Rgba8 c, std::array<bool, 4> mask, int x0, int y0, int x1, int y1);
  void clear_depth(double d, int x0, int y0, int x1, int y1);
  void clear_stencil(std::uint8_t s, std::uint8_t mask, int x0, int y0, int x1, int y1);

  // Executes everything recorded, in order, and empties the frame (its storage is kept for the
  // next frame).
  void flush();

  bool empty() const { return ops_.empty(); }
  // Triangles recorded and not yet flushed (callers bound a frame's memory with it).
  std::size_t triangles() const { return triangles_; }

  struct RecordedDraw;

 private:
  struct Op {
    enum class Kind : std::uint8_t { Draw, ClearColor, ClearDepth, ClearStencil } kind;
    std::uint32_t index = 0;  // into draws_ for a draw
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    Rgba8 color{};
    std::array<bool, 4> mask{};
    std::uint32_t depth = 0;
    std::uint8_t stencil = 0, stencil_mask = 0;
  };
  void record_chunks(const std::shared_ptr<const DrawPlan>& plan, const VertexArrays& v, std::span<const std::uint32_t> indices,
                     int c0, int c1, std::vector<FragmentTrace>* trace, SampleCounter* samples);
  bool small_triangles(const DrawPlan& plan, const VertexArrays& v, std::span<const std::uint32_t> indices);
  void draw_owned(const DrawPlan& plan, const VertexArrays& v, std::span<const std::uint32_t> indices, int chunks,
                  std::vector<FragmentTrace>* trace, SampleCounter* samples);
  void draw_now(const DrawPlan& plan, const VertexArrays& v, std::span<const std::uint32_t> indices, int chunks,
                std::vector<FragmentTrace>* trace, SampleCounter* samples);
  void run_band(int band);

  Framebuffer& fb_;
  FrameOptions options_;
  bool serial_;  // one thread: every draw and clear is executed when it is made
  std::vector<Op> ops_;
  std::vector<RecordedDraw> draws_;  // only the first `used_` are part of the frame
  std::size_t used_ = 0;
  std::size_t triangles_ = 0;
  std::int64_t pixels_ = 0;  // bounding-box pixels of the recorded triangles and clears
  std::size_t setup_bytes_ = 0;  // the recorded set-ups' storage
};

}  // namespace ffr
