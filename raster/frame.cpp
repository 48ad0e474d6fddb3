// raster/frame.cpp — Frame: draws recorded with their vertex stage and set-up done, executed at
// flush() band by band across all draws and clears (GL 1.5 chapters 2-4).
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

// Triangles per vertex-stage chunk: large enough to amortise the task, small enough that a
// few hundred triangles keep two threads busy.
constexpr std::size_t kTrianglesPerChunk = 256;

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

int band_count(const Framebuffer& fb) { return (fb.height() + kBandRows - 1) / kBandRows; }

std::size_t setup_bytes(const SetupChunk& c) {
  return c.tris.size() * sizeof(TriangleSetup) + c.planes.size() * sizeof(Plane) + c.gradients.size() * sizeof(TexGradient) +
         c.band_tris.size() * sizeof(std::uint32_t);
}

}  // namespace

struct Frame::RecordedDraw {
  std::shared_ptr<const DrawPlan> plan;  // shared by the groups of one draw
  std::vector<SetupChunk> setups;  // one per chunk of triangles; only the first `chunks` in use
  int chunks = 0;
  int band_lo = 0, band_hi = 0;  // the bands its triangles touch: [band_lo, band_hi)
  std::vector<FragmentTrace>* trace = nullptr;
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

Frame::Frame(Framebuffer& fb, FrameOptions options) : fb_(fb), options_(options) { draws_.swap(spare_draws()); }

Frame::~Frame() {
  std::vector<RecordedDraw>& spare = spare_draws();
  if (draws_.size() >= spare.size()) draws_.swap(spare);
}

void Frame::draw(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
                 std::vector<FragmentTrace>* trace) {
  auto plan = std::make_shared<DrawPlan>(prepare(fb_, v, indices, state));
  plan->shade.kernels = span_kernels(options_.isa);
  if (!plan->shade.kernels || !plan->shade.pipeline.select_isa(options_.isa)) {
    std::string why = "draw: this CPU cannot run the span kernels for ";
    why += name(options_.isa);
    throw std::invalid_argument(why);
  }
  if (plan->empty) return;
  const int chunks = static_cast<int>((plan->triangles + kTrianglesPerChunk - 1) / kTrianglesPerChunk);
  for (int c0 = 0; c0 < chunks; c0 += kChunksPerGroup) {
    record_chunks(plan, v, indices, c0, std::min(chunks, c0 + kChunksPerGroup), trace);
    if (setup_bytes_ > kSetupBudget) flush();
  }
}

void Frame::record_chunks(const std::shared_ptr<const DrawPlan>& plan, const VertexArrays& v, std::span<const std::uint32_t> indices,
                          int c0, int c1, std::vector<FragmentTrace>* trace) {
  if (draws_.size() <= used_) draws_.resize(used_ + 1);
  RecordedDraw& d = draws_[used_];
  d.plan = plan;
  d.trace = options_.trace_pixel ? trace : nullptr;
  const DrawPlan& p = *plan;
  d.chunks = c1 - c0;
  if (d.setups.size() < static_cast<std::size_t>(d.chunks)) d.setups.resize(static_cast<std::size_t>(d.chunks));
  parallel_for(d.chunks, options_.threads, [&](int k) {
    const std::size_t first = static_cast<std::size_t>(c0 + k) * kTrianglesPerChunk;
    const std::size_t last = std::min(p.triangles, first + kTrianglesPerChunk);
    thread_local GeometryChunk geo;  // per worker thread, reused like the setups
    geo.tris.clear();
    geo.attrs.clear();
    process_triangles(p.geometry, v, indices, first, last, geo);
    SetupChunk& out = d.setups[static_cast<std::size_t>(k)];
    out.tris.clear();
    out.planes.clear();
    out.gradients.clear();
    out.tris.reserve(geo.tris.size());
    for (const ScreenTriangle& t : geo.tris) setup_triangle(t, geo.attrs.data() + t.attr, p.geometry.layout, p.scissor, out);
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
  triangles_ += static_cast<std::size_t>(std::min(p.triangles, static_cast<std::size_t>(c1) * kTrianglesPerChunk) -
                                         static_cast<std::size_t>(c0) * kTrianglesPerChunk);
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
  if (ops_.empty()) return fb_.clear_color(c, mask, x0, y0, x1, y1);
  Op op{Op::Kind::ClearColor};
  op.x0 = x0, op.y0 = y0, op.x1 = x1, op.y1 = y1, op.color = c, op.mask = mask;
  ops_.push_back(op);
  pixels_ += std::int64_t{x1 - x0} * (y1 - y0);
}

void Frame::clear_depth(double d, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, fb_.width()), y1 = std::min(y1, fb_.height());
  if (x0 >= x1 || y0 >= y1) return;
  if (ops_.empty()) return fb_.clear_depth(d, x0, y0, x1, y1);
  Op op{Op::Kind::ClearDepth};
  op.x0 = x0, op.y0 = y0, op.x1 = x1, op.y1 = y1, op.depth = depth_from_unit(d);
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
  const int tx = tracing ? (*options_.trace_pixel)[0] : -1, ty = tracing ? (*options_.trace_pixel)[1] : -1;
  SpanScratch scratch;
  // One triangle of look-ahead: the next triangle's spans are traversed and their pixels
  // prefetched before the current one is shaded, so rows not yet in cache arrive while other
  // work runs. Shading stays in submission order.
  struct Pending {
    const SetupChunk* chunk = nullptr;
    const TriangleSetup* t = nullptr;
    int n = 0;
    Span spans[kBandRows];
  } pending[2];
  for (const Op& op : ops_) {
    if (op.kind != Op::Kind::Draw) {
      const int r0 = std::max(y0, op.y0), r1 = std::min(y1, op.y1);
      for (int y = r0; y < r1; ++y) {
        if (op.kind == Op::Kind::ClearDepth) {
          std::fill(fb_.depth_row(y) + op.x0, fb_.depth_row(y) + op.x1, op.depth);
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
    const ShadeState& shade_state = d.plan->shade;
    const bool trace_here = d.trace && ty >= y0 && ty < y1;
    int ahead = 0;  // pending[ahead ^ 1] waits to be shaded when `waiting`
    bool waiting = false;
    const bool depth = shade_state.depth_test;
    auto shade = [&](const Pending& p) {
      const TriangleSetup& t = *p.t;
      const SetupChunk& chunk = *p.chunk;
      if (!trace_here) {
        shade_spans(shade_state, t, chunk, p.spans, p.n, fb_, scratch);
        return;
      }
      for (int i = 0; i < p.n; ++i) {
        const Span& s = p.spans[i];
        if (s.y == ty && s.x0 <= tx && tx < s.x1) {
          // The traced pixel is shaded on its own, by the same formulas and pipeline.
          if (s.x0 < tx) shade_span(shade_state, t, chunk, {s.y, s.x0, tx}, fb_, scratch);
          shade_traced(shade_state, t, chunk, tx, ty, fb_, *d.trace);
          if (tx + 1 < s.x1) shade_span(shade_state, t, chunk, {s.y, tx + 1, s.x1}, fb_, scratch);
        } else {
          shade_span(shade_state, t, chunk, s, fb_, scratch);
        }
      }
    };
    for (int c = 0; c < d.chunks; ++c) {
      const SetupChunk& chunk = d.setups[static_cast<std::size_t>(c)];
      const auto [first, last] = chunk.bin(b);
      for (std::uint32_t k = first; k < last; ++k) {
        Pending& p = pending[ahead];
        p.chunk = &chunk;
        p.t = &chunk.tris[chunk.band_tris[k]];
        p.n = traverse(*p.t, y0, y1, p.spans);
        for (int i = 0; i < p.n; ++i) {
          const Span& sp = p.spans[i];
          const Rgba8* cr = fb_.color_row(sp.y);
          const std::uint32_t* z = fb_.depth_row(sp.y);
          // One prefetch per 64-byte line (16 pixels) and the last pixel's.
          for (int x = sp.x0; x < sp.x1; x += 16) {
            __builtin_prefetch(cr + x, 1);
            if (depth) __builtin_prefetch(z + x, 1);
          }
          __builtin_prefetch(cr + sp.x1 - 1, 1);
          if (depth) __builtin_prefetch(z + sp.x1 - 1, 1);
        }
        if (waiting) shade(pending[ahead ^ 1]);
        waiting = true;
        ahead ^= 1;
      }
    }
    if (waiting) shade(pending[ahead ^ 1]);
  }
}

}  // namespace ffr
