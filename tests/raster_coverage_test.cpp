// tests/raster_coverage_test.cpp — coverage (GL 1.5 §3.5.1 point sampling, docs/datapath.md
// §8): the scanline traversal against a brute-force sign test at every pixel centre on random
// triangles anywhere in the guard band; shared-edge meshes covering every pixel exactly once
// (counted by additive blending of 1/255); the ownership rule on hand-made cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "raster/draw.h"
#include "random_case.h"
#include "raster/setup.h"
#include "raster/traverse.h"

namespace {

using namespace ffr;

// The rule written from its definition, on the snapped vertices: E_i >= 0 at the centre, and
// E_i = 0 only counts when edge i is a left edge or a bottom horizontal edge (interior toward
// +x, or toward +y for a horizontal edge).
bool covered_brute_force(const ScreenTriangle& t, int px, int py) {
  const std::int64_t X = 256 * std::int64_t{px} + 128, Y = 256 * std::int64_t{py} + 128;
  for (int i = 0; i < 3; ++i) {
    const int a = (i + 1) % 3, b = (i + 2) % 3;
    const std::int64_t dx = std::int64_t{t.x[b]} - t.x[a], dy = std::int64_t{t.y[b]} - t.y[a];
    const std::int64_t e = dx * (Y - t.y[a]) - dy * (X - t.x[a]);
    const bool owns = dy < 0 || (dy == 0 && dx > 0);
    if (e < 0 || (e == 0 && !owns)) return false;
  }
  return true;
}

TEST(RasterCoverage, TraversalEqualsBruteForceAcrossTheGuardBand) {
  gen::Rng r(7);
  AttributeLayout layout;  // primary colour only
  const std::vector<double> attrs(3 * 4, 0.5);
  long triangles = 0, pixels = 0;
  for (int n = 0; n < 30000; ++n) {
    // A 40x40 window anywhere in the largest framebuffer; vertices near it or anywhere in the
    // guard band, on the 1/256 grid, a quarter of them on pixel centres.
    const int wx = r.range(0, kMaxFramebufferSize - 40), wy = r.range(0, kMaxFramebufferSize - 40);
    const Scissor sc{wx, wy, wx + 40, wy + 40};
    ScreenTriangle t;
    for (int k = 0; k < 3; ++k) {
      const int mode = r.below(4);
      std::int64_t x, y;
      if (mode == 0) {
        x = (wx + r.range(-5, 45)) * 256 + 128;
        y = (wy + r.range(-5, 45)) * 256 + 128;
      } else if (mode == 3) {
        x = r.range(-static_cast<int>(kMaxCoordFx), static_cast<int>(kMaxCoordFx));
        y = r.range(-static_cast<int>(kMaxCoordFx), static_cast<int>(kMaxCoordFx));
      } else {
        x = (wx - 20) * 256 + r.range(0, 80 * 256);
        y = (wy - 20) * 256 + r.range(0, 80 * 256);
      }
      t.x[k] = static_cast<Fx24_8>(x);
      t.y[k] = static_cast<Fx24_8>(y);
      t.z[k] = 0;
      t.inv_w[k] = 1;
    }
    const std::int64_t area = (std::int64_t{t.x[1]} - t.x[0]) * (std::int64_t{t.y[2]} - t.y[0]) -
                              (std::int64_t{t.y[1]} - t.y[0]) * (std::int64_t{t.x[2]} - t.x[0]);
    if (area == 0) continue;
    if (area < 0) std::swap(t.x[1], t.x[2]), std::swap(t.y[1], t.y[2]);
    ++triangles;
    SetupChunk chunk;
    setup_triangle(t, attrs.data(), layout, sc, chunk);
    bool mask[40][40] = {};
    if (!chunk.tris.empty()) {
      for (int y0 = sc.y0; y0 < sc.y1; y0 += kBandRows) {
        Span spans[kBandRows];
        const int count = traverse(chunk.tris[0], y0, std::min(sc.y1, y0 + kBandRows), spans);
        Span walked[kBandRows];
        ASSERT_EQ(count, traverse_walkers(chunk.tris[0], y0, std::min(sc.y1, y0 + kBandRows), walked));
        for (int i = 0; i < count; ++i) {
          ASSERT_EQ(spans[i].y, walked[i].y);
          ASSERT_EQ(spans[i].x0, walked[i].x0);
          ASSERT_EQ(spans[i].x1, walked[i].x1);
          ASSERT_GE(spans[i].x0, sc.x0);
          ASSERT_LE(spans[i].x1, sc.x1);
          ASSERT_LT(spans[i].x0, spans[i].x1);
          for (int x = spans[i].x0; x < spans[i].x1; ++x) mask[spans[i].y - wy][x - wx] = true;
        }
      }
    }
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        const bool want = covered_brute_force(t, wx + x, wy + y);
        pixels += want;
        ASSERT_EQ(mask[y][x], want) << "triangle " << n << " (" << t.x[0] << "," << t.y[0] << ") (" << t.x[1] << "," << t.y[1] << ") ("
                                    << t.x[2] << "," << t.y[2] << ") pixel " << wx + x << "," << wy + y;
      }
  }
  std::printf("%ld triangles, %ld covered pixels checked\n", triangles, pixels);
  EXPECT_GT(triangles, 25000);
  EXPECT_GT(pixels, 1000000);
}

