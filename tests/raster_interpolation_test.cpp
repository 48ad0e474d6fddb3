// tests/raster_interpolation_test.cpp — interpolation (GL 1.5 §3.5.1, §3.8.8): a texture drawn
// texel for pixel with NEAREST arrives texel for texel; a Gouraud ramp rounds once to the
// nearest k/255; texture coordinates and colours are perspective-correct and depth is linear in
// window space (checked against long-double evaluations of GL's equations 3.6 and 3.7 through
// the pixel trace); the analytic derivatives of s and t match the exact projective map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "raster/draw.h"
#include "random_case.h"

namespace {

using namespace ffr;

Texture random_texture(int w, int h, std::uint64_t seed) {
  gen::Rng r(seed);
  TexImage img;
  img.width = w;
  img.height = h;
  img.texels.resize(static_cast<std::size_t>(w * h));
  for (auto& t : img.texels) t = {r.byte(), r.byte(), r.byte(), r.byte()};
  return Texture::make_2d(BaseFormat::Rgba, {img});
}

DrawState replace_state(const Texture& tex, Filter filter) {
  DrawState s;
  s.textures[0] = &tex;
  s.samplers[0].min_filter = s.samplers[0].mag_filter = filter;
  s.fragment.units[0].enabled = true;
  s.fragment.units[0].env.mode = TexEnvMode::Replace;
  return s;
}

TEST(RasterInterpolation, TexelForPixelNearest) {
  struct Case {
    int w, h;
    float clip_w;  // every vertex at this w: the same window positions
  } cases[] = {{128, 128, 1.0f}, {128, 128, 3.0f}, {128, 128, 0.37f}, {100, 60, 1.0f}, {1, 1, 1.0f}, {257, 3, 2.0f}};
  for (const Case& c : cases) {
    const Texture tex = random_texture(c.w, c.h, 5);
    VertexArrays v;
    const float w = c.clip_w;
    v.positions = {{-w, -w, 0, w}, {w, -w, 0, w}, {w, w, 0, w}, {-w, w, 0, w}};
    v.texcoords[0] = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}};
    const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
    for (Filter f : {Filter::Nearest, Filter::Linear}) {
      // LINEAR at texel centres is the texel too (weights exactly 0).
      Framebuffer fb(c.w, c.h), ref(c.w, c.h);
      draw(fb, v, idx, replace_state(tex, f));
      draw_reference(ref, v, idx, replace_state(tex, f));
      int wrong = 0;
      for (int y = 0; y < c.h; ++y)
        for (int x = 0; x < c.w; ++x)
          if (!(fb.pixel(x, y) == tex.level(0).at(x, y)) && wrong++ < 3) ADD_FAILURE() << c.w << "x" << c.h << " w=" << w << " pixel " << x << "," << y;
      EXPECT_EQ(wrong, 0);
      EXPECT_TRUE(std::equal(fb.color().begin(), fb.color().end(), ref.color().begin()));
    }
  }
}

TEST(RasterInterpolation, GouraudRampRoundsOnceToNearest) {
  // Red from 0 at x = 0 to 1 at x = 256, green from 0 at y = 0 to 1 at y = 64: the exact value at
  // pixel centre x is (x + 0.5)·255/256, never a tie (odd/512), so the result is unique.
  VertexArrays v;
  v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  v.colors = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}};
  Framebuffer fb(256, 64);
  draw(fb, v, std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}, DrawState{});
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 256; ++x) {
      const int r = static_cast<int>(std::lround((x + 0.5) * 255.0 / 256.0));
      const int g = static_cast<int>(std::lround((y + 0.5) * 255.0 / 64.0));
      ASSERT_EQ(fb.pixel(x, y).r, r) << x << "," << y;
      ASSERT_EQ(fb.pixel(x, y).g, g) << x << "," << y;
      ASSERT_EQ(fb.pixel(x, y).a, 255);
    }
}

