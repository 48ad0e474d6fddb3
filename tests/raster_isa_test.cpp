// tests/raster_isa_test.cpp — every compiled instruction-set path of the chunk shader and its
// kernels (raster/span_kernels.h: SSE2, AVX2, AVX-512, each the CPU supports) against the
// general code and the reference path. Requirement: identical bytes, no tolerance.
//   1. The texel-fetch kernels (single and pair) against sample() on seeded random power-of-two
//      levels and coordinates (texel centres and edges, negative, large, near the kernels' range
//      limit); the trilinear kernel (single and pair) against project_texcoord() + sample().
//      The kernels are compiled into this test once more per ISA (raster_isa_probe.h).
//   2. draw() with DrawOptions::isa forced against draw_reference() on seeded random corpora
//      (tests/random_case.h) whose samplers are turned into the kernels' cases (REPEAT,
//      MIN = MAG), and on the canonical benchmark states (bench/canonical.h) at 240x135.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <cstring>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "bench/canonical.h"
#include "random_case.h"
#include "raster/interpolate.h"
#include "raster/plan.h"
#include "raster/span_kernels.h"
#include "raster_isa_probe.h"

namespace ffr {
namespace probe_sse2 { extern const IsaProbe kProbe; }
namespace probe_avx2 { extern const IsaProbe kProbe; }
namespace probe_avx512 { extern const IsaProbe kProbe; }

const IsaProbe* isa_probe(Isa isa) {
  if (isa == Isa::Auto) isa = auto_isa();
  if (!isa_supported(isa)) return nullptr;
  switch (isa) {
    case Isa::Avx512: return &probe_avx512::kProbe;
    case Isa::Avx2: return &probe_avx2::kProbe;
    default: return &probe_sse2::kProbe;
  }
}

}  // namespace ffr

