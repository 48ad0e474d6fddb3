// tests/raster_texture_border_test.cpp — texture borders (GL 1.5 §3.8.1 border width 1, §3.8.8):
// levels that carry their border texels, for 1D, 2D, cube-map and 3D textures.
//   * sample() and sample_span() equal ref::sample_texture() (which reads every texel, inside
//     too, from the bordered image GL specified) on random bordered textures under every filter,
//     wrap and format, with random coordinates and derivatives;
//   * what the border means: a border whose texels all equal TEXTURE_BORDER_COLOR gives exactly
//     the borderless texture's results, whatever the wrap; REPEAT and CLAMP_TO_EDGE never read
//     the border; GL_CLAMP's LINEAR lookup at s = 0 is the mean of texel 0 and border texel −1,
//     written here from eq. 3.19; CLAMP_TO_BORDER's NEAREST lookups beyond the edge read the
//     border texel of that row;
//   * generated mipmaps: the interior is the borderless chain's, each border texel the mean the
//     declared rule gives, corners kept;
//   * validation: wrong sizes, axes and mixed borders (incomplete).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "raster/texture.h"
#include "raster/texture_ref.h"
#include "tests/random_case.h"

namespace ffr {
namespace {

using gen::Rng;

constexpr Filter kFilters[] = {Filter::Nearest, Filter::Linear, Filter::NearestMipmapNearest, Filter::LinearMipmapNearest,
                               Filter::NearestMipmapLinear, Filter::LinearMipmapLinear};
constexpr Wrap kWraps[] = {Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirroredRepeat};

Rgba8 color(Rng& rng) { return {rng.byte(), rng.byte(), rng.byte(), rng.byte()}; }

// The image GL is given for a level of interior w × h × d with a border on `axes` axes:
// (w + 2) × (h + 2 or 1) × (d + 2 or 1) texels.
std::size_t bordered_count(int w, int h, int d, int axes) {
  return static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(axes >= 2 ? h + 2 : 1) * static_cast<std::size_t>(axes == 3 ? d + 2 : 1);
}

TexImage random_bordered(Rng& rng, int w, int h, int d, int axes) {
  std::vector<Rgba8> image(bordered_count(w, h, d, axes));
  const bool few = rng.chance(30);  // few distinct values: ties in the filters
  const Rgba8 a = color(rng), b = color(rng);
  for (Rgba8& c : image) c = few ? (rng.chance(50) ? a : b) : color(rng);
  return TexImage::from_bordered(w, h, d, axes, std::move(image));
}

// Every level of a chain from a bordered base: generated, or random levels of the halved sizes.
std::vector<TexImage> bordered_chain(Rng& rng, int w, int h, int d, int axes, TextureTarget target) {
  std::vector<TexImage> levels{random_bordered(rng, w, h, d, axes)};
  if (rng.chance(50)) {
    Texture t = target == TextureTarget::Texture3D ? Texture::make_3d(BaseFormat::Rgba, levels)
                : target == TextureTarget::Texture1D ? Texture::make_1d(BaseFormat::Rgba, levels)
                                                     : Texture::make_2d(BaseFormat::Rgba, levels);
    t.generate_mipmaps();
    levels.clear();
    for (int i = 0; i < t.level_count(); ++i) levels.push_back(t.level(i));
    return levels;
  }
  while (w > 1 || h > 1 || d > 1) {
    w = std::max(1, w / 2), h = std::max(1, h / 2), d = std::max(1, d / 2);
    levels.push_back(random_bordered(rng, w, h, d, axes));
  }
  return levels;
}

float coord(Rng& rng, int n) {
  switch (rng.below(4)) {
    case 0: return static_cast<float>(rng.below(8 * n + 9) - 2 * n - 4) / static_cast<float>(2 * n);  // centres and edges
    case 1: return static_cast<float>(rng.below(6 * 256 * n + 1) - 2 * 256 * n) / static_cast<float>(256 * n);
    default: return rng.f(-1.5, 2.5);
  }
}
float derivative(Rng& rng, int n) {
  if (rng.chance(20)) return 0.0f;
  return static_cast<float>(std::exp2(rng.unit() * 7.0 - 3.0) / n) * (rng.chance(50) ? -1.0f : 1.0f);
}

SamplerState sampler(Rng& rng) {
  SamplerState s;
  s.min_filter = kFilters[rng.below(6)];
  s.mag_filter = rng.chance(50) ? Filter::Nearest : Filter::Linear;
  s.wrap_s = kWraps[rng.below(5)], s.wrap_t = kWraps[rng.below(5)], s.wrap_r = kWraps[rng.below(5)];
  // GL_CLAMP and CLAMP_TO_BORDER are where borders are read: give them most of the cases.
  if (rng.chance(60)) s.wrap_s = rng.chance(50) ? Wrap::Clamp : Wrap::ClampToBorder;
  if (rng.chance(60)) s.wrap_t = rng.chance(50) ? Wrap::Clamp : Wrap::ClampToBorder;
  if (rng.chance(60)) s.wrap_r = rng.chance(50) ? Wrap::Clamp : Wrap::ClampToBorder;
  s.border_color = color(rng);
  return s;
}

std::string str(Rgba8 c) {
  return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," + std::to_string(c.a) + ")";
}

struct Counts {
  long samples = 0, mismatches = 0;
};

void compare(const Texture& tex, const SamplerState& s, const std::vector<TexCoord>& tcs, Counts& n, const std::string& what) {
  std::vector<Rgba8> span(tcs.size());
  sample_span(tex, s, tcs.data(), tcs.size(), span.data());
  for (std::size_t i = 0; i < tcs.size(); ++i) {
    const Rgba8 want = ref::sample_texture(tex, s, tcs[i]);
    const Rgba8 got = sample(tex, s, tcs[i]);
    ++n.samples;
    if (got != want || span[i] != got)
      if (++n.mismatches <= 5)
        ADD_FAILURE() << what << " min " << static_cast<int>(s.min_filter) << " mag " << static_cast<int>(s.mag_filter) << " wrap "
                      << static_cast<int>(s.wrap_s) << static_cast<int>(s.wrap_t) << static_cast<int>(s.wrap_r) << " tc (" << tcs[i].s
                      << ", " << tcs[i].t << ", " << tcs[i].r << "): reference " << str(want) << " sample " << str(got) << " span "
                      << str(span[i]);
  }
}

TEST(TextureBorder, FastPathEqualsReference) {
  Rng rng(0xb0d3);
  Counts n;
  long bordered_reads = 0;
  for (int c = 0; c < 1200; ++c) {
    const int kind = c % 4;  // 1D, 2D, cube, 3D
    const int w = 1 + rng.below(kind == 3 ? 5 : 9), h = kind == 0 ? 1 : (kind == 2 ? w : 1 + rng.below(kind == 3 ? 5 : 9));
    const int d = kind == 3 ? 1 + rng.below(5) : 1;
    Texture tex;
    std::string what;
    if (kind == 0) tex = Texture::make_1d(BaseFormat::Rgba, bordered_chain(rng, w, 1, 1, 1, TextureTarget::Texture1D)), what = "1d";
    if (kind == 1) tex = Texture::make_2d(BaseFormat::Rgba, bordered_chain(rng, w, h, 1, 2, TextureTarget::Texture2D)), what = "2d";
    if (kind == 3) tex = Texture::make_3d(BaseFormat::Rgba, bordered_chain(rng, w, h, d, 3, TextureTarget::Texture3D)), what = "3d";
    if (kind == 2) {
      std::array<std::vector<TexImage>, 6> faces;
      for (auto& f : faces) f = bordered_chain(rng, w, w, 1, 2, TextureTarget::Texture2D);
      tex = Texture::make_cube(BaseFormat::Rgba, std::move(faces));
      what = "cube";
    }
    what += " " + std::to_string(w) + "x" + std::to_string(h) + "x" + std::to_string(d);
    const SamplerState s = sampler(rng);
    if (!tex.complete(s)) continue;
    std::vector<TexCoord> tcs(64);
    for (TexCoord& tc : tcs) {
      if (kind == 2) {
        tc.s = rng.f(-2, 2), tc.t = rng.f(-2, 2), tc.r = rng.f(-2, 2);
      } else {
        tc.s = coord(rng, w), tc.t = coord(rng, h), tc.r = coord(rng, d);
      }
      tc.dsdx = derivative(rng, w), tc.dtdx = derivative(rng, h), tc.drdx = derivative(rng, d);
      tc.dsdy = derivative(rng, w), tc.dtdy = derivative(rng, h), tc.drdy = derivative(rng, d);
      bordered_reads += (s.wrap_s == Wrap::Clamp || s.wrap_s == Wrap::ClampToBorder) && (tc.s * static_cast<float>(2 * w) < 1.0f || (1.0f - tc.s) * static_cast<float>(2 * w) < 1.0f);
    }
    compare(tex, s, tcs, n, what);
  }
  EXPECT_EQ(n.mismatches, 0) << "of " << n.samples;
  EXPECT_GT(n.samples, 50000);
  EXPECT_GT(bordered_reads, 10000);
  std::printf("bordered textures: %ld samples, %ld with s in the border's reach\n", n.samples, bordered_reads);
}

// A border of TEXTURE_BORDER_COLOR texels is the borderless texture: every result equal.
TEST(TextureBorder, BorderOfTheBorderColourIsTheBorderlessTexture) {
  Rng rng(0xc010);
  long samples = 0, differ = 0;
  for (int c = 0; c < 400; ++c) {
    const bool three = c % 2 == 1;
    const int w = 1 + rng.below(7), h = 1 + rng.below(7), d = three ? 1 + rng.below(4) : 1;
    SamplerState s = sampler(rng);
    s.min_filter = rng.chance(50) ? Filter::Linear : Filter::Nearest;
    TexImage plain{w, h, {}, d};
    plain.texels.resize(static_cast<std::size_t>(w * h * d));
    for (Rgba8& t : plain.texels) t = color(rng);
    std::vector<Rgba8> image(bordered_count(w, h, d, three ? 3 : 2), s.border_color);
    TexImage bordered = TexImage::from_bordered(w, h, d, three ? 3 : 2, image);
    for (int z = 0; z < d; ++z)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) bordered.set(x, y, z, plain.at(x, y, z));
    ASSERT_EQ(bordered.texels, plain.texels);
    const Texture a = three ? Texture::make_3d(BaseFormat::Rgba, {plain}) : Texture::make_2d(BaseFormat::Rgba, {plain});
    const Texture b = three ? Texture::make_3d(BaseFormat::Rgba, {bordered}) : Texture::make_2d(BaseFormat::Rgba, {bordered});
    for (int k = 0; k < 64; ++k) {
      TexCoord tc;
      tc.s = coord(rng, w), tc.t = coord(rng, h), tc.r = coord(rng, d);
      ++samples;
      differ += sample(a, s, tc) != sample(b, s, tc);
    }
  }
  EXPECT_EQ(differ, 0) << "of " << samples;
}

