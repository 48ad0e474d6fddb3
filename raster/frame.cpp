// raster/frame.cpp — Frame: draws recorded with their vertex stage and set-up done, executed at
// flush() band by band across all draws and clears (GL 1.5 chapters 2-4); on one thread, each
// draw and clear executed when it is made, chunk by chunk while its set-ups are in cache; a
// draw of many small triangles executed when it is made by the owners of stripes of rows.
// Determinism: a chunk's output depends only on its triangles; a band is owned by one thread,
// which replays the frame's operations in order, each draw's chunks in order and each chunk's
// triangles binned to the band in order — submission order — and only writes its own rows. So
// the bytes do not depend on the thread count or the schedule, and equal those of the same
// draws and clears executed one after another.
#include "raster/frame.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "raster/fixed.h"
#include "raster/fragment.h"
#include "raster/parallel.h"
#include "raster/plan.h"
#include "raster/setup.h"
#include "raster/traverse.h"

namespace ffr {
namespace {

// Below this many pixels (bounding boxes and clears) a frame runs its bands serially: waking a
// thread team costs more than shading a small frame. Output bytes are the same either way.
constexpr std::int64_t kParallelPixels = 128 * 128;

// Chunks set up at a time: a draw is recorded in groups of this many chunks, and after each
// group the frame executes early if its set-up storage is over budget (below).
constexpr int kChunksPerGroup = 4;

// The set-up storage a frame may hold before it executes early: about half of a core's L2.
// Holding more lets a band of the framebuffer stay in cache across more draws, but streams the
// set-ups themselves through memory; for small triangles that costs far more than it saves
// (a frame of many tiny triangles is then shaded in L2-sized slices), and for large ones the
// slices still share each band's rows across the draws inside them.
constexpr std::size_t kSetupBudget = std::size_t{512} << 10;

// Schedule::Auto runs a draw of at least a chunk of triangles by the rows' owners when its first
// chunk's bounding boxes average at most this many pixels (bench/LOG.md, "Owners").
constexpr std::int64_t kOwnedBoxPixels = 1536;

// The rows of an owner's stripe in draw_owned(): two bands, so a small triangle seldom straddles
// owners, and stripes enough on any framebuffer to share the work.
constexpr int kOwnerRows = 2 * kBandRows;

int band_count(const Framebuffer& fb) { return (fb.height() + kBandRows - 1) / kBandRows; }

std::size_t setup_bytes(const SetupChunk& c) {
  return c.tris.size() * sizeof(TriangleSetup) + c.planes.size() * sizeof(Plane) + c.gradients.size() * sizeof(TexGradient) +
         c.band_tris.size() * sizeof(std::uint32_t);
}

// The vertex stage's output for the chunk being set up, per thread and reused. Not inlined: the
// caller then holds a plain pointer (inlined, GCC recomputed the thread-local address, a
// __tls_get_addr call in this position-independent code, at uses inside the triangle loop).
[[gnu::noinline]] GeometryChunk& geometry_storage() {
  thread_local GeometryChunk geo;
  return geo;
}

// An owner's set-ups in draw_owned(), per thread and reused.
[[gnu::noinline]] SetupChunk& owned_setups() {
  thread_local SetupChunk one;
  return one;
}

// The vertex stage of triangles [first, last) of a draw into `geo`, and `out` emptied for their
// set-ups, with capacity for all of them (the one-thread loop keeps pointers to earlier ones).
void vertex_stage(const DrawPlan& p, const VertexArrays& v, std::span<const std::uint32_t> indices, std::size_t first,
                  std::size_t last, GeometryChunk& geo, SetupChunk& out) {
  geo.tris.clear();
  geo.attrs.clear();
  process_triangles(p.geometry, v, indices, first, last, geo);
  out.tris.clear();
  out.planes.clear();
  out.gradients.clear();
  out.tris.reserve(geo.tris.size());
  out.planes.reserve(geo.tris.size() * static_cast<std::size_t>(p.geometry.layout.count));
}

// The set-up of a chunk's triangles (the vertex stage's output `geo`) into `out`.
void set_up_chunk(const DrawPlan& p, const GeometryChunk& geo, SetupChunk& out) {
  TriangleSetup s;  // constructed once: zeroing its default members per triangle was costly
  for (const ScreenTriangle& t : geo.tris)
    if (setup_coverage(t, p.scissor, s)) setup_attributes(t, geo.attrs.data() + t.attr, p.geometry.layout, s, out, p.geometry.depth_offset);
}

// The bounding-box area of a chunk's triangles in pixels (their snapped extents).
std::int64_t box_pixels(const GeometryChunk& geo) {
  std::int64_t sum = 0;
  for (const ScreenTriangle& t : geo.tris) {
    const std::int64_t w = std::max({t.x[0], t.x[1], t.x[2]}) - std::min({t.x[0], t.x[1], t.x[2]});
    const std::int64_t h = std::max({t.y[0], t.y[1], t.y[2]}) - std::min({t.y[0], t.y[1], t.y[2]});
    sum += ((w >> kSubpixelBits) + 1) * ((h >> kSubpixelBits) + 1);
  }
  return sum;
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
  // samples: where the samples the fragments pass are added when ShadeState::count_samples.
  BandShader(const ShadeState& s, Framebuffer& fb, const Trace& trace, SampleCounter* samples = nullptr)
      : s_(s), fb_(fb), trace_(trace), samples_(samples) {}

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
    if (samples_ && scratch_.samples) samples_->fetch_add(scratch_.samples, std::memory_order_relaxed);
    scratch_.samples = 0;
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
        const std::size_t before = trace_.out->size();
        shade_traced(s_, t, chunk, tx, ty, fb_, *trace_.out);
        if (s_.count_samples && trace_.out->size() > before) {
          const FragmentTrace& r = trace_.out->back();
          if (r.alpha_passed && (!r.stencil_tested || r.stencil_passed) && (!r.depth_tested || r.depth_passed)) ++scratch_.samples;
        }
        if (tx + 1 < sp.x1) shade_span(s_, t, chunk, {sp.y, tx + 1, sp.x1}, fb_, scratch_);
      } else {
        shade_span(s_, t, chunk, sp, fb_, scratch_);
      }
    }
  }

  const ShadeState& s_;
  Framebuffer& fb_;
  Trace trace_;
  SampleCounter* samples_;
  SpanScratch scratch_;
  Pending pending_[2];
  int ahead_ = 0;  // pending_[ahead_ ^ 1] waits to be shaded when waiting_
  bool waiting_ = false;
};

}  // namespace