// Small triangles, whose boxes traverse() tests pixel by pixel below kDirectWidth columns:
// the same spans as the walkers and as the brute-force test, in windows of rows starting
// anywhere (the one-thread loop of draw() starts them at a triangle's first row).
TEST(RasterCoverage, NarrowBoxesEqualTheWalkersAndBruteForce) {
  gen::Rng r(19);
  AttributeLayout layout;
  const std::vector<double> attrs(3 * 4, 0.5);
  long direct = 0, pixels = 0;
  for (int n = 0; n < 200000; ++n) {
    const int size = r.range(1, 12);
    const int cx = r.range(-20, 100), cy = r.range(-20, 100);
    const Scissor sc{0, 0, r.range(40, 80), r.range(40, 80)};
    ScreenTriangle t;
    for (int k = 0; k < 3; ++k) {
      // Pixel centres, pixel corners or any 1/256 point, within `size` pixels of (cx, cy).
      const int grid = r.below(3);
      auto coord = [&](int c) {
        const std::int64_t p = (c + r.range(0, size)) * 256;
        return static_cast<Fx24_8>(grid == 0 ? p + 128 : grid == 1 ? p : p + r.range(0, 255));
      };
      t.x[k] = coord(cx);
      t.y[k] = coord(cy);
      t.inv_w[k] = 1;
    }
    const std::int64_t area = (std::int64_t{t.x[1]} - t.x[0]) * (std::int64_t{t.y[2]} - t.y[0]) -
                              (std::int64_t{t.y[1]} - t.y[0]) * (std::int64_t{t.x[2]} - t.x[0]);
    if (area == 0) continue;
    if (area < 0) std::swap(t.x[1], t.x[2]), std::swap(t.y[1], t.y[2]);
    SetupChunk chunk;
    setup_triangle(t, attrs.data(), layout, sc, chunk);
    if (chunk.tris.empty()) continue;
    const TriangleSetup& s = chunk.tris[0];
    direct += s.x_max - s.x_min < kDirectWidth;
    for (int y0 = s.y_min - r.below(kBandRows); y0 <= s.y_max; y0 += kBandRows) {
      Span spans[kBandRows], walked[kBandRows];
      const int count = traverse(s, y0, y0 + kBandRows, spans);
      ASSERT_EQ(count, traverse_walkers(s, y0, y0 + kBandRows, walked)) << "triangle " << n;
      int row = 0;
      for (int y = std::max(y0, sc.y0); y < std::min(y0 + kBandRows, sc.y1); ++y) {
        int lo = sc.x1, hi = sc.x0 - 1;
        for (int x = sc.x0; x < sc.x1; ++x)
          if (covered_brute_force(t, x, y)) lo = std::min(lo, x), hi = x, ++pixels;
        if (lo > hi) continue;
        ASSERT_LT(row, count) << "triangle " << n << " row " << y;
        ASSERT_EQ(spans[row].y, y) << "triangle " << n;
        ASSERT_EQ(spans[row].x0, lo) << "triangle " << n << " row " << y;
        ASSERT_EQ(spans[row].x1, hi + 1) << "triangle " << n << " row " << y;
        ASSERT_EQ(walked[row].y, y);
        ASSERT_EQ(walked[row].x0, lo);
        ASSERT_EQ(walked[row].x1, hi + 1);
        ++row;
      }
      ASSERT_EQ(row, count) << "triangle " << n;
    }
  }
  std::printf("%ld narrow boxes, %ld covered pixels checked\n", direct, pixels);
  EXPECT_GT(direct, 40000);
}