// REPEAT, MIRRORED_REPEAT and CLAMP_TO_EDGE never read the border: any border texels give the
// borderless results.
TEST(TextureBorder, RepeatAndClampToEdgeNeverReadTheBorder) {
  Rng rng(0x4e9e);
  long differ = 0;
  for (int c = 0; c < 300; ++c) {
    const int w = 1 + rng.below(8), h = 1 + rng.below(8);
    const TexImage b = random_bordered(rng, w, h, 1, 2);
    TexImage plain{w, h, b.texels};
    SamplerState s;
    const Wrap never[] = {Wrap::Repeat, Wrap::MirroredRepeat, Wrap::ClampToEdge};
    s.wrap_s = never[rng.below(3)], s.wrap_t = never[rng.below(3)];
    s.min_filter = rng.chance(50) ? Filter::Linear : Filter::Nearest;
    s.mag_filter = s.min_filter;
    s.border_color = color(rng);
    const Texture tb = Texture::make_2d(BaseFormat::Rgba, {b}), tp = Texture::make_2d(BaseFormat::Rgba, {plain});
    for (int k = 0; k < 64; ++k) {
      TexCoord tc;
      tc.s = coord(rng, w), tc.t = coord(rng, h);
      differ += sample(tb, s, tc) != sample(tp, s, tc);
    }
  }
  EXPECT_EQ(differ, 0);
}