namespace {

using namespace ffr;

std::vector<Isa> supported_isas() {
  std::vector<Isa> v;
  for (Isa isa : kIsas)
    if (chunk_shader(isa)) v.push_back(isa);
  return v;
}

TEST(RasterIsa, BaselineAlwaysRuns) {
  ASSERT_NE(chunk_shader(Isa::Sse2), nullptr);
  ASSERT_NE(chunk_shader(Isa::Auto), nullptr);
  for (Isa isa : kIsas) EXPECT_EQ(chunk_shader(isa) != nullptr, isa_probe(isa) != nullptr) << name(isa);
  std::printf("span kernels on this CPU:");
  for (Isa isa : supported_isas()) std::printf(" %s", name(isa));
  std::printf(" (auto: %s)\n", name(auto_isa()));
}

float random_coord(std::mt19937_64& rng, int n) {
  std::uniform_int_distribution<int> kind(0, 9);
  std::uniform_real_distribution<float> u(-8.0f, 8.0f);
  switch (kind(rng)) {
    case 0: return static_cast<float>(std::uniform_int_distribution<int>(-4 * n, 4 * n)(rng)) / static_cast<float>(n);  // texel edge
    case 1: return (static_cast<float>(std::uniform_int_distribution<int>(-4 * n, 4 * n)(rng)) + 0.5f) / static_cast<float>(n);
    case 2: return static_cast<float>(std::uniform_int_distribution<int>(-512 * n, 512 * n)(rng)) / (256.0f * static_cast<float>(n));
    case 3: return std::nextafter(static_cast<float>(std::uniform_int_distribution<int>(-3, 3)(rng)), u(rng));
    case 4: return u(rng) * 1000.0f;
    case 5: return std::ldexp(u(rng), -30);
    default: return u(rng);
  }
}

// The kernels' clamp of a texture coordinate (NaN -> 0, ±2^24, to float; clamped after the
// narrowing) against interpolate.h tex_value(), through eval_st() with s = l1 exactly: random
// doubles of every exponent and sign, and the edges — ±2^24 and their neighbours, the halfway
// points around them, FLT_MAX and the double that rounds up to infinity, infinities, NaN, zeros,
// subnormals.
TEST(RasterIsa, ClampMatchesTexValue) {
  std::mt19937_64 rng(20261213);
  std::vector<double> v;
  for (double e : {16777216.0, 16777217.0, 16777215.0, 16777216.5, 16777215.5, 33554432.0, 8388608.0, 1.0, 0.5,
                   static_cast<double>(std::numeric_limits<float>::max()), 3.4028235677973366e38, 3.4028235677973362e38, 1e300,
                   std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min(), 1e-310, 0.0}) {
    for (double x : {e, std::nextafter(e, 0.0), std::nextafter(e, 1e308)}) {
      v.push_back(x);
      v.push_back(-x);
    }
  }
  v.push_back(std::numeric_limits<double>::quiet_NaN());
  v.push_back(-std::numeric_limits<double>::quiet_NaN());
  while (v.size() < (std::size_t{1} << 20)) {
    // Any sign, exponent and mantissa: NaNs and infinities included.
    const std::uint64_t bits = rng();
    v.push_back(rng() % 4 == 0 ? std::bit_cast<double>(bits)
                               : std::ldexp(std::uniform_real_distribution<double>(-2.0, 2.0)(rng), std::uniform_int_distribution<int>(-30, 30)(rng)));
  }
  const Plane p[2] = {{0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};  // s = (0 + l1·1) + l2·0, t = (0 + l1·0) + l2·1
  const double zero[kMaxKernelSpan] = {};
  for (Isa isa : supported_isas()) {
    const IsaProbe& k = *isa_probe(isa);
    std::size_t bad = 0;
    for (std::size_t at = 0; at < v.size(); at += kMaxKernelSpan) {
      const int n = static_cast<int>(std::min<std::size_t>(kMaxKernelSpan, v.size() - at));
      float s[kMaxKernelSpan], t[kMaxKernelSpan];
      k.eval_st(p, 1.0, v.data() + at, zero, n, s, t);
      for (int i = 0; i < n; ++i) {
        const double x = v[at + static_cast<std::size_t>(i)];
        const float want = tex_value((0.0 + x * 1.0) + 0.0 * 0.0);
        if (std::bit_cast<std::uint32_t>(s[i]) != std::bit_cast<std::uint32_t>(want) || std::bit_cast<std::uint32_t>(t[i]) != 0u) {
          if (++bad <= 5) ADD_FAILURE() << name(isa) << ": x = " << x << " gives " << s[i] << ", tex_value " << want;
        }
      }
    }
    EXPECT_EQ(bad, 0u) << name(isa);
  }
}

TEST(RasterIsa, TexelFetchKernelsEqualSample) {
  std::mt19937_64 rng(20240605);
  std::size_t samples = 0, fallbacks = 0;
  for (int k = 0; k < 120; ++k) {
    const int wl = std::uniform_int_distribution<int>(0, 8)(rng), hl = std::uniform_int_distribution<int>(0, 8)(rng);
    TexImage img;
    img.width = 1 << wl;
    img.height = 1 << hl;
    img.texels.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
    for (auto& t : img.texels) {
      const std::uint64_t v = rng();
      t = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 24)};
    }
    const Texture tex = Texture::make_2d(BaseFormat::Rgba, {img});
    const RepeatPotLevel lvl{tex.packed(), wl, hl};
    // A second texture of the same size for the pair kernels.
    TexImage img2 = img;
    for (auto& t : img2.texels) t = {static_cast<std::uint8_t>(t.g ^ 0x5a), static_cast<std::uint8_t>(rng()), t.r, static_cast<std::uint8_t>(t.a + 77)};
    const Texture tex2 = Texture::make_2d(BaseFormat::Rgba, {img2});
    const RepeatPotLevel lvl2{tex2.packed(), wl, hl};
    for (const bool linear : {true, false}) {
      SamplerState smp;
      smp.min_filter = smp.mag_filter = linear ? Filter::Linear : Filter::Nearest;
      for (int chunk = 0; chunk < 40; ++chunk) {
        const int n = std::uniform_int_distribution<int>(1, 64)(rng);
        float s[64], t[64];
        for (int i = 0; i < n; ++i) s[i] = random_coord(rng, img.width), t[i] = random_coord(rng, img.height);
        if (chunk == 0) s[0] = std::ldexp(1.0f, 22 - wl - (linear ? 8 : 0)) * 0.999f;  // just inside the limit
        Rgba8 expect[64], expect2[64];
        for (int i = 0; i < n; ++i) {
          TexCoord tc;
          tc.s = s[i];
          tc.t = t[i];
          expect[i] = sample(tex, smp, tc);
          expect2[i] = sample(tex2, smp, tc);
        }
        for (Isa isa : supported_isas()) {
          const IsaProbe& kern = *isa_probe(isa);
          Rgba8 got[64];
          const bool done = linear ? kern.sample_linear(lvl, s, t, n, got) : kern.sample_nearest(lvl, s, t, n, got);
          if (!done) {
            ++fallbacks;
            continue;
          }
          Rgba8 pair_a[64], pair_b[64];
          ASSERT_TRUE(linear ? kern.sample_linear2(lvl, lvl2, s, t, n, pair_a, pair_b) : kern.sample_nearest2(lvl, lvl2, s, t, n, pair_a, pair_b));
          for (int i = 0; i < n; ++i) {
            ASSERT_EQ(pair_a[i], expect[i]) << name(isa) << " pair kernel, first texture, fragment " << i;
            ASSERT_EQ(pair_b[i], expect2[i]) << name(isa) << " pair kernel, second texture, fragment " << i;
          }
          samples += static_cast<std::size_t>(n);
          for (int i = 0; i < n; ++i)
            ASSERT_EQ(got[i], expect[i]) << name(isa) << (linear ? " LINEAR " : " NEAREST ") << img.width << "x" << img.height << " s=" << s[i]
                                         << " t=" << t[i] << ": got (" << int(got[i].r) << "," << int(got[i].g) << "," << int(got[i].b) << ","
                                         << int(got[i].a) << ") expected (" << int(expect[i].r) << "," << int(expect[i].g) << ","
                                         << int(expect[i].b) << "," << int(expect[i].a) << ")";
        }
      }
    }
  }
  std::printf("%zu kernel samples equal sample(), %zu chunks out of the kernels' range\n", samples, fallbacks);
  EXPECT_GT(samples, 200000u);
}

