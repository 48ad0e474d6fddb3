// tests/raster_points_test.cpp — aliased points (GL 1.5 §3.3, GL 1.4's point parameters): the
// pixels each point covers equal the spec's rule computed here from the window coordinates in
// long double, snapped to the 1/256 sub-pixel grid as triangle vertices are (odd width: ⌊x_w⌋ ±
// (w − 1)/2; even: w pixels centred on ⌊x_w + 1/2⌋), with the
// derived size from the distance attenuation and clamps; every covered pixel gets the point's
// colour and depth exactly; points outside the clip volume or a user plane vanish whole;
// draw() equals draw_reference() byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/draw.h"

namespace {

using namespace ffr;
using LD = long double;

// [lo, hi] of a point of width w at window coordinate c, snapped to 1/256; false when c·256 lies
// within 1e-6 of a half-integer (the double and long double evaluations might snap apart).
bool spec_pixels(LD c, int w, long& lo, long& hi) {
  const LD k = c * 256;
  if (std::fabs(k - std::floor(k) - 0.5L) < 1e-6L) return false;
  const LD snapped = std::round(k) / 256;  // exact: a multiple of 1/256
  const LD edge = w % 2 ? snapped : snapped + 0.5L;
  const long f = static_cast<long>(std::floor(edge));
  lo = w % 2 ? f - (w - 1) / 2 : f - w / 2;
  hi = w % 2 ? f + (w - 1) / 2 : f + w / 2 - 1;
  return true;
}

TEST(RasterPoints, CoverTheSpecsSquaresWithTheirColourAndDepth) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), u01(0.0f, 1.0f);
  const int W = 64, H = 48;
  long points = 0, pixels = 0;
  for (int trial = 0; trial < 400; ++trial) {
    DrawState s;
    s.primitive = Primitive::Points;
    const bool perspective = trial % 2 == 1;
    if (perspective) {
      s.projection = glm::frustum(-0.5f, 0.5f, -0.4f, 0.4f, 1.0f, 8.0f);
      s.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3));
    }
    s.point.size = trial % 4 == 0 ? static_cast<float>(1 + trial % 9) : 0.5f + 9.0f * u01(rng);
    if (trial % 3 == 0) s.point.attenuation = {0.2f, 0.3f * u01(rng), 0.1f * u01(rng)};
    if (trial % 5 == 0) s.point.min_size = 2.0f, s.point.max_size = 5.0f;
    s.depth.test = true;
    s.depth.func = CompareFunc::Always;
    VertexArrays v;
    v.positions.push_back({u(rng) * 1.1f, u(rng) * 1.1f, perspective ? u(rng) : u(rng) * 1.1f, 1.0f});
    v.colors.push_back({u01(rng), u01(rng), u01(rng), 1.0f});
    const std::vector<std::uint32_t> idx = {0};
    Framebuffer fb(W, H), ref(W, H);
    draw(fb, v, idx, s);
    draw_reference(ref, v, idx, s);
    ASSERT_TRUE(fb == ref) << trial;
    // The spec's pixels, in long double from the same float matrices.
    const glm::dvec4 obj(v.positions[0]);
    const glm::dvec4 eye = glm::dmat4(s.modelview) * obj, clip = glm::dmat4(s.projection) * eye;
    const bool inside = clip.w > 0 && std::fabs(clip.x) <= clip.w && std::fabs(clip.y) <= clip.w && std::fabs(clip.z) <= clip.w;
    long covered = 0;
    for (const Rgba8& p : fb.color()) covered += p.a != 0;
    if (!inside) {
      EXPECT_EQ(covered, 0) << trial;
      continue;
    }
    LD size = s.point.size;
    if (s.point.attenuation != std::array<float, 3>{1, 0, 0}) {
      const LD d = std::sqrt(static_cast<LD>(eye.x) * eye.x + static_cast<LD>(eye.y) * eye.y + static_cast<LD>(eye.z) * eye.z);
      size *= std::sqrt(1 / (s.point.attenuation[0] + s.point.attenuation[1] * d + s.point.attenuation[2] * d * d));
    }
    size = std::min(std::max(size, static_cast<LD>(s.point.min_size)), static_cast<LD>(s.point.max_size));
    size = std::min(std::max(size, 1.0L), 256.0L);
    if (std::fabs(size + 0.5L - std::round(size + 0.5L)) < 1e-7L) continue;
    const int w = static_cast<int>(std::floor(size + 0.5L));
    const LD xw = W / 2.0L + W / 2.0L * (static_cast<LD>(clip.x) / clip.w), yw = H / 2.0L + H / 2.0L * (static_cast<LD>(clip.y) / clip.w);
    long x0, x1, y0, y1;
    if (!spec_pixels(xw, w, x0, x1) || !spec_pixels(yw, w, y0, y1)) continue;
    ++points;
    const Rgba8 colour{to_unorm8_unit(v.colors[0].r), to_unorm8_unit(v.colors[0].g), to_unorm8_unit(v.colors[0].b), 255};
    std::uint32_t depth = 0;
    bool first = true;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const bool want = x >= x0 && x <= x1 && y >= y0 && y <= y1;
        const Rgba8 p = fb.pixel(x, y);
        ASSERT_EQ(p.a != 0, want) << "trial " << trial << " pixel " << x << "," << y << " width " << w;
        if (!want) continue;
        ++pixels;
        ASSERT_EQ(p, colour);
        const std::uint32_t d = fb.depth()[static_cast<std::size_t>(y * W + x)];
        if (first) depth = d, first = false;
        ASSERT_EQ(d, depth);  // one depth for the whole point
      }
  }
  std::printf("%ld points checked, %ld pixels\n", points, pixels);
  EXPECT_GT(points, 250);
}

TEST(RasterPoints, ClippedWholeAndNeitherCulledNorOffset) {
  DrawState s;
  s.primitive = Primitive::Points;
  s.point.size = 5.0f;
  VertexArrays v;
  v.positions = {{0.0f, 0.0f, 0.0f, 1.0f}, {0.99f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.5f, 1.0f}, {-0.5f, 0.5f, 0.0f, 1.0f}};
  const std::vector<std::uint32_t> idx = {0, 1, 2, 3};
  s.cull.enabled = true;
  s.cull.mode = CullFace::FrontAndBack;  // culls polygons, not points
  s.polygon_offset_fill = true;
  s.polygon_offset_units = 1e9f;  // polygons only
  s.depth.test = true;
  s.clip_planes[0] = {true, glm::dvec4(1, 0, 0, 0.25)};  // x_eye >= -0.25: removes the last point
  Framebuffer fb(32, 32);
  draw(fb, v, idx, s);
  int covered = 0;
  for (const Rgba8& p : fb.color()) covered += p.a != 0;
  // Point 0 whole (25 pixels); point 1 at x_w = 31.84, columns 29..33 of which 29..31 are in the
  // framebuffer (3 columns of 5); point 2 beyond the far plane, point 3 outside the user plane.
  EXPECT_EQ(covered, 25 + 15);
  EXPECT_EQ(fb.depth()[16 * 32 + 16], depth_from_unit(0.5));
}

}  // namespace