// Affine colours are float planes anchored on 256 x 256 pixel blocks (raster/interpolate.h
// colour_anchor()). On a window wider and taller than a block, random triangles from a few pixels to the
// whole width, and slivers (kept in double by the slope limit), with arbitrary colours in
// [0, 1]: every covered pixel's byte is within 0.5 + 2^-6 of 255 times GL's exact value (eq. 3.7 with w = 1, in long double), almost always
// the correctly rounded one; the reference renderer gives the same bytes; and a scissor changes
// no pixel it keeps — colours alone, and textured through each fetch path.
TEST(RasterInterpolation, AffineColoursWithinTheDeclaredBound) {
  gen::Rng r(11);
  const int W = 640, H = 320;
  Texture mipmapped = random_texture(64, 64, 5);
  mipmapped.generate_mipmaps();
  int textured = 0;
  std::size_t pixels = 0, not_nearest = 0;
  long double worst = 0;
  for (int n = 0; n < 60; ++n) {
    // Every fourth triangle a sliver: a long edge through g + 1 pixel centres with the third
    // vertex 1..8 subpixels off its middle, whose colour slopes are far beyond the anchored
    // planes' limit (where anchored floats would be off by several steps).
    const int size = n % 3 == 0 ? 8 : (n % 3 == 1 ? 64 : W);
    const bool sliver = n % 4 == 3;
    int cx = r.range(0, W * 256), cy = r.range(0, H * 256), ex = 0, ey = 0;
    if (sliver) {
      const int g = r.range(4, 40);
      do {
        ex = g * r.range(-4, 4), ey = g * r.range(-2, 2);
      } while ((ex == 0 && ey == 0) || std::abs(ex) >= W || std::abs(ey) >= H);
      cx = 256 * r.range(std::max(0, -ex), W - 1 - std::max(0, ex)) + 128;
      cy = 256 * r.range(std::max(0, -ey), H - 1 - std::max(0, ey)) + 128;
    }
    const int ox = r.range(-8, 8), oy = r.range(-8, 8);
    long double wx[3], wy[3], col[3][3];
    VertexArrays v;
    for (int k = 0; k < 3; ++k) {
      int X = std::clamp(cx + r.range(-size * 128, size * 128), 0, W * 256), Y = std::clamp(cy + r.range(-size * 128, size * 128), 0, H * 256);
      if (sliver) {
        X = k == 0 ? cx : k == 1 ? cx + 256 * ex : std::clamp(cx + 128 * ex + ox, 0, W * 256);
        Y = k == 0 ? cy : k == 1 ? cy + 256 * ey : std::clamp(cy + 128 * ey + oy, 0, H * 256);
      }
      wx[k] = X / 256.0L;
      wy[k] = Y / 256.0L;
      for (int c = 0; c < 3; ++c) col[k][c] = static_cast<long double>(r.chance(50) ? static_cast<float>(r.byte()) / 255.0f : r.f(0, 1));
      v.positions.push_back({static_cast<float>(2 * wx[k] / W - 1), static_cast<float>(2 * wy[k] / H - 1), 0, 1});
      v.colors.push_back({static_cast<float>(col[k][0]), static_cast<float>(col[k][1]), static_cast<float>(col[k][2]), 1});
    }
    const long double area = (wx[1] - wx[0]) * (wy[2] - wy[0]) - (wy[1] - wy[0]) * (wx[2] - wx[0]);
    if (std::fabs(static_cast<double>(area)) < 1e-9) continue;
    DrawState st;  // culling off: either winding
    Framebuffer fb(W, H), ref(W, H), cut(W, H);
    fb.clear_color({0, 0, 0, 0});
    ref.clear_color({0, 0, 0, 0});
    cut.clear_color({0, 0, 0, 0});
    const std::vector<std::uint32_t> idx{0, 1, 2};
    draw(fb, v, idx, st);
    draw_reference(ref, v, idx, st);
    ASSERT_TRUE(std::equal(fb.color().begin(), fb.color().end(), ref.color().begin())) << n;
    DrawState sc = st;
    sc.scissor = {true, r.range(0, W / 2), r.range(0, H / 2), r.range(1, W), r.range(1, H)};
    draw(cut, v, idx, sc);
    // The same triangle textured (anchored s/q, t/q: interpolate.h coord_anchor()) through the
    // LINEAR, NEAREST and trilinear fetches: fast == reference, and the scissor changes nothing.
    for (int k = 0; k < 3; ++k) v.texcoords[0].push_back({r.f(-4, 4), r.f(-4, 4), 0, 1});
    for (const Filter f : {Filter::Linear, Filter::Nearest, Filter::LinearMipmapLinear}) {
      DrawState tx = replace_state(mipmapped, f);
      tx.samplers[0].mag_filter = f == Filter::Nearest ? Filter::Nearest : Filter::Linear;
      tx.fragment.units[0].env.mode = TexEnvMode::Modulate;
      Framebuffer a(W, H), b(W, H), c(W, H);
      draw(a, v, idx, tx);
      draw_reference(b, v, idx, tx);
      ASSERT_TRUE(std::equal(a.color().begin(), a.color().end(), b.color().begin())) << n << " filter " << int(f);
      tx.scissor = sc.scissor;
      draw(c, v, idx, tx);
      for (int y = sc.scissor.y; y < std::min(H, sc.scissor.y + sc.scissor.height); ++y)
        for (int x = sc.scissor.x; x < std::min(W, sc.scissor.x + sc.scissor.width); ++x) ASSERT_EQ(c.pixel(x, y), a.pixel(x, y)) << n;
      ++textured;
    }
    v.texcoords[0].clear();
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const Rgba8 p = fb.pixel(x, y);
        const bool inside = x >= sc.scissor.x && x < sc.scissor.x + sc.scissor.width && y >= sc.scissor.y && y < sc.scissor.y + sc.scissor.height;
        if (inside) ASSERT_EQ(cut.pixel(x, y), p) << n << " at " << x << "," << y;
        if (p.a != 255) continue;
        const long double X = x + 0.5L, Y = y + 0.5L;
        long double b[3];
        for (int k = 0; k < 3; ++k) {
          const int i = (k + 1) % 3, j = (k + 2) % 3;
          b[k] = ((wx[j] - wx[i]) * (Y - wy[i]) - (wy[j] - wy[i]) * (X - wx[i])) / area;
        }
        const std::uint8_t got[3] = {p.r, p.g, p.b};
        for (int c = 0; c < 3; ++c) {
          const long double exact = 255 * (b[0] * col[0][c] + b[1] * col[1][c] + b[2] * col[2][c]);
          const long double e = std::fabs(got[c] - exact);
          worst = std::max(worst, e);
          ASSERT_LE(e, 0.5L + 1.0L / 64) << n << " at " << x << "," << y << " channel " << c << ": " << int(got[c]) << " for " << static_cast<double>(exact);
          not_nearest += got[c] != std::nearbyint(exact);
          ++pixels;
        }
      }
  }
  std::printf("%zu channel values, %zu not the nearest byte, worst distance %.6f\n", pixels, not_nearest, static_cast<double>(worst));
  EXPECT_GT(pixels, 200000u);
  EXPECT_GT(textured, 150);
  EXPECT_LT(not_nearest, pixels / 10000 + 1);
}