DrawState counting_state() {
  DrawState s;
  s.fragment.blend.enabled = true;
  s.fragment.blend.src_rgb = s.fragment.blend.dst_rgb = s.fragment.blend.src_alpha = s.fragment.blend.dst_alpha = BlendFactor::One;
  s.current_color = {1.0f / 255, 1.0f / 255, 1.0f / 255, 1.0f / 255};
  return s;
}

// Every pixel of the framebuffer counted exactly once.
void expect_each_pixel_once(const Framebuffer& fb, const char* what) {
  int wrong = 0;
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x)
      if (fb.pixel(x, y).r != 1 && wrong++ < 5) ADD_FAILURE() << what << ": pixel " << x << "," << y << " counted " << int{fb.pixel(x, y).r};
  EXPECT_EQ(wrong, 0) << what;
}

TEST(RasterCoverage, SharedEdgeMeshesCoverEveryPixelExactlyOnce) {
  gen::Rng r(11);
  for (int m = 0; m < 300; ++m) {
    const int w = r.range(1, 70), h = r.range(1, 70);
    gen::Pass p;
    // Jitter of at most a quarter cell keeps every cell convex, so either diagonal makes a planar
    // subdivision. A third of the meshes are
    // regular grids with their interior vertices moved onto pixel centres or pixel corners (a
    // monotone map, so still a subdivision), where the tie rule decides.
    gen::random_mesh(r, p, r.range(1, 12), m % 3 == 0 ? 0.0 : r.uniform(0, 0.45), 0.0f);
    if (m % 3 == 0)
      for (auto& v : p.vertices.positions) {
        if (std::abs(v.x) == 1.0f || std::abs(v.y) == 1.0f) continue;
        const double off = m % 2 ? 0.5 : 0.0;
        const double x = std::floor((v.x + 1.0) * w / 2) + off, y = std::floor((v.y + 1.0) * h / 2) + off;
        v.x = static_cast<float>(2 * x / w - 1);
        v.y = static_cast<float>(2 * y / h - 1);

      }
    // The same window positions at random w (perspective): coverage must not change.
    if (m % 4 == 1)
      for (auto& v : p.vertices.positions) v *= r.f(0.1, 10);
    Framebuffer fb(w, h), ref(w, h);
    const DrawState s = counting_state();
    draw(fb, p.vertices, p.indices, s);
    draw_reference(ref, p.vertices, p.indices, s);
    expect_each_pixel_once(fb, ("mesh " + std::to_string(m) + " " + std::to_string(w) + "x" + std::to_string(h)).c_str());
    ASSERT_TRUE(std::equal(fb.color().begin(), fb.color().end(), ref.color().begin())) << "mesh " << m;
  }
}

TEST(RasterCoverage, FanAroundAPixelCentreCoversEachPixelOnce) {
  // 3..40 triangles around a vertex exactly on a pixel centre, rim on the framebuffer border.
  for (int n = 3; n <= 40; ++n) {
    const int w = 33, h = 33;
    VertexArrays v;
    v.positions.push_back(gen::clip_at_window(16.5, 16.5, 0, w, h));
    std::vector<glm::vec4> rim;
    for (int k = 0; k < n; ++k) {
      // Walk the border of [0, 33]² counter-clockwise, n points.
      const double s = 4.0 * 33 * k / n;
      double x, y;
      if (s < 33) x = s, y = 0;
      else if (s < 66) x = 33, y = s - 33;
      else if (s < 99) x = 99 - s, y = 33;
      else x = 0, y = 132 - s;
      v.positions.push_back(gen::clip_at_window(x, y, 0, w, h));
    }
    std::vector<std::uint32_t> idx;
    for (int k = 0; k < n; ++k) idx.insert(idx.end(), {0u, static_cast<std::uint32_t>(1 + k), static_cast<std::uint32_t>(1 + (k + 1) % n)});
    Framebuffer fb(w, h);
    draw(fb, v, idx, counting_state());
    // With n a multiple of 4 the corners are rim points and the fan is the whole square: every
    // pixel once. Otherwise pixels near the corners are outside; none is covered twice.
    if (n % 4 == 0) expect_each_pixel_once(fb, ("fan " + std::to_string(n)).c_str());
    for (Rgba8 p : fb.color()) ASSERT_LE(p.r, 1);
    EXPECT_EQ(fb.pixel(16, 16).r, 1);
  }
}