// The trilinear kernel (LINEAR_MIPMAP_LINEAR / LINEAR, REPEAT, packed POT chain) against
// interpolate.h's project_texcoord() + sample() — what the general path computes — on random
// chains (generated or supplied levels), LOD parameters, s/t/q planes, gradients spanning
// magnification to strong minification, and weights.
TEST(RasterIsa, TrilinearKernelEqualsSample) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto ru = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  std::size_t samples = 0, fallbacks = 0, two_level = 0;
  for (int k = 0; k < 150; ++k) {
    const int wl = std::uniform_int_distribution<int>(0, 8)(rng), hl = std::uniform_int_distribution<int>(0, 8)(rng);
    const bool generate = k % 3 != 0;
    // Two textures of one layout and different texels: the pair kernel reads both.
    auto make = [&] {
      std::vector<TexImage> levels;
      for (int d = 0; d <= std::max(wl, hl); ++d) {
        TexImage img;
        img.width = 1 << std::max(0, wl - d);
        img.height = 1 << std::max(0, hl - d);
        img.texels.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
        for (auto& t : img.texels) {
          const std::uint64_t v = rng();
          t = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 24)};
        }
        levels.push_back(std::move(img));
        if (generate) break;
      }
      Texture t = Texture::make_2d(BaseFormat::Rgba, levels);
      if (generate) t.generate_mipmaps();
      return t;
    };
    const Texture tex = make(), tex_b = make();
    SamplerState smp;
    smp.min_filter = Filter::LinearMipmapLinear;
    smp.mag_filter = Filter::Linear;
    if (k % 2) {
      smp.lod_bias = static_cast<float>(ru(-3, 3));
      smp.min_lod = static_cast<float>(ru(-2, 3));
      smp.max_lod = static_cast<float>(ru(smp.min_lod, 9));
      smp.base_level = std::uniform_int_distribution<int>(0, std::max(wl, hl))(rng);
      smp.max_level = std::uniform_int_distribution<int>(smp.base_level, 12)(rng);
    }
    if (!tex.complete(smp)) continue;
    RepeatPotChain chain, chain_b;
    ASSERT_TRUE(repeat_pot_chain(tex, smp, chain)) << "chain " << (1 << wl) << "x" << (1 << hl);
    ASSERT_TRUE(repeat_pot_chain(tex_b, smp, chain_b));
    ASSERT_TRUE(same_layout(chain, chain_b));
    for (int chunk = 0; chunk < 30; ++chunk) {
      const int n = std::uniform_int_distribution<int>(1, 64)(rng);
      const double scale = std::ldexp(1.0, std::uniform_int_distribution<int>(-14, 4)(rng));
      // The planes s, t, r, q and their gradients.
      Plane planes[4];
      TexGradient g;
      for (int c = 0; c < 2; ++c) {
        planes[c] = {ru(-6, 6), ru(-3, 3), ru(-3, 3)};
        g.gx[c] = ru(-1, 1) * scale, g.gy[c] = ru(-1, 1) * scale;
      }
      const bool q_constant = chunk % 2 == 0;
      planes[3].a0 = ru(0.25, 4);
      planes[3].d1 = q_constant ? 0.0 : ru(-0.2, 2);
      planes[3].d2 = q_constant ? 0.0 : ru(-0.2, 2);
      g.gx[3] = ru(-1, 1) * scale * 0.1, g.gy[3] = ru(-1, 1) * scale * 0.1;
      double l1[64], l2[64], ip[64];
      for (int i = 0; i < 64; ++i) {  // the kernel reads whole vectors of 16 past n
        l1[i] = u01(rng);
        l2[i] = (1.0 - l1[i]) * u01(rng);
        ip[i] = ru(0.5, 2.0);
      }
      Rgba8 expect[64], expect_b[64];
      for (int i = 0; i < n; ++i) {
        const Weights w{l1[i], l2[i], ip[i]};
        const double iq = q_constant ? 1.0 / planes[3].a0 : 1.0 / eval(planes[3], w);
        const TexCoord tc = project_texcoord(eval(planes[0], w), eval(planes[1], w), eval(planes[2], w), iq, ip[i], g, true);
        expect[i] = sample(tex, smp, tc);
        expect_b[i] = sample(tex_b, smp, tc);
      }
      for (Isa isa : supported_isas()) {
        const IsaProbe& kern = *isa_probe(isa);
        Rgba8 got[64], got_a[64], got_b[64];
        const bool one = kern.sample_trilinear(chain, planes, g, l1, l2, ip, nullptr, n, got);
        const bool two = kern.sample_trilinear2(chain, chain_b.texels, planes, g, l1, l2, ip, nullptr, n, got_a, got_b);
        ASSERT_EQ(one, two) << name(isa);
        if (!one) {
          ++fallbacks;
          continue;
        }
        samples += static_cast<std::size_t>(n);
        for (int i = 0; i < n; ++i) {
          ASSERT_EQ(got[i], expect[i]) << name(isa) << " " << (1 << wl) << "x" << (1 << hl) << " fragment " << i << " of chunk " << chunk;
          ASSERT_EQ(got_a[i], expect[i]) << name(isa) << " pair, first, fragment " << i << " of chunk " << chunk;
          ASSERT_EQ(got_b[i], expect_b[i]) << name(isa) << " pair, second, fragment " << i << " of chunk " << chunk;
        }
      }
      if (std::abs(g.gx[0]) * (1 << wl) > 1.5) ++two_level;
    }
  }
  std::printf("%zu trilinear kernel samples equal sample(), %zu chunks out of range, %zu minified chunks\n", samples, fallbacks, two_level);
  EXPECT_GT(samples, 100000u);
  EXPECT_GT(two_level, 100u);
}