struct Frame::RecordedDraw {
  std::shared_ptr<const DrawPlan> plan;  // shared by the groups of one draw
  std::vector<SetupChunk> setups;  // one per chunk of triangles; only the first `chunks` in use
  int chunks = 0;
  int band_lo = 0, band_hi = 0;  // the bands its triangles touch: [band_lo, band_hi)
  std::vector<FragmentTrace>* trace = nullptr;
  SampleCounter* samples = nullptr;
};

namespace {

// The recorded draws' storage, handed from one frame to the next on a thread: the vectors keep
// their capacity, so a program of many frames (draw() is a frame of one draw) allocates and
// page-faults its set-up storage once rather than in every frame. Everything in them is
// rewritten before it is read.
std::vector<Frame::RecordedDraw>& spare_draws() {
  thread_local std::vector<Frame::RecordedDraw> s;
  return s;
}

}  // namespace

Frame::Frame(Framebuffer& fb, FrameOptions options) : fb_(fb), options_(options), serial_(team_size(options.threads) == 1) {
  draws_.swap(spare_draws());
}

Frame::~Frame() {
  std::vector<RecordedDraw>& spare = spare_draws();
  if (draws_.size() >= spare.size()) draws_.swap(spare);
}

void Frame::draw(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
                 std::vector<FragmentTrace>* trace, SampleCounter* samples) {
  auto plan = std::make_shared<DrawPlan>(prepare(fb_, v, indices, state));
  plan->shade.count_samples = samples != nullptr;
  plan->shade.shade_chunk = chunk_shader(options_.isa);
  if (!plan->shade.shade_chunk || !plan->shade.pipeline.select_isa(options_.isa)) {
    std::string why = "draw: this CPU cannot run the span kernels for ";
    why += name(options_.isa);
    throw std::invalid_argument(why);
  }
  if (plan->empty) return;
  const int chunks = static_cast<int>((plan->triangles + plan->per_chunk - 1) / plan->per_chunk);
  if (serial_) return draw_now(*plan, v, indices, chunks, trace, samples);
  const bool owned = options_.schedule == Schedule::Owners ||
                     (options_.schedule == Schedule::Auto && plan->triangles >= kPrimitivesPerChunk && small_triangles(*plan, v, indices));
  if (owned) {
    // Many small triangles: executed now by the rows' owners, set-up next to shading.
    flush();
    return draw_owned(*plan, v, indices, chunks, trace, samples);
  }
  for (int c0 = 0; c0 < chunks; c0 += kChunksPerGroup) {
    record_chunks(plan, v, indices, c0, std::min(chunks, c0 + kChunksPerGroup), trace, samples);
    if (setup_bytes_ > kSetupBudget) flush();
  }
}