// A square [0,8]² split along a line; returns who drew each pixel: 1 = first triangle, 2 = second.
TEST(RasterCoverage, OwnershipLeftEdgesAndBottomEdges) {
  const int w = 8, h = 8;
  auto who = [&](const std::vector<glm::vec4>& pos, const std::vector<std::uint32_t>& idx) {
    VertexArrays v;
    v.positions = pos;
    v.colors.resize(pos.size(), {1, 0, 0, 1});
    for (std::size_t i = 3; i < pos.size(); ++i) v.colors[i] = {0, 1, 0, 1};
    Framebuffer fb(w, h);
    DrawState s = counting_state();
    s.fragment.blend.enabled = true;
    v.colors.clear();
    // Triangle 0 adds 1 to red, triangle 1 adds 1 to green.
    for (std::size_t i = 0; i < pos.size(); ++i) v.colors.push_back(i < 3 ? glm::vec4(1.0f / 255, 0, 0, 0) : glm::vec4(0, 1.0f / 255, 0, 0));
    draw(fb, v, idx, s);
    return fb;
  };
  // Vertical shared edge x = 4.5 through the centres of column 4: left triangle [0,4.5], right
  // triangle [4.5,8]. The centres on it belong to the right triangle (it is its left edge).
  {
    const std::vector<glm::vec4> pos = {gen::clip_at_window(0, 0, 0, w, h),   gen::clip_at_window(4.5, 0, 0, w, h),
                                        gen::clip_at_window(4.5, 8, 0, w, h), gen::clip_at_window(4.5, 0, 0, w, h),
                                        gen::clip_at_window(8, 0, 0, w, h),   gen::clip_at_window(4.5, 8, 0, w, h)};
    // First triangle: (0,0), (4.5,0), (4.5,8) — its right edge is x = 4.5.
    const Framebuffer fb = who(pos, {0, 1, 2, 3, 4, 5});
    for (int y = 0; y < h; ++y) {
      EXPECT_EQ(fb.pixel(4, y).r, 0) << y;
      EXPECT_EQ(fb.pixel(4, y).g, 1) << y;
    }
  }
  // Horizontal shared edge y = 3.5 through the centres of row 3: the centres belong to the
  // upper triangle, for which it is the lowest horizontal edge (GL window coordinates, y up).
  {
    const std::vector<glm::vec4> pos = {gen::clip_at_window(0, 0, 0, w, h),   gen::clip_at_window(8, 3.5, 0, w, h),
                                        gen::clip_at_window(0, 3.5, 0, w, h), gen::clip_at_window(0, 3.5, 0, w, h),
                                        gen::clip_at_window(8, 3.5, 0, w, h), gen::clip_at_window(8, 8, 0, w, h)};
    const Framebuffer fb = who(pos, {0, 1, 2, 3, 4, 5});
    for (int x = 1; x < w - 1; ++x) {
      EXPECT_EQ(fb.pixel(x, 3).r, 0) << x;
      EXPECT_EQ(fb.pixel(x, 3).g, x == 0 ? 0 : 1) << x;
    }
  }
  // A lone triangle: bottom edge on row 1's centres is drawn, top edge on row 5's is not.
  {
    VertexArrays v;
    v.positions = {gen::clip_at_window(0.5, 1.5, 0, w, h), gen::clip_at_window(7.5, 1.5, 0, w, h), gen::clip_at_window(4, 5.5, 0, w, h)};
    Framebuffer fb(w, h);
    draw(fb, v, std::vector<std::uint32_t>{0, 1, 2}, DrawState{});
    EXPECT_EQ(fb.pixel(3, 1).r, 255);
    EXPECT_EQ(fb.pixel(0, 1).r, 255);  // the bottom-left vertex's centre: left edge and bottom edge
    EXPECT_EQ(fb.pixel(7, 1).r, 0);    // the bottom-right vertex's centre: on the right edge
    v.positions = {gen::clip_at_window(4, 1.5, 0, w, h), gen::clip_at_window(7.5, 5.5, 0, w, h), gen::clip_at_window(0.5, 5.5, 0, w, h)};
    fb.clear_color({});
    draw(fb, v, std::vector<std::uint32_t>{0, 1, 2}, DrawState{});
    EXPECT_EQ(fb.pixel(4, 5).r, 0);
    EXPECT_EQ(fb.pixel(4, 4).r, 255);
  }
}

}  // namespace
