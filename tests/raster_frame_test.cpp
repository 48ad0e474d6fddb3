// tests/raster_frame_test.cpp — raster::Frame, the frame that records draws and clears and
// executes them band by band: on a seeded corpus of random multi-pass cases (tests/random_case.h)
// with random scissored, masked colour and depth clears between the passes, the frame's bytes
// equal those of the same draws and clears run one after another with draw() and the
// Framebuffer clears, and those of the per-pixel reference, for 1, 2 and 3 threads; several
// flushes, the pixel trace and refused draws behave as draw() does.
// Requirement: identical colour and depth buffers, byte for byte — no tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "raster/frame.h"
#include "random_case.h"

namespace {

using namespace ffr;

// A clear between passes: a rectangle that may reach past the buffer, a colour mask, or depth.
struct ClearStep {
  bool depth = false;
  Rgba8 color{};
  std::array<bool, 4> mask{};
  double value = 1.0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct FrameCase {
  gen::RandomCase c;
  std::vector<std::vector<ClearStep>> clears;  // before pass i; clears.back() after the last
};

FrameCase frame_case(std::uint64_t seed, const gen::CaseOptions& o) {
  FrameCase f{gen::random_case(seed, o), {}};
  gen::Rng r(seed ^ 0x9e3779b97f4a7c15ull);
  f.clears.resize(f.c.passes.size() + 1);
  for (auto& list : f.clears) {
    const int n = r.chance(40) ? r.range(1, 2) : 0;
    for (int k = 0; k < n; ++k) {
      ClearStep s;
      s.depth = r.chance(40);
      s.color = gen::random_rgba(r);
      for (bool& m : s.mask) m = r.chance(70);
      s.value = r.unit();
      s.x0 = r.range(-4, f.c.width), s.y0 = r.range(-4, f.c.height);
      s.x1 = s.x0 + r.range(0, f.c.width + 8), s.y1 = s.y0 + r.range(0, f.c.height + 8);
      list.push_back(s);
    }
  }
  return f;
}

void apply(Framebuffer& fb, const ClearStep& s) {
  if (s.depth) fb.clear_depth(s.value, s.x0, s.y0, s.x1, s.y1);
  else fb.clear_color(s.color, s.mask, s.x0, s.y0, s.x1, s.y1);
}

void apply(Frame& frame, const ClearStep& s) {
  if (s.depth) frame.clear_depth(s.value, s.x0, s.y0, s.x1, s.y1);
  else frame.clear_color(s.color, s.mask, s.x0, s.y0, s.x1, s.y1);
}

enum class Path { Sequential, Reference, Frame };

Framebuffer render(const FrameCase& f, Path path, int threads) {
  const gen::RandomCase& c = f.c;
  Framebuffer fb(c.width, c.height);
  fb.clear_color(c.clear_color);
  fb.clear_depth(c.clear_depth);
  if (path == Path::Frame) {
    FrameOptions o;
    o.threads = threads;
    Frame frame(fb, o);
    for (std::size_t i = 0; i < c.passes.size(); ++i) {
      for (const ClearStep& s : f.clears[i]) apply(frame, s);
      frame.draw(c.passes[i].vertices, c.passes[i].indices, c.passes[i].state);
    }
    for (const ClearStep& s : f.clears.back()) apply(frame, s);
    frame.flush();
    return fb;
  }
  for (std::size_t i = 0; i < c.passes.size(); ++i) {
    for (const ClearStep& s : f.clears[i]) apply(fb, s);
    const gen::Pass& p = c.passes[i];
    if (path == Path::Reference) {
      draw_reference(fb, p.vertices, p.indices, p.state);
    } else {
      DrawOptions o;
      o.threads = 1;
      draw(fb, p.vertices, p.indices, p.state, o);
    }
  }
  for (const ClearStep& s : f.clears.back()) apply(fb, s);
  return fb;
}

void run_corpus(std::uint64_t first_seed, int cases, const gen::CaseOptions& o, std::size_t min_triangles) {
  std::size_t triangles = 0;
  int failures = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(first_seed, static_cast<std::uint64_t>(cases))) {
    const FrameCase f = frame_case(seed, o);
    gen::print_replayed(seed, f.c);
    triangles += f.c.triangle_count();
    const Framebuffer seq = render(f, Path::Sequential, 1);
    const Framebuffer ref = render(f, Path::Reference, 1);
    bool ok = seq == ref;
    for (int threads : {1, 2, 3}) ok = ok && render(f, Path::Frame, threads) == seq;
    if (!ok) {
      ADD_FAILURE() << "seed " << seed << " (" << f.c.width << "x" << f.c.height << ", " << f.c.passes.size()
                    << " passes): the frame, draw() and the reference differ; replay it: FFRASTER_SEED=" << seed;
      if (++failures >= 5) break;
    }
  }
  if (!gen::replaying()) {
    EXPECT_GE(triangles, min_triangles);
  }
}

// Small buffers (one to three bands) with every state the corpus draws.
TEST(RasterFrame, EqualsDrawsOneAfterAnotherFullStates) {
  gen::CaseOptions o;
  o.max_passes = 5;
  run_corpus(7000001, 1500, o, 15000);
}

// Taller buffers: many bands, triangles spanning several, draws touching only some.
TEST(RasterFrame, EqualsDrawsOneAfterAnotherManyBands) {
  gen::CaseOptions o;
  o.max_size = 200;
  o.max_passes = 6;
  o.max_triangles = 12;
  run_corpus(7100001, 300, o, 4000);
}

// A frame flushed several times, reused across frames, with draws that change nothing between.
TEST(RasterFrame, SeveralFlushesAndReuse) {
  gen::CaseOptions o;
  o.max_size = 96;
  o.max_passes = 4;
  for (const std::uint64_t seed : gen::corpus_seeds(7200001, 100)) {
    const FrameCase f = frame_case(seed, o);
    const Framebuffer seq = render(f, Path::Sequential, 1);
    Framebuffer fb(f.c.width, f.c.height);
    fb.clear_color(f.c.clear_color);
    fb.clear_depth(f.c.clear_depth);
    FrameOptions fo;
    fo.threads = 2;
    Frame frame(fb, fo);
    for (std::size_t i = 0; i < f.c.passes.size(); ++i) {
      for (const ClearStep& s : f.clears[i]) apply(frame, s);
      frame.draw(f.c.passes[i].vertices, f.c.passes[i].indices, f.c.passes[i].state);
      if (i % 2 == 1) frame.flush();
      EXPECT_TRUE(i % 2 == 0 || frame.empty());
    }
    for (const ClearStep& s : f.clears.back()) apply(frame, s);
    frame.flush();
    frame.flush();  // nothing recorded: no change
    EXPECT_TRUE(fb == seq) << "seed " << seed;
  }
}

// The trace of a pixel through a frame of several draws: the same records, in the same order,
// as each draw traced on its own.
TEST(RasterFrame, TraceEqualsEachDrawsTrace) {
  gen::CaseOptions o;
  o.max_passes = 4;
  o.non_finite = false;
  int traced = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(7300001, 200)) {
    const gen::RandomCase c = gen::random_case(seed, o);
    const std::array<int, 2> px{c.width / 2, c.height / 2};
    Framebuffer a(c.width, c.height), b(c.width, c.height);
    for (Framebuffer* fb : {&a, &b}) fb->clear_color(c.clear_color), fb->clear_depth(c.clear_depth);
    std::vector<std::vector<FragmentTrace>> each(c.passes.size()), framed(c.passes.size());
    for (std::size_t i = 0; i < c.passes.size(); ++i) {
      DrawOptions d;
      d.trace_pixel = px;
      d.trace = &each[i];
      draw(a, c.passes[i].vertices, c.passes[i].indices, c.passes[i].state, d);
    }
    FrameOptions fo;
    fo.trace_pixel = px;
    fo.threads = 2;
    Frame frame(b, fo);
    for (std::size_t i = 0; i < c.passes.size(); ++i) frame.draw(c.passes[i].vertices, c.passes[i].indices, c.passes[i].state, &framed[i]);
    frame.flush();
    ASSERT_TRUE(a == b) << "seed " << seed;
    for (std::size_t i = 0; i < c.passes.size(); ++i) {
      ASSERT_EQ(each[i].size(), framed[i].size()) << "seed " << seed << " pass " << i;
      for (std::size_t k = 0; k < each[i].size(); ++k) EXPECT_EQ(to_string(each[i][k]), to_string(framed[i][k])) << "seed " << seed;
      traced += static_cast<int>(each[i].size());
    }
  }
  EXPECT_GT(traced, 50);
}

