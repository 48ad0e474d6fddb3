// tests/mesa_raster_test.cpp — differential tests of raster/ against Mesa's llvmpipe (OSMesa).
// Coverage must be identical pixel for pixel (counted by additive blending of 1/255 per hit);
// Gouraud colour within ±1 (llvmpipe keeps the interpolated colour in float and rounds it at the
// end of a float combiner chain, we round it once to 8 bits on entry: docs/datapath.md §7); NEAREST
// texture sampling identical where the texel choice is not on a texel boundary.
// llvmpipe environment: recorded in every failure message (mesa::environment()); the suite
// sets LP_NUM_THREADS=1 only to keep the comparison cheap — coverage does not depend on it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "mesa_peer.h"
#include "raster/draw.h"

namespace {

using namespace ffr;

double percent(long part, long whole) { return 100.0 * static_cast<double>(part) / static_cast<double>(std::max(1L, whole)); }

constexpr int kSize = 256;  // power of two: window coordinates on the 1/256 grid are exact in NDC

mesa::Context& context() {
  static mesa::Context ctx = [] {
    mesa::set_threads(1);
    return mesa::Context(kSize, kSize);
  }();
  return ctx;
}

// Clip-space position (w = 1) of window position (x, y) with the full-framebuffer viewport.
glm::vec4 clip_of_window(double x, double y, double z = 0.0) {
  return {static_cast<float>(2.0 * x / kSize - 1.0), static_cast<float>(2.0 * y / kSize - 1.0), static_cast<float>(z), 1.0f};
}

DrawState counting_state() {
  DrawState s;
  BlendState& b = s.fragment.blend;
  b.enabled = true;
  b.src_rgb = b.dst_rgb = b.src_alpha = b.dst_alpha = BlendFactor::One;
  s.current_color = {1.0f / 255, 1.0f / 255, 1.0f / 255, 1.0f / 255};
  return s;
}

// The same draw through ffraster and through llvmpipe, each into a framebuffer cleared to zero.
struct Both {
  Framebuffer ours{kSize, kSize};
  std::span<const Rgba8> theirs;
};

Both draw_both(const VertexArrays& v, std::span<const std::uint32_t> idx, const DrawState& s) {
  Both b;
  b.ours.clear_color({0, 0, 0, 0});
  draw(b.ours, v, idx, s);
  mesa::Context& ctx = context();
  ctx.clear({0, 0, 0, 0});
  ctx.draw(v, idx, s);
  b.theirs = ctx.pixels();
  return b;
}

// The largest per-channel difference of two pixels.
long channel_error(Rgba8 a, Rgba8 b) {
  return std::max({std::labs(a.r - b.r), std::labs(a.g - b.g), std::labs(a.b - b.b), std::labs(a.a - b.a)});
}

// Pixel errors of frames compared for "within ±2": pixels clear in both frames are not counted.
struct WithinTwo {
  long total = 0, any = 0, beyond = 0, worst = 0;
  void add(Rgba8 a, Rgba8 b) {
    if (a == Rgba8{} && b == Rgba8{}) return;
    const long e = channel_error(a, b);
    ++total;
    any += e > 0;
    beyond += e > 2;
    worst = std::max(worst, e);
  }
};

struct Diff {
  long differ = 0, total = 0, worst = 0;
  int first_x = -1, first_y = -1;
  Rgba8 ours{}, theirs{};
};

Diff compare(const Framebuffer& fb, std::span<const Rgba8> mesa) {
  Diff d;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const Rgba8 a = fb.pixel(x, y), b = mesa[static_cast<std::size_t>(y) * kSize + x];
      ++d.total;
      const long w = channel_error(a, b);
      if (w != 0) {
        if (d.differ++ == 0) d.first_x = x, d.first_y = y, d.ours = a, d.theirs = b;
        d.worst = std::max(d.worst, w);
      }
    }
  }
  return d;
}

std::string describe(const Diff& d) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%ld of %ld pixels differ (worst %ld); first at (%d,%d): ffraster (%d,%d,%d,%d) llvmpipe (%d,%d,%d,%d); %s",
                d.differ, d.total, d.worst, d.first_x, d.first_y, d.ours.r, d.ours.g, d.ours.b, d.ours.a, d.theirs.r, d.theirs.g,
                d.theirs.b, d.theirs.a, mesa::environment().c_str());
  return buf;
}

// Random triangles with window-space vertices on the 1/256-pixel grid (exactly representable
// all the way through the viewport transform), many of them on pixel centres, in edges and
// corners shared with the previous triangle, plus slivers and off-screen parts.
// With `inside`, every vertex lies in the framebuffer; otherwise up to 40 pixels outside.
VertexArrays random_grid_triangles(std::mt19937_64& rng, int count, std::vector<std::uint32_t>& idx, bool inside = true) {
  VertexArrays v;
  const int margin = inside ? 0 : 40;
  std::uniform_int_distribution<int> coord(-margin * 256, (kSize + margin) * 256 - 1);
  std::uniform_int_distribution<int> kind(0, 9);
  auto grid = [&](int k) { return k / 256.0; };
  auto vertex = [&]() -> glm::dvec2 {
    switch (kind(rng)) {
      case 0:
      case 1: return {std::floor(grid(coord(rng))) + 0.5, std::floor(grid(coord(rng))) + 0.5};  // on a pixel centre
      case 2: return {std::floor(grid(coord(rng))), std::floor(grid(coord(rng)))};               // on a pixel corner
      default: return {grid(coord(rng)), grid(coord(rng))};
    }
  };
  glm::dvec2 prev[3];
  for (int t = 0; t < count; ++t) {
    glm::dvec2 p[3] = {vertex(), vertex(), vertex()};
    if (t > 0 && kind(rng) < 5) {  // share an edge with the previous triangle, other orientation
      p[0] = prev[1];
      p[1] = prev[0];
    }
    if (kind(rng) == 0) p[2] = p[0] + (p[1] - p[0]) * (kind(rng) / 9.0) + glm::dvec2(1.0 / 256, 0);  // sliver
    for (int k = 0; k < 3; ++k) {
      prev[k] = p[k];
      v.positions.push_back(clip_of_window(p[k].x, p[k].y));
      idx.push_back(static_cast<std::uint32_t>(idx.size()));
    }
  }
  return v;
}

TEST(MesaRaster, CoverageIdenticalOnGridTriangles) {
  std::mt19937_64 rng(20261213);
  long pixels = 0;
  for (int batch = 0; batch < 20; ++batch) {
    std::vector<std::uint32_t> idx;
    const VertexArrays v = random_grid_triangles(rng, 500, idx, true);
    const DrawState s = counting_state();
    const Both both = draw_both(v, idx, s);
    const Framebuffer& fb = both.ours;
    const Diff d = compare(fb, both.theirs);
    pixels += d.total;
    ASSERT_EQ(d.differ, 0) << "batch " << batch << ": " << describe(d);
  }
  std::printf("coverage: 10000 triangles, %ld pixels compared, identical to llvmpipe\n", pixels);
}