// GL_CLAMP, LINEAR, s = 0 on a 4-texel 1D level: u = 0, i0 = ⌊u − 1/2⌋ = −1, i1 = 0, α = 1/2
// (eq. 3.19–3.20), so the texel is (τ_−1 + τ_0)/2 rounded to even; beyond s = 1 likewise
// (τ_3 + τ_4)/2. With CLAMP_TO_BORDER and NEAREST, s < 0 reads τ_−1 and s > 1 reads τ_4 alone.
TEST(TextureBorder, ClampReadsTheBorderTexels) {
  std::vector<Rgba8> row = {{10, 0, 0, 255}, {21, 0, 0, 255}, {30, 0, 0, 255}, {40, 0, 0, 255}, {50, 0, 0, 255}, {61, 0, 0, 255}};
  const Texture t = Texture::make_1d(BaseFormat::Rgba, {TexImage::from_bordered(4, 1, 1, 1, row)});
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Linear;
  s.wrap_s = Wrap::Clamp;
  s.border_color = {200, 200, 200, 200};
  TexCoord tc;
  tc.s = 0.0f;
  EXPECT_EQ(sample(t, s, tc).r, 16);  // (10 + 21)/2 = 15.5: ties to even
  tc.s = -3.0f;
  EXPECT_EQ(sample(t, s, tc).r, 16);  // clamped to 0 first
  tc.s = 1.0f;
  EXPECT_EQ(sample(t, s, tc).r, 56);  // (50 + 61)/2 = 55.5
  tc.s = 0.125f;                      // texel 0's centre
  EXPECT_EQ(sample(t, s, tc).r, 21);
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.wrap_s = Wrap::ClampToBorder;
  tc.s = -0.01f;
  EXPECT_EQ(sample(t, s, tc).r, 10);
  tc.s = 1.01f;
  EXPECT_EQ(sample(t, s, tc).r, 61);
  tc.s = 1.0f;  // eq. 3.17: s = 1 is texel N − 1
  EXPECT_EQ(sample(t, s, tc).r, 50);
  // Two texels beyond the edge there is no texel: TEXTURE_BORDER_COLOR (only CLAMP_TO_BORDER's
  // LINEAR weight-0 neighbour gets there, so check the accessor itself).
  EXPECT_EQ(t.level(0).outside(5, 0, 0, s.border_color), s.border_color);
  EXPECT_EQ(t.level(0).outside(-2, 0, 0, s.border_color), s.border_color);
  EXPECT_EQ(t.level(0).outside(4, 0, 0, s.border_color).r, 61);
}