// prepare()'s span program: which units share coordinates and which pairs one kernel samples,
// decided from the draw's arrays and texture matrices (the chunk shader trusts it: a wrong
// "same coordinates" would sample one unit at the other's coordinates, which the corpus tests
// above would see; this one sees a sharing that silently stopped).
TEST(RasterIsa, SpanProgramSharesEqualCoordinates) {
  TexImage img;
  img.width = 16, img.height = 8;
  img.texels.assign(16 * 8, Rgba8{10, 20, 30, 40});
  const Texture a = Texture::make_2d(BaseFormat::Rgba, {img}), b = Texture::make_2d(BaseFormat::Rgba, {img});
  img.width = 8;
  img.texels.resize(8 * 8);
  const Texture narrow = Texture::make_2d(BaseFormat::Rgba, {img});
  const Framebuffer fb(8, 8);
  VertexArrays v;
  v.positions = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
  const std::vector<glm::vec4> uv = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
  const std::vector<std::uint32_t> idx = {0, 1, 2};
  auto program = [&](const DrawState& s, const VertexArrays& va) { return prepare(fb, va, idx, s).shade; };
  DrawState s;
  for (int u = 0; u < 3; ++u) {
    s.fragment.units[u].enabled = true;
    s.samplers[u].min_filter = s.samplers[u].mag_filter = Filter::Linear;
    s.samplers[u].wrap_s = s.samplers[u].wrap_t = Wrap::Repeat;
  }
  s.textures = {&a, &b, &narrow};
  v.texcoords[0] = v.texcoords[1] = v.texcoords[2] = uv;  // equal arrays, not one array
  ShadeState p = program(s, v);
  ASSERT_EQ(p.step_count, 3);
  EXPECT_EQ(p.steps[0].fetch, TexFetch::Linear);
  EXPECT_EQ(p.steps[0].pair, 1);  // same size, same coordinates
  EXPECT_FALSE(p.steps[0].st_held);
  EXPECT_TRUE(p.steps[1].st_held);
  EXPECT_EQ(p.steps[1].pair, -1);  // unit 2's level is narrower
  EXPECT_TRUE(p.steps[2].st_held);

  v.texcoords[1][2].x = 0.5f;  // one vertex differs
  p = program(s, v);
  EXPECT_EQ(p.steps[0].pair, -1);
  EXPECT_FALSE(p.steps[1].st_held);
  EXPECT_FALSE(p.steps[2].st_held);  // it follows unit 1, whose coordinates differ
  v.texcoords[1] = uv;
  s.texture_matrix[1] = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  p = program(s, v);
  EXPECT_EQ(p.steps[0].pair, -1);
  EXPECT_FALSE(p.steps[1].st_held);
  s.texture_matrix[1] = glm::mat4(1.0f);

  // Current texture coordinates (no arrays): equal values share.
  for (auto& t : v.texcoords) t.clear();
  s.current_texcoord[0] = s.current_texcoord[1] = {0.25f, 0.5f, 0.0f, 1.0f};
  s.current_texcoord[2] = {0.25f, 0.75f, 0.0f, 1.0f};
  p = program(s, v);
  EXPECT_EQ(p.steps[0].pair, 1);
  EXPECT_TRUE(p.steps[1].st_held);
  EXPECT_FALSE(p.steps[2].st_held);
  // An array and current values are not compared.
  v.texcoords[1] = {{0.25f, 0.5f, 0.0f, 1.0f}, {0.25f, 0.5f, 0.0f, 1.0f}, {0.25f, 0.5f, 0.0f, 1.0f}};
  p = program(s, v);
  EXPECT_EQ(p.steps[0].pair, -1);
  v.texcoords[1].clear();

  // Different fetches neither pair nor share; the General step reads 1/P.
  s.samplers[1].min_filter = Filter::Nearest;
  p = program(s, v);
  EXPECT_EQ(p.steps[1].fetch, TexFetch::General);
  EXPECT_EQ(p.steps[0].pair, -1);
  EXPECT_TRUE(p.needs_inv_p);
  s.samplers[1].mag_filter = Filter::Nearest;
  p = program(s, v);
  EXPECT_EQ(p.steps[1].fetch, TexFetch::Nearest);
  EXPECT_EQ(p.steps[0].pair, -1);
  EXPECT_TRUE(p.steps[1].st_held);  // the coordinates are still those in the scratch
  EXPECT_FALSE(p.needs_inv_p);
}