TEST(MesaRaster, CoverageOfTrianglesLeavingTheViewport) {
  // Where we differ on purpose: llvmpipe (Mesa 22.3) clips a triangle that leaves the viewport
  // against the viewport's edges in float, so the clipped polygon's new vertices are rounded and
  // its edges move by a fraction of 1/256 pixel. ffraster clips only against a guard band far
  // outside (raster/README.md): its edges stay exactly where the snapped vertices put them.
  // Pixel centres closer to an edge than that can flip. Each triangle is drawn alone; every
  // pixel that differs must have its centre within 1/256 pixel of one of the triangle's edges.
  std::mt19937_64 rng(4242);
  std::vector<std::uint32_t> idx;
  const VertexArrays v = random_grid_triangles(rng, 1000, idx, false);
  const DrawState s = counting_state();
  long differ = 0, covered = 0;
  double farthest = 0;
  for (std::size_t t = 0; t < idx.size(); t += 3) {
    const std::span<const std::uint32_t> one(idx.data() + t, 3);
    const Both both = draw_both(v, one, s);
    const Framebuffer& fb = both.ours;
    const auto px = both.theirs;
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        covered += fb.pixel(x, y).r;
        if (fb.pixel(x, y).r == px[static_cast<std::size_t>(y) * kSize + x].r) continue;
        ++differ;
        // Distance of the centre to the nearest edge, in 1/256 pixel, from the exact snapped
        // vertices (all on the 1/256 grid by construction).
        const double cx = (x + 0.5) * 256, cy = (y + 0.5) * 256;
        double nearest = 1e30;
        for (int k = 0; k < 3; ++k) {
          const glm::vec4 a = v.positions[idx[t + k]], b = v.positions[idx[t + (k + 1) % 3]];
          const double ax = (a.x + 1.0) * 128 * 256, ay = (a.y + 1.0) * 128 * 256, bx = (b.x + 1.0) * 128 * 256, by = (b.y + 1.0) * 128 * 256;
          const double e = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
          nearest = std::min(nearest, std::abs(e) / std::hypot(bx - ax, by - ay));
        }
        farthest = std::max(farthest, nearest);
        EXPECT_LE(nearest, 1.0) << "triangle " << t / 3 << " pixel (" << x << "," << y << ") is " << nearest / 256 << " px from every edge";
      }
    }
  }
  std::printf("coverage, 1000 triangles leaving the viewport: %ld of %ld fragments differ from llvmpipe (%.4f%%), all within %.3f/256 px of an edge; %s\n",
              differ, covered, percent(differ, covered), farthest, mesa::environment().c_str());
}

TEST(MesaRaster, SharedEdgeMeshCoveredOnce) {
  // A jittered grid mesh over the whole framebuffer: every pixel hit exactly once, in both.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> jitter(-200, 200);
  const int n = 16;
  std::vector<glm::dvec2> pts;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      pts.push_back({i * kSize / double(n) + (border ? 0 : jitter(rng) / 256.0), j * kSize / double(n) + (border ? 0 : jitter(rng) / 256.0)});
    }
  VertexArrays v;
  for (auto& p : pts) v.positions.push_back(clip_of_window(p.x, p.y));
  std::vector<std::uint32_t> idx;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      idx.insert(idx.end(), {a, b, d, a, d, c});
    }
  const DrawState s = counting_state();
  Framebuffer fb(kSize, kSize);
  fb.clear_color({0, 0, 0, 0});
  draw(fb, v, idx, s);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) ASSERT_EQ(fb.pixel(x, y).r, 1) << "pixel (" << x << "," << y << ")";
  mesa::Context& ctx = context();
  ctx.clear({0, 0, 0, 0});
  ctx.draw(v, idx, s);
  const Diff d = compare(fb, ctx.pixels());
  EXPECT_EQ(d.differ, 0) << describe(d);
}

TEST(MesaRaster, GouraudWithinOne) {
  // llvmpipe interpolates colour perspective-correctly in float and converts once at the end; we
  // round the interpolated colour once to 8 bits. Both are valid GL; they may differ by 1.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<float> col(0.004f, 1.0f), w(0.5f, 3.0f);
  long differ = 0, total = 0, worst = 0;
  for (int batch = 0; batch < 20; ++batch) {
    std::vector<std::uint32_t> idx;
    VertexArrays v = random_grid_triangles(rng, 50, idx, true);
    for (auto& p : v.positions) {
      const float ww = w(rng);  // perspective: scale the clip position by a random w
      p *= ww;
      v.colors.push_back({col(rng), col(rng), col(rng), col(rng)});
    }
    DrawState s;
    s.depth.test = false;
    // Draw each triangle alone so overlaps do not hide differences. Slivers (less than 2 pixels
    // high over their longest edge) are left out: their colour gradients are ill-conditioned,
    // and llvmpipe derives them from unsnapped float positions, so any two valid
    // implementations may disagree there by much more than rounding.
    for (std::size_t t = 0; t < idx.size(); t += 3) {
      const std::span<const std::uint32_t> one(idx.data() + t, 3);
      glm::dvec2 w0[3];
      for (int k = 0; k < 3; ++k) {
        const glm::vec4 q = v.positions[one[k]];
        w0[k] = {(q.x / q.w + 1.0) * kSize / 2, (q.y / q.w + 1.0) * kSize / 2};
      }
      const double area2 = std::abs((w0[1].x - w0[0].x) * (w0[2].y - w0[0].y) - (w0[2].x - w0[0].x) * (w0[1].y - w0[0].y));
      const double longest = std::max({glm::length(w0[1] - w0[0]), glm::length(w0[2] - w0[1]), glm::length(w0[0] - w0[2])});
      if (area2 < 2.0 * longest) continue;
      const Both both = draw_both(v, one, s);
      const Framebuffer& fb = both.ours;
      const auto px = both.theirs;
      for (int i = 0; i < kSize * kSize; ++i) {
        const Rgba8 a = fb.color()[i], b = px[i];
        // Only pixels both drew: a vertex divided by w may snap differently in float (Mesa
        // multiplies by 1/w), which is a coverage question, tested above.
        if (a == Rgba8{} || b == Rgba8{}) continue;
        const long e = channel_error(a, b);
        ++total;
        if (e) ++differ;
        worst = std::max(worst, e);
      }
    }
  }
  std::printf("gouraud: %ld covered pixels, %.3f%% differ from llvmpipe, worst %ld\n", total, percent(differ, total), worst);
  EXPECT_LE(worst, 1) << mesa::environment();
}

// A UV sphere of radius 1 (40 segments, 20 rings) with unit normals and colours from the normal,
// as indexed triangles into idx.
VertexArrays unit_sphere(std::vector<std::uint32_t>& idx) {
  VertexArrays v;
  const int seg = 40, rings = 20;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= seg; ++j) {
      const float th = 3.14159265f * static_cast<float>(i) / rings, ph = 6.2831853f * static_cast<float>(j) / seg;
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      v.positions.push_back(glm::vec4(n, 1.0f));
      v.normals.push_back(n);
      v.colors.push_back({0.5f + 0.5f * n.x, 0.5f + 0.5f * n.y, 0.5f + 0.5f * n.z, 1.0f});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      const std::uint32_t a = static_cast<std::uint32_t>(i * (seg + 1) + j), b = a + 1, c = a + seg + 1, d = c + 1;
      idx.insert(idx.end(), {a, c, b, b, c, d});
    }
  return v;
}

// A lit UV sphere (positions and normals) under random lights, materials and light models.
TEST(MesaRaster, LightingWithinTwo) {
  // llvmpipe lights in float (Mesa's fixed-function vertex program), we in double: per-vertex
  // colours differ by float roundings, and pow() of the specular and spot terms by llvmpipe's
  // approximation; after interpolation and the 8-bit rounding that should stay within ±2.
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), u11(-1.0f, 1.0f);
  auto colour = [&](float k) { return glm::vec4(k * u01(rng), k * u01(rng), k * u01(rng), 1.0f); };
  std::vector<std::uint32_t> idx;
  const VertexArrays v = unit_sphere(idx);
  WithinTwo errors;
  for (int trial = 0; trial < 24; ++trial) {
    DrawState s;
    s.projection = glm::frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 10.0f);
    s.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)), 0.4f * static_cast<float>(trial), glm::vec3(0.3f, 1, 0.1f));
    s.depth.test = true;
    LightingState& L = s.lighting;
    L.enabled = true;
    for (LightSource& l : L.lights) {
      l.enabled = u01(rng) < 0.35f;
      l.ambient = colour(0.2f), l.diffuse = colour(1.0f), l.specular = colour(1.0f);
      l.position = {3 * u11(rng), 3 * u11(rng), 2 * u01(rng), u01(rng) < 0.5f ? 0.0f : 1.0f};
      l.spot_direction = {-l.position.x, -l.position.y, -3.0f - l.position.z};
      if (u01(rng) < 0.3f) l.spot_cutoff = 30.0f + 50.0f * u01(rng), l.spot_exponent = 10.0f * u01(rng);
      if (l.position.w != 0.0f) l.linear_attenuation = 0.2f * u01(rng);
    }
    L.lights[static_cast<std::size_t>(trial % kMaxLights)].enabled = true;
    L.model_ambient = colour(0.3f);
    L.local_viewer = trial % 2 == 0;
    L.separate_specular = trial % 3 == 0;
    L.material[0].ambient = colour(1.0f), L.material[0].diffuse = colour(1.0f), L.material[0].specular = colour(1.0f);
    L.material[0].shininess = 60.0f * u01(rng);
    L.color_material = trial % 4 == 1;
    L.normalize = trial % 5 == 2;
    s.fragment.color_sum = L.separate_specular;
    Framebuffer fb(kSize, kSize);
    fb.clear_color({0, 0, 0, 0});
    fb.clear_depth(1.0);
    draw(fb, v, idx, s);
    mesa::Context& ctx = context();
    ctx.clear({0, 0, 0, 0});
    ctx.draw(v, idx, s);
    const auto px = ctx.pixels();
    for (std::size_t i = 0; i < static_cast<std::size_t>(kSize) * kSize; ++i) errors.add(fb.color()[i], px[i]);
  }
  std::printf("lighting: %ld pixels, %.3f%% differ from llvmpipe, %.4f%% by more than 2, worst %ld\n", errors.total,
              percent(errors.any, errors.total), percent(errors.beyond, errors.total), errors.worst);
  EXPECT_GT(errors.total, 24L * 20000);
  EXPECT_LE(percent(errors.beyond, errors.total), 0.1) << mesa::environment();
}

