// tests/raster_trace_test.cpp — the pixel trace (DrawOptions::trace_pixel / trace): tracing
// never changes the output bytes; one record per fragment at the pixel, in submission order;
// the records are consistent with the pipeline (unit chain, colour sum, fog, blend, result).
#include <gtest/gtest.h>

#include <cstring>

#include "raster/draw.h"
#include "random_case.h"

namespace {

using namespace ffr;

TEST(RasterTrace, TracingDoesNotChangeTheBytesAndRecordsAreConsistent) {
  gen::Rng pick(4);
  std::size_t records = 0;
  // The traced pixel comes from one generator across the seeds, so FFRASTER_SEED=N within
  // 1..600 walks the seeds before N (generating their cases, drawing nothing) to trace the
  // same pixel as the full run; a seed past 600 starts the generator afresh.
  const std::optional<std::uint64_t> only = gen::replay_seed();
  const std::vector<std::uint64_t> seeds = only && *only > 600 ? gen::corpus_seeds(1, 600) : gen::corpus_seeds_unreplayed(1, 600);
  for (const std::uint64_t seed : seeds) {
    const gen::RandomCase c = gen::random_case(seed);
    const int tx = pick.below(c.width), ty = pick.below(c.height);
    if (only && seed != *only) continue;
    gen::print_replayed(seed, c);
    if (only) std::printf("traced pixel (%d, %d)\n", tx, ty);
    Framebuffer plain(c.width, c.height), traced(c.width, c.height);
    for (Framebuffer* fb : {&plain, &traced}) {
      fb->clear_color(c.clear_color);
      fb->clear_depth(c.clear_depth);
    }
    for (const gen::Pass& p : c.passes) {
      draw(plain, p.vertices, p.indices, p.state);
      std::vector<FragmentTrace> trace;
      DrawOptions o;
      o.trace_pixel = std::array<int, 2>{tx, ty};
      o.trace = &trace;
      const Rgba8 before = traced.pixel(tx, ty);
      draw(traced, p.vertices, p.indices, p.state, o);
      records += trace.size();
      Rgba8 dst = before;
      std::uint32_t prev_triangle = 0;
      for (const FragmentTrace& t : trace) {
        ASSERT_EQ(t.x, tx);
        ASSERT_EQ(t.y, ty);
        ASSERT_GE(t.triangle, prev_triangle) << "submission order";
        prev_triangle = t.triangle;
        ASSERT_EQ(t.blend_dst, dst) << "seed " << seed;
        for (int u = 1; u < kMaxTextureUnits; ++u) ASSERT_EQ(t.units[u].incoming, t.units[u - 1].output);
        ASSERT_EQ(t.units[0].incoming, t.primary);
        if (!p.state.fragment.color_sum) {
          ASSERT_EQ(t.after_color_sum, t.after_texturing);
        }
        if (!p.state.fragment.fog) {
          ASSERT_EQ(t.after_fog, t.after_color_sum);
        }
        ASSERT_EQ(t.written, t.alpha_passed && t.depth_passed) << "seed " << seed;
        if (t.written) {
          const auto& m = p.state.fragment.color_mask;
          const Rgba8 r = t.blend_result;
          ASSERT_EQ(t.result, (Rgba8{m[0] ? r.r : dst.r, m[1] ? r.g : dst.g, m[2] ? r.b : dst.b, m[3] ? r.a : dst.a})) << "seed " << seed;
        } else {
          ASSERT_EQ(t.result, dst);
        }
        ASSERT_FALSE(to_string(t).empty());
        dst = t.result;
      }
      ASSERT_EQ(dst, traced.pixel(tx, ty)) << "seed " << seed;
    }
    ASSERT_TRUE(plain == traced) << "seed " << seed << " (replay it: FFRASTER_SEED=" << seed << ")";
  }
  if (!only) {
    EXPECT_GT(records, 200u);
  }
}

TEST(RasterTrace, OneRecordPerFragmentInOrder) {
  VertexArrays v;
  std::vector<std::uint32_t> idx;
  for (int q = 0; q < 5; ++q) {
    const auto base = static_cast<std::uint32_t>(v.positions.size());
    for (glm::vec2 p : {glm::vec2{-1, -1}, glm::vec2{1, -1}, glm::vec2{1, 1}, glm::vec2{-1, 1}}) {
      v.positions.push_back({p.x, p.y, 0, 1});
      v.colors.push_back({static_cast<float>(q) / 4.0f, 0, 0, 1});
    }
    idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  Framebuffer fb(16, 16);
  std::vector<FragmentTrace> trace;
  DrawOptions o;
  o.trace_pixel = std::array<int, 2>{3, 12};  // above the diagonal: the second triangle of each quad
  o.trace = &trace;
  draw(fb, v, idx, DrawState{}, o);
  ASSERT_EQ(trace.size(), 5u);
  for (std::uint32_t q = 0; q < 5; ++q) {
    EXPECT_EQ(trace[q].triangle, 2 * q + 1);
    EXPECT_EQ(trace[q].primary.r, std::lround(q / 4.0 * 255));
  }
}

}  // namespace