TEST(RasterIsa, RandomCorporaEqualReferenceOnEveryIsa) {
  int cases = 0, fast_units = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(7000, 2000)) {
    gen::RandomCase c = gen::random_case(seed);
    gen::Rng r(seed);
    for (gen::Pass& p : c.passes)
      for (int u = 0; u < kMaxTextureUnits; ++u) {
        SamplerState& s = p.state.samplers[u];
        s.wrap_s = s.wrap_t = Wrap::Repeat;
        s.min_filter = s.mag_filter = r.chance(50) ? Filter::Linear : Filter::Nearest;
        fast_units += p.state.fragment.units[u].enabled && p.state.textures[u] != nullptr;
      }
    gen::print_replayed(seed, c);
    Framebuffer ref(c.width, c.height);
    ref.clear_color(c.clear_color);
    ref.clear_depth(c.clear_depth);
    for (const gen::Pass& p : c.passes) draw_reference(ref, p.vertices, p.indices, p.state);
    for (Isa isa : supported_isas()) {
      Framebuffer fast(c.width, c.height);
      fast.clear_color(c.clear_color);
      fast.clear_depth(c.clear_depth);
      DrawOptions o;
      o.threads = 1;
      o.isa = isa;
      for (const gen::Pass& p : c.passes) draw(fast, p.vertices, p.indices, p.state, o);
      ASSERT_TRUE(fast == ref) << "seed " << seed << " isa " << name(isa) << " (replay it: FFRASTER_SEED=" << seed << ")";
    }
    ++cases;
  }
  std::printf("%d cases, %d units on REPEAT with MIN = MAG\n", cases, fast_units);
  if (!gen::replaying()) {
    EXPECT_GT(fast_units, 1000);
  }
}