// Texture coordinate generation on a sphere: sphere, reflection and normal maps and the linear
// modes, through a smooth texture (so that a coordinate differing by float rounding moves the
// colour by little), LINEAR.
TEST(MesaRaster, TexGenWithinTwo) {
  std::vector<TexImage> level(1);
  level[0].width = level[0].height = 64;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      level[0].texels.push_back({static_cast<std::uint8_t>(x * 4), static_cast<std::uint8_t>(y * 4), static_cast<std::uint8_t>(128 + (x - y)), 255});
  const Texture tex = Texture::make_2d(BaseFormat::Rgba, std::move(level));
  std::vector<std::uint32_t> idx;
  VertexArrays v = unit_sphere(idx);
  v.colors.clear();
  const TexGenMode kModes[][2] = {{TexGenMode::SphereMap, TexGenMode::SphereMap},
                                  {TexGenMode::ReflectionMap, TexGenMode::ReflectionMap},
                                  {TexGenMode::NormalMap, TexGenMode::NormalMap},
                                  {TexGenMode::ObjectLinear, TexGenMode::EyeLinear}};
  WithinTwo errors;
  for (int trial = 0; trial < 16; ++trial) {
    DrawState s;
    s.projection = glm::frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 10.0f);
    s.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)), 0.5f * static_cast<float>(trial), glm::vec3(0.3f, 1, 0.1f));
    s.depth.test = true;
    s.textures[0] = &tex;
    s.fragment.units[0].enabled = true;
    s.fragment.units[0].env.mode = TexEnvMode::Replace;
    s.samplers[0].min_filter = s.samplers[0].mag_filter = Filter::Linear;
    TexGenState& g = s.texgen[0];
    g.mode[0] = kModes[trial % 4][0], g.mode[1] = kModes[trial % 4][1];
    g.object_plane[0] = {0.3f, 0.2f, 0.1f, 0.5f}, g.eye_plane[1] = {0.1f, 0.35f, 0.05f, 1.2f};
    s.lighting.normalize = trial % 3 == 0;
    Framebuffer fb(kSize, kSize);
    fb.clear_color({0, 0, 0, 0});
    fb.clear_depth(1.0);
    draw(fb, v, idx, s);
    mesa::Context& ctx = context();
    ctx.clear({0, 0, 0, 0});
    ctx.draw(v, idx, s);
    const auto px = ctx.pixels();
    for (std::size_t i = 0; i < static_cast<std::size_t>(kSize) * kSize; ++i) errors.add(fb.color()[i], px[i]);
  }
  std::printf("texgen: %ld pixels, %.3f%% differ from llvmpipe, %.4f%% by more than 2, worst %ld\n", errors.total,
              percent(errors.any, errors.total), percent(errors.beyond, errors.total), errors.worst);
  EXPECT_GT(errors.total, 16L * 20000);
  EXPECT_LE(percent(errors.beyond, errors.total), 0.1) << mesa::environment();
}

// User clip planes on a sphere: llvmpipe clips in clip space in float against the planes times
// the inverse projection, we in eye space in double, so coverage may differ only where a plane
// passes within rounding of a pixel centre.
TEST(MesaRaster, UserClipPlanesCoverTheSamePixels) {
  std::vector<std::uint32_t> idx;
  VertexArrays v = unit_sphere(idx);
  v.colors.clear(), v.normals.clear();  // the counting state's colour, no lighting
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u11(-1.0, 1.0);
  long differ = 0, covered = 0, removed = 0;
  for (int trial = 0; trial < 16; ++trial) {
    DrawState s = counting_state();
    s.projection = glm::frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 10.0f);
    s.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)), 0.3f * static_cast<float>(trial), glm::vec3(0.3f, 1, 0.1f));
    for (int i = 0; i < 1 + trial % 3; ++i) {
      // Through a point near the sphere's centre (0, 0, -3) in eye space.
      const glm::dvec3 n(u11(rng), u11(rng), u11(rng)), c(0.5 * u11(rng), 0.5 * u11(rng), -3.0 + 0.5 * u11(rng));
      s.clip_planes[static_cast<std::size_t>((trial + 2 * i) % kMaxClipPlanes)] = {true, glm::dvec4(n, -glm::dot(n, c))};
    }
    const Both both = draw_both(v, idx, s);
    DrawState whole = s;
    whole.clip_planes = {};
    Framebuffer unclipped(kSize, kSize);
    unclipped.clear_color({0, 0, 0, 0});
    draw(unclipped, v, idx, whole);
    for (int i = 0; i < kSize * kSize; ++i) {
      const bool a = both.ours.color()[static_cast<std::size_t>(i)].r != 0, b = both.theirs[static_cast<std::size_t>(i)].r != 0;
      covered += a || b;
      differ += a != b;
      removed += !a && unclipped.color()[static_cast<std::size_t>(i)].r != 0;
    }
  }
  std::printf("clip planes: %ld pixels covered by either, %ld (%.4f%%) by one only, %ld removed by the planes\n", covered, differ,
              percent(differ, covered), removed);
  EXPECT_GT(covered, 16L * 5000);
  EXPECT_GT(removed, 16L * 2000);
  EXPECT_LE(percent(differ, covered), 0.1) << mesa::environment();
}

// Aliased points of sizes 1 to 9 (integer and not) at random positions: the same pixels (both
// snap the window position to 1/256 before the pixel rule).
TEST(MesaRaster, PointsCoverTheSamePixels) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> pos(0.0, kSize), size(0.6, 9.4);
  long differ = 0, covered = 0, points = 0;
  for (int batch = 0; batch < 40; ++batch) {
    DrawState s = counting_state();
    s.primitive = Primitive::Points;
    s.point.size = batch % 2 ? static_cast<float>(1 + batch % 9) : static_cast<float>(size(rng));
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int i = 0; i < 60; ++i) {
      v.positions.push_back(clip_of_window(pos(rng), pos(rng)));
      idx.push_back(static_cast<std::uint32_t>(i));
    }
    points += 60;
    const Both both = draw_both(v, idx, s);
    long d = 0;
    for (int i = 0; i < kSize * kSize; ++i) {
      const int a = both.ours.color()[static_cast<std::size_t>(i)].r, b = both.theirs[static_cast<std::size_t>(i)].r;
      covered += a != 0 || b != 0;
      d += a != b;
    }
    differ += d;
  }
  std::printf("points: %ld points, %ld pixels covered by either, %ld (%.4f%%) differ\n", points, covered, differ, percent(differ, covered));
  EXPECT_GT(covered, 40L * 60);
  EXPECT_EQ(differ, 0) << mesa::environment();
}