// 2D: the corner texel (−1, −1) under CLAMP_TO_BORDER, NEAREST; a row's own border texel
// under GL_CLAMP LINEAR at t on a texel centre.
TEST(TextureBorder, CornersAndEdgesOfA2DLevel) {
  std::vector<Rgba8> image(4 * 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) image[static_cast<std::size_t>(y * 4 + x)] = {static_cast<std::uint8_t>(10 * x + 100 * (y > 0) + 40 * y), 0, 0, 0};
  const Texture t = Texture::make_2d(BaseFormat::Rgba, {TexImage::from_bordered(2, 2, 1, 2, image)});
  EXPECT_EQ(t.level(0).at(0, 0).r, image[5].r);
  SamplerState s;
  s.min_filter = s.mag_filter = Filter::Nearest;
  s.wrap_s = s.wrap_t = Wrap::ClampToBorder;
  TexCoord tc;
  tc.s = -0.1f, tc.t = -0.1f;
  EXPECT_EQ(sample(t, s, tc).r, image[0].r);
  tc.s = 1.1f, tc.t = 1.1f;
  EXPECT_EQ(sample(t, s, tc).r, image[15].r);
  tc.s = 1.1f, tc.t = 0.25f;  // row 0 of the interior = row 1 of the image, border column 3
  EXPECT_EQ(sample(t, s, tc).r, image[7].r);
  s.min_filter = s.mag_filter = Filter::Linear;
  s.wrap_s = s.wrap_t = Wrap::Clamp;
  tc.s = 0.0f, tc.t = 0.25f;  // α = 1/2 between border column −1 and column 0, β = 0 on row 0
  const int want = (image[4].r + image[5].r + 1) / 2 + (((image[4].r + image[5].r) & 3) == 1 ? -1 : 0);
  EXPECT_EQ(sample(t, s, tc).r, want);
}