// One triangle with vertices on the 1/256 grid of a 64x64 window (identity matrices, w_i
// varying): the traced fragment's texture coordinates, colour and depth against GL's equations
// evaluated in long double at the pixel centre.
TEST(RasterInterpolation, PerspectiveCorrectAttributesAndLinearDepth) {
  gen::Rng r(3);
  const Texture tex = random_texture(8, 8, 1);
  int checked = 0;
  for (int n = 0; n < 200; ++n) {
    const int W = 64;
    long double wx[3], wy[3], wz[3], cw[3], s[3], t[3], q[3], red[3];
    VertexArrays v;
    for (int k = 0; k < 3; ++k) {
      wx[k] = r.range(0, W * 256) / 256.0L;
      wy[k] = r.range(0, W * 256) / 256.0L;
      wz[k] = r.range(0, 1024) / 1024.0L;  // window z in [0, 1]
      cw[k] = r.chance(50) ? r.range(1, 64) / 8.0L : 1.0L;
      s[k] = r.range(-512, 512) / 64.0L;
      t[k] = r.range(-512, 512) / 64.0L;
      q[k] = r.chance(50) ? 1.0L : r.range(16, 64) / 32.0L;
      red[k] = r.byte() / 255.0L;
      const long double xn = 2 * wx[k] / W - 1, yn = 2 * wy[k] / W - 1, zn = 2 * wz[k] - 1;
      v.positions.push_back({static_cast<float>(xn * cw[k]), static_cast<float>(yn * cw[k]), static_cast<float>(zn * cw[k]),
                             static_cast<float>(cw[k])});
      v.texcoords[0].push_back({static_cast<float>(s[k]), static_cast<float>(t[k]), 0, static_cast<float>(q[k])});
      v.colors.push_back({static_cast<float>(red[k]), 0, 0, 1});
    }
    const long double area = (wx[1] - wx[0]) * (wy[2] - wy[0]) - (wy[1] - wy[0]) * (wx[2] - wx[0]);
    if (std::fabs(static_cast<double>(area)) < 30) continue;
    // A pixel strictly inside.
    const int px = static_cast<int>((wx[0] + wx[1] + wx[2]) / 3), py = static_cast<int>((wy[0] + wy[1] + wy[2]) / 3);
    const long double X = px + 0.5L, Y = py + 0.5L;
    long double b[3];
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      b[k] = ((wx[j] - wx[i]) * (Y - wy[i]) - (wy[j] - wy[i]) * (X - wx[i])) / area;
    }
    if (b[0] < 0.02L || b[1] < 0.02L || b[2] < 0.02L) continue;
    DrawState st = replace_state(tex, Filter::Nearest);
    st.fragment.units[0].env.mode = TexEnvMode::Modulate;
    st.depth.test = true;
    st.depth.func = CompareFunc::Always;
    Framebuffer fb(W, W);
    std::vector<FragmentTrace> trace;
    DrawOptions o;
    o.trace_pixel = std::array<int, 2>{px, py};
    o.trace = &trace;
    draw(fb, v, std::vector<std::uint32_t>{0, 1, 2}, st, o);
    ASSERT_EQ(trace.size(), 1u) << n;
    const FragmentTrace& f = trace[0];
    // GL eq. 3.7 (perspective) for s, t, q and the colour; eq. 3.6 (linear) for depth.
    long double den = 0, sn = 0, tn = 0, qn = 0, rn = 0, z = 0;
    for (int k = 0; k < 3; ++k) {
      den += b[k] / cw[k];
      sn += b[k] * s[k] / cw[k];
      tn += b[k] * t[k] / cw[k];
      qn += b[k] * q[k] / cw[k];
      rn += b[k] * red[k] / cw[k];
      z += b[k] * wz[k];
    }
    const long double S = sn / qn, T = tn / qn;
    EXPECT_NEAR(f.units[0].coord.s, static_cast<double>(S), 1e-5 * (1 + std::fabs(static_cast<double>(S)))) << n;
    EXPECT_NEAR(f.units[0].coord.t, static_cast<double>(T), 1e-5 * (1 + std::fabs(static_cast<double>(T)))) << n;
    EXPECT_NEAR(f.units[0].q, static_cast<double>(qn / den), 1e-9) << n;
    EXPECT_NEAR(f.primary.r, static_cast<double>(rn / den * 255), 0.5 + 1e-9) << n;
    EXPECT_NEAR(static_cast<double>(f.depth), static_cast<double>(z * 4294967295.0L), 1.0) << n;
    // Derivatives of s/q against central differences of the exact map.
    auto s_at = [&](long double x, long double y) {
      long double bb[3], d = 0, ns = 0, nq = 0;
      for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        bb[k] = ((wx[j] - wx[i]) * (y - wy[i]) - (wy[j] - wy[i]) * (x - wx[i])) / area;
        d += bb[k] / cw[k];
        ns += bb[k] * s[k] / cw[k];
        nq += bb[k] * q[k] / cw[k];
      }
      (void)d;
      return ns / nq;
    };
    const long double h = 1e-4L;
    const double dsdx = static_cast<double>((s_at(X + h, Y) - s_at(X - h, Y)) / (2 * h));
    const double dsdy = static_cast<double>((s_at(X, Y + h) - s_at(X, Y - h)) / (2 * h));
    EXPECT_NEAR(f.units[0].coord.dsdx, dsdx, 1e-4 * (1 + std::fabs(dsdx))) << n;
    EXPECT_NEAR(f.units[0].coord.dsdy, dsdy, 1e-4 * (1 + std::fabs(dsdy))) << n;
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(RasterInterpolation, TexelForPixelDerivativesAreOneTexelPerPixel) {
  const Texture tex = random_texture(128, 128, 2);
  VertexArrays v;
  v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  v.texcoords[0] = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}};
  for (int px : {0, 17, 64, 127}) {
    std::vector<FragmentTrace> trace;
    DrawOptions o;
    o.trace_pixel = std::array<int, 2>{px, 127 - px};
    o.trace = &trace;
    Framebuffer fb(128, 128);
    draw(fb, v, std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}, replace_state(tex, Filter::Nearest), o);
    ASSERT_EQ(trace.size(), 1u);
    const TexCoord& c = trace[0].units[0].coord;
    EXPECT_NEAR(c.s, (px + 0.5) / 128, 1e-7);
    EXPECT_NEAR(c.dsdx, 1.0 / 128, 1e-9);
    EXPECT_NEAR(c.dtdy, 1.0 / 128, 1e-9);
    EXPECT_NEAR(c.dsdy, 0.0, 1e-9);
    EXPECT_NEAR(c.dtdx, 0.0, 1e-9);
  }
}

}  // namespace