// Lines (GL 1.5 §3.4): segments with ends on the 1/256 grid (on pixel centres in the first
// batches: Bresenham's case), widths 1 to 5, counted by additive blending. GL lets an
// implementation depart from the diamond-exit rule by a fragment at each end; llvmpipe (lines as
// rectangles with its own end rule) does, by a whole end column (row) of a wide line, and breaks
// the exact ties of a line through the midpoint of two pixel centres the other way from the
// specification's perturbation (ffraster follows the perturbation; raster_lines_test).
TEST(MesaRaster, LinesCoverNearlyTheSamePixels) {
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<int> coord(8 * 256, (kSize - 8) * 256 - 1), centre(8, kSize - 9);
  long differ = 0, covered = 0, segments = 0, centred_differ = 0, centred_covered = 0;
  long by_width[6][2] = {};
  for (int batch = 0; batch < 60; ++batch) {
    DrawState s = counting_state();
    s.primitive = Primitive::Lines;
    const int w = 1 + batch % 5;
    s.line.width = static_cast<float>(w);
    const bool centred = batch < 20;
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int i = 0; i < 2 * 30; ++i) {
      const double x = centred ? centre(rng) + 0.5 : coord(rng) / 256.0, y = centred ? centre(rng) + 0.5 : coord(rng) / 256.0;
      v.positions.push_back(clip_of_window(x, y));
      idx.push_back(static_cast<std::uint32_t>(i));
    }
    segments += 30;
    const Both both = draw_both(v, idx, s);
    for (int i = 0; i < kSize * kSize; ++i) {
      const int a = both.ours.color()[static_cast<std::size_t>(i)].r, b = both.theirs[static_cast<std::size_t>(i)].r;
      const bool either = a != 0 || b != 0;
      covered += either;
      differ += a != b;
      if (centred && w == 1) centred_covered += either, centred_differ += a != b;
      if (!centred) by_width[w][0] += either, by_width[w][1] += a != b;
    }
  }
  long random_covered = 0, random_differ = 0;
  for (int k = 1; k <= 5; ++k) {
    std::printf("width %d (random ends): %ld of %ld differ\n", k, by_width[k][1], by_width[k][0]);
    random_covered += by_width[k][0], random_differ += by_width[k][1];
  }
  std::printf("lines: %ld segments, %ld pixels covered by either, %ld (%.4f%%) differ; width 1 on pixel centres: %ld of %ld differ\n",
              segments, covered, differ, percent(differ, covered), centred_differ, centred_covered);
  EXPECT_GT(covered, 20000);
  EXPECT_LE(percent(by_width[1][1], by_width[1][0]), 0.1) << mesa::environment();
  EXPECT_LE(percent(random_differ, random_covered), 0.5) << mesa::environment();
}

// Polygon modes: random triangles (ends on the 1/256 grid) outlined (LINE, widths 1 and 2) or
// as their vertices (POINT), counted by additive blending, against llvmpipe's unfilled stage.
TEST(MesaRaster, PolygonModesCoverNearlyTheSamePixels) {
  std::mt19937_64 rng(15);
  long differ[2] = {}, covered[2] = {};
  for (int batch = 0; batch < 40; ++batch) {
    DrawState s = counting_state();
    const bool points = batch % 4 == 3;
    s.polygon_mode = {points ? PolygonMode::Point : PolygonMode::Line, points ? PolygonMode::Point : PolygonMode::Line};
    s.line.width = static_cast<float>(1 + batch % 2);
    s.point.size = 2.0f;
    std::vector<std::uint32_t> idx;
    const VertexArrays v = random_grid_triangles(rng, 12, idx);
    const Both both = draw_both(v, idx, s);
    for (int i = 0; i < kSize * kSize; ++i) {
      const int a = both.ours.color()[static_cast<std::size_t>(i)].r, b = both.theirs[static_cast<std::size_t>(i)].r;
      covered[points] += a != 0 || b != 0;
      differ[points] += a != b;
    }
  }
  std::printf("polygon mode LINE: %ld of %ld pixels differ (%.4f%%); POINT: %ld of %ld\n", differ[0], covered[0],
              percent(differ[0], covered[0]), differ[1], covered[1]);
  EXPECT_GT(covered[0], 20000);
  EXPECT_LE(percent(differ[0], covered[0]), 1.0) << mesa::environment();
  EXPECT_EQ(differ[1], 0) << mesa::environment();
}

// Polygon offset (GL 1.5 §3.5.5) as programs use it: a sphere drawn again over itself in a flat
// colour, pulled forward (LESS: without the offset it would lose everywhere) or pushed back
// (LEQUAL: without it, it would win everywhere), and a tilted plane through the sphere offset by
// a random amount, which moves where the two intersect. llvmpipe's depth buffer has 24 bits and
// ours 32, so a unit is a different depth (each the resolvable difference of its buffer), and the
// depth planes are evaluated in different arithmetic: pixels may differ only where the offset
// depths are within such a difference of the sphere's.
TEST(MesaRaster, PolygonOffsetWithinTwo) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), u11(-1.0f, 1.0f);
  std::vector<std::uint32_t> sphere_idx;
  const VertexArrays sphere = unit_sphere(sphere_idx);
  VertexArrays flat_sphere = sphere;
  flat_sphere.colors.clear();
  const std::uint32_t plane_idx[] = {0, 1, 2, 0, 2, 3};
  WithinTwo errors;
  long moved = 0;
  for (int trial = 0; trial < 24; ++trial) {
    DrawState base;
    base.projection = glm::frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 10.0f);
    base.modelview = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3)), 0.37f * static_cast<float>(trial), glm::vec3(0.3f, 1, 0.1f));
    base.depth.test = true;
    DrawState second = base;
    second.current_color = {u01(rng), u01(rng), u01(rng), 1.0f};
    second.polygon_offset_fill = true;
    const VertexArrays* v = &flat_sphere;
    std::span<const std::uint32_t> idx = sphere_idx;
    VertexArrays plane;
    switch (trial % 3) {
      case 0:  // a decal: pulled towards the eye
        second.polygon_offset_factor = -0.5f - 1.5f * u01(rng);
        second.polygon_offset_units = -static_cast<float>(1 + trial % 4);
        break;
      case 1:  // pushed away, under a depth test that equal depths pass
        second.depth.func = CompareFunc::Lequal;
        second.polygon_offset_factor = 0.5f + 1.5f * u01(rng);
        second.polygon_offset_units = static_cast<float>(1 + trial % 4);
        break;
      default: {  // a plane through the sphere at a random tilt, offset either way
        const glm::vec3 a = glm::normalize(glm::vec3(u11(rng), u11(rng), u11(rng)));
        const glm::vec3 b = glm::normalize(glm::cross(a, glm::vec3(u11(rng), u11(rng), u11(rng))));
        const glm::vec3 c = glm::cross(a, b);
        for (const glm::vec2 k : {glm::vec2(-2, -2), glm::vec2(2, -2), glm::vec2(2, 2), glm::vec2(-2, 2)})
          plane.positions.push_back(glm::vec4(0.3f * u11(rng) * a + k.x * b + k.y * c, 1.0f));
        second.polygon_offset_factor = 4.0f * u11(rng);
        second.polygon_offset_units = 8.0f * u11(rng);
        v = &plane, idx = plane_idx;
        break;
      }
    }
    auto ours = [&](const DrawState& s) {
      Framebuffer fb(kSize, kSize);
      fb.clear_color({0, 0, 0, 0});
      fb.clear_depth(1.0);
      draw(fb, sphere, sphere_idx, base);
      draw(fb, *v, idx, s);
      return fb;
    };
    const Framebuffer fb = ours(second);
    DrawState no_offset = second;
    no_offset.polygon_offset_fill = false;
    const Framebuffer without = ours(no_offset);
    mesa::Context& ctx = context();
    ctx.clear({0, 0, 0, 0});
    ctx.draw(sphere, sphere_idx, base);
    ctx.draw(*v, idx, second);
    const auto px = ctx.pixels();
    for (std::size_t i = 0; i < static_cast<std::size_t>(kSize) * kSize; ++i) {
      const Rgba8 a = fb.color()[i], b = px[i];
      if (a == Rgba8{} && b == Rgba8{}) continue;
      errors.add(a, b);
      moved += !(a == without.color()[i]);
    }
  }
  std::printf("polygon offset: %ld pixels, %ld changed by the offset, %.4f%% differ from llvmpipe, %.4f%% by more than 2, worst %ld\n",
              errors.total, moved, percent(errors.any, errors.total), percent(errors.beyond, errors.total), errors.worst);
  EXPECT_GT(errors.total, 24L * 20000);
  EXPECT_GT(moved, errors.total / 3);  // the offset decides much of what is seen
  EXPECT_LE(percent(errors.beyond, errors.total), 0.1) << mesa::environment();
}

