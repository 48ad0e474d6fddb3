// tests/raster_texture_test.cpp — texture objects and texel lookup (raster/texture.h, GL 1.5
// §3.8.6-§3.8.10). The fast sample() must equal the reference ref::sample_texture() bit for bit
// on seeded random corpora over every filter, wrap mode, format and size (non-power-of-two,
// 1×N, cube maps): exact equality, no epsilon. Spot tests pin the GL behaviour itself: NEAREST
// texel for pixel, LINEAR at texel centres, constant textures, the border colour, mirrored
// symmetry, cube face selection and orientation, mipmap level choice at λ boundaries, the
// c = 0.5 switch-over, generated mipmaps and completeness.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "raster/texture.h"
#include "raster/texture_fixed.h"
#include "raster/texture_ref.h"

namespace ffr {
namespace {

// ---------------------------------------------------------------------------------------------
// Seeded randomness that is the same on every platform (no std:: distributions).
// ---------------------------------------------------------------------------------------------
struct Rng {
  std::uint64_t state;
  explicit Rng(std::uint64_t seed) : state(seed) {}
  std::uint64_t next() {  // splitmix64
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  bool chance(int percent) { return below(100) < percent; }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }           // [0, 1)
  float range(double lo, double hi) { return static_cast<float>(lo + (hi - lo) * unit()); }
  std::uint8_t byte() { return static_cast<std::uint8_t>(next() & 255); }
  Rgba8 color() { return {byte(), byte(), byte(), byte()}; }
};

constexpr std::array<Filter, 6> kFilters = {Filter::Nearest,
                                            Filter::Linear,
                                            Filter::NearestMipmapNearest,
                                            Filter::LinearMipmapNearest,
                                            Filter::NearestMipmapLinear,
                                            Filter::LinearMipmapLinear};
constexpr std::array<Wrap, 5> kWraps = {Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder,
                                        Wrap::MirroredRepeat};
constexpr std::array<BaseFormat, 6> kFormats = {BaseFormat::Alpha,     BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
                                                BaseFormat::Intensity, BaseFormat::Rgb,       BaseFormat::Rgba};

std::string str(Rgba8 c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," + std::to_string(c.a) + ")";
}

std::string describe(const Texture& t, const SamplerState& s, const TexCoord& tc) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s %dx%dx%d levels=%d min=%d mag=%d wrap=(%d,%d,%d) base=%d max=%d bias=%a lod=[%a,%a] "
                "tc=(%a,%a,%a) d/dx=(%a,%a,%a) d/dy=(%a,%a,%a)",
                t.target() == TextureTarget::CubeMap ? "cube" : t.target() == TextureTarget::Texture3D ? "3d" : "2d", t.level(0).width,
                t.level(0).height, t.level(0).depth, t.level_count(), static_cast<int>(s.min_filter), static_cast<int>(s.mag_filter),
                static_cast<int>(s.wrap_s), static_cast<int>(s.wrap_t), static_cast<int>(s.wrap_r), s.base_level, s.max_level, static_cast<double>(s.lod_bias),
                static_cast<double>(s.min_lod), static_cast<double>(s.max_lod), static_cast<double>(tc.s),
                static_cast<double>(tc.t), static_cast<double>(tc.r), static_cast<double>(tc.dsdx),
                static_cast<double>(tc.dtdx), static_cast<double>(tc.drdx), static_cast<double>(tc.dsdy),
                static_cast<double>(tc.dtdy), static_cast<double>(tc.drdy));
  return buf;
}

// Texels as a texture of this format would store them: unused components zero (the sampler
// filters all four anyway; the combiner expands by format).
Rgba8 format_texel(BaseFormat f, Rgba8 c) {
  switch (f) {
    case BaseFormat::Alpha: return {0, 0, 0, c.a};
    case BaseFormat::Luminance:
    case BaseFormat::Intensity: return {c.r, 0, 0, 0};
    case BaseFormat::LuminanceAlpha: return {c.r, 0, 0, c.a};
    case BaseFormat::Rgb: return {c.r, c.g, c.b, 0};
    case BaseFormat::Rgba: return c;
  }
  return c;
}

TexImage random_image(Rng& rng, int w, int h, BaseFormat f) {
  TexImage img{w, h, {}};
  img.texels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  // Some images are smooth, some are noise, some use few values (so that ties occur).
  const int style = rng.below(3);
  const Rgba8 a = rng.color(), b = rng.color();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      Rgba8 c;
      if (style == 0) c = rng.color();
      else if (style == 1) c = rng.chance(50) ? a : b;
      else c = {static_cast<std::uint8_t>(x * 7 + y), static_cast<std::uint8_t>(y * 5), static_cast<std::uint8_t>(x ^ y), rng.byte()};
      img.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = format_texel(f, c);
    }
  }
  return img;
}

// A full chain for base size (w, h): generated from level 0, or every level random.
std::vector<TexImage> random_chain(Rng& rng, int w, int h, BaseFormat f) {
  std::vector<TexImage> levels;
  levels.push_back(random_image(rng, w, h, f));
  if (rng.chance(50)) {
    Texture t = Texture::make_2d(f, levels);
    t.generate_mipmaps();
    levels.clear();
    for (int i = 0; i < t.level_count(); ++i) levels.push_back(t.level(i));
  } else {
    while (w > 1 || h > 1) {
      w = std::max(1, w / 2);
      h = std::max(1, h / 2);
      levels.push_back(random_image(rng, w, h, f));
    }
  }
  return levels;
}

SamplerState random_sampler(Rng& rng, int level_count) {
  SamplerState s;
  s.min_filter = kFilters[static_cast<std::size_t>(rng.below(6))];
  s.mag_filter = rng.chance(50) ? Filter::Nearest : Filter::Linear;
  s.wrap_s = kWraps[static_cast<std::size_t>(rng.below(5))];
  s.wrap_t = kWraps[static_cast<std::size_t>(rng.below(5))];
  s.border_color = rng.color();
  if (rng.chance(30)) s.base_level = rng.below(std::min(3, level_count));
  if (rng.chance(30)) s.max_level = s.base_level + rng.below(4);
  const int bias_kind = rng.below(4);
  if (bias_kind == 1) s.lod_bias = static_cast<float>(rng.below(2049) - 1024) / 256.0f;  // exact 1/256 steps
  if (bias_kind == 2) s.lod_bias = rng.range(-4.0, 4.0);
  if (bias_kind == 3) s.lod_bias = rng.range(-40.0, 40.0);  // beyond MAX_TEXTURE_LOD_BIAS
  if (rng.chance(25)) s.min_lod = rng.range(-2.0, 3.0);
  if (rng.chance(25)) s.max_lod = rng.range(-1.0, 8.0);
  return s;
}

// A coordinate: mostly ordinary values, with texel centres and edges, the ends of [0, 1], and
// extreme values mixed in.
float random_coord(Rng& rng, int n) {
  switch (rng.below(12)) {
    case 0: return static_cast<float>(rng.below(8 * n + 1) - 2 * n) / static_cast<float>(2 * n);  // centres and edges
    case 1: return static_cast<float>(rng.below(4 * 256 * n + 1) - 256 * n) / static_cast<float>(256 * n);  // 1/256 texel grid
    case 2: {
      const float v[] = {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, 0.5f, std::nextafter(1.0f, 2.0f), std::nextafter(1.0f, 0.0f),
                         std::nextafter(0.0f, -1.0f), std::nextafter(0.0f, 1.0f), 1e-30f, -1e-30f, 3e7f, -3e7f, 1e30f, -1e30f,
                         1048576.5f, -1048575.75f, 16777216.0f, -5e6f};
      return v[rng.below(20)];
    }
    case 3:
      if (rng.chance(5)) return rng.chance(50) ? INFINITY : NAN;
      return rng.range(-1e4, 1e4);
    default: return rng.range(-3.0, 4.0);
  }
}