bool Frame::small_triangles(const DrawPlan& p, const VertexArrays& v, std::span<const std::uint32_t> indices) {
  // The draw's first chunk stands for it: the vertex stage of its triangles, on this thread.
  GeometryChunk& geo = geometry_storage();
  geo.tris.clear();
  geo.attrs.clear();
  process_triangles(p.geometry, v, indices, 0, std::min(p.triangles, kPrimitivesPerChunk), geo);
  return !geo.tris.empty() && box_pixels(geo) <= kOwnedBoxPixels * static_cast<std::int64_t>(geo.tris.size());
}

void Frame::draw_owned(const DrawPlan& p, const VertexArrays& v, std::span<const std::uint32_t> indices, int chunks,
                       std::vector<FragmentTrace>* trace, SampleCounter* samples) {
  // Rows belong to owners in stripes of kOwnerRows: owner o of `owners` shades the rows of the
  // stripes k with k % owners == o. Each owner runs the vertex stage of the whole draw itself
  // and sets up the triangles touching its rows (a small triangle mostly touches one stripe),
  // so no vertex or set-up crosses between the cores: for small triangles that crossing (each
  // line written by one core and read by the other) costs more than the second vertex stage.
  // Each pixel is written by one owner, in submission order, so the bytes are the serial loop's.
  const int owners = team_size(options_.threads);
  const bool tracing = trace != nullptr && options_.trace_pixel.has_value();
  const BandShader::Trace tr{tracing, tracing ? (*options_.trace_pixel)[0] : -1, tracing ? (*options_.trace_pixel)[1] : -1, trace};
  parallel_for(owners, options_.threads, [&](int o) {
    SetupChunk& one = owned_setups();
    GeometryChunk& geo = geometry_storage();
    BandShader shader(p.shade, fb_, tr, samples);
    TriangleSetup s;
    Span spans[kBandRows];
    for (int c = 0; c < chunks; ++c) {
      const std::size_t first = static_cast<std::size_t>(c) * p.per_chunk;
      vertex_stage(p, v, indices, first, std::min(p.triangles, first + p.per_chunk), geo, one);
      for (const ScreenTriangle& st : geo.tris) {
        if (!setup_coverage(st, p.scissor, s)) continue;
        const TriangleSetup* t = nullptr;
        const double* attrs = geo.attrs.data() + st.attr;
        for (int y = s.y_min; y <= s.y_max;) {
          const int stripe = y / kOwnerRows, stripe_end = std::min(s.y_max + 1, (stripe + 1) * kOwnerRows);
          if (stripe % owners != o) {
            y = stripe_end;
            continue;
          }
          for (; y < stripe_end; y += kBandRows) {
            const int y1 = std::min(stripe_end, y + kBandRows);
            const int n = traverse(s, y, y1, spans);
            if (n == 0) continue;
            if (!t) {
              setup_attributes(st, attrs, p.geometry.layout, s, one, p.geometry.depth_offset);
              t = &one.tris.back();
            }
            shader.push(one, *t, y, y1, spans, n);
          }
        }
      }
      shader.drain();  // before the chunk's storage is reused
    }
  });
}

