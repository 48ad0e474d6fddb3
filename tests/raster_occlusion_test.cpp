// tests/raster_occlusion_test.cpp — occlusion queries' sample counts (GL 1.5 §4.1.6A: the
// fragments that pass the depth test, after the alpha and stencil tests; one sample each):
//   * draws whose counts follow from the spec by hand: a full-viewport quad over a cleared depth
//     buffer with each depth function, the scissor box, the alpha test, the stencil test, colour
//     and depth masks (which do not matter), the polygon stipple;
//   * the seeded corpus (every fragment-op path, stencil, lines, points, lighting): draw()'s count
//     equals draw_reference()'s per-pixel count on 1 and 2 threads, both schedules, every
//     instruction set the CPU runs, and the bytes stay the same with counting on.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "raster/draw.h"
#include "random_case.h"

namespace {

using namespace ffr;

constexpr int kW = 37, kH = 23;

// Two triangles covering the viewport exactly, at window depth z (in [0, 1]) and colour c.
gen::Pass quad(float z, glm::vec4 c) {
  gen::Pass p;
  const float d = 2 * z - 1;
  p.vertices.positions = {{-1, -1, d, 1}, {1, -1, d, 1}, {1, 1, d, 1}, {-1, 1, d, 1}};
  p.vertices.colors = {c, c, c, c};
  p.indices = {0, 1, 2, 0, 2, 3};
  return p;
}

std::uint64_t counted(Framebuffer& fb, const gen::Pass& p, int threads = 1) {
  std::uint64_t n = 0;
  DrawOptions o;
  o.threads = threads;
  o.samples_passed = &n;
  draw(fb, p.vertices, p.indices, p.state, o);
  return n;
}

TEST(RasterOcclusion, CountsFollowTheSpecByHand) {
  const std::uint64_t all = kW * kH;
  struct Case {
    CompareFunc func;
    std::uint64_t expected;  // the quad at 0.5 over a buffer cleared to 0.5
  };
  const Case cases[] = {{CompareFunc::Never, 0},   {CompareFunc::Less, 0},       {CompareFunc::Equal, all},  {CompareFunc::Lequal, all},
                        {CompareFunc::Greater, 0}, {CompareFunc::Notequal, 0}, {CompareFunc::Gequal, all}, {CompareFunc::Always, all}};
  for (const Case& c : cases) {
    Framebuffer fb(kW, kH);
    fb.clear_depth(0.5);
    gen::Pass p = quad(0.5f, {1, 0, 0, 1});
    p.state.depth.test = true;
    p.state.depth.func = c.func;
    for (const bool mask : {true, false}) {
      p.state.depth.mask = mask;
      for (int threads : {1, 2}) EXPECT_EQ(counted(fb, p, threads), c.expected) << static_cast<int>(c.func);
    }
  }
  // Without the depth test every fragment counts, whatever the masks.
  Framebuffer fb(kW, kH);
  gen::Pass p = quad(0.25f, {0, 1, 0, 1});
  p.state.fragment.color_mask = {false, false, false, false};
  EXPECT_EQ(counted(fb, p), all);
  // The scissor box.
  p.state.scissor = {true, 3, 4, 10, 6};
  EXPECT_EQ(counted(fb, p), 60u);
  p.state.scissor.enabled = false;
  // The alpha test on a constant alpha of 64/255.
  p.state.fragment.color_mask = {true, true, true, true};
  p.vertices.colors.assign(4, {0, 1, 0, 64.0f / 255});
  p.state.fragment.alpha_test = {true, CompareFunc::Greater, 64};
  EXPECT_EQ(counted(fb, p), 0u);
  p.state.fragment.alpha_test = {true, CompareFunc::Lequal, 64};
  EXPECT_EQ(counted(fb, p), all);
  p.state.fragment.alpha_test.enabled = false;
  // The stencil test: a first pass writes 1 inside the scissor box, a second counts where it is 1.
  gen::Pass mark = quad(0.5f, {1, 1, 1, 1});
  mark.state.scissor = {true, 5, 5, 7, 3};
  mark.state.stencil.test = true;
  mark.state.stencil.func = CompareFunc::Always;
  mark.state.stencil.ref = 1;
  mark.state.stencil.depth_pass = StencilOp::Replace;
  EXPECT_EQ(counted(fb, mark), 21u);
  gen::Pass test = quad(0.5f, {1, 1, 1, 1});
  test.state.stencil.test = true;
  test.state.stencil.func = CompareFunc::Equal;
  test.state.stencil.ref = 1;
  EXPECT_EQ(counted(fb, test), 21u);
  test.state.stencil.func = CompareFunc::Notequal;
  EXPECT_EQ(counted(fb, test), all - 21);
  // The polygon stipple: every other column of every row kept.
  gen::Pass st = quad(0.5f, {1, 1, 1, 1});
  st.state.polygon_stipple = true;
  st.state.stipple.fill(0x55555555u);
  const std::uint64_t even_columns = (kW + 1) / 2 * kH;
  EXPECT_EQ(counted(fb, st), even_columns);
}

TEST(RasterOcclusion, RandomCasesCountAsTheReference) {
  gen::CaseOptions o;
  o.max_size = 40;
  o.stencil = true;
  o.lines = true;
  o.clip_planes = true;
  o.lighting = true;
  std::size_t cases = 0, passes = 0, nonzero = 0;
  std::uint64_t total = 0;
  int failures = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(0x0CC10000, 3000)) {
    const gen::RandomCase c = gen::random_case(seed, o);
    gen::print_replayed(seed, c);
    ++cases;
    Framebuffer ref(c.width, c.height);
    ref.clear_color(c.clear_color);
    ref.clear_depth(c.clear_depth);
    std::vector<Framebuffer> fast;
    struct Run {
      int threads;
      Schedule schedule;
      Isa isa;
    };
    std::vector<Run> runs = {{1, Schedule::Auto, Isa::Auto}, {2, Schedule::Bands, Isa::Auto}, {2, Schedule::Owners, Isa::Auto}};
    for (const Isa isa : kIsas)
      if (isa_supported(isa)) runs.push_back({1, Schedule::Auto, isa});
    for (std::size_t k = 0; k < runs.size(); ++k) fast.push_back(ref);
    for (const gen::Pass& p : c.passes) {
      ++passes;
      std::uint64_t want = 0;
      draw_reference(ref, p.vertices, p.indices, p.state, &want);
      total += want;
      nonzero += want > 0;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        std::uint64_t got = 0;
        DrawOptions d;
        d.threads = runs[k].threads;
        d.schedule = runs[k].schedule;
        d.isa = runs[k].isa;
        d.samples_passed = &got;
        draw(fast[k], p.vertices, p.indices, p.state, d);
        if (got != want && ++failures <= 5)
          ADD_FAILURE() << "seed " << seed << " run " << k << ": " << got << " samples, the reference " << want;
      }
    }
    for (const Framebuffer& f : fast)
      if (!(f == ref) && ++failures <= 5) ADD_FAILURE() << "seed " << seed << ": bytes differ with counting on";
  }
  std::printf("%zu cases, %zu passes (%zu with samples), %llu samples counted, %d differ\n", cases, passes, nonzero,
              static_cast<unsigned long long>(total), failures);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(nonzero, passes / 4);
}

}  // namespace