// The stencil buffer as shadow volumes use it (GL 1.5 has no two-sided stencil: two passes):
// random grid triangles, front faces incrementing and back faces decrementing with wrap where
// the depth test passes behind a floor, then a pass colouring where the count is not 0 — and
// random tests and operations with masks: llvmpipe's stencil and colour buffers equal ours.
TEST(MesaRaster, StencilBuffersAreIdentical) {
  std::mt19937_64 rng(16);
  std::uniform_int_distribution<int> pick(0, 7), byte(0, 255);
  const StencilOp ops[] = {StencilOp::Keep, StencilOp::Zero, StencilOp::Replace, StencilOp::Incr,
                           StencilOp::Decr, StencilOp::Invert, StencilOp::IncrWrap, StencilOp::DecrWrap};
  long stencil_differ = 0, colour_differ = 0, nonzero = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Framebuffer ours(kSize, kSize);
    ours.clear_color({0, 0, 0, 0});
    mesa::Context& ctx = context();
    ctx.clear({0, 0, 0, 0});
    for (int pass = 0; pass < 4; ++pass) {
      std::vector<std::uint32_t> idx;
      VertexArrays v = random_grid_triangles(rng, 20, idx);
      for (auto& p : v.positions) p.z = static_cast<float>(byte(rng)) / 300.0f - 0.4f;
      DrawState s;
      s.depth.test = true;
      s.depth.func = CompareFunc::Lequal;
      s.current_color = {byte(rng) / 255.0f, byte(rng) / 255.0f, byte(rng) / 255.0f, 1};
      if (trial % 2 == 0) {  // shadow-volume passes
        s.cull.enabled = pass < 2;
        s.cull.mode = pass == 0 ? CullFace::Back : CullFace::Front;
        s.depth.mask = pass >= 2;
        s.stencil = {true, pass < 2 ? CompareFunc::Always : CompareFunc::Notequal, 0, 0xFF, 0xFF, StencilOp::Keep, StencilOp::Keep,
                     pass == 0 ? StencilOp::IncrWrap : pass == 1 ? StencilOp::DecrWrap : StencilOp::Keep};
      } else {
        s.stencil = {true, static_cast<CompareFunc>(pick(rng)), byte(rng), static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)),
                     ops[pick(rng)], ops[pick(rng)], ops[pick(rng)]};
        s.fragment.logic_op_enabled = pass % 2 == 1;  // and the colour logic op
        s.fragment.logic_op = static_cast<LogicOp>(byte(rng) % 16);
      }
      draw(ours, v, idx, s);
      ctx.draw(v, idx, s);
    }
    const std::vector<std::uint8_t> theirs = ctx.stencil();
    const std::span<const Rgba8> colours = ctx.pixels();
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      stencil_differ += ours.stencil()[i] != theirs[i];
      nonzero += ours.stencil()[i] != 0;
      colour_differ += !(ours.color()[i] == colours[i]);
    }
  }
  std::printf("stencil: %ld of %d values differ (%ld nonzero), %ld colours differ\n", stencil_differ, 12 * kSize * kSize, nonzero, colour_differ);
  EXPECT_GT(nonzero, 10000);
  EXPECT_EQ(stencil_differ, 0) << mesa::environment();
  EXPECT_EQ(colour_differ, 0) << mesa::environment();
}

// Occlusion queries: llvmpipe's GL_SAMPLES_PASSED of each pass against raster's count
// (DrawOptions::samples_passed), over depth-tested grid triangles (every function, the depth
// mask on and off) with the alpha test on exact colours and the stencil test.
TEST(MesaRaster, OcclusionQueriesCountTheSameSamples) {
  std::mt19937_64 rng(17);
  std::uniform_int_distribution<int> pick(0, 7), byte(0, 255);
  const CompareFunc funcs[] = {CompareFunc::Never, CompareFunc::Less,     CompareFunc::Equal,  CompareFunc::Lequal,
                               CompareFunc::Greater, CompareFunc::Notequal, CompareFunc::Gequal, CompareFunc::Always};
  long passes = 0, differ = 0;
  std::uint64_t samples = 0, off = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Framebuffer ours(kSize, kSize);
    ours.clear_color({0, 0, 0, 0});
    mesa::Context& ctx = context();
    ctx.clear({0, 0, 0, 0});
    for (int pass = 0; pass < 6; ++pass) {
      std::vector<std::uint32_t> idx;
      VertexArrays v = random_grid_triangles(rng, 20, idx);
      for (auto& p : v.positions) p.z = static_cast<float>(byte(rng)) / 300.0f - 0.4f;
      DrawState s;
      s.depth.test = pass > 0;
      s.depth.func = funcs[pick(rng)];
      s.depth.mask = pass % 3 != 2;
      s.current_color = {byte(rng) / 255.0f, byte(rng) / 255.0f, byte(rng) / 255.0f, byte(rng) / 255.0f};
      if (trial % 2 == 1) s.fragment.alpha_test = {true, funcs[pick(rng)], static_cast<std::uint8_t>(byte(rng))};
      if (trial % 3 == 0)
        s.stencil = {true, funcs[pick(rng)], byte(rng) % 4, 0xFF, 0xFF, StencilOp::Keep, StencilOp::Incr, StencilOp::IncrWrap};
      std::uint64_t want = 0;
      DrawOptions o;
      o.samples_passed = &want;
      draw(ours, v, idx, s, o);
      ctx.begin_samples();
      ctx.draw(v, idx, s);
      const std::uint64_t got = ctx.end_samples();
      ++passes;
      samples += want;
      differ += got != want;
      off += got > want ? got - want : want - got;
    }
  }
  std::printf("occlusion queries: %ld of %ld passes count differently, by %llu of %llu samples\n", differ, passes,
              static_cast<unsigned long long>(off), static_cast<unsigned long long>(samples));
  EXPECT_GT(samples, 10000u);
  // llvmpipe's depth buffer has 24 bits and raster's 32: a depth comparison at a near-tie may go
  // the other way (GL leaves the precision to the implementation); nothing else may differ.
  EXPECT_LE(off * 100000, samples) << mesa::environment();
}