void Frame::draw_now(const DrawPlan& p, const VertexArrays& v, std::span<const std::uint32_t> indices, int chunks,
                     std::vector<FragmentTrace>* trace, SampleCounter* samples) {
  // One thread: each chunk is shaded as soon as it is set up, triangle by triangle, each in
  // windows of kBandRows rows from its first row (a small triangle is one window wherever the
  // band edges fall). A pixel still sees the triangles in submission order, each shaded from
  // its own values, so the bytes are the band loop's; the chunk's set-ups are still in cache
  // and need no bins. A triangle that fits one window is traversed before its planes are set
  // up: in a draw of tiny triangles many cover no pixel centre.
  if (draws_.empty()) draws_.resize(1);
  if (draws_[0].setups.empty()) draws_[0].setups.resize(1);
  SetupChunk& one = draws_[0].setups[0];
  GeometryChunk& geo = geometry_storage();
  const bool tracing = trace != nullptr && options_.trace_pixel.has_value();
  const BandShader::Trace tr{tracing, tracing ? (*options_.trace_pixel)[0] : -1, tracing ? (*options_.trace_pixel)[1] : -1, trace};
  BandShader shader(p.shade, fb_, tr, samples);
  // Out of the loop: both have default member initialisers, and zeroing them per triangle was
  // most of this loop's own time. Set-up rewrites every field.
  TriangleSetup s;
  Span spans[kBandRows];
  for (int c = 0; c < chunks; ++c) {
    const std::size_t first = static_cast<std::size_t>(c) * p.per_chunk;
    const std::size_t last = std::min(p.triangles, first + p.per_chunk);
    vertex_stage(p, v, indices, first, last, geo, one);
    for (const ScreenTriangle& st : geo.tris) {
      if (!setup_coverage(st, p.scissor, s)) continue;
      const double* attrs = geo.attrs.data() + st.attr;
      if (s.y_max - s.y_min < kBandRows) {
        const int n = traverse(s, s.y_min, s.y_max + 1, spans);
        if (n == 0) continue;
        setup_attributes(st, attrs, p.geometry.layout, s, one, p.geometry.depth_offset);
        shader.push(one, one.tris.back(), s.y_min, s.y_max + 1, spans, n);
        continue;
      }
      setup_attributes(st, attrs, p.geometry.layout, s, one, p.geometry.depth_offset);
      const TriangleSetup& t = one.tris.back();
      for (int y0 = t.y_min; y0 <= t.y_max; y0 += kBandRows) shader.push(one, t, y0, std::min(t.y_max + 1, y0 + kBandRows));
    }
    shader.drain();  // before the chunk's storage is reused
  }
}

void Frame::record_chunks(const std::shared_ptr<const DrawPlan>& plan, const VertexArrays& v, std::span<const std::uint32_t> indices,
                          int c0, int c1, std::vector<FragmentTrace>* trace, SampleCounter* samples) {
  if (draws_.size() <= used_) draws_.resize(used_ + 1);
  RecordedDraw& d = draws_[used_];
  d.plan = plan;
  d.trace = options_.trace_pixel ? trace : nullptr;
  d.samples = samples;
  const DrawPlan& p = *plan;
  d.chunks = c1 - c0;
  if (d.setups.size() < static_cast<std::size_t>(d.chunks)) d.setups.resize(static_cast<std::size_t>(d.chunks));
  parallel_for(d.chunks, options_.threads, [&](int k) {
    const std::size_t first = static_cast<std::size_t>(c0 + k) * p.per_chunk;
    const std::size_t last = std::min(p.triangles, first + p.per_chunk);
    GeometryChunk& geo = geometry_storage();
    SetupChunk& out = d.setups[static_cast<std::size_t>(k)];
    vertex_stage(p, v, indices, first, last, geo, out);
    set_up_chunk(p, geo, out);
    bin_triangles(out, 0, kBandRows);
  });

  std::int64_t pixels = 0;
  std::size_t bytes = 0;
  int lo = band_count(fb_), hi = 0;
  for (int k = 0; k < d.chunks; ++k) {
    const SetupChunk& chunk = d.setups[static_cast<std::size_t>(k)];
    bytes += setup_bytes(chunk);
    for (const TriangleSetup& t : chunk.tris) {
      pixels += std::int64_t{t.x_max - t.x_min + 1} * (t.y_max - t.y_min + 1);
      lo = std::min(lo, t.y_min / kBandRows);
      hi = std::max(hi, t.y_max / kBandRows + 1);
    }
  }
  triangles_ += static_cast<std::size_t>(std::min(p.triangles, static_cast<std::size_t>(c1) * p.per_chunk) -
                                         static_cast<std::size_t>(c0) * p.per_chunk);
  if (lo >= hi) return;  // no triangle survived clipping, culling and the scissor
  d.band_lo = lo, d.band_hi = hi;
  ops_.push_back(Op{Op::Kind::Draw, static_cast<std::uint32_t>(used_)});
  ++used_;
  pixels_ += pixels;
  setup_bytes_ += bytes;
}

