// tests/raster_depth_texture_test.cpp — depth textures (raster/texture.h; GL 1.5 §3.8.13-§3.8.14,
// ARB_depth_texture, ARB_shadow, EXT_shadow_funcs). The fast sample() and sample_span() must
// equal ref::sample_texture() bit for bit on seeded random corpora over every filter, wrap mode,
// compare function and DEPTH_TEXTURE_MODE, 1D and 2D; r's conversion to depth units is checked
// against the reference's exact one on every float of [1/4, 1] and a stride of the rest. Spot
// tests pin GL's behaviour: the direction of each compare function, the 8-bit rounding of
// depth values, percentage-closer filtering, the border's depth, r clamping, mipmap generation.
// Draws with depth textures are the same bytes under every instruction set and thread count as
// draw_reference().
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "combiners/isa.h"
#include "raster/draw.h"
#include "raster/texture.h"
#include "raster/texture_ref.h"

namespace ffr {
namespace {

struct Rng {  // splitmix64: the same stream on every platform
  std::uint64_t state;
  explicit Rng(std::uint64_t seed) : state(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
  bool chance(int percent) { return below(100) < percent; }
  double unit() { return static_cast<double>(next() >> 11) * 0x1p-53; }
  float range(double lo, double hi) { return static_cast<float>(lo + (hi - lo) * unit()); }
};

constexpr std::array<Filter, 6> kFilters = {Filter::Nearest,           Filter::Linear,           Filter::NearestMipmapNearest,
                                            Filter::LinearMipmapNearest, Filter::NearestMipmapLinear, Filter::LinearMipmapLinear};
constexpr std::array<Wrap, 5> kWraps = {Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirroredRepeat};
constexpr std::array<CompareFunc, 8> kFuncs = {CompareFunc::Never,   CompareFunc::Less,     CompareFunc::Equal,  CompareFunc::Lequal,
                                               CompareFunc::Greater, CompareFunc::Notequal, CompareFunc::Gequal, CompareFunc::Always};
constexpr std::array<DepthMode, 3> kModes = {DepthMode::Luminance, DepthMode::Intensity, DepthMode::Alpha};

constexpr std::uint32_t kMax = 0xFFFFFFFFu;

std::string str(Rgba8 c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," + std::to_string(c.a) + ")";
}

// A depth image: values from a small palette (so that r often equals some), uniform, or the
// extremes.
TexImage depth_image(Rng& rng, int w, int h, const std::vector<std::uint32_t>& palette) {
  TexImage img;
  img.width = w;
  img.height = h;
  img.depth_texels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  const int kind = rng.below(3);
  for (std::uint32_t& d : img.depth_texels) {
    if (kind == 0 || rng.chance(30)) d = palette[static_cast<std::size_t>(rng.below(static_cast<int>(palette.size())))];
    else if (kind == 1) d = static_cast<std::uint32_t>(rng.next());
    else d = rng.chance(50) ? 0u : kMax;
  }
  return img;
}

std::vector<TexImage> depth_chain(Rng& rng, int w, int h, const std::vector<std::uint32_t>& palette) {
  std::vector<TexImage> levels{depth_image(rng, w, h, palette)};
  if (rng.chance(50)) {
    Texture t = Texture::make_depth_2d(levels);
    t.generate_mipmaps();
    levels.clear();
    for (int i = 0; i < t.level_count(); ++i) levels.push_back(t.level(i));
    return levels;
  }
  while (w > 1 || h > 1) {
    w = std::max(1, w / 2), h = std::max(1, h / 2);
    levels.push_back(depth_image(rng, w, h, palette));
  }
  return levels;
}

// r: a palette value's own float image (r = d / (2^32 − 1) rounded to float) and its
// neighbours, the ends of [0, 1] and beyond, NaN, and uniform values.
float random_r(Rng& rng, const std::vector<std::uint32_t>& palette) {
  switch (rng.below(6)) {
    case 0:
    case 1: {
      float r = static_cast<float>(static_cast<double>(palette[static_cast<std::size_t>(rng.below(static_cast<int>(palette.size())))]) / kMax);
      if (rng.chance(40)) r = std::nextafter(r, rng.chance(50) ? 2.0f : -1.0f);
      return r;
    }
    case 2: {
      const float v[] = {0.0f, -0.0f, 1.0f, 0.5f, 0.25f, -1.0f, 2.0f, 1e-30f, 1e-12f, std::nextafter(1.0f, 0.0f), NAN, INFINITY, -INFINITY};
      return v[rng.below(13)];
    }
    default: return rng.range(-0.1, 1.1);
  }
}

float random_coord(Rng& rng, int n) {
  switch (rng.below(6)) {
    case 0: return static_cast<float>(rng.below(8 * n + 1) - 2 * n) / static_cast<float>(2 * n);  // centres and edges
    case 1: return static_cast<float>(rng.below(4 * 256 * n + 1) - 256 * n) / static_cast<float>(256 * n);
    case 2: {
      const float v[] = {0.0f, 1.0f, -1.0f, 2.0f, 1e30f, -3e7f, NAN, INFINITY};
      return v[rng.below(8)];
    }
    default: return rng.range(-2.0, 3.0);
  }
}

float random_derivative(Rng& rng, int n) {
  if (rng.chance(15)) return 0.0f;
  const double mag = std::exp2(rng.unit() * (std::log2(static_cast<double>(n)) + 7.0) - 4.0) / n;
  return static_cast<float>(rng.chance(50) ? -mag : mag);
}

SamplerState random_sampler(Rng& rng, int level_count) {
  SamplerState s;
  s.min_filter = kFilters[static_cast<std::size_t>(rng.below(6))];
  s.mag_filter = rng.chance(50) ? Filter::Nearest : Filter::Linear;
  s.wrap_s = kWraps[static_cast<std::size_t>(rng.below(5))];
  s.wrap_t = kWraps[static_cast<std::size_t>(rng.below(5))];
  s.border_depth = rng.chance(50) ? static_cast<std::uint32_t>(rng.next()) : (rng.chance(50) ? 0u : kMax);
  if (rng.chance(30)) s.base_level = rng.below(std::min(3, level_count));
  if (rng.chance(30)) s.max_level = s.base_level + rng.below(4);
  if (rng.chance(40)) s.lod_bias = rng.range(-4.0, 4.0);
  s.depth_mode = kModes[static_cast<std::size_t>(rng.below(3))];
  s.compare = rng.chance(70);
  s.compare_func = kFuncs[static_cast<std::size_t>(rng.below(8))];
  return s;
}

struct Stats {
  long samples = 0, mismatches = 0;
};

void compare_all(const Texture& tex, const SamplerState& s, const std::vector<TexCoord>& tcs, Stats& st) {
  std::vector<Rgba8> span(tcs.size());
  sample_span(tex, s, tcs.data(), tcs.size(), span.data());
  for (std::size_t i = 0; i < tcs.size(); ++i) {
    const Rgba8 expected = ref::sample_texture(tex, s, tcs[i]);
    const Rgba8 actual = sample(tex, s, tcs[i]);
    ++st.samples;
    if (actual != expected || span[i] != actual) {
      if (++st.mismatches <= 5)
        ADD_FAILURE() << "level 0 " << tex.level(0).width << "x" << tex.level(0).height << " min " << static_cast<int>(s.min_filter) << " mag "
                      << static_cast<int>(s.mag_filter) << " wrap " << static_cast<int>(s.wrap_s) << "/" << static_cast<int>(s.wrap_t)
                      << " compare " << s.compare << " func " << static_cast<int>(s.compare_func) << " mode " << static_cast<int>(s.depth_mode)
                      << " s,t,r " << tcs[i].s << "," << tcs[i].t << "," << tcs[i].r << ": reference " << str(expected) << " sample "
                      << str(actual) << " span " << str(span[i]);
    }
  }
}

void run_corpus(bool one_d, std::uint64_t seed, long min_samples) {
  const int sizes_2d[][2] = {{1, 1}, {2, 2}, {3, 5}, {8, 8}, {16, 4}, {13, 17}, {32, 32}, {64, 1}, {1, 64}, {100, 37}, {128, 128}, {7, 9}};
  const int sizes_1d[] = {1, 2, 3, 7, 16, 33, 64, 100, 256, 1000, 4096, 5};
  Rng rng(seed);
  Stats st;
  int textures = 0;
  for (int k = 0; k < 12; ++k) {
    const int w = one_d ? sizes_1d[k] : sizes_2d[k][0];
    const int h = one_d ? 1 : sizes_2d[k][1];
    for (int rep = 0; rep < 3; ++rep) {
      std::vector<std::uint32_t> palette;
      for (int i = 0; i < 6; ++i) palette.push_back(static_cast<std::uint32_t>(rng.next()));
      palette.push_back(0), palette.push_back(kMax), palette.push_back(0x80000000u), palette.push_back(0x7FFFFFFFu);
      const std::vector<TexImage> chain = depth_chain(rng, w, h, palette);
      const Texture tex = one_d ? Texture::make_depth_1d(chain) : Texture::make_depth_2d(chain);
      ++textures;
      for (int c = 0; c < 40; ++c) {
        const SamplerState s = random_sampler(rng, tex.level_count());
        ASSERT_TRUE(tex.complete(s));
        const TexImage& b = tex.level(s.base_level);
        std::vector<TexCoord> tcs(800);
        for (TexCoord& tc : tcs) {
          tc.s = random_coord(rng, b.width);
          tc.t = random_coord(rng, b.height);
          tc.r = random_r(rng, palette);
          tc.dsdx = random_derivative(rng, b.width), tc.dsdy = random_derivative(rng, b.width);
          tc.dtdx = random_derivative(rng, b.height), tc.dtdy = random_derivative(rng, b.height);
        }
        compare_all(tex, s, tcs, st);
      }
    }
  }
  EXPECT_EQ(st.mismatches, 0) << "of " << st.samples;
  EXPECT_GE(st.samples, min_samples);
  std::printf("%s depth corpus: %d textures, %ld samples, %ld mismatches\n", one_d ? "1D" : "2D", textures, st.samples, st.mismatches);
}

TEST(DepthTextureDifferential, TwoDimensionalMatchesReference) { run_corpus(false, 0xd397'0001, 1'000'000); }
TEST(DepthTextureDifferential, OneDimensionalMatchesReference) { run_corpus(true, 0xd397'0002, 1'000'000); }

// The reference's D_r = round(r·(2^32 − 1)) for r in [0, 1], exactly (long double has 64
// significant bits: r·(2^32 − 1) needs 24 + 32 = 56, so the product is exact).
std::uint32_t exact_depth_of(float r) {
  const long double p = static_cast<long double>(r) * 4294967295.0L;
  const long double fl = std::floor(p);
  auto q = static_cast<std::uint64_t>(fl);
  const long double frac = p - fl;
  if (frac > 0.5L || (frac == 0.5L && (q & 1) != 0)) ++q;
  return static_cast<std::uint32_t>(q);
}

// Every float of [1/4, 1] and every 64th float of (0, 1/4): D_r must be exact_depth_of(r). Each
// r is checked by EQUAL against texels D, D − 1 and D + 1 of a 1D NEAREST texture (1, 0, 0).
TEST(DepthTextureExhaustive, ReferenceDepthOfR) {
  std::vector<float> rs;
  for (std::uint32_t b = std::bit_cast<std::uint32_t>(0.25f); b <= std::bit_cast<std::uint32_t>(1.0f); ++b) rs.push_back(std::bit_cast<float>(b));
  for (std::uint32_t b = 1; b < std::bit_cast<std::uint32_t>(0.25f); b += 64) rs.push_back(std::bit_cast<float>(b));
  constexpr int kW = 4096;
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.wrap_s = Wrap::ClampToEdge;
  s.compare = true;
  s.compare_func = CompareFunc::Equal;
  long checked = 0, wrong = 0;
  std::vector<TexCoord> tcs(kW);
  std::vector<Rgba8> out(kW);
  for (std::size_t base = 0; base < rs.size(); base += kW) {
    const int n = static_cast<int>(std::min<std::size_t>(kW, rs.size() - base));
    for (int delta = -1; delta <= 1; ++delta) {
      TexImage img;
      img.width = n, img.height = 1;
      img.depth_texels.resize(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) {
        const std::int64_t d = static_cast<std::int64_t>(exact_depth_of(rs[base + static_cast<std::size_t>(i)])) + delta;
        img.depth_texels[static_cast<std::size_t>(i)] = static_cast<std::uint32_t>(d < 0 ? 0 : (d > kMax ? kMax : d));
      }
      const Texture tex = Texture::make_depth_1d({img});
      for (int i = 0; i < n; ++i) {
        tcs[static_cast<std::size_t>(i)] = TexCoord{};
        tcs[static_cast<std::size_t>(i)].s = (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
        tcs[static_cast<std::size_t>(i)].r = rs[base + static_cast<std::size_t>(i)];
      }
      sample_span(tex, s, tcs.data(), static_cast<std::size_t>(n), out.data());
      for (int i = 0; i < n; ++i) {
        const std::uint32_t e = exact_depth_of(rs[base + static_cast<std::size_t>(i)]);
        const bool clamped = (delta < 0 && e == 0) || (delta > 0 && e == kMax);
        const std::uint8_t want = delta == 0 || clamped ? 255 : 0;
        ++checked;
        if (out[static_cast<std::size_t>(i)].r != want && ++wrong <= 5)
          ADD_FAILURE() << "r = " << rs[base + static_cast<std::size_t>(i)] << " delta " << delta << " got " << int(out[static_cast<std::size_t>(i)].r);
        if (i < 8 && delta == 0) {
          EXPECT_EQ(ref::sample_texture(tex, s, tcs[static_cast<std::size_t>(i)]).r, 255);
        }
      }
    }
  }
  EXPECT_EQ(wrong, 0);
  std::printf("D_r checked for %zu values of r (%ld samples)\n", rs.size(), checked);
}

// The 8-bit value of a depth d is round(255·d / (2^32 − 1)), ties to even: checked at ±3 around
// every step between two 8-bit values and against the reference.
TEST(DepthTextureExhaustive, EightBitRoundingAtEveryStep) {
  std::vector<std::uint32_t> ds;
  for (int k = 0; k < 255; ++k) {
    const std::uint64_t step = (static_cast<std::uint64_t>(2 * k + 1) * kMax) / 510;  // near (k + 1/2)·(2^32 − 1)/255
    for (int o = -3; o <= 3; ++o) ds.push_back(static_cast<std::uint32_t>(step + static_cast<std::uint64_t>(o + 3) - 3));
  }
  ds.push_back(0), ds.push_back(kMax);
  TexImage img;
  img.width = static_cast<int>(ds.size()), img.height = 1;
  img.depth_texels = ds;
  const Texture tex = Texture::make_depth_1d({img});
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    TexCoord tc;
    tc.s = static_cast<float>((static_cast<double>(i) + 0.5) / static_cast<double>(ds.size()));
    const long double exact = 255.0L * ds[i] / 4294967295.0L;
    const auto want = static_cast<int>(std::nearbyint(exact));  // no ties: 255·d/(2^32 − 1) = d/16843009 is never k + 1/2
    EXPECT_EQ(sample(tex, s, tc).r, want) << ds[i];
    EXPECT_EQ(ref::sample_texture(tex, s, tc).r, want) << ds[i];
  }
}

Texture one_texel(std::uint32_t d) {
  TexImage img;
  img.width = img.height = 1;
  img.depth_texels = {d};
  return Texture::make_depth_2d({img});
}

TEST(DepthTextureSpot, CompareDirectionOfEveryFunction) {
  // r FUNC D_t (table 3.24): D_t = 1/2 in depth units (round((2^32 − 1)/2) = 2^31), r below, equal, above.
  const Texture tex = one_texel(0x80000000u);
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.compare = true;
  struct Case {
    CompareFunc f;
    int below, equal, above;
  };
  const Case cases[] = {{CompareFunc::Lequal, 255, 255, 0}, {CompareFunc::Gequal, 0, 255, 255}, {CompareFunc::Less, 255, 0, 0},
                        {CompareFunc::Greater, 0, 0, 255},  {CompareFunc::Equal, 0, 255, 0},    {CompareFunc::Notequal, 255, 0, 255},
                        {CompareFunc::Always, 255, 255, 255}, {CompareFunc::Never, 0, 0, 0}};
  for (const Case& c : cases) {
    s.compare_func = c.f;
    TexCoord tc;
    tc.s = tc.t = 0.5f;
    tc.r = 0.25f;
    EXPECT_EQ(sample(tex, s, tc), (Rgba8{std::uint8_t(c.below), std::uint8_t(c.below), std::uint8_t(c.below), 255})) << int(c.f);
    tc.r = 0.5f;  // D_r = round(2147483647.5) = 2^31 (ties to even)
    EXPECT_EQ(sample(tex, s, tc).r, c.equal) << int(c.f);
    tc.r = 0.75f;
    EXPECT_EQ(sample(tex, s, tc).r, c.above) << int(c.f);
  }
}

TEST(DepthTextureSpot, DepthModePlacesTheValue) {
  // 0x80808080 = 128 · 16843009: exactly 128/255.
  const Texture tex = one_texel(0x80808080u);
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Linear;
  TexCoord tc;
  tc.s = tc.t = 0.3f;
  s.depth_mode = DepthMode::Luminance;
  EXPECT_EQ(sample(tex, s, tc), (Rgba8{128, 128, 128, 255}));
  EXPECT_EQ(sampled_format(tex, s), BaseFormat::Luminance);
  s.depth_mode = DepthMode::Intensity;
  EXPECT_EQ(sample(tex, s, tc), (Rgba8{128, 128, 128, 128}));
  EXPECT_EQ(sampled_format(tex, s), BaseFormat::Intensity);
  s.depth_mode = DepthMode::Alpha;
  EXPECT_EQ(sample(tex, s, tc), (Rgba8{0, 0, 0, 128}));
  EXPECT_EQ(sampled_format(tex, s), BaseFormat::Alpha);
  s.compare = true;  // r = 0 <= D_t
  EXPECT_EQ(sample(tex, s, tc), (Rgba8{0, 0, 0, 255}));
}

TEST(DepthTextureSpot, LinearComparesEachTexelThenFilters) {
  // Two texels 0.25 and 0.75 in depth units; r = 1/2: LEQUAL passes the right one only. Halfway
  // the filtered result is 1/2, 127.5 → 128 (ties to even); a quarter of the way 0.25 → 64
  // (63.75); filtering the depths first and comparing once would give 255 or 0 instead.
  TexImage img;
  img.width = 2, img.height = 1;
  img.depth_texels = {0x40000000u, 0xC0000000u};
  const Texture tex = Texture::make_depth_2d({img});
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Linear;
  s.wrap_s = s.wrap_t = Wrap::ClampToEdge;
  s.compare = true;
  s.compare_func = CompareFunc::Lequal;
  TexCoord tc;
  tc.t = 0.5f;
  tc.r = 0.5f;
  tc.s = 0.5f;
  EXPECT_EQ(sample(tex, s, tc).r, 128);
  tc.s = 0.375f;  // u = 0.75: weight 1/4 on the right texel
  EXPECT_EQ(sample(tex, s, tc).r, 64);
  tc.s = 0.25f;
  EXPECT_EQ(sample(tex, s, tc).r, 0);
  tc.s = 0.75f;
  EXPECT_EQ(sample(tex, s, tc).r, 255);
  s.compare = false;  // plain depth: the mean of 0.25 and 0.75 (in 32-bit units), 127.5 → 128
  tc.s = 0.5f;
  EXPECT_EQ(sample(tex, s, tc).r, 128);
}

TEST(DepthTextureSpot, BorderDepthAndRClamp) {
  const Texture tex = one_texel(0);
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.wrap_s = s.wrap_t = Wrap::ClampToBorder;
  s.border_depth = kMax;
  s.compare = true;
  s.compare_func = CompareFunc::Gequal;
  TexCoord tc;
  tc.s = tc.t = 0.5f;
  tc.r = -3.0f;  // clamped to 0: 0 >= 0
  EXPECT_EQ(sample(tex, s, tc).r, 255);
  tc.r = NAN;
  EXPECT_EQ(sample(tex, s, tc).r, 255);
  tc.s = 1.5f;  // the border: 0 >= 1 fails; r = 7 clamps to 1 and passes
  tc.r = 0.0f;
  EXPECT_EQ(sample(tex, s, tc).r, 0);
  tc.r = 7.0f;
  EXPECT_EQ(sample(tex, s, tc).r, 255);
  s.compare = false;
  EXPECT_EQ(sample(tex, s, tc).r, 255);  // the border's depth itself
}

TEST(DepthTextureObject, GeneratedMipmapsAreRoundedBoxMeans) {
  TexImage img;
  img.width = 2, img.height = 2;
  img.depth_texels = {1, 2, 2, 2};   // 7/4 → 2
  Texture a = Texture::make_depth_2d({img});
  a.generate_mipmaps();
  ASSERT_EQ(a.level_count(), 2);
  EXPECT_EQ(a.level(1).depth_texels, std::vector<std::uint32_t>{2});
  img.depth_texels = {1, 1, 2, 2};   // 6/4 = 1.5 → 2 (even)
  Texture b = Texture::make_depth_2d({img});
  b.generate_mipmaps();
  EXPECT_EQ(b.level(1).depth_texels, std::vector<std::uint32_t>{2});
  img.depth_texels = {kMax, kMax, kMax, kMax - 2};  // sum needs 34 bits; 4·max − 2 over 4 → max − 0.5 → max − 1 (even)
  Texture c = Texture::make_depth_2d({img});
  c.generate_mipmaps();
  EXPECT_EQ(c.level(1).depth_texels, std::vector<std::uint32_t>{kMax - 1});
  EXPECT_TRUE(c.is_depth());
  EXPECT_EQ(c.packed(), nullptr);
}

TEST(DepthTextureObject, ValidationRejectsBadImages) {
  TexImage img;
  img.width = 2, img.height = 1;
  img.depth_texels = {1};
  EXPECT_THROW(Texture::make_depth_2d({img}), std::invalid_argument);
  img.depth_texels = {1, 2};
  img.texels = {Rgba8{}, Rgba8{}};  // colour texels in a depth level
  EXPECT_THROW(Texture::make_depth_2d({img}), std::invalid_argument);
  img.texels.clear();
  EXPECT_NO_THROW(Texture::make_depth_1d({img}));
  EXPECT_THROW(Texture::make_2d(BaseFormat::Rgba, {img}), std::invalid_argument);  // depth texels in a colour level
  img.height = 2;
  img.depth_texels = {1, 2, 3, 4};
  EXPECT_THROW(Texture::make_depth_1d({img}), std::invalid_argument);
  EXPECT_THROW(Texture::make_depth_2d({}), std::invalid_argument);
}

// Random perspective triangles with projective (s, t, r, q) on two units: a depth texture (each
// filter, compare on or off, each function and depth mode) and a colour texture, MODULATE and
// ADD. draw() under every instruction set the CPU runs and 1 or 3 threads == draw_reference().
TEST(DepthTextureDraw, EveryIsaAndThreadCountEqualsTheReference) {
  Rng rng(0xd397'0003);
  std::vector<std::uint32_t> palette = {0, kMax, 0x40000000u, 0x80000000u, 0xC0000000u};
  const Texture depth = Texture::make_depth_2d(depth_chain(rng, 32, 16, palette));
  TexImage colour;
  colour.width = colour.height = 8;
  for (int i = 0; i < 64; ++i) colour.texels.push_back({static_cast<std::uint8_t>(rng.next()), static_cast<std::uint8_t>(rng.next()), 200, 255});
  const Texture rgba = Texture::make_2d(BaseFormat::Rgba, {colour});
  constexpr int kSide = 48;
  long draws = 0, mismatched = 0, covered = 0;
  for (int trial = 0; trial < 24; ++trial) {
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int t = 0; t < 6; ++t) {
      for (int k = 0; k < 3; ++k) {
        const float w = rng.range(0.5, 2.5);
        v.positions.push_back({rng.range(-1.2, 1.2) * w, rng.range(-1.2, 1.2) * w, rng.range(-0.9, 0.9) * w, w});
        const float q = rng.range(0.5, 2.0);
        v.texcoords[0].push_back({rng.range(-0.5, 1.5) * q, rng.range(-0.5, 1.5) * q, rng.range(-0.2, 1.2) * q, q});
        v.texcoords[1].push_back({rng.range(-1, 2), rng.range(-1, 2), 0, 1});
        v.colors.push_back({rng.range(0, 1), rng.range(0, 1), rng.range(0, 1), 1});
        idx.push_back(static_cast<std::uint32_t>(idx.size()));
      }
    }
    DrawState s;
    s.textures[0] = &depth;
    s.samplers[0] = random_sampler(rng, depth.level_count());
    s.samplers[0].base_level = 0;
    s.samplers[0].max_level = 1000;
    s.fragment.units[0].enabled = true;
    s.fragment.units[0].env.mode = rng.chance(50) ? TexEnvMode::Modulate : TexEnvMode::Replace;
    s.textures[1] = &rgba;
    s.fragment.units[1].enabled = rng.chance(50);
    s.fragment.units[1].env.mode = TexEnvMode::Add;
    Framebuffer want(kSide, kSide);
    want.clear_color({0, 0, 0, 0});
    draw_reference(want, v, idx, s);
    for (const Rgba8 c : want.color()) covered += c != Rgba8{0, 0, 0, 0};
    for (Isa isa : kIsas) {
      if (!isa_supported(isa)) continue;
      for (int threads : {1, 3}) {
        Framebuffer got(kSide, kSide);
        got.clear_color({0, 0, 0, 0});
        DrawOptions o;
        o.isa = isa;
        o.threads = threads;
        draw(got, v, idx, s, o);
        ++draws;
        if (!(got == want)) ++mismatched;
      }
    }
  }
  EXPECT_EQ(mismatched, 0) << "of " << draws;
  EXPECT_GT(covered, 24 * kSide * kSide / 8);
  std::printf("depth texture draws: %ld, %ld differ from draw_reference(); %ld coloured reference pixels\n", draws, mismatched, covered);
}

}  // namespace
}  // namespace ffr