// The accumulation buffer: motion-blur averages of n frames (glAccum LOAD and ACCUM by 1/n), then
// MULT or ADD and a RETURN with a factor, leave colours within 1 of llvmpipe's, whose buffer is
// 16-bit too but truncates where raster rounds. Nothing in the sequence reads llvmpipe's buffer
// back: after a glFinish, its accumulation operations no longer see the buffer's contents
// (docs/mesa-peer.md).
TEST(MesaRaster, AccumulationWithinOne) {
  std::mt19937_64 rng(18);
  std::uniform_int_distribution<int> byte(0, 255);
  long compared = 0, off = 0, beyond = 0;
  for (int trial = 0; trial < 12; ++trial) {
    mesa::Context ctx(kSize, kSize, 16);
    Framebuffer ours(kSize, kSize);
    AccumBuffer acc(kSize, kSize);
    // n frames averaged: LOAD 1/n of the first, ACCUM 1/n of the others, RETURN 1 (with thirds,
    // fifths and sevenths the factor is not a binary fraction).
    const int n = 2 + trial % 7;
    const float value = 1.0f / static_cast<float>(n);
    for (int f = 0; f <= n; ++f) {
      if (f < n) {
        std::vector<std::uint32_t> idx;
        VertexArrays v = random_grid_triangles(rng, 12, idx);
        for (auto& c : v.colors) c = {byte(rng) / 255.0f, byte(rng) / 255.0f, byte(rng) / 255.0f, byte(rng) / 255.0f};
        const Rgba8 clear{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)), 255};
        // Flat triangles of exact colours: both colour buffers hold the same bytes (coverage is
        // identical, CoverageIdenticalOnGridTriangles), without reading llvmpipe's back, which
        // would be a glFinish: after one, llvmpipe's next ACCUM starts from an empty buffer.
        DrawState s;
        s.shade_model = ShadeModel::Flat;
        ours.clear_color(clear);
        draw(ours, v, idx, s);
        ctx.clear(clear);
        ctx.draw(v, idx, s);
      }
      if (f == n) {
        // Then MULT or ADD (within llvmpipe's range: it does not clamp) and RETURN with a factor.
        const float mult[] = {0.5f, 0.75f, 0.9f}, add[] = {-0.1f, -0.25f}, ret[] = {1.0f, 0.5f, 1.5f};
        const bool by = rng() % 2 == 0;
        const float k = by ? mult[rng() % 3] : add[rng() % 2];
        accumulate(acc, ours, by ? AccumOp::Mult : AccumOp::Add, k, {0, 0, kSize, kSize}, {});
        ctx.accum(by ? AccumOp::Mult : AccumOp::Add, k);
        const float r = ret[rng() % 3];
        accumulate(acc, ours, AccumOp::Return, r, {0, 0, kSize, kSize}, {true, true, true, true});
        ctx.accum(AccumOp::Return, r);
        break;
      }
      const AccumOp op = f == 0 ? AccumOp::Load : AccumOp::Accum;
      accumulate(acc, ours, op, value, {0, 0, kSize, kSize}, {true, true, true, true});
      ctx.accum(op, value);
    }
    const std::span<const Rgba8> theirs = ctx.pixels();
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      const Rgba8 a = ours.color()[i], b = theirs[i];
      const int d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
      off += d > 0;
      beyond += d > 1;
      ++compared;
    }
  }
  std::printf("accumulation: %ld of %ld pixels differ, %ld by more than 1\n", off, compared, beyond);
  EXPECT_GT(compared, 10000);
  EXPECT_EQ(beyond, 0) << mesa::environment();
}

// Smooth-shaded lines, affine and in perspective, widths 1 to 4: where both draw a pixel, its
// colour within 2 of llvmpipe's (which also gives a wide line's column one value).
TEST(MesaRaster, LineColoursWithinTwo) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<float> u(-0.9f, 0.9f), u01(0.0f, 1.0f);
  long both_cover = 0, within1 = 0, beyond2 = 0;
  for (int batch = 0; batch < 40; ++batch) {
    DrawState s;
    s.primitive = Primitive::Lines;
    s.line.width = static_cast<float>(1 + batch % 4);
    const bool perspective = batch % 2 == 1;
    if (perspective) s.projection = glm::frustum(-0.5f, 0.5f, -0.5f, 0.5f, 1.0f, 10.0f);
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int i = 0; i < 2 * 20; ++i) {
      const float z = 1.5f + 4.0f * u01(rng);
      v.positions.push_back(perspective ? glm::vec4(u(rng) * 0.5f * z, u(rng) * 0.5f * z, -z, 1) : glm::vec4(u(rng), u(rng), 0, 1));
      v.colors.push_back({u01(rng), u01(rng), u01(rng), 1});
      idx.push_back(static_cast<std::uint32_t>(i));
    }
    Framebuffer ours(kSize, kSize);
    mesa::Context& ctx = context();
    // One segment per draw, so that crossing segments compare the same (last) fragment.
    for (std::size_t k = 0; k + 1 < idx.size(); k += 2) {
      const std::uint32_t seg[2] = {idx[k], idx[k + 1]};
      ours.clear_color({0, 0, 0, 0});
      ctx.clear({0, 0, 0, 0});
      draw(ours, v, seg, s);
      ctx.draw(v, seg, s);
      const std::span<const Rgba8> theirs = ctx.pixels();
      for (int i = 0; i < kSize * kSize; ++i) {
        const Rgba8 a = ours.color()[static_cast<std::size_t>(i)], b = theirs[static_cast<std::size_t>(i)];
        if (a.a == 0 || b.a == 0) continue;
        ++both_cover;
        const long d = std::max({std::labs(a.r - b.r), std::labs(a.g - b.g), std::labs(a.b - b.b)});
        within1 += d <= 1;
        beyond2 += d > 2;
      }
    }
  }
  std::printf("line colours: %ld pixels drawn by both, %.4f%% within 1, %ld beyond 2\n", both_cover, percent(within1, both_cover), beyond2);
  EXPECT_GT(both_cover, 20000);
  EXPECT_LE(percent(beyond2, both_cover), 0.1) << mesa::environment();
}

TEST(MesaRaster, NearestSamplingIdenticalTexelAligned) {
  // Magnification by 1, 2 and 4 with pixel centres strictly inside texels: the texel choice is
  // not on a boundary, so any correct implementation picks the same texel.
  std::mt19937_64 rng(5);
  TexImage img;
  img.width = img.height = 64;
  for (int i = 0; i < 64 * 64; ++i) {
    const auto r = rng();
    img.texels.push_back({static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(r >> 8), static_cast<std::uint8_t>(r >> 16), static_cast<std::uint8_t>(r >> 24)});
  }
  const Texture tex = Texture::make_2d(BaseFormat::Rgba, {img});
  for (int scale : {1, 2, 4}) {
    VertexArrays v;
    v.positions = {clip_of_window(0, 0), clip_of_window(kSize, 0), clip_of_window(kSize, kSize), clip_of_window(0, kSize)};
    const float span = static_cast<float>(kSize) / (64.0f * static_cast<float>(scale));
    v.texcoords[0] = {{0, 0, 0, 1}, {span, 0, 0, 1}, {span, span, 0, 1}, {0, span, 0, 1}};
    const std::vector<std::uint32_t> idx{0, 1, 2, 0, 2, 3};
    DrawState s;
    s.textures[0] = &tex;
    s.samplers[0].min_filter = s.samplers[0].mag_filter = Filter::Nearest;
    s.fragment.units[0].enabled = true;
    s.fragment.units[0].env.mode = TexEnvMode::Replace;
    const Both both = draw_both(v, idx, s);
    const Framebuffer& fb = both.ours;
    const Diff d = compare(fb, both.theirs);
    EXPECT_EQ(d.differ, 0) << "scale " << scale << ": " << describe(d);
  }
}

TEST(MesaRaster, NearestSamplingRandomTriangles) {
  // Random perspective triangles with random texture coordinates. The texel choice agrees except
  // where a pixel centre's coordinate lies within float rounding of a texel boundary: llvmpipe
  // takes floor(fl32(s·N)) of its float interpolant, we take floor(N·s) of ours (texture.h), and
  // the two interpolants differ in their last bits. Such pixels must be rare.
  std::mt19937_64 rng(11);
  TexImage img;
  img.width = img.height = 32;
  for (int i = 0; i < 32 * 32; ++i) {
    const auto r = rng();
    img.texels.push_back({static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(r >> 8), static_cast<std::uint8_t>(r >> 16), 255});
  }
  const Texture tex = Texture::make_2d(BaseFormat::Rgba, {img});
  std::uniform_real_distribution<float> uv(-2.0f, 3.0f), w(0.5f, 3.0f);
  long differ = 0, total = 0;
  for (int batch = 0; batch < 10; ++batch) {
    std::vector<std::uint32_t> idx;
    VertexArrays v = random_grid_triangles(rng, 20, idx, true);
    for (auto& p : v.positions) {
      p *= w(rng);
      v.texcoords[0].push_back({uv(rng), uv(rng), 0, 1});
    }
    DrawState s;
    s.textures[0] = &tex;
    s.samplers[0].min_filter = s.samplers[0].mag_filter = Filter::Nearest;
    s.fragment.units[0].enabled = true;
    s.fragment.units[0].env.mode = TexEnvMode::Replace;
    for (std::size_t t = 0; t < idx.size(); t += 3) {
      const std::span<const std::uint32_t> one(idx.data() + t, 3);
      const Both both = draw_both(v, one, s);
      const Framebuffer& fb = both.ours;
      const auto px = both.theirs;
      for (int i = 0; i < kSize * kSize; ++i) {
        const Rgba8 a = fb.color()[i], b = px[i];
        if (a.a == 0 || b.a == 0) continue;  // a coverage question, tested above
        ++total;
        differ += !(a == b);
      }
    }
  }
  std::printf("nearest sampling, random perspective triangles: %ld of %ld pixels pick a different texel than llvmpipe (%.4f%%)\n", differ,
              total, percent(differ, total));
  EXPECT_LT(differ * 1000, total) << "more than 0.1% of texels differ";
}

