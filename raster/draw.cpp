// raster/draw.cpp — draw(): prepare the plan, run the vertex stage and setup over chunks of
// triangles, then traverse and shade over bands of rows (GL 1.5 chapters 2-4).
// Determinism: a chunk's output depends only on its triangles; a band is owned by one thread,
// which visits every chunk in order and the chunk's triangles binned to the band in order —
// submission order — and only writes its own rows. So the bytes do not depend on the thread
// count or the schedule. On one thread the two loops are fused: each chunk is shaded right after
// its setup, its triangles in order, each in windows of rows as tall as a band.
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
  GeometryChunk geo;               // the vertex stage's output for the chunk being set up
};
// Not inlined: the caller then holds a plain pointer. Inlined, GCC recomputed the thread-local
// address (a __tls_get_addr call in this position-independent code) at uses in the triangle
// loop, once per triangle.
[[gnu::noinline]] DrawStorage& draw_storage() {
  thread_local DrawStorage s;
  return s;
}

// Traversal and shading of one band's share of triangles, in the order they are pushed. One
// triangle of look-ahead: the next triangle's spans are traversed and their pixels prefetched
// before the current one is shaded, so the framebuffer rows a pass touches first (a 1080p
// frame's colour and depth do not fit in L2) arrive while other work runs. Shading stays in
// push order. The pushed setups must stay alive until drain().
class BandShader {
 public:
  struct Trace {
    bool on = false;
    int x = -1, y = -1;
    std::vector<FragmentTrace>* out = nullptr;
  };
  BandShader(const ShadeState& s, Framebuffer& fb, const Trace& trace) : s_(s), fb_(fb), trace_(trace) {}

  // Rows [y0, y1) of t, at most kBandRows (a band, or a window of the triangle's rows).
  void push(const SetupChunk& chunk, const TriangleSetup& t, int y0, int y1) {
    Pending& p = pending_[ahead_];
    p.n = traverse(t, y0, y1, p.spans);
    queue(chunk, t, y0, y1);
  }
  // The same with the window's spans already traversed (n of them).
  void push(const SetupChunk& chunk, const TriangleSetup& t, int y0, int y1, const Span* spans, int n) {
    Pending& p = pending_[ahead_];
    std::copy_n(spans, n, p.spans);
    p.n = n;
    queue(chunk, t, y0, y1);
  }

  void drain() {
    if (waiting_) shade(pending_[ahead_ ^ 1]);
    waiting_ = false;
  }

 private:
  struct Pending {
    const SetupChunk* chunk = nullptr;
    const TriangleSetup* t = nullptr;
    int y0 = 0, y1 = 0, n = 0;
    Span spans[kBandRows];
  };

  void queue(const SetupChunk& chunk, const TriangleSetup& t, int y0, int y1) {
    Pending& p = pending_[ahead_];
    p.chunk = &chunk;
    p.t = &t;
    p.y0 = y0;
    p.y1 = y1;
    const bool depth = s_.depth_test;
    for (int i = 0; i < p.n; ++i) {
      const Span& sp = p.spans[i];
      const Rgba8* c = fb_.color_row(sp.y);
      const std::uint32_t* z = fb_.depth_row(sp.y);
      // One prefetch per 64-byte line (16 pixels) and the last pixel's.
      for (int x = sp.x0; x < sp.x1; x += 16) {
        __builtin_prefetch(c + x, 1);
        if (depth) __builtin_prefetch(z + x, 1);
      }
      __builtin_prefetch(c + sp.x1 - 1, 1);
      if (depth) __builtin_prefetch(z + sp.x1 - 1, 1);
    }
    if (waiting_) shade(pending_[ahead_ ^ 1]);
    waiting_ = true;
    ahead_ ^= 1;
  }

  void shade(const Pending& p) {
    const TriangleSetup& t = *p.t;
    const SetupChunk& chunk = *p.chunk;
    const int tx = trace_.x, ty = trace_.y;
    if (!trace_.on || ty < p.y0 || ty >= p.y1) {
      shade_spans(s_, t, chunk, p.spans, p.n, fb_, scratch_);
      return;
    }
    for (int i = 0; i < p.n; ++i) {
      const Span& sp = p.spans[i];
      if (sp.y == ty && sp.x0 <= tx && tx < sp.x1) {
        // The traced pixel is shaded on its own, by the same formulas and pipeline.
        if (sp.x0 < tx) shade_span(s_, t, chunk, {sp.y, sp.x0, tx}, fb_, scratch_);
        shade_traced(s_, t, chunk, tx, ty, fb_, *trace_.out);
        if (tx + 1 < sp.x1) shade_span(s_, t, chunk, {sp.y, tx + 1, sp.x1}, fb_, scratch_);
      } else {
        shade_span(s_, t, chunk, sp, fb_, scratch_);
      }
    }
  }