// Bump-mapping draws as the default scene makes them: perspective meshes of small triangles
// (short spans: chunks gathered across rows), depth test, two LINEAR_MIPMAP_LINEAR units on
// REPEAT — DOT3_RGB with the primary colour, then MODULATE — whose textures have the same size
// and the same coordinates in most cases (the trilinear pair kernel) and differ otherwise;
// RGB and RGBA textures, LOD bias, a second pass at equal depth.
TEST(RasterIsa, MipmappedMeshesEqualReferenceOnEveryIsa) {
  int cases = 0, paired = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(1, 120)) {
    gen::Rng r(seed * 7919);
    const int w = r.range(24, 96), h = r.range(24, 96);
    std::vector<std::unique_ptr<Texture>> textures;
    auto texture = [&](int wl, int hl) {
      TexImage img;
      img.width = 1 << wl;
      img.height = 1 << hl;
      img.texels.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
      for (auto& t : img.texels) t = gen::random_rgba(r);
      textures.push_back(std::make_unique<Texture>(Texture::make_2d(r.chance(50) ? BaseFormat::Rgb : BaseFormat::Rgba, {img})));
      textures.back()->generate_mipmaps();
      return textures.back().get();
    };
    const int wl = r.range(1, 7), hl = r.range(1, 7);
    const bool same_size = r.chance(75), same_coords = r.chance(80);
    DrawState s;
    s.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(r.f(-0.3, 0.3), r.f(-0.3, 0.3), r.f(-3.5, -1.6)));
    s.modelview = glm::rotate(s.modelview, r.f(-1.2, 1.2), glm::normalize(glm::vec3(r.f(-1, 1), r.f(-1, 1), 0.3f)));
    s.projection = glm::perspective(r.f(0.6, 1.2), static_cast<float>(w) / static_cast<float>(h), 0.1f, 20.0f);
    s.depth.test = true;
    s.depth.func = CompareFunc::Lequal;
    s.textures[0] = texture(wl, hl);
    s.textures[1] = same_size ? texture(wl, hl) : texture(r.range(1, 7), r.range(1, 7));
    for (int u = 0; u < 2; ++u) {
      SamplerState& smp = s.samplers[u];
      smp.min_filter = Filter::LinearMipmapLinear;
      smp.mag_filter = Filter::Linear;
      smp.wrap_s = smp.wrap_t = Wrap::Repeat;
      if (r.chance(20)) smp.lod_bias = r.f(-1.5, 1.5);
      s.fragment.units[u].enabled = true;
    }
    if (r.chance(50)) s.samplers[1] = s.samplers[0];
    TexEnv& dot3 = s.fragment.units[0].env;
    dot3.mode = TexEnvMode::Combine;
    dot3.combine_rgb = CombineFunc::Dot3Rgb;
    dot3.source_rgb = {Source::Texture, Source::PrimaryColor, Source::Constant};
    gen::Pass p;
    p.state = s;
    gen::random_mesh(r, p, r.range(3, 14), 0.6, r.f(-0.4, 0.4));
    const double scale = r.uniform(0.5, 12.0);
    for (std::size_t i = 0; i < p.vertices.positions.size(); ++i) {
      const glm::vec4 pos = p.vertices.positions[i];
      // Texture coordinates that follow the surface (smooth minification across the mesh).
      const glm::vec4 tc{static_cast<float>((pos.x + 1.0) * scale), static_cast<float>((pos.y + 1.0) * scale * 0.7), 0.0f, 1.0f};
      p.vertices.texcoords[0].push_back(tc);
      p.vertices.texcoords[1].push_back(same_coords ? tc : glm::vec4{tc.y, tc.x * 1.5f, 0.0f, 1.0f});
      p.vertices.colors.push_back(gen::random_colour(r));
    }
    paired += same_size && same_coords && s.samplers[0] == s.samplers[1];
    if (gen::replaying()) {
      gen::RandomCase d;  // the case as the corpus printer sees it: the pass drawn twice
      d.width = w;
      d.height = h;
      d.clear_color = {5, 10, 15, 255};
      d.passes = {p, p};
      gen::print_replayed(seed, d);
    }
    Framebuffer ref(w, h);
    ref.clear_color({5, 10, 15, 255});
    ref.clear_depth(1.0);
    for (int k = 0; k < 2; ++k) draw_reference(ref, p.vertices, p.indices, p.state);
    for (Isa isa : supported_isas()) {
      Framebuffer fast(w, h);
      fast.clear_color({5, 10, 15, 255});
      fast.clear_depth(1.0);
      DrawOptions o;
      o.threads = 1;
      o.isa = isa;
      for (int k = 0; k < 2; ++k) draw(fast, p.vertices, p.indices, p.state, o);
      ASSERT_TRUE(fast == ref) << "seed " << seed << " isa " << name(isa) << " (replay it: FFRASTER_SEED=" << seed << ")";
    }
    ++cases;
  }
  std::printf("%d mipmapped mesh cases, %d with equal units on equal coordinates\n", cases, paired);
  if (!gen::replaying()) {
    EXPECT_GT(paired, 30);
  }
}

TEST(RasterIsa, CanonicalStatesEqualReferenceOnEveryIsa) {
  for (const char* state : bench::kStates) {
    bench::Canonical c(state);
    Framebuffer ref(240, 135);
    ref.clear_color({10, 20, 30, 40});
    for (int k = 0; k < 2; ++k) draw_reference(ref, c.vertices, c.indices, c.state);
    for (Isa isa : supported_isas()) {
      Framebuffer fast(240, 135);
      fast.clear_color({10, 20, 30, 40});
      DrawOptions o;
      o.isa = isa;
      for (int k = 0; k < 2; ++k) draw(fast, c.vertices, c.indices, c.state, o);
      EXPECT_TRUE(fast == ref) << state << " isa " << name(isa);
    }
  }
}

}  // namespace