// GENERATE_MIPMAP on a bordered level: the interior of every level is the borderless chain's,
// and each border texel is the mean of the rule in raster/README.md, checked here against a
// direct evaluation on the bordered image.
TEST(TextureBorder, GeneratedMipmapsKeepTheInteriorAndAverageTheBorder) {
  Rng rng(0x313a);
  for (int c = 0; c < 40; ++c) {
    const int w = 1 + rng.below(13), h = 1 + rng.below(13);
    const TexImage base = random_bordered(rng, w, h, 1, 2);
    Texture tb = Texture::make_2d(BaseFormat::Rgba, {base});
    Texture tp = Texture::make_2d(BaseFormat::Rgba, {TexImage{w, h, base.texels}});
    tb.generate_mipmaps();
    tp.generate_mipmaps();
    ASSERT_EQ(tb.level_count(), tp.level_count());
    for (int l = 1; l < tb.level_count(); ++l) {
      const TexImage& src = tb.level(l - 1);
      const TexImage& dst = tb.level(l);
      ASSERT_EQ(dst.texels, tp.level(l).texels) << "level " << l;
      ASSERT_EQ(dst.border_axes, 2);
      const std::vector<Rgba8> full = dst.with_border(), from = src.with_border();
      const int fw = src.width + 2;
      auto at = [&](int x, int y) { return from[static_cast<std::size_t>((y + 1) * fw + x + 1)]; };
      // Source indices along one axis of destination index x (dst size n, src size m).
      auto pick = [](int x, int n, int m, int k) { return x < 0 ? -1 : x >= n ? m : m == 1 ? 0 : 2 * x + k; };
      for (int y = -1; y <= dst.height; ++y)
        for (int x = -1; x <= dst.width; ++x) {
          int sum = 0;
          for (int k = 0; k < 4; ++k) sum += at(pick(x, dst.width, src.width, k & 1), pick(y, dst.height, src.height, k >> 1)).g;
          const int floor = sum / 4, rest = sum % 4;
          const int want = rest > 2 || (rest == 2 && (floor & 1)) ? floor + 1 : floor;
          ASSERT_EQ(full[static_cast<std::size_t>((y + 1) * (dst.width + 2) + x + 1)].g, want) << x << "," << y << " level " << l;
        }
      // Corners are copied.
      EXPECT_EQ(full.front(), from.front());
      EXPECT_EQ(full.back(), from.back());
    }
  }
}

