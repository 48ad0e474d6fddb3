// tests/raster_fragment_test.cpp — per-fragment operations in GL order (GL 1.5 §3.9, §3.10,
// §4.1): the eight depth functions, the depth mask, depth range, deterministic depth across
// passes (LEQUAL / EQUAL see the same values), alpha test before the depth write, fog factors
// (LINEAR, EXP, EXP2; eye distance and fog coordinate) rounded once, colour sum.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/draw.h"
#include "raster/fixed.h"
#include "random_case.h"

namespace {

using namespace ffr;

VertexArrays quad(float z, glm::vec4 colour) {
  VertexArrays v;
  v.positions = {{-1, -1, z, 1}, {1, -1, z, 1}, {1, 1, z, 1}, {-1, 1, z, 1}};
  v.colors.assign(4, colour);
  return v;
}
const std::vector<std::uint32_t> kQuad = {0, 1, 2, 0, 2, 3};

TEST(RasterFragment, DepthFunctionsAndMask) {
  // Stored depth from a quad at z_ndc = 0 (window 0.5); incoming at -0.5, 0 and +0.5.
  for (int f = 0; f < 8; ++f)
    for (float z : {-0.5f, 0.0f, 0.5f})
      for (bool mask : {true, false}) {
        Framebuffer fb(4, 4);
        DrawState s;
        s.depth.test = true;
        s.depth.func = CompareFunc::Always;
        draw(fb, quad(0.0f, {1, 0, 0, 1}), kQuad, s);
        const std::uint32_t stored = fb.depth_at(1, 1);
        EXPECT_EQ(stored, depth_from_unit(0.5));
        s.depth.func = static_cast<CompareFunc>(f);
        s.depth.mask = mask;
        draw(fb, quad(z, {0, 1, 0, 1}), kQuad, s);
        const std::uint32_t incoming = depth_from_unit(0.5 + z / 2.0);
        const bool pass = f == 0 ? false : f == 1 ? incoming < stored : f == 2 ? incoming == stored : f == 3 ? incoming <= stored
                        : f == 4 ? incoming > stored : f == 5 ? incoming != stored : f == 6 ? incoming >= stored : true;
        for (int y = 0; y < 4; ++y)
          for (int x = 0; x < 4; ++x) {
            EXPECT_EQ(fb.pixel(x, y).g, pass ? 255 : 0) << f << " " << z;
            EXPECT_EQ(fb.depth_at(x, y), pass && mask ? incoming : stored) << f << " " << z;
          }
      }
}

TEST(RasterFragment, DepthTestDisabledNeitherTestsNorWrites) {
  Framebuffer fb(4, 4);
  fb.clear_depth(0.25);
  DrawState s;
  s.depth.func = CompareFunc::Never;
  draw(fb, quad(0.5f, {1, 1, 1, 1}), kQuad, s);
  EXPECT_EQ(fb.pixel(2, 2), (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(fb.depth_at(2, 2), depth_from_unit(0.25));
}

TEST(RasterFragment, DepthRange) {
  Framebuffer fb(4, 4);
  DrawState s;
  s.depth.test = true;
  s.depth.func = CompareFunc::Always;
  s.depth.range_near = 0.2;
  s.depth.range_far = 0.6;
  draw(fb, quad(0.5f, {1, 1, 1, 1}), kQuad, s);  // z_w = 0.4 + 0.2·0.5
  EXPECT_EQ(fb.depth_at(0, 0), depth_from_unit(0.5));
  s.depth.range_near = 1.0;  // reversed
  s.depth.range_far = 0.0;
  draw(fb, quad(0.5f, {1, 1, 1, 1}), kQuad, s);
  EXPECT_EQ(fb.depth_at(3, 3), depth_from_unit(0.25));
}

TEST(RasterFragment, SameGeometryGivesTheSameDepthInEveryPass) {
  gen::Rng r(17);
  for (int m = 0; m < 40; ++m) {
    gen::Pass p;
    gen::random_mesh(r, p, r.range(2, 10), 0.4, 0.0f);
    for (auto& v : p.vertices.positions) v.z = r.f(-0.5, 0.5);
    DrawState s;
    s.projection = glm::perspective(1.0f, 1.3f, 0.3f, 30.0f);
    s.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, r.f(-3, -1.2))), r.f(-1, 1), glm::vec3(1, 0.5f, 0));
    s.depth.test = true;
    s.depth.func = CompareFunc::Less;
    s.current_color = {1, 0, 0, 1};
    Framebuffer fb(90, 70);
    draw(fb, p.vertices, p.indices, s);
    const Framebuffer first = fb;
    // Pass 2 with different attributes and state, EQUAL; pass 3 LEQUAL with the mask off.
    VertexArrays v2 = p.vertices;
    for (std::size_t i = 0; i < v2.positions.size(); ++i) v2.colors.push_back({0, r.f(0.5, 1), 0, 1});
    s.depth.func = CompareFunc::Equal;
    s.shade_model = ShadeModel::Flat;
    draw(fb, v2, p.indices, s);
    int drawn = 0;
    for (int y = 0; y < fb.height(); ++y)
      for (int x = 0; x < fb.width(); ++x) {
        if (first.pixel(x, y).r == 0) continue;
        ++drawn;
        ASSERT_EQ(fb.pixel(x, y).r, 0) << "mesh " << m << " pixel " << x << "," << y << " failed EQUAL in pass 2";
      }
    EXPECT_GT(drawn, 100);
    s.depth.func = CompareFunc::Lequal;
    s.depth.mask = false;
    s.current_color = {0, 0, 1, 1};
    draw(fb, p.vertices, p.indices, s);
    for (int y = 0; y < fb.height(); ++y)
      for (int x = 0; x < fb.width(); ++x) {
        if (first.pixel(x, y).r != 0) {
          ASSERT_EQ(fb.pixel(x, y), (Rgba8{0, 0, 255, 255}));
        }
      }
  }
}

