// raster/draw.cpp — draw(): prepare the plan, run the vertex stage and setup over chunks of
// triangles, then traverse and shade over bands of rows (GL 1.5 chapters 2-4).
// Determinism: a chunk's output depends only on its triangles; a band is owned by one thread,
// which visits every chunk in order and the chunk's triangles binned to the band in order —
// submission order — and only writes its own rows. So the bytes do not depend on the thread
// count or the schedule.
#include "raster/draw.h"

#include <algorithm>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "raster/fragment.h"
#include "raster/parallel.h"
#include "raster/plan.h"
#include "raster/setup.h"
#include "raster/traverse.h"

namespace ffr {
namespace {

// Triangles per vertex-stage chunk: large enough to amortise the task, small enough that a
// few hundred triangles keep two threads busy.
constexpr std::size_t kTrianglesPerChunk = 256;

// Below this many bounding-box pixels a draw runs its bands serially: waking a thread team costs
// more than shading a small draw, and a frame of many small draws would pay it in every one
// (bench/LOG.md). Output bytes are the same either way.
constexpr std::int64_t kParallelPixels = 128 * 128;

// The vertex stage's and setup's storage, kept per thread across draws: the vectors keep their
// capacity, so a frame of many draws allocates (and page-faults in fresh pages) once rather than
// in every draw. Everything in them is rewritten
// before it is read, so they carry no state from one draw to the next.
struct DrawStorage {
  std::vector<SetupChunk> setups;  // one per chunk of triangles; only the first `chunks` in use
};
DrawStorage& draw_storage() {
  thread_local DrawStorage s;
  return s;
}

}  // namespace

void draw(Framebuffer& fb, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
          const DrawOptions& options) {
  DrawPlan plan = prepare(fb, v, indices, state);
  plan.shade.kernels = span_kernels(options.isa);
  if (!plan.shade.kernels || !plan.shade.pipeline.select_isa(options.isa)) {
    std::string why = "draw: this CPU cannot run the span kernels for ";
    why += name(options.isa);
    throw std::invalid_argument(why);
  }
  if (plan.empty) return;

  const int chunks = static_cast<int>((plan.triangles + kTrianglesPerChunk - 1) / kTrianglesPerChunk);
  const int y_first = plan.scissor.y0;
  const int bands = (plan.scissor.y1 - y_first + kBandRows - 1) / kBandRows;
  std::vector<SetupChunk>& storage = draw_storage().setups;
  if (storage.size() < static_cast<std::size_t>(chunks)) storage.resize(static_cast<std::size_t>(chunks));
  const std::span<SetupChunk> setups(storage.data(), static_cast<std::size_t>(chunks));
  parallel_for(chunks, options.threads, [&](int c) {
    const std::size_t first = static_cast<std::size_t>(c) * kTrianglesPerChunk;
    const std::size_t last = std::min(plan.triangles, first + kTrianglesPerChunk);
    thread_local GeometryChunk geo;  // per worker thread, reused like the setups
    geo.tris.clear();
    geo.attrs.clear();
    process_triangles(plan.geometry, v, indices, first, last, geo);
    SetupChunk& out = setups[static_cast<std::size_t>(c)];
    out.tris.clear();
    out.planes.clear();
    out.gradients.clear();
    out.tris.reserve(geo.tris.size());
    for (const ScreenTriangle& t : geo.tris)
      setup_triangle(t, geo.attrs.data() + t.attr, plan.geometry.layout, plan.scissor, out);
    bin_triangles(out, y_first, kBandRows);
  });

  std::int64_t pixels = 0;
  for (const SetupChunk& chunk : setups)
    for (const TriangleSetup& t : chunk.tris) pixels += std::int64_t{t.x_max - t.x_min + 1} * (t.y_max - t.y_min + 1);
  const int band_threads = pixels < kParallelPixels ? 1 : options.threads;

  const bool tracing = options.trace != nullptr && options.trace_pixel.has_value();
  const int tx = tracing ? (*options.trace_pixel)[0] : -1, ty = tracing ? (*options.trace_pixel)[1] : -1;
  parallel_for(bands, band_threads, [&](int b) {
    const int y0 = y_first + b * kBandRows, y1 = std::min(plan.scissor.y1, y0 + kBandRows);
    SpanScratch scratch;
    // One triangle of look-ahead: the next triangle's spans are traversed and their pixels
    // prefetched before the current one is shaded, so the framebuffer rows a pass touches
    // first (a 1080p frame's colour and depth do not fit in L2) arrive while other work runs.
    // Shading stays in submission order.
    struct Pending {
      const SetupChunk* chunk = nullptr;
      const TriangleSetup* t = nullptr;
      int n = 0;
      Span spans[kBandRows];
    } pending[2];
    int ahead = 0;  // pending[ahead ^ 1] waits to be shaded when `waiting`
    bool waiting = false;
    const bool depth = plan.shade.depth_test;
    auto shade = [&](const Pending& p) {
      const TriangleSetup& t = *p.t;
      const SetupChunk& chunk = *p.chunk;
      const int n = p.n;
      const Span* spans = p.spans;
      if (!tracing || ty < y0 || ty >= y1) {
        shade_spans(plan.shade, t, chunk, spans, n, fb, scratch);
        return;
      }
      for (int i = 0; i < n; ++i) {
        const Span& s = spans[i];
        if (s.y == ty && s.x0 <= tx && tx < s.x1) {
          // The traced pixel is shaded on its own, by the same formulas and pipeline.
          if (s.x0 < tx) shade_span(plan.shade, t, chunk, {s.y, s.x0, tx}, fb, scratch);
          shade_traced(plan.shade, t, chunk, tx, ty, fb, *options.trace);
          if (tx + 1 < s.x1) shade_span(plan.shade, t, chunk, {s.y, tx + 1, s.x1}, fb, scratch);
        } else {
          shade_span(plan.shade, t, chunk, s, fb, scratch);
        }
      }
    };
    for (const SetupChunk& chunk : setups) {
      const auto [first, last] = chunk.bin(b);
      for (std::uint32_t k = first; k < last; ++k) {
        Pending& p = pending[ahead];
        p.chunk = &chunk;
        p.t = &chunk.tris[chunk.band_tris[k]];
        p.n = traverse(*p.t, y0, y1, p.spans);
        for (int i = 0; i < p.n; ++i) {
          const Span& sp = p.spans[i];
          const Rgba8* c = fb.color_row(sp.y);
          const std::uint32_t* z = fb.depth_row(sp.y);
          // One prefetch per 64-byte line (16 pixels) and the last pixel's.
          for (int x = sp.x0; x < sp.x1; x += 16) {
            __builtin_prefetch(c + x, 1);
            if (depth) __builtin_prefetch(z + x, 1);
          }
          __builtin_prefetch(c + sp.x1 - 1, 1);
          if (depth) __builtin_prefetch(z + sp.x1 - 1, 1);
        }
        if (waiting) shade(pending[ahead ^ 1]);
        waiting = true;
        ahead ^= 1;
      }
    }
    if (waiting) shade(pending[ahead ^ 1]);
  });
}

}  // namespace ffr
