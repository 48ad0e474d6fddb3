// tests/raster_draw_test.cpp — draw() basics: constant colours arrive exactly, clears, the
// viewport, culling and flat shading, argument validation. Fast path vs reference equality on
// every case (bit-exact, no tolerance).
#include <gtest/gtest.h>

#include <cstring>

#include "raster/draw.h"

namespace {

using namespace ffr;

VertexArrays quad(float z = 0.0f) {
  VertexArrays v;
  v.positions = {{-1, -1, z, 1}, {1, -1, z, 1}, {1, 1, z, 1}, {-1, 1, z, 1}};
  return v;
}
const std::vector<std::uint32_t> kQuad = {0, 1, 2, 0, 2, 3};

TEST(RasterDraw, ConstantColourArrivesExactlyForEveryK) {
  for (int k = 0; k < 256; ++k) {
    Framebuffer fb(17, 13), ref(17, 13);
    DrawState s;
    s.current_color = {static_cast<float>(k) / 255.0f, static_cast<float>(255 - k) / 255.0f, static_cast<float>(k) / 255.0f, 1.0f};
    draw(fb, quad(), kQuad, s);
    draw_reference(ref, quad(), kQuad, s);
    for (Rgba8 p : fb.color()) {
      ASSERT_EQ(p.r, k);
      ASSERT_EQ(p.g, 255 - k);
      ASSERT_EQ(p.a, 255);
    }
    ASSERT_TRUE(fb == ref);
  }
}

TEST(RasterDraw, ConstantPerVertexColourThroughPerspective) {
  // The same colour at three vertices of very different w arrives exactly as well.
  for (int k = 0; k < 256; k += 5) {
    VertexArrays v;
    const float c = static_cast<float>(k) / 255.0f;
    v.positions = {{-1, -1, 0, 1}, {7, -7, 0, 7}, {0.01f, 0.01f, 0, 0.01f}};
    v.colors = {{c, c, c, c}, {c, c, c, c}, {c, c, c, c}};
    Framebuffer fb(32, 32);
    fb.clear_color({1, 2, 3, 4});
    draw(fb, v, std::vector<std::uint32_t>{0, 1, 2}, DrawState{});
    int hits = 0;
    for (Rgba8 p : fb.color())
      if (!(p == Rgba8{1, 2, 3, 4})) {
        ASSERT_EQ(p, (Rgba8{static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(k)}));
        ++hits;
      }
    ASSERT_GT(hits, 100);
  }
}

TEST(RasterDraw, ClearsAndDepthConversion) {
  Framebuffer fb(4, 3);
  fb.clear_color({9, 8, 7, 6});
  fb.clear_depth(0.5);
  for (Rgba8 p : fb.color()) EXPECT_EQ(p, (Rgba8{9, 8, 7, 6}));
  for (auto d : fb.depth()) EXPECT_EQ(d, 2147483648u);  // round_even(0.5 · (2^32 - 1)) = 2^31 (tie to even)
  fb.clear_color({1, 1, 1, 1}, {true, false, true, false});
  for (Rgba8 p : fb.color()) EXPECT_EQ(p, (Rgba8{1, 8, 1, 6}));
  fb.clear_depth(2.0);
  for (auto d : fb.depth()) EXPECT_EQ(d, 0xffffffffu);
  EXPECT_THROW(Framebuffer(0, 5), std::invalid_argument);
  EXPECT_THROW(Framebuffer(20000, 5), std::invalid_argument);
}

TEST(RasterDraw, ViewportLimitsTheDrawnPixels) {
  Framebuffer fb(20, 20), ref(20, 20);
  DrawState s;
  s.viewport = {3, 5, 10, 7};
  draw(fb, quad(), kQuad, s);
  draw_reference(ref, quad(), kQuad, s);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      const bool inside = x >= 3 && x < 13 && y >= 5 && y < 12;
      EXPECT_EQ(fb.pixel(x, y).r, inside ? 255 : 0) << x << "," << y;
    }
  EXPECT_TRUE(fb == ref);
}