void Frame::clear_color(Rgba8 c, std::array<bool, 4> mask, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, fb_.width()), y1 = std::min(y1, fb_.height());
  if (x0 >= x1 || y0 >= y1 || mask == std::array<bool, 4>{}) return;
  if (serial_ || ops_.empty()) return fb_.clear_color(c, mask, x0, y0, x1, y1);
  Op op{Op::Kind::ClearColor};
  op.x0 = x0, op.y0 = y0, op.x1 = x1, op.y1 = y1, op.color = c, op.mask = mask;
  ops_.push_back(op);
  pixels_ += std::int64_t{x1 - x0} * (y1 - y0);
}

void Frame::clear_depth(double d, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, fb_.width()), y1 = std::min(y1, fb_.height());
  if (x0 >= x1 || y0 >= y1) return;
  if (serial_ || ops_.empty()) return fb_.clear_depth(d, x0, y0, x1, y1);
  Op op{Op::Kind::ClearDepth};
  op.x0 = x0, op.y0 = y0, op.x1 = x1, op.y1 = y1, op.depth = depth_from_unit(d);
  ops_.push_back(op);
  pixels_ += std::int64_t{x1 - x0} * (y1 - y0);
}

void Frame::clear_stencil(std::uint8_t s, std::uint8_t mask, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, fb_.width()), y1 = std::min(y1, fb_.height());
  if (x0 >= x1 || y0 >= y1 || mask == 0) return;
  if (serial_ || ops_.empty()) return fb_.clear_stencil(s, mask, x0, y0, x1, y1);
  Op op{Op::Kind::ClearStencil};
  op.x0 = x0, op.y0 = y0, op.x1 = x1, op.y1 = y1, op.stencil = s, op.stencil_mask = mask;
  ops_.push_back(op);
  pixels_ += std::int64_t{x1 - x0} * (y1 - y0);
}

void Frame::flush() {
  if (!ops_.empty()) {
    const int band_threads = pixels_ < kParallelPixels ? 1 : options_.threads;
    parallel_for(band_count(fb_), band_threads, [&](int b) { run_band(b); });
  }
  ops_.clear();
  for (std::size_t i = 0; i < used_; ++i) draws_[i].plan.reset();
  used_ = 0;
  triangles_ = 0;
  pixels_ = 0;
  setup_bytes_ = 0;
}

void Frame::run_band(int b) {
  const int y0 = b * kBandRows, y1 = std::min(fb_.height(), y0 + kBandRows);
  const bool tracing = options_.trace_pixel.has_value();
  for (const Op& op : ops_) {
    if (op.kind != Op::Kind::Draw) {
      const int r0 = std::max(y0, op.y0), r1 = std::min(y1, op.y1);
      for (int y = r0; y < r1; ++y) {
        if (op.kind == Op::Kind::ClearDepth) {
          std::fill(fb_.depth_row(y) + op.x0, fb_.depth_row(y) + op.x1, op.depth);
          continue;
        }
        if (op.kind == Op::Kind::ClearStencil) {
          fb_.clear_stencil(op.stencil, op.stencil_mask, op.x0, y, op.x1, y + 1);
          continue;
        }
        Rgba8* row = fb_.color_row(y);
        for (int x = op.x0; x < op.x1; ++x) {
          Rgba8& p = row[x];
          p = {op.mask[0] ? op.color.r : p.r, op.mask[1] ? op.color.g : p.g, op.mask[2] ? op.color.b : p.b,
               op.mask[3] ? op.color.a : p.a};
        }
      }
      continue;
    }
    const RecordedDraw& d = draws_[op.index];
    if (b < d.band_lo || b >= d.band_hi) continue;
    const bool trace_on = tracing && d.trace != nullptr;
    const BandShader::Trace t{trace_on, trace_on ? (*options_.trace_pixel)[0] : -1, trace_on ? (*options_.trace_pixel)[1] : -1, d.trace};
    BandShader shader(d.plan->shade, fb_, t, d.samples);
    for (int c = 0; c < d.chunks; ++c) {
      const SetupChunk& chunk = d.setups[static_cast<std::size_t>(c)];
      const auto [first, last] = chunk.bin(b);
      for (std::uint32_t k = first; k < last; ++k) shader.push(chunk, chunk.tris[chunk.band_tris[k]], y0, y1);
    }
    shader.drain();
  }
}

}  // namespace ffr