// A derivative giving λ roughly in [-4, log2(size) + 3].
float random_derivative(Rng& rng, int n) {
  if (rng.chance(15)) return 0.0f;
  const double mag = std::exp2(rng.unit() * (std::log2(static_cast<double>(n)) + 7.0) - 4.0) / n;
  float d = static_cast<float>(rng.chance(50) ? -mag : mag);
  if (rng.chance(10)) d = static_cast<float>(std::exp2(rng.below(12) - 4)) / static_cast<float>(n);  // exact powers of two
  return d;
}

TexCoord random_texcoord_2d(Rng& rng, int w, int h) {
  TexCoord tc;
  tc.s = random_coord(rng, w);
  tc.t = random_coord(rng, h);
  tc.r = rng.range(-1, 1);
  tc.dsdx = random_derivative(rng, w);
  tc.dtdx = random_derivative(rng, h);
  tc.dsdy = random_derivative(rng, w);
  tc.dtdy = random_derivative(rng, h);
  if (rng.chance(5)) tc.dsdx = rng.chance(50) ? INFINITY : NAN;
  return tc;
}

TexCoord random_texcoord_cube(Rng& rng, int n) {
  TexCoord tc;
  float v[3];
  for (float& c : v) c = rng.range(-2.0, 2.0);
  const int kind = rng.below(8);
  if (kind == 0) v[1] = rng.chance(50) ? v[0] : -v[0];  // |x| = |y|
  if (kind == 1) v[2] = rng.chance(50) ? v[0] : -v[0];  // |x| = |z|
  if (kind == 2) v[2] = rng.chance(50) ? v[1] : -v[1];  // |y| = |z|
  if (kind == 3) v[rng.below(3)] = 0.0f;
  if (kind == 4) v[0] = v[1] = v[2] = rng.chance(90) ? 0.75f : 0.0f;
  tc.s = v[0], tc.t = v[1], tc.r = v[2];
  tc.dsdx = random_derivative(rng, n), tc.dtdx = random_derivative(rng, n), tc.drdx = random_derivative(rng, n);
  tc.dsdy = random_derivative(rng, n), tc.dtdy = random_derivative(rng, n), tc.drdy = random_derivative(rng, n);
  return tc;
}

struct Stats {
  long samples = 0;
  long mismatches = 0;
};