TEST(RasterDraw, ScissorTestLimitsTheDrawnPixels) {
  for (const bool enabled : {false, true}) {
    Framebuffer fb(20, 20), ref(20, 20);
    DrawState s;
    s.viewport = {3, 5, 10, 7};
    s.scissor = {enabled, -4, 7, 10, 30};  // intersects the viewport in x 3..5, y 7..11
    draw(fb, quad(), kQuad, s);
    draw_reference(ref, quad(), kQuad, s);
    for (int y = 0; y < 20; ++y)
      for (int x = 0; x < 20; ++x) {
        const bool in_viewport = x >= 3 && x < 13 && y >= 5 && y < 12;
        const bool inside = in_viewport && (!enabled || (x < 6 && y >= 7));
        EXPECT_EQ(fb.pixel(x, y).r, inside ? 255 : 0) << x << "," << y << " scissor " << enabled;
      }
    EXPECT_TRUE(fb == ref);
  }
  Framebuffer fb(4, 4);
  DrawState s;
  s.scissor = {true, 0, 0, -1, 2};
  EXPECT_THROW(draw(fb, quad(), kQuad, s), std::invalid_argument);
}

TEST(RasterDraw, TextureMatrixTransformsTexcoords) {
  // An 8x1 NEAREST texture with texel i = (32 i, 0, 0, 255), drawn texel for pixel over 8x1
  // pixels; a texture matrix translating s by 2/8 shifts the texels by two pixels (REPEAT).
  std::vector<Rgba8> texels;
  for (int i = 0; i < 8; ++i) texels.push_back({static_cast<std::uint8_t>(32 * i), 0, 0, 255});
  const Texture tex = Texture::make_2d(BaseFormat::Rgba, {TexImage{8, 1, texels}});
  VertexArrays v = quad();
  v.texcoords[0] = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}};
  DrawState s;
  s.textures[0] = &tex;
  s.samplers[0].min_filter = s.samplers[0].mag_filter = Filter::Nearest;
  s.fragment.units[0].enabled = true;
  s.fragment.units[0].env.mode = TexEnvMode::Replace;
  s.texture_matrix[0][3][0] = 2.0f / 8.0f;
  Framebuffer fb(8, 1), ref(8, 1);
  draw(fb, v, kQuad, s);
  draw_reference(ref, v, kQuad, s);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(fb.pixel(x, 0).r, 32 * ((x + 2) % 8)) << x;
  EXPECT_TRUE(fb == ref);
}

TEST(RasterDraw, CullingFollowsFrontFaceAndCullFace) {
  // kQuad is counter-clockwise in window coordinates (y up).
  struct Case {
    bool enabled;
    CullFace mode;
    FrontFace front;
    bool drawn;
  } cases[] = {{false, CullFace::Back, FrontFace::Ccw, true},       {true, CullFace::Back, FrontFace::Ccw, true},
               {true, CullFace::Front, FrontFace::Ccw, false},      {true, CullFace::Back, FrontFace::Cw, false},
               {true, CullFace::Front, FrontFace::Cw, true},        {true, CullFace::FrontAndBack, FrontFace::Ccw, false}};
  for (const Case& c : cases) {
    Framebuffer fb(8, 8);
    DrawState s;
    s.cull = {c.enabled, c.mode, c.front};
    draw(fb, quad(), kQuad, s);
    EXPECT_EQ(fb.pixel(4, 4).r, c.drawn ? 255 : 0);
  }
}

TEST(RasterDraw, FlatShadingUsesTheLastVertex) {
  VertexArrays v = quad();
  v.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 0, 1}};
  DrawState s;
  s.shade_model = ShadeModel::Flat;
  Framebuffer fb(16, 16), ref(16, 16);
  draw(fb, v, kQuad, s);
  draw_reference(ref, v, kQuad, s);
  // Triangle (0,1,2) is below the diagonal, provoking vertex 2 (blue); (0,2,3) above, vertex 3 (yellow).
  EXPECT_EQ(fb.pixel(12, 2), (Rgba8{0, 0, 255, 255}));
  EXPECT_EQ(fb.pixel(2, 12), (Rgba8{255, 255, 0, 255}));
  EXPECT_TRUE(fb == ref);
}