// Depth levels with a border: the border's depths are read where a colour level's border
// texels are (raw depth, and compared with r under every function), fast == reference.
TEST(TextureBorder, DepthLevelsFastPathEqualsReference) {
  Rng rng(0xde9b);
  Counts n;
  constexpr CompareFunc kFuncs[] = {CompareFunc::Never, CompareFunc::Less, CompareFunc::Equal, CompareFunc::Lequal,
                                    CompareFunc::Greater, CompareFunc::Notequal, CompareFunc::Gequal, CompareFunc::Always};
  for (int c = 0; c < 600; ++c) {
    const bool one_d = c % 2 == 0;
    const int w = 1 + rng.below(9), h = one_d ? 1 : 1 + rng.below(9), axes = one_d ? 1 : 2;
    std::vector<std::uint32_t> image(bordered_count(w, h, 1, axes));
    for (std::uint32_t& d : image) d = rng.chance(20) ? 0x80000000u : static_cast<std::uint32_t>(rng.bits());
    std::vector<TexImage> levels{TexImage::from_bordered_depth(w, h, axes, image)};
    Texture tex = one_d ? Texture::make_depth_1d(levels) : Texture::make_depth_2d(levels);
    if (rng.chance(50)) tex.generate_mipmaps();
    SamplerState s = sampler(rng);
    s.compare = rng.chance(60);
    s.compare_func = kFuncs[rng.below(8)];
    s.border_depth = static_cast<std::uint32_t>(rng.bits());
    if (!tex.complete(s)) continue;
    std::vector<TexCoord> tcs(64);
    for (TexCoord& tc : tcs) {
      tc.s = coord(rng, w), tc.t = coord(rng, h), tc.r = rng.chance(20) ? 0.5f : rng.f(-0.2, 1.2);
      tc.dsdx = derivative(rng, w), tc.dtdx = derivative(rng, h), tc.dsdy = derivative(rng, w), tc.dtdy = derivative(rng, h);
    }
    compare(tex, s, tcs, n, one_d ? "depth 1d" : "depth 2d");
  }
  EXPECT_EQ(n.mismatches, 0) << "of " << n.samples;
  EXPECT_GT(n.samples, 20000);
}

TEST(TextureBorder, ValidationAndCompleteness) {
  std::vector<Rgba8> nine(9);
  EXPECT_THROW(TexImage::from_bordered(2, 2, 1, 2, nine), std::invalid_argument);  // needs 16
  EXPECT_THROW(TexImage::from_bordered(2, 2, 1, 1, nine), std::invalid_argument);  // 1D of height 2
  EXPECT_THROW(TexImage::from_bordered(0, 1, 1, 1, {{}, {}}), std::invalid_argument);
  const TexImage b1 = TexImage::from_bordered(3, 1, 1, 1, std::vector<Rgba8>(5));
  const TexImage b2 = TexImage::from_bordered(1, 1, 1, 2, nine);
  EXPECT_THROW(Texture::make_2d(BaseFormat::Rgba, {b1}), std::invalid_argument);  // a 1D border on a 2D level
  EXPECT_THROW(Texture::make_1d(BaseFormat::Rgba, {b2}), std::invalid_argument);
  EXPECT_THROW(Texture::make_3d(BaseFormat::Rgba, {b2}), std::invalid_argument);
  TexImage broken = b2;
  broken.bordered.pop_back();
  EXPECT_THROW(Texture::make_2d(BaseFormat::Rgba, {broken}), std::invalid_argument);
  // A chain whose levels do not all have the border is mipmap incomplete (§3.8.10).
  const TexImage top = TexImage::from_bordered(2, 2, 1, 2, std::vector<Rgba8>(16));
  const Texture mixed = Texture::make_2d(BaseFormat::Rgba, {top, TexImage{1, 1, {Rgba8{}}}});
  SamplerState s;
  EXPECT_FALSE(mixed.complete(s));
  s.min_filter = Filter::Linear;
  EXPECT_TRUE(mixed.complete(s));
  std::array<std::vector<TexImage>, 6> faces;
  for (auto& f : faces) f = {b2};
  faces[3] = {TexImage{1, 1, {Rgba8{}}}};
  EXPECT_FALSE(Texture::make_cube(BaseFormat::Rgba, faces).complete(s));
}

}  // namespace
}  // namespace ffr