  const ShadeState& s_;
  Framebuffer& fb_;
  Trace trace_;
  SpanScratch scratch_;
  Pending pending_[2];
  int ahead_ = 0;  // pending_[ahead_ ^ 1] waits to be shaded when waiting_
  bool waiting_ = false;
};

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
  const bool tracing = options.trace != nullptr && options.trace_pixel.has_value();
  const BandShader::Trace trace{tracing, tracing ? (*options.trace_pixel)[0] : -1, tracing ? (*options.trace_pixel)[1] : -1, options.trace};
  // The vertex stage of chunk c, its output in `geo` and `out` emptied for its setups.
  auto vertex_stage = [&](int c, GeometryChunk& geo, SetupChunk& out) {
    const std::size_t first = static_cast<std::size_t>(c) * kTrianglesPerChunk;
    const std::size_t last = std::min(plan.triangles, first + kTrianglesPerChunk);
    geo.tris.clear();
    geo.attrs.clear();
    process_triangles(plan.geometry, v, indices, first, last, geo);
    out.tris.clear();
    out.planes.clear();
    out.gradients.clear();
    // Capacity for every triangle: the one-thread loop keeps pointers to earlier setups.
    out.tris.reserve(geo.tris.size());
    out.planes.reserve(geo.tris.size() * static_cast<std::size_t>(plan.geometry.layout.count));
  };

  if (team_size(options.threads) == 1) {
    // One thread: each chunk is shaded as soon as it is set up, triangle by triangle, each in
    // windows of kBandRows rows from its first row (a small triangle is one window wherever the
    // band edges fall). A pixel still sees the triangles in submission order, each shaded from
    // its own values, so the bytes are the band loop's; the chunk's setups are still in cache
    // and need no bins.
    // A triangle that fits one window is traversed before its planes are set up: in a draw of
    // tiny triangles many cover no pixel centre (bench/LOG.md, "BM_Immediate").
    DrawStorage& storage = draw_storage();
    if (storage.setups.empty()) storage.setups.resize(1);
    SetupChunk& one = storage.setups.front();
    GeometryChunk& geo = storage.geo;
    BandShader shader(plan.shade, fb, trace);
    // Out of the loop: both have default member initialisers, and zeroing them per triangle
    // (a rep stos each) was most of this loop's own time. Setup rewrites every field.
    TriangleSetup s;
    Span spans[kBandRows];
    for (int c = 0; c < chunks; ++c) {
      vertex_stage(c, geo, one);
      for (const ScreenTriangle& st : geo.tris) {
        if (!setup_coverage(st, plan.scissor, s)) continue;
        const double* attrs = geo.attrs.data() + st.attr;
        if (s.y_max - s.y_min < kBandRows) {
          const int n = traverse(s, s.y_min, s.y_max + 1, spans);
          if (n == 0) continue;
          setup_attributes(st, attrs, plan.geometry.layout, s, one);
          shader.push(one, one.tris.back(), s.y_min, s.y_max + 1, spans, n);
          continue;
        }
        setup_attributes(st, attrs, plan.geometry.layout, s, one);
        const TriangleSetup& t = one.tris.back();
        for (int y0 = t.y_min; y0 <= t.y_max; y0 += kBandRows) shader.push(one, t, y0, std::min(t.y_max + 1, y0 + kBandRows));
      }
      shader.drain();  // before the chunk's storage is reused
    }
    return;
  }

  std::vector<SetupChunk>& storage = draw_storage().setups;
  if (storage.size() < static_cast<std::size_t>(chunks)) storage.resize(static_cast<std::size_t>(chunks));
  const std::span<SetupChunk> setups(storage.data(), static_cast<std::size_t>(chunks));
  parallel_for(chunks, options.threads, [&](int c) {
    SetupChunk& out = setups[static_cast<std::size_t>(c)];
    GeometryChunk& geo = draw_storage().geo;  // the worker thread's
    vertex_stage(c, geo, out);
    TriangleSetup s;  // setup_triangle()'s, constructed once (see the one-thread loop)
    for (const ScreenTriangle& t : geo.tris)
      if (setup_coverage(t, plan.scissor, s)) setup_attributes(t, geo.attrs.data() + t.attr, plan.geometry.layout, s, out);
    bin_triangles(out, y_first, kBandRows);
  });

  std::int64_t pixels = 0;
  for (const SetupChunk& chunk : setups)
    for (const TriangleSetup& t : chunk.tris) pixels += std::int64_t{t.x_max - t.x_min + 1} * (t.y_max - t.y_min + 1);
  const int band_threads = pixels < kParallelPixels ? 1 : options.threads;

  parallel_for(bands, band_threads, [&](int b) {
    const int y0 = y_first + b * kBandRows, y1 = std::min(plan.scissor.y1, y0 + kBandRows);
    BandShader shader(plan.shade, fb, trace);
    for (const SetupChunk& chunk : setups) {
      const auto [first, last] = chunk.bin(b);
      for (std::uint32_t k = first; k < last; ++k) shader.push(chunk, chunk.tris[chunk.band_tris[k]], y0, y1);
    }
    shader.drain();
  });
}

}  // namespace ffr