// 3D textures: random perspective triangles with random (s, t, r) over a 12×8×16 noise volume
// with its generated chain, REPEAT and CLAMP_TO_EDGE. LINEAR: llvmpipe's 8-bit path lerps in s,
// t and r one after another, rounding each time, where ffraster rounds the sum of eight texels
// once (raster/README.md "Texture sampling"): within ±1 but for rare pixels, where the float
// coordinates put a weight on the other side of a 1/256 step. LINEAR_MIPMAP_LINEAR is reported
// only: llvmpipe takes one λ per 2×2 quad, and the same comparison on a 2D noise texture differs
// as much.
TEST(MesaRaster, VolumeTexturesWithinOne) {
  std::mt19937_64 rng(29);
  TexImage img{12, 8, {}, 16};
  for (int i = 0; i < 12 * 8 * 16; ++i) {
    const auto r = rng();
    img.texels.push_back({static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(r >> 8), static_cast<std::uint8_t>(r >> 16), 255});
  }
  Texture tex = Texture::make_3d(BaseFormat::Rgba, {img});
  tex.generate_mipmaps();
  std::uniform_real_distribution<float> uv(-1.5f, 2.5f), w(0.5f, 3.0f);
  for (const Filter min : {Filter::Linear, Filter::LinearMipmapLinear}) {
    long total = 0, differ = 0, beyond1 = 0, worst = 0;
    for (const Wrap wrap : {Wrap::Repeat, Wrap::ClampToEdge}) {
      for (int batch = 0; batch < 6; ++batch) {
        std::vector<std::uint32_t> idx;
        VertexArrays v = random_grid_triangles(rng, 20, idx, true);
        for (auto& p : v.positions) {
          p *= w(rng);
          v.texcoords[0].push_back({uv(rng), uv(rng), uv(rng), 1});
        }
        DrawState s;
        s.textures[0] = &tex;
        s.samplers[0].min_filter = min;
        s.samplers[0].mag_filter = Filter::Linear;
        s.samplers[0].wrap_s = s.samplers[0].wrap_t = s.samplers[0].wrap_r = wrap;
        s.fragment.units[0].enabled = true;
        s.fragment.units[0].env.mode = TexEnvMode::Replace;
        for (std::size_t t = 0; t < idx.size(); t += 3) {
          const Both both = draw_both(v, std::span<const std::uint32_t>(idx.data() + t, 3), s);
          for (int i = 0; i < kSize * kSize; ++i) {
            const Rgba8 a = both.ours.color()[i], b = both.theirs[i];
            if (a.a == 0 || b.a == 0) continue;  // a coverage question, tested above
            const long d = std::max({std::labs(a.r - b.r), std::labs(a.g - b.g), std::labs(a.b - b.b)});
            ++total;
            differ += d != 0;
            beyond1 += d > 1;
            worst = std::max(worst, d);
          }
        }
      }
    }
    std::printf("3D textures, %s: %ld pixels, %.3f%% differ from llvmpipe, %.4f%% by more than 1, worst %ld\n",
                min == Filter::Linear ? "LINEAR" : "LINEAR_MIPMAP_LINEAR", total, percent(differ, total), percent(beyond1, total), worst);
    EXPECT_GT(total, 10000);
    if (min == Filter::Linear) EXPECT_LE(percent(beyond1, total), 0.1) << mesa::environment();
  }
}

// Shadow maps (GL 1.5 §3.8.13-§3.8.14): a 64×64 depth texture (a ramp from 0.25 to 0.75 with a
// square occluder at 0.1 and a strip at exactly 1/2) on a full-window quad with projective
// (s, t, r, q), r a plane crossing the ramp, CLAMP_TO_EDGE, under NEAREST and LINEAR, without
// comparison and with each compare function, in each DEPTH_TEXTURE_MODE; REPLACE with a grey
// primary colour, every channel compared. Differences come where the two disagree on a texel
// (llvmpipe's float coordinates against ffraster's exact ones), on r against D_t within float
// precision (llvmpipe compares floats, ffraster r rounded to 32-bit depth units with the texels
// exact), and for LINEAR in the weights (float in llvmpipe's depth path, 8-bit in ffraster).
// One is systematic: without comparison the occluder's D_t = round(0.1·(2^32 − 1)) is 25.5000...03
// in 8-bit units, 26 here; llvmpipe keeps the top 24 bits of a 32-bit unorm texel when it makes
// it a float (gallivm lp_build_unsigned_norm_to_float truncates what a float cannot hold), which
// lands just below 25.5: 25 on every occluder pixel (about 5.6% of the window, by 1).
TEST(MesaRaster, ShadowMapsWithinTwo) {
  constexpr int kN = 64;
  TexImage img;
  img.width = img.height = kN;
  for (int y = 0; y < kN; ++y)
    for (int x = 0; x < kN; ++x) {
      double z = 0.25 + 0.5 * (x + y) / (2.0 * (kN - 1));
      if (x >= 20 && x < 36 && y >= 24 && y < 40) z = 0.1;
      if (y >= 50 && y < 54) z = 0.5;
      img.depth_texels.push_back(static_cast<std::uint32_t>(std::nearbyint(z * 4294967295.0)));
    }
  const Texture tex = Texture::make_depth_2d({img});
  VertexArrays v;
  const float q[4] = {1.0f, 1.5f, 2.0f, 0.75f};
  const float st[4][3] = {{-0.05f, -0.05f, 0.15f}, {1.05f, -0.05f, 0.55f}, {1.05f, 1.05f, 0.85f}, {-0.05f, 1.05f, 0.45f}};
  const double corners[4][2] = {{0, 0}, {kSize, 0}, {kSize, kSize}, {0, kSize}};
  for (int i = 0; i < 4; ++i) {
    v.positions.push_back(clip_of_window(corners[i][0], corners[i][1]));
    v.texcoords[0].push_back({st[i][0] * q[i], st[i][1] * q[i], st[i][2] * q[i], q[i]});
  }
  const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
  struct Totals {
    long total = 0, differ = 0, beyond1 = 0, beyond2 = 0, worst = 0;
  };
  Totals all[2];
  for (const Filter filter : {Filter::Nearest, Filter::Linear}) {
    Totals& tf = all[filter == Filter::Linear ? 1 : 0];
    for (int cmp = -1; cmp < 8; ++cmp) {
      for (const DepthMode mode : {DepthMode::Luminance, DepthMode::Intensity, DepthMode::Alpha}) {
        DrawState s;
        s.textures[0] = &tex;
        SamplerState& sm = s.samplers[0];
        sm.min_filter = sm.mag_filter = filter;
        sm.wrap_s = sm.wrap_t = Wrap::ClampToEdge;
        sm.depth_mode = mode;
        sm.compare = cmp >= 0;
        if (cmp >= 0) sm.compare_func = static_cast<CompareFunc>(cmp);
        s.fragment.units[0].enabled = true;
        s.fragment.units[0].env.mode = TexEnvMode::Replace;
        s.current_color = {0.5f, 0.5f, 0.5f, 0.5f};
        const Both both = draw_both(v, idx, s);
        Totals t;
        for (int i = 0; i < kSize * kSize; ++i) {
          const Rgba8 a = both.ours.color()[i], b = both.theirs[i];
          const long d = channel_error(a, b);
          ++t.total;
          t.differ += d != 0;
          t.beyond1 += d > 1;
          t.beyond2 += d > 2;
          t.worst = std::max(t.worst, d);
        }
        std::printf("shadow %s %s mode %d: %ld pixels, %ld differ, %ld by more than 1, %ld by more than 2, worst %ld\n",
                    filter == Filter::Linear ? "LINEAR" : "NEAREST", cmp < 0 ? "no compare" : ("func " + std::to_string(cmp)).c_str(),
                    static_cast<int>(mode), t.total, t.differ, t.beyond1, t.beyond2, t.worst);
        tf.total += t.total, tf.differ += t.differ, tf.beyond1 += t.beyond1, tf.beyond2 += t.beyond2, tf.worst = std::max(tf.worst, t.worst);
        EXPECT_LE(percent(t.beyond2, t.total), 0.1) << "filter " << static_cast<int>(filter) << " func " << cmp << " mode "
                                                    << static_cast<int>(mode) << "; " << mesa::environment();
      }
    }
  }
  for (int f = 0; f < 2; ++f)
    std::printf("shadow maps, %s: %ld pixels, %.4f%% differ from llvmpipe, %.4f%% by more than 1, %.4f%% by more than 2, worst %ld\n",
                f ? "LINEAR" : "NEAREST", all[f].total, percent(all[f].differ, all[f].total), percent(all[f].beyond1, all[f].total),
                percent(all[f].beyond2, all[f].total), all[f].worst);
}

}  // namespace