// Draws of many small triangles outgrow the frame's set-up budget and are executed in slices,
// within a draw and across draws: blended and depth-tested, so any change of order would show.
TEST(RasterFrame, ABigDrawIsExecutedInSlices) {
  gen::Rng r(7400001);
  const int side = 24;
  std::vector<VertexArrays> arrays(3);
  std::vector<std::vector<std::uint32_t>> indices(3);
  DrawState state;
  state.viewport = {0, 0, side, side};
  state.depth.test = true;
  state.depth.func = CompareFunc::Lequal;
  state.fragment.blend.enabled = true;
  state.fragment.blend.src_rgb = BlendFactor::SrcAlpha;
  state.fragment.blend.dst_rgb = BlendFactor::OneMinusSrcAlpha;
  std::size_t triangles = 0;
  for (std::size_t d = 0; d < arrays.size(); ++d) {
    const int n = d == 1 ? 300 : 12000;  // two draws far over the 512 KiB budget, one under
    for (int i = 0; i < n; ++i) {
      const float cx = r.f(-1, 1), cy = r.f(-1, 1), z = r.f(-1, 1);
      for (int k = 0; k < 3; ++k) {
        arrays[d].positions.push_back({cx + r.f(-0.3, 0.3), cy + r.f(-0.3, 0.3), z, 1});
        arrays[d].colors.push_back(gen::random_colour(r));
        indices[d].push_back(static_cast<std::uint32_t>(arrays[d].positions.size() - 1));
      }
    }
    triangles += static_cast<std::size_t>(n);
  }
  Framebuffer ref(side, side);
  for (std::size_t d = 0; d < arrays.size(); ++d) draw_reference(ref, arrays[d], indices[d], state);
  for (int threads : {1, 2}) {
    Framebuffer fb(side, side);
    FrameOptions o;
    o.threads = threads;
    Frame frame(fb, o);
    std::size_t most = 0;
    for (std::size_t d = 0; d < arrays.size(); ++d) {
      frame.draw(arrays[d], indices[d], state);
      most = std::max(most, frame.triangles());
    }
    EXPECT_LT(most, triangles) << "the budget never made the frame execute early";
    frame.flush();
    EXPECT_TRUE(fb == ref) << threads << " threads";
  }
}

// A draw draw() refuses is refused by the frame too, at the call, and leaves what is recorded.
TEST(RasterFrame, ARefusedDrawRecordsNothing) {
  Framebuffer fb(8, 8), expect(8, 8);
  VertexArrays v;
  v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {0, 1, 0, 1}};
  const std::vector<std::uint32_t> idx{0, 1, 2};
  DrawState good;
  good.viewport = {0, 0, 8, 8};
  good.current_color = {1, 0, 0, 1};
  DrawState bad = good;
  bad.viewport.width = -1;
  draw(expect, v, idx, good);
  Frame frame(fb);
  frame.draw(v, idx, good);
  const std::vector<std::uint32_t> past_end{0, 1, 7};
  EXPECT_THROW(frame.draw(v, idx, bad), std::invalid_argument);
  EXPECT_THROW(frame.draw(v, past_end, good), std::invalid_argument);
  EXPECT_EQ(frame.triangles(), 1u);
  frame.flush();
  EXPECT_TRUE(fb == expect);
}

}  // namespace