void compare(const Texture& tex, const SamplerState& s, const std::vector<TexCoord>& tcs, Stats& st) {
  std::vector<Rgba8> span(tcs.size());
  sample_span(tex, s, tcs.data(), tcs.size(), span.data());
  for (std::size_t i = 0; i < tcs.size(); ++i) {
    const Rgba8 expected = ref::sample_texture(tex, s, tcs[i]);
    const Rgba8 actual = sample(tex, s, tcs[i]);
    ++st.samples;
    if (actual != expected || span[i] != actual) {
      if (++st.mismatches <= 5)
        ADD_FAILURE() << describe(tex, s, tcs[i]) << "\n  reference " << str(expected) << " sample " << str(actual)
                      << " sample_span " << str(span[i]);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The differential corpus
// ---------------------------------------------------------------------------------------------

TEST(TextureDifferential, TwoDimensionalMatchesReference) {
  const int sizes[][2] = {{1, 1},   {1, 7},  {7, 1},   {2, 2},   {3, 5},  {4, 4},   {5, 3},   {8, 8},    {16, 4},
                          {1, 64},  {64, 1}, {13, 17}, {32, 32}, {100, 37}, {128, 128}, {256, 1}, {255, 3}, {64, 256},
                          {6, 10},  {31, 33}};
  Rng rng(0x7e57'0001);
  Stats st;
  int textures = 0;
  for (const auto& sz : sizes) {
    for (int rep = 0; rep < 2; ++rep) {
      const BaseFormat f = kFormats[static_cast<std::size_t>(rng.below(6))];
      const Texture tex = Texture::make_2d(f, random_chain(rng, sz[0], sz[1], f));
      ++textures;
      for (int k = 0; k < 30; ++k) {
        const SamplerState s = random_sampler(rng, tex.level_count());
        ASSERT_TRUE(tex.complete(s));
        const TexImage& b = tex.level(s.base_level);
        std::vector<TexCoord> tcs(850);
        for (TexCoord& tc : tcs) tc = random_texcoord_2d(rng, b.width, b.height);
        compare(tex, s, tcs, st);
      }
    }
  }
  EXPECT_EQ(st.mismatches, 0) << "of " << st.samples;
  EXPECT_GE(st.samples, 1'000'000);
  std::printf("2D corpus: %d textures, %ld samples, %ld mismatches\n", textures, st.samples, st.mismatches);
}

TEST(TextureDifferential, CubeMapMatchesReference) {
  Rng rng(0x7e57'0002);
  Stats st;
  for (int n : {1, 2, 3, 4, 8, 16, 31, 64}) {
    for (int rep = 0; rep < 2; ++rep) {
      const BaseFormat f = kFormats[static_cast<std::size_t>(rng.below(6))];
      std::array<std::vector<TexImage>, 6> faces;
      for (auto& face : faces) face = random_chain(rng, n, n, f);
      const Texture tex = Texture::make_cube(f, faces);
      for (int k = 0; k < 25; ++k) {
        const SamplerState s = random_sampler(rng, tex.level_count());
        ASSERT_TRUE(tex.complete(s));
        std::vector<TexCoord> tcs(800);
        for (TexCoord& tc : tcs) tc = random_texcoord_cube(rng, tex.level(s.base_level).width);
        compare(tex, s, tcs, st);
      }
    }
  }
  EXPECT_EQ(st.mismatches, 0) << "of " << st.samples;
  std::printf("cube corpus: %ld samples, %ld mismatches\n", st.samples, st.mismatches);
}

TEST(TextureDifferential, LambdaQuantisationMatchesLog2) {
  // λ_fx from the threshold table equals round(256·log2 ρ) computed with std::log2, over the
  // whole double range, at powers of two and at their square roots (λ exactly k/2).
  Rng rng(0x7e57'0003);
  long mismatches = 0;
  for (int i = 0; i < 400000; ++i) {
    double du = std::ldexp(rng.unit() + 0.5, rng.below(120) - 60);
    double dv = rng.chance(50) ? 0.0 : std::ldexp(rng.unit(), rng.below(120) - 60);
    if (rng.chance(10)) du = std::ldexp(1.0, rng.below(200) - 100), dv = 0;
    if (rng.chance(5)) du = std::ldexp(1.0, rng.below(200) - 100), dv = du;  // ρ = 2^k·√2
    const double rho2 = du * du + dv * dv;
    const std::int32_t fast = tex::lambda_fx_from_rho2(rho2);
    const std::int32_t slow = ref::texture_lambda_fx(du, dv, 0, 0, 1, 1);
    if (fast != slow && ++mismatches <= 5) ADD_FAILURE() << "rho2=" << rho2 << " fast " << fast << " ref " << slow;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(tex::lambda_fx_from_rho2(1.0), 0);
  EXPECT_EQ(tex::lambda_fx_from_rho2(2.0), 128);   // ρ = √2: λ = 1/2 exactly
  EXPECT_EQ(tex::lambda_fx_from_rho2(4.0), 256);
  EXPECT_EQ(tex::lambda_fx_from_rho2(0.25), -256);
  EXPECT_EQ(tex::lambda_fx_from_rho2(0.0), -tex::kLambdaInf);
  EXPECT_EQ(tex::lambda_fx_from_rho2(INFINITY), tex::kLambdaInf);
  EXPECT_EQ(tex::lambda_fx_from_rho2(0x1p-1074), 128 * -1074);
  // Around every threshold: just below rounds down, at or above rounds up.
  for (int j = 0; j < 128; ++j) {
    const double t = tex::kLog2Thresholds[static_cast<std::size_t>(j)];
    EXPECT_EQ(tex::lambda_fx_from_rho2(t), j + 1);
    EXPECT_EQ(tex::lambda_fx_from_rho2(std::nextafter(t, 0.0)), j);
    EXPECT_EQ(tex::lambda_fx_from_rho2(std::ldexp(t, 10)), 1280 + j + 1);
  }
}

// ---------------------------------------------------------------------------------------------
// Spot tests of GL behaviour
// ---------------------------------------------------------------------------------------------

Texture gradient_texture(int w, int h, bool mipmaps) {
  TexImage img{w, h, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.texels.push_back({static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(y), static_cast<std::uint8_t>(x ^ (y * 3)),
                            static_cast<std::uint8_t>(255 - x)});
  Texture t = Texture::make_2d(BaseFormat::Rgba, {img});
  if (mipmaps) t.generate_mipmaps();
  return t;
}

TEST(TextureSpot, NearestTexelForPixel) {
  // s = (i + 1/2)/N hits texel i exactly, for every i, under every wrap and every min filter
  // (ρ = 1 is λ = 0: magnification) and with zero derivatives.
  for (int n : {128, 256, 100, 37}) {
    const Texture tex = gradient_texture(n, n, true);
    for (Wrap w : kWraps) {
      for (Filter minf : kFilters) {
        SamplerState s;
        s.wrap_s = s.wrap_t = w;
        s.min_filter = minf;
        s.mag_filter = Filter::Nearest;
        for (int j = 0; j < n; j += 3) {
          for (int i = 0; i < n; ++i) {
            TexCoord tc;
            tc.s = (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
            tc.t = (static_cast<float>(j) + 0.5f) / static_cast<float>(n);
            tc.dsdx = tc.dtdy = 1.0f / static_cast<float>(n);
            ASSERT_EQ(sample(tex, s, tc), tex.level(0).at(i, j)) << "n=" << n << " i=" << i << " j=" << j;
            tc.dsdx = tc.dtdy = 0;
            ASSERT_EQ(sample(tex, s, tc), tex.level(0).at(i, j));
          }
        }
      }
    }
  }
}

TEST(TextureSpot, LinearAtTexelCentresIsExact) {
  for (int n : {1, 2, 5, 64, 128, 100}) {
    const Texture tex = gradient_texture(n, n + 3, false);
    for (Wrap w : kWraps) {
      SamplerState s;
      s.wrap_s = s.wrap_t = w;
      s.min_filter = s.mag_filter = Filter::Linear;
      for (int j = 0; j < n + 3; ++j) {
        for (int i = 0; i < n; ++i) {
          TexCoord tc;
          tc.s = (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
          tc.t = (static_cast<float>(j) + 0.5f) / static_cast<float>(n + 3);
          ASSERT_EQ(sample(tex, s, tc), tex.level(0).at(i, j)) << "n=" << n << " i=" << i << " j=" << j;
        }
      }
    }
  }
}

TEST(TextureSpot, LinearBetweenTwoTexelsRoundsHalfToEven) {
  // A 2×1 texture (10, 11) sampled half way: 10.5 rounds to 10; (11, 12) gives 12.
  for (auto [a, b, want] : {std::array<int, 3>{10, 11, 10}, {11, 12, 12}, {0, 255, 128}, {0, 1, 0}}) {
    const auto ca = static_cast<std::uint8_t>(a), cb = static_cast<std::uint8_t>(b);
    const Texture tex = Texture::make_2d(BaseFormat::Luminance, {TexImage{2, 1, {{ca, ca, ca, ca}, {cb, cb, cb, cb}}}});
    SamplerState s;
    s.min_filter = s.mag_filter = Filter::Linear;
    s.wrap_s = s.wrap_t = Wrap::ClampToEdge;
    TexCoord tc;
    tc.s = 0.5f;
    tc.t = 0.5f;
    EXPECT_EQ(sample(tex, s, tc).r, want) << a << " " << b;
    // A quarter of the way: (3a + b)/4.
    tc.s = 0.375f;  // u = 0.75: α = 1/4 between texel 0 and 1
    const double exact = (3.0 * a + b) / 4.0;
    EXPECT_EQ(sample(tex, s, tc).r, static_cast<int>(std::nearbyint(exact)));
  }
}

TEST(TextureSpot, ConstantTextureIsConstantUnderEveryFilter) {
  Rng rng(0x7e57'0004);
  for (int rep = 0; rep < 6; ++rep) {
    const Rgba8 c = rng.color();
    const int w = 1 + rng.below(70), h = 1 + rng.below(70);
    TexImage img{w, h, std::vector<Rgba8>(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), c)};
    Texture tex = Texture::make_2d(BaseFormat::Rgba, {img});
    tex.generate_mipmaps();
    for (Filter minf : kFilters) {
      for (Filter magf : {Filter::Nearest, Filter::Linear}) {
        for (Wrap ws : kWraps) {
          for (Wrap wt : kWraps) {
            SamplerState s;
            s.min_filter = minf;
            s.mag_filter = magf;
            s.wrap_s = ws;
            s.wrap_t = wt;
            s.border_color = c;  // CLAMP and CLAMP_TO_BORDER read the border too
            for (int k = 0; k < 200; ++k) {
              const TexCoord tc = random_texcoord_2d(rng, w, h);
              ASSERT_EQ(sample(tex, s, tc), c) << describe(tex, s, tc);
            }
          }
        }
      }
    }
  }
}

TEST(TextureSpot, ClampToBorderFarOutsideIsBorderColour) {
  const Texture tex = gradient_texture(16, 8, true);
  const Rgba8 border{12, 34, 56, 78};
  for (Filter minf : kFilters) {
    for (Filter magf : {Filter::Nearest, Filter::Linear}) {
      SamplerState s;
      s.min_filter = minf;
      s.mag_filter = magf;
      s.wrap_s = s.wrap_t = Wrap::ClampToBorder;
      s.border_color = border;
      // Beyond [-1/2N, 1 + 1/2N] for every level size N >= 1.
      for (float x : {-5.0f, -1.0f, 2.0f, 7.0f, 1e30f, -1e30f}) {
        for (float d : {0.0f, 1.0f / 16, 1.0f / 4, 1.0f}) {
          TexCoord tc;
          tc.s = x;
          tc.t = 0.5f;
          tc.dsdx = tc.dtdy = d;
          EXPECT_EQ(sample(tex, s, tc), border) << x << " " << d;
          tc.s = 0.5f;
          tc.t = x;
          EXPECT_EQ(sample(tex, s, tc), border) << x << " " << d;
        }
      }
    }
  }
  // GL_CLAMP with LINEAR at s = 0 mixes half border, half edge texel (u = 0: α = 1/2).
  const TexImage one{1, 1, {{100, 100, 100, 100}}};
  const Texture t1 = Texture::make_2d(BaseFormat::Rgba, {one});
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Linear;
  s.wrap_s = Wrap::Clamp;
  s.wrap_t = Wrap::ClampToEdge;
  s.border_color = {201, 0, 255, 100};
  TexCoord tc;
  tc.s = 0.0f;
  tc.t = 0.5f;
  EXPECT_EQ(sample(t1, s, tc), (Rgba8{150, 50, 178, 100}));  // 150.5 -> 150, 50, 177.5 -> 178
}

TEST(TextureSpot, MirroredRepeatSymmetry) {
  const int n = 16;
  const Texture tex = gradient_texture(n, n, false);
  for (Filter f : {Filter::Nearest, Filter::Linear}) {
    SamplerState s;
    s.min_filter = s.mag_filter = f;
    s.wrap_s = s.wrap_t = Wrap::MirroredRepeat;
    for (int k = 1; k < 4096; ++k) {
      const float x = static_cast<float>(k) / 4096.0f;  // exact, and so are -x, 2 - x, 2 + x
      TexCoord a, b, c, d;
      a.s = x, b.s = -x, c.s = 2.0f - x, d.s = 2.0f + x;
      a.t = b.t = c.t = d.t = 0.3f;
      const Rgba8 va = sample(tex, s, a);
      ASSERT_EQ(sample(tex, s, b), va) << x;
      ASSERT_EQ(sample(tex, s, d), va) << x;
      ASSERT_EQ(sample(tex, s, c), va) << x;
    }
    // The odd period is the image reversed: 1 + (i + 1/2)/N reads texel N - 1 - i.
    for (int i = 0; i < n; ++i) {
      TexCoord tc;
      tc.s = 1.0f + (static_cast<float>(i) + 0.5f) / n;
      tc.t = 0.5f / n;
      EXPECT_EQ(sample(tex, s, tc), tex.level(0).at(n - 1 - i, 0));
    }
  }
}

Texture face_texture(int n) {
  // Face f, texel (i, j): (f·40, i, j, 255).
  std::array<std::vector<TexImage>, 6> faces;
  for (int f = 0; f < 6; ++f) {
    TexImage img{n, n, {}};
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        img.texels.push_back({static_cast<std::uint8_t>(f * 40), static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(j), 255});
    faces[static_cast<std::size_t>(f)] = {img};
  }
  return Texture::make_cube(BaseFormat::Rgb, faces);
}

TEST(TextureSpot, CubeFaceSelectionOnAxesAndTies) {
  const Texture tex = face_texture(4);
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.wrap_s = s.wrap_t = Wrap::ClampToEdge;
  auto face_of = [&](float x, float y, float z) {
    TexCoord tc;
    tc.s = x, tc.t = y, tc.r = z;
    return sample(tex, s, tc).r / 40;
  };
  EXPECT_EQ(face_of(1, 0, 0), 0);
  EXPECT_EQ(face_of(-1, 0, 0), 1);
  EXPECT_EQ(face_of(0, 1, 0), 2);
  EXPECT_EQ(face_of(0, -1, 0), 3);
  EXPECT_EQ(face_of(0, 0, 1), 4);
  EXPECT_EQ(face_of(0, 0, -1), 5);
  // Ties: z wins whenever |z| >= max(|x|, |y|); between x and y, y wins a tie.
  EXPECT_EQ(face_of(1, 1, 1), 4);
  EXPECT_EQ(face_of(-1, -1, -1), 5);
  EXPECT_EQ(face_of(1, 0, 1), 4);
  EXPECT_EQ(face_of(0, -1, -1), 5);
  EXPECT_EQ(face_of(1, 1, 0), 2);
  EXPECT_EQ(face_of(-1, 1, 0.5f), 2);
  EXPECT_EQ(face_of(1, -1, 0), 3);
  EXPECT_EQ(face_of(2, 1, 1), 0);
  EXPECT_EQ(face_of(-2, 1, -1), 1);
  EXPECT_EQ(face_of(0, 0, 0), 4);  // the zero direction reads +Z (its centre)
}

TEST(TextureSpot, CubeFaceOrientationFollowsTable320) {
  // For every face and texel, build the direction whose face coordinates are the texel centre
  // from table 3.20 (sc, tc, ma) and check the texel comes back.
  const int n = 8;
  const Texture tex = face_texture(n);
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.wrap_s = s.wrap_t = Wrap::ClampToEdge;
  for (int f = 0; f < 6; ++f) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const float sc = 2.0f * (static_cast<float>(i) + 0.5f) / n - 1.0f;  // s = (sc/|ma| + 1)/2 with |ma| = 1
        const float tcv = 2.0f * (static_cast<float>(j) + 0.5f) / n - 1.0f;
        float x = 0, y = 0, z = 0;
        switch (f) {
          case 0: x = 1, z = -sc, y = -tcv; break;   // +X: sc = -rz, tc = -ry
          case 1: x = -1, z = sc, y = -tcv; break;   // -X: sc = rz, tc = -ry
          case 2: y = 1, x = sc, z = tcv; break;     // +Y: sc = rx, tc = rz
          case 3: y = -1, x = sc, z = -tcv; break;   // -Y: sc = rx, tc = -rz
          case 4: z = 1, x = sc, y = -tcv; break;    // +Z: sc = rx, tc = -ry
          case 5: z = -1, x = -sc, y = -tcv; break;  // -Z: sc = -rx, tc = -ry
        }
        TexCoord tc;
        tc.s = 3 * x, tc.t = 3 * y, tc.r = 3 * z;  // any positive scale of the direction
        const Rgba8 want{static_cast<std::uint8_t>(f * 40), static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(j), 255};
        ASSERT_EQ(sample(tex, s, tc), want) << "face " << f << " texel " << i << "," << j;
      }
    }
  }
}

// Levels 0..4 of a 16×16 texture, each a constant: level k = 10 + 50k.
Texture level_coded_texture() {
  std::vector<TexImage> levels;
  for (int k = 0, n = 16; n >= 1; ++k, n /= 2) {
    const auto v = static_cast<std::uint8_t>(10 + 50 * k);
    levels.push_back(TexImage{n, n, std::vector<Rgba8>(static_cast<std::size_t>(n * n), Rgba8{v, v, v, v})});
  }
  return Texture::make_2d(BaseFormat::Luminance, levels);
}

int sample_at_lambda(const Texture& tex, SamplerState s, int lambda_fx) {
  // ρ = 1 for the base level (λ = 0 from the derivatives); the bias puts λ at lambda_fx/256.
  s.lod_bias = static_cast<float>(lambda_fx) / 256.0f;
  TexCoord tc;
  tc.s = tc.t = 0.3f;
  tc.dsdx = tc.dtdy = 1.0f / static_cast<float>(tex.level(s.base_level).width);
  return sample(tex, s, tc).r;
}

TEST(TextureSpot, MipmapLevelChoiceAtLambdaBoundaries) {
  const Texture tex = level_coded_texture();
  SamplerState s;
  s.mag_filter = Filter::Nearest;  // c = 0
  for (Filter f : {Filter::NearestMipmapNearest, Filter::LinearMipmapNearest}) {
    s.min_filter = f;
    // eq. 3.23: λ <= 1/2 -> level 0; (1/2, 3/2] -> 1; (3/2, 5/2] -> 2; ... capped at q = 4.
    EXPECT_EQ(sample_at_lambda(tex, s, 0), 10);
    EXPECT_EQ(sample_at_lambda(tex, s, 128), 10);
    EXPECT_EQ(sample_at_lambda(tex, s, 129), 60);
    EXPECT_EQ(sample_at_lambda(tex, s, 384), 60);
    EXPECT_EQ(sample_at_lambda(tex, s, 385), 110);
    EXPECT_EQ(sample_at_lambda(tex, s, 4 * 256 - 128), 160);
    EXPECT_EQ(sample_at_lambda(tex, s, 4 * 256 - 127), 210);
    EXPECT_EQ(sample_at_lambda(tex, s, 16 * 256), 210);
  }
  for (Filter f : {Filter::NearestMipmapLinear, Filter::LinearMipmapLinear}) {
    s.min_filter = f;
    // eq. 3.24-3.25 with an 8-bit fraction: λ = 1 + 64/256 -> (192·60 + 64·110)/256 = 72.5 -> 72.
    EXPECT_EQ(sample_at_lambda(tex, s, 256), 60);
    EXPECT_EQ(sample_at_lambda(tex, s, 256 + 64), 72);
    EXPECT_EQ(sample_at_lambda(tex, s, 256 + 128), 85);
    EXPECT_EQ(sample_at_lambda(tex, s, 1), 10);  // (255·10 + 60)/256 = 10.19
    EXPECT_EQ(sample_at_lambda(tex, s, 255), 60);  // (10 + 255·60)/256 = 59.8
    EXPECT_EQ(sample_at_lambda(tex, s, 3 * 256 + 255), 210);  // 159.8 + ... -> (160 + 255·210)/256 = 209.8
    EXPECT_EQ(sample_at_lambda(tex, s, 4 * 256), 210);
    EXPECT_EQ(sample_at_lambda(tex, s, 40 * 256), 210);
  }
  // λ from the derivatives alone: ρ = √2 is λ = 1/2 exactly (level 0), ρ = 2 is λ = 1.
  s.min_filter = Filter::NearestMipmapNearest;
  TexCoord tc;
  tc.s = tc.t = 0.3f;
  tc.dsdx = tc.dtdx = 1.0f / 16;
  EXPECT_EQ(sample(tex, s, tc).r, 10);
  tc.dtdx = 0;
  tc.dsdx = 2.0f / 16;
  EXPECT_EQ(sample(tex, s, tc).r, 60);
  tc.dsdx = 0;
  tc.dsdy = -8.0f / 16;  // the longer of the two derivative vectors counts: λ = 3
  EXPECT_EQ(sample(tex, s, tc).r, 160);
}

TEST(TextureSpot, LodClampsAndLevelRange) {
  const Texture tex = level_coded_texture();
  SamplerState s;
  s.mag_filter = Filter::Nearest;
  s.min_filter = Filter::NearestMipmapNearest;
  s.max_lod = 2.0f;
  EXPECT_EQ(sample_at_lambda(tex, s, 10 * 256), 110);
  s.max_lod = 1000;
  s.min_lod = 3.0f;
  EXPECT_EQ(sample_at_lambda(tex, s, -8 * 256), 160);
  s.min_lod = -1000;
  s.base_level = 1;  // levels 1..4; λ is relative to the base level's size (8×8 here)
  EXPECT_EQ(sample_at_lambda(tex, s, 0), 60);
  EXPECT_EQ(sample_at_lambda(tex, s, 129), 110);
  s.max_level = 2;
  EXPECT_EQ(sample_at_lambda(tex, s, 5 * 256), 110);
  s.min_filter = Filter::LinearMipmapLinear;
  EXPECT_EQ(sample_at_lambda(tex, s, 5 * 256), 110);
  EXPECT_EQ(sample_at_lambda(tex, s, 128), 85);
  // The bias sum is clamped to ±16 before it is added.
  s = SamplerState{};
  s.mag_filter = Filter::Nearest;
  s.min_filter = Filter::NearestMipmapNearest;
  s.lod_bias = -100.0f;
  TexCoord tc;
  tc.s = tc.t = 0.3f;
  tc.dsdx = static_cast<float>(std::exp2(17.0));  // λ = 17 + 4 = 21, bias -16 -> 5 -> q = 4
  EXPECT_EQ(sample(tex, s, tc).r, 210);
  tc.dsdx = static_cast<float>(std::exp2(13.0)) / 16;  // λ = 13, -16 -> -3: magnified
  EXPECT_EQ(sample(tex, s, tc).r, 10);
}

TEST(TextureSpot, MagnificationSwitchOverAtCHalf) {
  // Level 0 is a 2×2 checker of 0 and 200; level 1 is 77. At the texel corner (s = t = 1/2)
  // LINEAR magnification gives 100, NEAREST minification one texel, level 1 gives 77.
  TexImage l0{2, 2, {{0, 0, 0, 0}, {200, 200, 200, 200}, {200, 200, 200, 200}, {0, 0, 0, 0}}};
  TexImage l1{1, 1, {{77, 77, 77, 77}}};
  const Texture tex = Texture::make_2d(BaseFormat::Luminance, {l0, l1});
  SamplerState s;
  s.mag_filter = Filter::Linear;
  auto at = [&](int lambda_fx) {
    s.lod_bias = static_cast<float>(lambda_fx) / 256.0f;
    TexCoord tc;
    tc.s = tc.t = 0.5f;
    tc.dsdx = tc.dtdy = 0.5f;  // ρ = 1
    return sample(tex, s, tc).r;
  };
  // MIN = NEAREST_MIPMAP_NEAREST: c = 1/2, so λ in (0, 1/2] is still magnified.
  s.min_filter = Filter::NearestMipmapNearest;
  EXPECT_EQ(at(0), 100);
  EXPECT_EQ(at(64), 100);
  EXPECT_EQ(at(128), 100);
  EXPECT_EQ(at(129), 77);
  // MIN = NEAREST_MIPMAP_LINEAR: c = 1/2 as well; just above, level 0 (NEAREST) blends with level 1.
  s.min_filter = Filter::NearestMipmapLinear;
  EXPECT_EQ(at(128), 100);
  const int t0 = sample(tex, SamplerState{Filter::Nearest, Filter::Nearest}, TexCoord{0.5f, 0.5f}).r;
  EXPECT_EQ(at(129), static_cast<int>(std::nearbyint((127.0 * t0 + 129.0 * 77) / 256.0)));
  // MIN = LINEAR_MIPMAP_NEAREST: c = 0, so any λ > 0 minifies (level 0 with LINEAR still 100),
  // and λ > 1/2 reads level 1.
  s.min_filter = Filter::LinearMipmapNearest;
  EXPECT_EQ(at(1), 100);
  EXPECT_EQ(at(129), 77);
  // MIN = NEAREST: c = 0, λ = 1/256 minifies with NEAREST: one of the checker texels.
  s.min_filter = Filter::Nearest;
  EXPECT_EQ(at(0), 100);
  EXPECT_EQ(at(1), t0);
  EXPECT_TRUE(t0 == 0 || t0 == 200);
}

TEST(TextureSpot, NearestClampEdgesFollowEquation317) {
  // s = 1 reads texel N - 1 under CLAMP and CLAMP_TO_BORDER; just above 1 reads the border
  // only under CLAMP_TO_BORDER.
  const Texture tex = gradient_texture(8, 1, false);
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.border_color = {9, 9, 9, 9};
  TexCoord tc;
  tc.t = 0.5f;
  for (Wrap w : {Wrap::Clamp, Wrap::ClampToBorder, Wrap::ClampToEdge}) {
    s.wrap_s = w;
    tc.s = 1.0f;
    EXPECT_EQ(sample(tex, s, tc), tex.level(0).at(7, 0));
    tc.s = 1.0f + 1.0f / 16;  // u = 8.5
    EXPECT_EQ(sample(tex, s, tc), w == Wrap::ClampToBorder ? s.border_color : tex.level(0).at(7, 0));
    tc.s = -1.0f / 16;
    EXPECT_EQ(sample(tex, s, tc), w == Wrap::ClampToBorder ? s.border_color : tex.level(0).at(0, 0));
  }
  s.wrap_s = Wrap::Repeat;
  tc.s = 1.0f;
  EXPECT_EQ(sample(tex, s, tc), tex.level(0).at(0, 0));
  tc.s = -1e-30f;
  EXPECT_EQ(sample(tex, s, tc), tex.level(0).at(7, 0));
}

// ---------------------------------------------------------------------------------------------
// Texture objects: generated mipmaps, completeness, validation
// ---------------------------------------------------------------------------------------------

TEST(TextureObject, GeneratedMipmapsOfAConstantAreConstant) {
  Rng rng(0x7e57'0005);
  for (int rep = 0; rep < 20; ++rep) {
    const int w = 1 + rng.below(300), h = 1 + rng.below(300);
    const Rgba8 c = rng.color();
    Texture t = Texture::make_2d(BaseFormat::Rgba, {TexImage{w, h, std::vector<Rgba8>(static_cast<std::size_t>(w * h), c)}});
    t.generate_mipmaps();
    int expect_levels = 1;
    for (int m = std::max(w, h); m > 1; m /= 2) ++expect_levels;
    ASSERT_EQ(t.level_count(), expect_levels);
    for (int l = 0; l < t.level_count(); ++l) {
      const TexImage& img = t.level(l);
      EXPECT_EQ(img.width, std::max(1, w >> l));
      EXPECT_EQ(img.height, std::max(1, h >> l));
      for (Rgba8 v : img.texels) ASSERT_EQ(v, c);
    }
  }
}

TEST(TextureObject, GeneratedMipmapsAreRoundedBoxMeans) {
  // Ties to even: (0+0+1+1)/4 = 0.5 -> 0; (1+1+2+2)/4 = 1.5 -> 2; 0.75 -> 1; 0.25 -> 0.
  auto one = [](std::uint8_t a, std::uint8_t b, std::uint8_t c, std::uint8_t d) {
    Texture t = Texture::make_2d(BaseFormat::Alpha, {TexImage{2, 2, {{0, 0, 0, a}, {0, 0, 0, b}, {0, 0, 0, c}, {0, 0, 0, d}}}});
    t.generate_mipmaps();
    return t.level(1).at(0, 0).a;
  };
  EXPECT_EQ(one(0, 0, 1, 1), 0);
  EXPECT_EQ(one(1, 1, 2, 2), 2);
  EXPECT_EQ(one(0, 1, 1, 1), 1);
  EXPECT_EQ(one(0, 0, 0, 1), 0);
  EXPECT_EQ(one(255, 255, 255, 254), 255);
  EXPECT_EQ(one(3, 4, 3, 4), 4);  // 3.5 -> 4
  // Against the definition, written out with doubles, on random images of any size.
  Rng rng(0x7e57'0006);
  for (int rep = 0; rep < 30; ++rep) {
    const int w = 1 + rng.below(40), h = 1 + rng.below(40);
    Texture t = Texture::make_2d(BaseFormat::Rgba, {random_image(rng, w, h, BaseFormat::Rgba)});
    t.generate_mipmaps();
    for (int l = 1; l < t.level_count(); ++l) {
      const TexImage& src = t.level(l - 1);
      const TexImage& dst = t.level(l);
      for (int y = 0; y < dst.height; ++y) {
        for (int x = 0; x < dst.width; ++x) {
          const int xs[2] = {src.width == 1 ? 0 : 2 * x, src.width == 1 ? 0 : 2 * x + 1};
          const int ys[2] = {src.height == 1 ? 0 : 2 * y, src.height == 1 ? 0 : 2 * y + 1};
          double sum[4] = {0, 0, 0, 0};
          for (int yy : ys)
            for (int xx : xs) {
              const Rgba8 v = src.at(xx, yy);
              sum[0] += v.r, sum[1] += v.g, sum[2] += v.b, sum[3] += v.a;
            }
          const Rgba8 got = dst.at(x, y);
          const int g[4] = {got.r, got.g, got.b, got.a};
          for (int c = 0; c < 4; ++c) ASSERT_EQ(g[c], static_cast<int>(std::nearbyint(sum[c] / 4.0)));
        }
      }
    }
  }
}

TEST(TextureObject, Completeness) {
  const TexImage i4{4, 4, std::vector<Rgba8>(16)}, i2{2, 2, std::vector<Rgba8>(4)}, i1{1, 1, std::vector<Rgba8>(1)};
  const TexImage i3{3, 3, std::vector<Rgba8>(9)}, i21{2, 1, std::vector<Rgba8>(2)};
  SamplerState mip;  // default MIN filter NEAREST_MIPMAP_LINEAR
  SamplerState plain;
  plain.min_filter = Filter::Linear;
  const Texture only_base = Texture::make_2d(BaseFormat::Rgb, {i4});
  EXPECT_FALSE(only_base.complete(mip));  // GL's classic trap: default filter, no mipmaps
  EXPECT_TRUE(only_base.complete(plain));
  EXPECT_TRUE(Texture::make_2d(BaseFormat::Rgb, {i4, i2, i1}).complete(mip));
  EXPECT_FALSE(Texture::make_2d(BaseFormat::Rgb, {i4, i2}).complete(mip));
  EXPECT_FALSE(Texture::make_2d(BaseFormat::Rgb, {i4, i3, i1}).complete(mip));
  SamplerState capped = mip;
  capped.max_level = 1;
  EXPECT_TRUE(Texture::make_2d(BaseFormat::Rgb, {i4, i2}).complete(capped));
  SamplerState based = mip;
  based.base_level = 1;
  EXPECT_TRUE(Texture::make_2d(BaseFormat::Rgb, {i4, i2, i1}).complete(based));
  EXPECT_TRUE(Texture::make_2d(BaseFormat::Rgb, {i3, i2, i1}).complete(based));  // level 0 is not used
  based.base_level = 3;
  EXPECT_FALSE(Texture::make_2d(BaseFormat::Rgb, {i4, i2, i1}).complete(based));
  based.base_level = 2;
  based.max_level = 1;
  EXPECT_FALSE(Texture::make_2d(BaseFormat::Rgb, {i4, i2, i1}).complete(based));  // base > max level
  SamplerState negative = plain;
  negative.base_level = -1;
  EXPECT_FALSE(only_base.complete(negative));
  // Non-power-of-two chains halve with floor: 5×3 -> 2×1 -> 1×1.
  const TexImage i53{5, 3, std::vector<Rgba8>(15)};
  EXPECT_TRUE(Texture::make_2d(BaseFormat::Rgb, {i53, i21, i1}).complete(mip));
  // Cube maps: six equal square faces (cube complete), each mipmap complete for mipmap filters.
  const std::vector<TexImage> chain{i4, i2, i1};
  EXPECT_TRUE(Texture::make_cube(BaseFormat::Rgb, {chain, chain, chain, chain, chain, chain}).complete(mip));
  EXPECT_FALSE(Texture::make_cube(BaseFormat::Rgb, {chain, chain, chain, chain, chain, {i4, i2}}).complete(mip));
  EXPECT_TRUE(Texture::make_cube(BaseFormat::Rgb, {chain, chain, chain, chain, chain, {i4}}).complete(plain));
  EXPECT_FALSE(Texture::make_cube(BaseFormat::Rgb, {chain, chain, chain, chain, chain, {i2, i1}}).complete(plain));
}

TEST(TextureObject, ValidationRejectsBadImages) {
  EXPECT_THROW(Texture::make_2d(BaseFormat::Rgba, {}), std::invalid_argument);
  EXPECT_THROW(Texture::make_2d(BaseFormat::Rgba, {TexImage{0, 1, {}}}), std::invalid_argument);
  EXPECT_THROW(Texture::make_2d(BaseFormat::Rgba, {TexImage{2, 2, std::vector<Rgba8>(3)}}), std::invalid_argument);
  EXPECT_THROW(Texture::make_2d(BaseFormat::Rgba, {TexImage{kMaxTextureSize + 1, 1, std::vector<Rgba8>(kMaxTextureSize + 1)}}),
               std::invalid_argument);
  const std::vector<TexImage> sq{TexImage{2, 2, std::vector<Rgba8>(4)}};
  const std::vector<TexImage> rect{TexImage{2, 1, std::vector<Rgba8>(2)}};
  EXPECT_THROW(Texture::make_cube(BaseFormat::Rgba, {sq, sq, sq, sq, sq, rect}), std::invalid_argument);
  EXPECT_THROW(Texture::make_cube(BaseFormat::Rgba, {sq, sq, sq, sq, sq, {}}), std::invalid_argument);
  EXPECT_NO_THROW(Texture::make_cube(BaseFormat::Rgba, {sq, sq, sq, sq, sq, sq}));
}

// A 1D texture samples at t = 1/2 with no t derivatives (raster/texture.h): sample() and the
// reference agree with each other and with the height-1 2D texture sampled there, for every
// filter and wrap, whatever the fragment's t.
TEST(RasterTexture, OneDimensionalTexturesIgnoreT) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-3, 3), d(-0.5f, 0.5f);
  std::vector<TexImage> levels;
  for (int w = 32; w >= 1; w /= 2) {
    TexImage img;
    img.width = w, img.height = 1;
    for (int i = 0; i < w; ++i) img.texels.push_back({static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), 255});
    levels.push_back(img);
  }
  const Texture one = Texture::make_1d(BaseFormat::Rgba, levels), two = Texture::make_2d(BaseFormat::Rgba, levels);
  const Filter filters[] = {Filter::Nearest, Filter::Linear, Filter::NearestMipmapLinear, Filter::LinearMipmapLinear};
  const Wrap wraps[] = {Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirroredRepeat};
  int checked = 0;
  for (const Filter f : filters)
    for (const Wrap w : wraps) {
      SamplerState s;
      s.min_filter = f, s.mag_filter = f == Filter::Nearest ? Filter::Nearest : Filter::Linear, s.wrap_s = w, s.wrap_t = w;
      for (int k = 0; k < 500; ++k) {
        TexCoord tc;
        tc.s = u(rng), tc.t = u(rng), tc.dsdx = d(rng), tc.dsdy = d(rng), tc.dtdx = d(rng), tc.dtdy = d(rng);
        TexCoord flat = tc;
        flat.t = 0.5f, flat.dtdx = flat.dtdy = 0;
        const Rgba8 a = sample(one, s, tc), b = ref::sample_texture(one, s, tc), c = sample(two, s, flat);
        ASSERT_TRUE(a == b && a == c) << k;
        ++checked;
      }
    }
  std::printf("%d 1D samples\n", checked);
}

// ---------------------------------------------------------------------------------------------
// 3D textures (GL 1.5 §3.8: s, t and r filtered; λ with the w = depth·r terms)
// ---------------------------------------------------------------------------------------------

TexImage random_volume(Rng& rng, int w, int h, int d, BaseFormat f) {
  TexImage img{w, h, {}, d};
  img.texels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(d));
  const bool noise = rng.chance(50);
  const Rgba8 a = rng.color(), b = rng.color();
  for (Rgba8& t : img.texels) t = format_texel(f, noise ? rng.color() : (rng.chance(50) ? a : b));
  return img;
}

// A full 3D chain: generated from level 0, or every level random.
std::vector<TexImage> random_volume_chain(Rng& rng, int w, int h, int d, BaseFormat f) {
  std::vector<TexImage> levels{random_volume(rng, w, h, d, f)};
  if (rng.chance(50)) {
    Texture t = Texture::make_3d(f, levels);
    t.generate_mipmaps();
    levels.clear();
    for (int i = 0; i < t.level_count(); ++i) levels.push_back(t.level(i));
    return levels;
  }
  while (w > 1 || h > 1 || d > 1) {
    w = std::max(1, w / 2), h = std::max(1, h / 2), d = std::max(1, d / 2);
    levels.push_back(random_volume(rng, w, h, d, f));
  }
  return levels;
}

TexCoord random_texcoord_3d(Rng& rng, const TexImage& b) {
  TexCoord tc = random_texcoord_2d(rng, b.width, b.height);
  tc.r = random_coord(rng, b.depth);
  tc.drdx = random_derivative(rng, b.depth);
  tc.drdy = random_derivative(rng, b.depth);
  if (rng.chance(3)) tc.drdy = rng.chance(50) ? INFINITY : NAN;
  return tc;
}

TEST(TextureDifferential, ThreeDimensionalMatchesReference) {
  const int sizes[][3] = {{1, 1, 1}, {1, 1, 7}, {7, 1, 1}, {1, 6, 1}, {2, 2, 2}, {5, 3, 2}, {4, 4, 4}, {8, 2, 16},
                          {3, 7, 5}, {16, 16, 16}, {13, 1, 9}, {2, 2, 1}, {33, 17, 6}, {1, 32, 3}};
  Rng rng(0x7e57'3d01);
  Stats st;
  for (const auto& sz : sizes) {
    const BaseFormat f = kFormats[static_cast<std::size_t>(rng.below(6))];
    const Texture tex = Texture::make_3d(f, random_volume_chain(rng, sz[0], sz[1], sz[2], f));
    for (const Filter filter : kFilters)
      for (const Wrap wrap : kWraps) {
        SamplerState s = random_sampler(rng, tex.level_count());
        s.min_filter = filter;
        s.wrap_r = wrap;
        if (rng.chance(50)) s.wrap_s = s.wrap_t = wrap;
        ASSERT_TRUE(tex.complete(s));
        std::vector<TexCoord> tcs(130);
        for (TexCoord& tc : tcs) tc = random_texcoord_3d(rng, tex.level(s.base_level));
        compare(tex, s, tcs, st);
      }
  }
  EXPECT_EQ(st.mismatches, 0) << "of " << st.samples;
  EXPECT_GE(st.samples, 50'000);
  std::printf("3D corpus: %zu textures, %ld samples, %ld mismatches\n", std::size(sizes), st.samples, st.mismatches);
}

// A 3D texture of depth 1 with CLAMP_TO_EDGE on r reads its one slice with weight 1 (γ = 0) at
// every r, and with r constant its λ is the 2D one: the 2D texture's bytes exactly.
TEST(TextureSpot, DepthOneVolumeIsTheTwoDimensionalTexture) {
  Rng rng(0x7e57'3d02);
  long checked = 0;
  for (const auto& sz : {std::array{1, 1}, std::array{8, 8}, std::array{13, 5}, std::array{1, 32}, std::array{64, 64}}) {
    const BaseFormat f = kFormats[static_cast<std::size_t>(rng.below(6))];
    const std::vector<TexImage> chain = random_chain(rng, sz[0], sz[1], f);
    const Texture flat = Texture::make_2d(f, chain), vol = Texture::make_3d(f, chain);
    for (const Filter filter : kFilters)
      for (const Wrap wrap : kWraps) {
        SamplerState s = random_sampler(rng, flat.level_count());
        s.min_filter = filter;
        s.wrap_s = wrap;
        s.wrap_r = Wrap::ClampToEdge;
        for (int k = 0; k < 100; ++k) {
          TexCoord tc = random_texcoord_2d(rng, sz[0], sz[1]);
          tc.r = k % 2 ? 0.5f : random_coord(rng, 1);
          tc.drdx = tc.drdy = 0;
          const Rgba8 a = sample(vol, s, tc), b = sample(flat, s, tc);
          ASSERT_EQ(a, b) << describe(flat, s, tc);
          ASSERT_EQ(a, ref::sample_texture(vol, s, tc));
          ++checked;
        }
      }
    // Generating the chain from a depth-1 level gives the 2D chain.
    Texture g2 = Texture::make_2d(f, {chain[0]}), g3 = Texture::make_3d(f, {chain[0]});
    g2.generate_mipmaps();
    g3.generate_mipmaps();
    ASSERT_EQ(g2.level_count(), g3.level_count());
    for (int l = 0; l < g2.level_count(); ++l) EXPECT_EQ(g2.level(l), g3.level(l));
  }
  std::printf("%ld depth-1 3D samples == 2D\n", checked);
}

// NEAREST at texel centres reads texel (i, j, k); LINEAR between two slices is their mean, ties
// to even; r selects the slice.
TEST(TextureSpot, VolumeTexelsAndSlices) {
  Rng rng(0x7e57'3d03);
  const TexImage img = random_volume(rng, 4, 3, 5, BaseFormat::Rgba);
  const Texture tex = Texture::make_3d(BaseFormat::Rgba, {img});
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  for (const Filter f : {Filter::Nearest, Filter::Linear}) {
    s.min_filter = s.mag_filter = f;
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
          TexCoord tc;
          tc.s = (static_cast<float>(i) + 0.5f) / 4, tc.t = (static_cast<float>(j) + 0.5f) / 3, tc.r = (static_cast<float>(k) + 0.5f) / 5;
          ASSERT_EQ(sample(tex, s, tc), img.at(i, j, k)) << i << " " << j << " " << k;
        }
  }
  auto between = [](std::uint8_t a, std::uint8_t b) {
    const Texture t = Texture::make_3d(BaseFormat::Alpha, {TexImage{1, 1, {{0, 0, 0, a}, {0, 0, 0, b}}, 2}});
    SamplerState ls;
    ls.min_filter = ls.mag_filter = Filter::Linear;
    ls.wrap_r = Wrap::ClampToEdge;
    TexCoord tc;
    tc.s = tc.t = 0.5f, tc.r = 0.5f;
    return sample(t, ls, tc).a;
  };
  EXPECT_EQ(between(0, 1), 0);  // 0.5 -> 0
  EXPECT_EQ(between(1, 2), 2);  // 1.5 -> 2
  EXPECT_EQ(between(10, 30), 20);
  EXPECT_EQ(between(255, 254), 254);  // 254.5 -> 254
  // The border colour for r outside the level under CLAMP_TO_BORDER, whatever s and t.
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.wrap_r = Wrap::ClampToBorder;
  s.border_color = {1, 2, 3, 4};
  TexCoord tc;
  tc.s = tc.t = 0.5f, tc.r = -0.25f;
  EXPECT_EQ(sample(tex, s, tc), s.border_color);
  tc.r = 1.0f;  // eq. 3.17: r = 1 reads the last slice
  EXPECT_EQ(sample(tex, s, tc), img.at(2, 1, 4));
}

// λ grows with ∂r: a texture whose levels are constant colours shows which level is read.
TEST(TextureSpot, VolumeLambdaCountsTheRDerivatives) {
  std::vector<TexImage> chain;
  for (int n = 8, l = 0; n >= 1; n /= 2, ++l)
    chain.push_back(TexImage{n, n, std::vector<Rgba8>(static_cast<std::size_t>(n) * n * n, Rgba8{static_cast<std::uint8_t>(l), 0, 0, 0}), n});
  const Texture tex = Texture::make_3d(BaseFormat::Rgba, chain);
  SamplerState s;
  s.min_filter = Filter::NearestMipmapNearest;
  s.mag_filter = Filter::Nearest;
  TexCoord tc;
  tc.s = tc.t = tc.r = 0.3f;
  for (int l = 0; l <= 3; ++l) {
    tc.drdx = static_cast<float>(1 << l) / 8;  // ρ = 2^l from r alone
    EXPECT_EQ(sample(tex, s, tc).r, l);
    EXPECT_EQ(ref::sample_texture(tex, s, tc).r, l);
  }
  tc.drdx = 0, tc.drdy = 0.5f;  // ρ = 4 in y
  EXPECT_EQ(sample(tex, s, tc).r, 2);
}

// Generated 3D levels against the definition in integers: each texel of level i+1 is
// rne(sum / 8) of the 2×2×2 block at (2x, 2y, 2z), a size-1 dimension counted twice.
TEST(TextureObject, GeneratedVolumeMipmapsAreRoundedBoxMeans) {
  Rng rng(0x7e57'3d04);
  const int sizes[][3] = {{2, 2, 2}, {5, 3, 4}, {1, 1, 8}, {8, 1, 1}, {1, 7, 1}, {7, 6, 5}, {16, 2, 9}, {3, 3, 3}};
  for (const auto& sz : sizes) {
    Texture t = Texture::make_3d(BaseFormat::Rgba, {random_volume(rng, sz[0], sz[1], sz[2], BaseFormat::Rgba)});
    t.generate_mipmaps();
    int expect_levels = 1;
    for (int m = std::max({sz[0], sz[1], sz[2]}); m > 1; m /= 2) ++expect_levels;
    ASSERT_EQ(t.level_count(), expect_levels);
    for (int l = 1; l < t.level_count(); ++l) {
      const TexImage& src = t.level(l - 1);
      const TexImage& dst = t.level(l);
      ASSERT_EQ(dst.width, std::max(1, src.width / 2));
      ASSERT_EQ(dst.height, std::max(1, src.height / 2));
      ASSERT_EQ(dst.depth, std::max(1, src.depth / 2));
      for (int z = 0; z < dst.depth; ++z)
        for (int y = 0; y < dst.height; ++y)
          for (int x = 0; x < dst.width; ++x) {
            int sum[4] = {0, 0, 0, 0};
            for (int zz : {src.depth == 1 ? 0 : 2 * z, src.depth == 1 ? 0 : 2 * z + 1})
              for (int yy : {src.height == 1 ? 0 : 2 * y, src.height == 1 ? 0 : 2 * y + 1})
                for (int xx : {src.width == 1 ? 0 : 2 * x, src.width == 1 ? 0 : 2 * x + 1}) {
                  const Rgba8 v = src.at(xx, yy, zz);
                  sum[0] += v.r, sum[1] += v.g, sum[2] += v.b, sum[3] += v.a;
                }
            const Rgba8 got = dst.at(x, y, z);
            const int g[4] = {got.r, got.g, got.b, got.a};
            for (int c = 0; c < 4; ++c) {
              int q = sum[c] / 8;
              const int rem = sum[c] % 8;
              if (rem > 4 || (rem == 4 && q % 2 == 1)) ++q;
              ASSERT_EQ(g[c], q) << x << " " << y << " " << z << " level " << l;
            }
          }
    }
  }
  // Ties to even: (0·4 + 1·4)/8 = 0.5 -> 0, (1·4 + 2·4)/8 = 1.5 -> 2.
  auto mean = [](std::uint8_t a, std::uint8_t b) {
    std::vector<Rgba8> texels(8, Rgba8{0, 0, 0, a});
    for (int i = 4; i < 8; ++i) texels[static_cast<std::size_t>(i)].a = b;
    Texture t = Texture::make_3d(BaseFormat::Alpha, {TexImage{2, 2, texels, 2}});
    t.generate_mipmaps();
    return t.level(1).at(0, 0, 0).a;
  };
  EXPECT_EQ(mean(0, 1), 0);
  EXPECT_EQ(mean(1, 2), 2);
}

TEST(TextureObject, VolumeCompletenessHalvesEachSide) {
  auto vol = [](int w, int h, int d) { return TexImage{w, h, std::vector<Rgba8>(static_cast<std::size_t>(w) * h * d), d}; };
  SamplerState mip;
  SamplerState plain;
  plain.min_filter = Filter::Linear;
  EXPECT_TRUE(Texture::make_3d(BaseFormat::Rgb, {vol(8, 2, 4), vol(4, 1, 2), vol(2, 1, 1), vol(1, 1, 1)}).complete(mip));
  EXPECT_FALSE(Texture::make_3d(BaseFormat::Rgb, {vol(8, 2, 4), vol(4, 1, 2), vol(2, 1, 1)}).complete(mip));  // 1×1×1 missing
  EXPECT_FALSE(Texture::make_3d(BaseFormat::Rgb, {vol(8, 2, 4), vol(4, 1, 4), vol(2, 1, 1), vol(1, 1, 1)}).complete(mip));  // depth kept
  EXPECT_TRUE(Texture::make_3d(BaseFormat::Rgb, {vol(8, 2, 4), vol(4, 1, 4)}).complete(plain));
  // The chain's length comes from the depth when it is the largest side: 2×2×8 needs 4 levels.
  EXPECT_FALSE(Texture::make_3d(BaseFormat::Rgb, {vol(2, 2, 8), vol(1, 1, 4)}).complete(mip));
  EXPECT_TRUE(Texture::make_3d(BaseFormat::Rgb, {vol(2, 2, 8), vol(1, 1, 4), vol(1, 1, 2), vol(1, 1, 1)}).complete(mip));
  SamplerState capped = mip;
  capped.max_level = 1;
  EXPECT_TRUE(Texture::make_3d(BaseFormat::Rgb, {vol(2, 2, 8), vol(1, 1, 4)}).complete(capped));
  SamplerState based = mip;
  based.base_level = 1;
  EXPECT_TRUE(Texture::make_3d(BaseFormat::Rgb, {vol(3, 3, 3), vol(2, 2, 4), vol(1, 1, 2), vol(1, 1, 1)}).complete(based));
}

TEST(TextureObject, VolumeValidationRejectsBadImages) {
  EXPECT_THROW(Texture::make_3d(BaseFormat::Rgba, {}), std::invalid_argument);
  EXPECT_THROW(Texture::make_3d(BaseFormat::Rgba, {TexImage{1, 1, {}, 0}}), std::invalid_argument);
  EXPECT_THROW(Texture::make_3d(BaseFormat::Rgba, {TexImage{2, 2, std::vector<Rgba8>(4), 2}}), std::invalid_argument);
  EXPECT_THROW(Texture::make_3d(BaseFormat::Rgba, {TexImage{kMax3DTextureSize + 1, 1, std::vector<Rgba8>(kMax3DTextureSize + 1), 1}}),
               std::invalid_argument);
  // Sides within the limit whose product is not: refused before any texel is looked at.
  EXPECT_THROW(Texture::make_3d(BaseFormat::Rgba, {TexImage{kMax3DTextureSize, kMax3DTextureSize, {}, kMax3DTextureSize}}),
               std::invalid_argument);
  EXPECT_THROW(Texture::make_3d(BaseFormat::Rgba, {TexImage{kMax3DTextureSize, kMax3DTextureSize, {}, 128}}), std::invalid_argument);
  EXPECT_NO_THROW(Texture::make_3d(BaseFormat::Rgba, {TexImage{2, 2, std::vector<Rgba8>(8), 2}}));
  // 2D, 1D and cube levels have depth 1.
  EXPECT_THROW(Texture::make_2d(BaseFormat::Rgba, {TexImage{2, 2, std::vector<Rgba8>(8), 2}}), std::invalid_argument);
  EXPECT_THROW(Texture::make_1d(BaseFormat::Rgba, {TexImage{2, 1, std::vector<Rgba8>(4), 2}}), std::invalid_argument);
}

}  // namespace
}  // namespace ffr