TEST(RasterFragment, AlphaTestFailuresDoNotWriteDepth) {
  VertexArrays v = quad(0.0f, {1, 1, 1, 1});
  v.colors = {{1, 1, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 0}};  // alpha ramps with x
  DrawState s;
  s.depth.test = true;
  s.depth.func = CompareFunc::Less;
  s.fragment.alpha_test = {true, CompareFunc::Greater, 128};
  Framebuffer fb(64, 2);
  draw(fb, v, kQuad, s);
  for (int x = 0; x < 64; ++x) {
    const int alpha = static_cast<int>(std::lround((x + 0.5) * 255.0 / 64));
    const bool pass = alpha > 128;
    EXPECT_EQ(fb.pixel(x, 0).a, pass ? alpha : 0) << x;
    EXPECT_EQ(fb.depth_at(x, 0), pass ? depth_from_unit(0.5) : depth_from_unit(1.0)) << x;
  }
}

Rgba8 fogged(Rgba8 c, Rgba8 fog, int f) {
  auto mix = [&](int a, int b) { return static_cast<std::uint8_t>((a * f + b * (255 - f) + 127) / 255); };
  return {mix(c.r, fog.r), mix(c.g, fog.g), mix(c.b, fog.b), c.a};
}

TEST(RasterFragment, FogFactorsPerFragment) {
  const Rgba8 fog_colour{10, 200, 30, 77};
  for (int mode = 0; mode < 3; ++mode)
    for (double dist : {0.0, 0.3, 1.0, 2.5, 7.0}) {
      DrawState s;
      s.fragment.fog = true;
      s.fragment.fog_color = fog_colour;
      s.fog = {static_cast<FogMode>(mode), FogSource::FragmentDepth, 0.7f, 0.5f, 4.0f};
      // Eye distance |z_eye| = dist for the whole quad (ortho projection, modelview translate).
      s.projection = glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, -100.0f, 100.0f);
      s.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, static_cast<float>(-dist)));
      Framebuffer fb(3, 3);
      draw(fb, quad(0, {0.8f, 0.4f, 0.2f, 1}), kQuad, s);
      const double c = std::abs(static_cast<double>(static_cast<float>(-dist)));
      const double d = 0.7f, st = 0.5f, en = 4.0f;
      double f = mode == 0 ? (en - c) / (en - st) : mode == 1 ? std::exp(-d * c) : std::exp(-(d * c) * (d * c));
      f = std::clamp(f, 0.0, 1.0);
      const int f8 = static_cast<int>(std::nearbyint(f * 255));
      EXPECT_EQ(fb.pixel(1, 1), fogged({204, 102, 51, 255}, fog_colour, f8)) << mode << " " << dist;
    }
  // Fog coordinate source.
  DrawState s;
  s.fragment.fog = true;
  s.fragment.fog_color = fog_colour;
  s.fog = {FogMode::Linear, FogSource::FogCoord, 1.0f, 0.0f, 2.0f};
  VertexArrays v = quad(0, {1, 1, 1, 1});
  v.fog_coords = {0.5f, 0.5f, 0.5f, 0.5f};
  Framebuffer fb(3, 3);
  draw(fb, v, kQuad, s);
  EXPECT_EQ(fb.pixel(1, 1), fogged({255, 255, 255, 255}, fog_colour, 191));  // f = 0.75 -> 191.25 -> 191
}

TEST(RasterFragment, ColourSumAddsTheSecondaryColour) {
  VertexArrays v = quad(0, {100 / 255.0f, 200 / 255.0f, 30 / 255.0f, 40 / 255.0f});
  v.secondary_colors.assign(4, {50 / 255.0f, 100 / 255.0f, 7 / 255.0f, 1.0f});
  DrawState s;
  s.fragment.color_sum = true;
  Framebuffer fb(3, 3);
  draw(fb, v, kQuad, s);
  EXPECT_EQ(fb.pixel(1, 1), (Rgba8{150, 255, 37, 40}));
  s.fragment.color_sum = false;
  draw(fb, v, kQuad, s);
  EXPECT_EQ(fb.pixel(1, 1), (Rgba8{100, 200, 30, 40}));
}

TEST(RasterFragment, IncompleteTextureDisablesItsUnit) {
  TexImage img{2, 2, {{255, 0, 0, 255}, {255, 0, 0, 255}, {255, 0, 0, 255}, {255, 0, 0, 255}}};
  const Texture tex = Texture::make_2d(BaseFormat::Rgba, {img});  // no mipmaps
  DrawState s;
  s.textures[0] = &tex;
  s.fragment.units[0].enabled = true;
  s.fragment.units[0].env.mode = TexEnvMode::Replace;
  Framebuffer fb(3, 3);
  draw(fb, quad(0, {0, 0, 1, 1}), kQuad, s);  // default MIN_FILTER needs mipmaps: unit disabled
  EXPECT_EQ(fb.pixel(1, 1), (Rgba8{0, 0, 255, 255}));
  s.samplers[0].min_filter = Filter::Nearest;
  draw(fb, quad(0, {0, 0, 1, 1}), kQuad, s);
  EXPECT_EQ(fb.pixel(1, 1), (Rgba8{255, 0, 0, 255}));
}

}  // namespace