namespace {

// Smooth points, lines and polygons against llvmpipe's antialiasing (its draw module's aapoint
// and aaline stages, which rasterize a textured quad whose alpha is the coverage), measured, not
// required to agree: one primitive per 32×32 cell, so no two overlap, white at alpha 1 blended
// SRC_ALPHA, ONE_MINUS_SRC_ALPHA over black, so each pixel's red is its 8-bit coverage.
struct SmoothStats {
  long prims = 0, either = 0, both = 0, only_ours = 0, only_theirs = 0, equal = 0, within8 = 0, sum_abs = 0, worst = 0;
  long ours_partial = 0, theirs_partial = 0;  // pixels of coverage strictly between 0 and 255
  double ours_total = 0, theirs_total = 0;
  void add(const Both& b) {
    for (int i = 0; i < kSize * kSize; ++i) {
      const int a = b.ours.color()[static_cast<std::size_t>(i)].r, t = b.theirs[static_cast<std::size_t>(i)].r;
      if (a == 0 && t == 0) continue;
      ++either;
      both += a != 0 && t != 0;
      only_ours += a != 0 && t == 0;
      only_theirs += a == 0 && t != 0;
      equal += a == t;
      within8 += std::abs(a - t) <= 8;
      sum_abs += std::abs(a - t);
      worst = std::max<long>(worst, std::abs(a - t));
      ours_total += a, theirs_total += t;
      ours_partial += a > 0 && a < 255, theirs_partial += t > 0 && t < 255;
    }
  }
  // With FFR_SMOOTH_DUMP set: the red values of both around window (x0, y0), for a look at the models.
  static void dump(const Both& b, int x0, int y0, int n) {
    if (!std::getenv("FFR_SMOOTH_DUMP")) return;
    for (int y = y0 + n - 1; y >= y0; --y) {
      for (int x = x0; x < x0 + n; ++x) std::printf("%4d", b.ours.color()[static_cast<std::size_t>(y) * kSize + x].r);
      std::printf("   |");
      for (int x = x0; x < x0 + n; ++x) std::printf("%4d", b.theirs[static_cast<std::size_t>(y) * kSize + x].r);
      std::printf("\n");
    }
  }
  void print(const char* what) const {
    std::printf("%s: %ld primitives, %ld pixels covered by either: both %ld, only ffraster %ld, only llvmpipe %ld; equal %ld (%.1f%%), "
                "within 8 %ld (%.1f%%), mean |diff| %.2f, worst %ld; partial coverage ffraster %ld llvmpipe %ld; total coverage "
                "ffraster %.0f llvmpipe %.0f (in 1/255)\n",
                what, prims, either, both, only_ours, only_theirs, equal, percent(equal, either), within8, percent(within8, either),
                static_cast<double>(sum_abs) / static_cast<double>(std::max(1L, either)), worst, ours_partial, theirs_partial, ours_total,
                theirs_total);
  }
};

DrawState smooth_state() {
  DrawState s;
  BlendState& b = s.fragment.blend;
  b.enabled = true;
  b.src_rgb = b.src_alpha = BlendFactor::SrcAlpha;
  b.dst_rgb = b.dst_alpha = BlendFactor::OneMinusSrcAlpha;
  s.current_color = {1, 1, 1, 1};
  return s;
}

TEST(MesaRaster, SmoothPointsMeasured) {
  std::mt19937_64 rng(31);
  std::uniform_int_distribution<int> sub(0, 255), size16(16, 16 * 14);
  SmoothStats st;
  for (int batch = 0; batch < 12; ++batch) {
    DrawState s = smooth_state();
    s.primitive = Primitive::Points;
    s.point.smooth = true;
    s.point.size = static_cast<float>(size16(rng) / 16.0);
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int cy = 0; cy < kSize / 32; ++cy)
      for (int cx = 0; cx < kSize / 32; ++cx) {
        v.positions.push_back(clip_of_window(32 * cx + 16 + sub(rng) / 256.0, 32 * cy + 16 + sub(rng) / 256.0));
        idx.push_back(static_cast<std::uint32_t>(idx.size()));
      }
    st.prims += static_cast<long>(idx.size());
    const Both both = draw_both(v, idx, s);
    if (batch < 2) SmoothStats::dump(both, 8, 8, 16);
    st.add(both);
  }
  st.print("smooth points (sizes 1 to 14)");
  EXPECT_GT(st.either, 5000);
  // llvmpipe (without multisampling) draws a smooth point as the aliased disc of the pixels whose
  // centres it holds; both approximate the disc's area.
  EXPECT_NEAR(st.ours_total, st.theirs_total, 0.01 * st.theirs_total) << mesa::environment();
}

TEST(MesaRaster, SmoothLinesMeasured) {
  std::mt19937_64 rng(32);
  std::uniform_int_distribution<int> end(4 * 256, 28 * 256 - 1), width16(16, 16 * 5);
  SmoothStats st;
  for (int batch = 0; batch < 12; ++batch) {
    DrawState s = smooth_state();
    s.primitive = Primitive::Lines;
    s.line.smooth = true;
    s.line.width = static_cast<float>(width16(rng) / 16.0);
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int cy = 0; cy < kSize / 32; ++cy)
      for (int cx = 0; cx < kSize / 32; ++cx)
        for (int k = 0; k < 2; ++k) {
          v.positions.push_back(clip_of_window(32 * cx + end(rng) / 256.0, 32 * cy + end(rng) / 256.0));
          idx.push_back(static_cast<std::uint32_t>(idx.size()));
        }
    st.prims += static_cast<long>(idx.size() / 2);
    const Both both = draw_both(v, idx, s);
    if (batch < 1) SmoothStats::dump(both, 0, 0, 32);
    st.add(both);
  }
  st.print("smooth lines (widths 1 to 5)");
  EXPECT_GT(st.either, 5000);
  // llvmpipe's aaline stage antialiases too: nearly the same coverage per pixel.
  EXPECT_NEAR(st.ours_total, st.theirs_total, 0.01 * st.theirs_total) << mesa::environment();
  EXPECT_GE(percent(st.within8, st.either), 90.0) << mesa::environment();
}

TEST(MesaRaster, SmoothPolygonsMeasured) {
  std::mt19937_64 rng(33);
  std::uniform_int_distribution<int> corner(2 * 256, 30 * 256 - 1);
  SmoothStats st;
  for (int batch = 0; batch < 6; ++batch) {
    DrawState s = smooth_state();
    s.polygon_smooth = true;
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int cy = 0; cy < kSize / 32; ++cy)
      for (int cx = 0; cx < kSize / 32; ++cx)
        for (int k = 0; k < 3; ++k) {
          v.positions.push_back(clip_of_window(32 * cx + corner(rng) / 256.0, 32 * cy + corner(rng) / 256.0));
          idx.push_back(static_cast<std::uint32_t>(idx.size()));
        }
    st.prims += static_cast<long>(idx.size() / 3);
    const Both both = draw_both(v, idx, s);
    if (batch < 1) SmoothStats::dump(both, 0, 0, 32);
    st.add(both);
  }
  st.print("smooth polygons");
  EXPECT_GT(st.either, 5000);
  // llvmpipe fills them aliased (GL_POLYGON_SMOOTH has no effect there); both cover the area.
  EXPECT_NEAR(st.ours_total, st.theirs_total, 0.01 * st.theirs_total) << mesa::environment();
}

}  // namespace