TEST(RasterDraw, RejectsBadInput) {
  Framebuffer fb(8, 8);
  DrawState s;
  EXPECT_THROW(draw(fb, quad(), std::vector<std::uint32_t>{0, 1, 4}, s), std::invalid_argument);
  VertexArrays v = quad();
  v.colors = {{1, 1, 1, 1}};
  EXPECT_THROW(draw(fb, v, kQuad, s), std::invalid_argument);
  s.viewport = {0, 0, -1, 4};
  EXPECT_THROW(draw(fb, quad(), kQuad, s), std::invalid_argument);
  // A trailing incomplete triangle is ignored.
  EXPECT_NO_THROW(draw(fb, quad(), std::vector<std::uint32_t>{0, 1, 2, 3}, DrawState{}));
}

}  // namespace

namespace {

// Polygon offset (GL 1.5 §3.5.5): o = m·factor + units (32-bit depth steps) on every fragment's
// depth, m the larger of the depth plane's slopes in x and y; clamped like any depth.
TEST(RasterDraw, PolygonOffsetAddsFactorTimesSlopePlusUnits) {
  const int W = 64, H = 32;
  VertexArrays v;
  // z_ndc = x_ndc / 2: window depth grows by (2^32 - 1) · 0.25 · 2 / W per pixel in x, not in y.
  v.positions = {{-1, -1, -0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}, {-1, 1, -0.5f, 1}};
  DrawState s;
  s.depth.test = true;
  s.depth.func = CompareFunc::Always;
  Framebuffer plain(W, H), offset(W, H), ref(W, H);
  draw(plain, v, kQuad, s);
  s.polygon_offset_fill = true;
  s.polygon_offset_factor = 2.0f;
  s.polygon_offset_units = 3.0f;
  draw(offset, v, kQuad, s);
  draw_reference(ref, v, kQuad, s);
  EXPECT_TRUE(offset == ref);
  const double m = 4294967295.0 * 0.25 * 2.0 / W, o = 2.0 * m + 3.0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double d = static_cast<double>(offset.depth()[static_cast<std::size_t>(y * W + x)]) - plain.depth()[static_cast<std::size_t>(y * W + x)];
      ASSERT_LE(std::abs(d - o), 1.0) << x << "," << y;  // each side rounded once
    }
  // A constant depth gets exactly units more; beyond the range the depth clamps.
  VertexArrays flat = quad(0.25f);
  s.polygon_offset_factor = 0.0f;
  s.polygon_offset_units = -7.0f;
  Framebuffer a(W, H), b(W, H);
  s.polygon_offset_fill = false;
  draw(a, flat, kQuad, s);
  s.polygon_offset_fill = true;
  draw(b, flat, kQuad, s);
  EXPECT_EQ(static_cast<std::int64_t>(b.depth()[100]), static_cast<std::int64_t>(a.depth()[100]) - 7);
  s.polygon_offset_units = 1e30f;
  draw(b, flat, kQuad, s);
  EXPECT_EQ(b.depth()[100], 4294967295u);
  s.polygon_offset_units = -1e30f;
  draw(b, flat, kQuad, s);
  EXPECT_EQ(b.depth()[100], 0u);
  // A coplanar decal drawn with units -1 passes LESS against its own base.
  s.depth.func = CompareFunc::Less;
  s.polygon_offset_fill = false;
  Framebuffer d(W, H);
  draw(d, flat, kQuad, s);
  s.polygon_offset_fill = true;
  s.polygon_offset_units = -1.0f;
  s.current_color = {1, 0, 0, 1};
  draw(d, flat, kQuad, s);
  EXPECT_EQ(d.color()[100], (Rgba8{255, 0, 0, 255}));
}

}  // namespace
