// tests/random_case.h — seeded random draws for the differential tests: fast vs reference here,
// ffraster vs llvmpipe (tests/mesa_*) later. Not used by draw() itself.
// In: a seed and what to include. Out: a RandomCase — a framebuffer size, clear values and one
// or more passes (vertex arrays, indices, a valid DrawState, owned textures) — that is the same
// for the same seed on every machine (std::mt19937_64 and integer-derived floats only; no
// std::*_distribution, whose output is implementation-defined).
// Triangle kinds: random in clip space with random w, vertices exactly on pixel centres,
// shared-edge meshes, slivers, huge and off-screen triangles, triangles crossing the near plane
// or behind the eye, and (optionally) NaN / infinite / 1e30 coordinates.
#pragma once

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/draw.h"

namespace ffr::gen {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  // Draws its bits from `bytes` (four at a time, little-endian, the 32 bits repeated in both
  // halves; zeros once they run out) instead of the generator: the fuzz targets steer the same
  // case generator with their input.
  explicit Rng(std::span<const std::uint8_t> bytes) : bytes_(bytes), from_bytes_(true) {}
  std::uint64_t bits() {
    if (!from_bytes_) return g_();
    std::uint64_t v = 0;
    for (int i = 0; i < 4 && !bytes_.empty(); ++i) {
      v |= static_cast<std::uint64_t>(bytes_.front()) << (8 * i);
      bytes_ = bytes_.subspan(1);
    }
    return v << 32 | v;
  }
  int below(int n) { return static_cast<int>(bits() % static_cast<std::uint64_t>(n)); }  // 0 .. n-1
  int range(int lo, int hi) { return lo + below(hi - lo + 1); }                           // lo .. hi
  bool chance(int percent) { return below(100) < percent; }
  double unit() { return static_cast<double>(bits() >> 11) * 0x1p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  float f(double lo, double hi) { return static_cast<float>(uniform(lo, hi)); }
  std::uint8_t byte() { return static_cast<std::uint8_t>(bits()); }
  template <class E>
  E pick(int count) { return static_cast<E>(below(count)); }

 private:
  std::mt19937_64 g_;
  std::span<const std::uint8_t> bytes_;
  bool from_bytes_ = false;
};

struct Pass {
  VertexArrays vertices;
  std::vector<std::uint32_t> indices;
  DrawState state;
};

struct RandomCase {
  int width = 1, height = 1;
  Rgba8 clear_color{};
  double clear_depth = 1.0;
  std::vector<Pass> passes;
  std::vector<std::unique_ptr<Texture>> textures;  // owned; DrawState::textures point here
  std::size_t triangle_count() const {
    std::size_t n = 0;
    for (const Pass& p : passes) n += p.indices.size() / 3;
    return n;
  }
};

struct CaseOptions {
  int max_size = 48;          // framebuffer width and height in 1..max_size
  int max_passes = 3;
  int max_triangles = 8;      // per pass (meshes may add more)
  bool textures = true;
  bool non_finite = true;     // NaN, infinity, 1e30 coordinates in some triangles
  bool fragment_ops = true;   // blending, alpha test, fog, colour sum, masks; off: plain colour
  bool lighting = false;      // some passes lit (lights, light model, materials, normals)
  bool texgen = false;        // some units' coordinates generated (every mode, planes, normals)
  bool clip_planes = false;   // some passes with user clip planes, polygon offset, or drawn as points
  bool lines = false;         // some passes drawn as lines or line strips (widths, stipple, provoking vertex)
  bool stencil = false;       // some passes with the stencil test and its operations
};

inline Rgba8 random_rgba(Rng& r) { return {r.byte(), r.byte(), r.byte(), r.byte()}; }
inline glm::vec4 random_colour(Rng& r) {
  // Mostly exact k/255 values, sometimes arbitrary floats (also out of [0, 1], clamped by GL).
  if (r.chance(80)) return {static_cast<float>(r.byte()) / 255.0f, static_cast<float>(r.byte()) / 255.0f,
                            static_cast<float>(r.byte()) / 255.0f, static_cast<float>(r.byte()) / 255.0f};
  return {r.f(-0.2, 1.2), r.f(0, 1), r.f(0, 1), r.f(-0.1, 1.1)};
}

inline std::unique_ptr<Texture> random_texture(Rng& r) {
  const auto format = r.pick<BaseFormat>(6);
  auto image = [&](int w, int h) {
    TexImage img;
    img.width = w;
    img.height = h;
    img.texels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    for (auto& t : img.texels) t = random_rgba(r);
    return img;
  };
  if (r.chance(20)) {
    const int n = 1 << r.range(0, 4);
    std::array<std::vector<TexImage>, 6> faces;
    for (auto& f : faces) f.push_back(image(n, n));
    auto t = std::make_unique<Texture>(Texture::make_cube(format, std::move(faces)));
    if (r.chance(50)) t->generate_mipmaps();
    return t;
  }
  const bool pot = r.chance(75);
  const int w = pot ? 1 << r.range(0, 5) : r.range(1, 20), h = pot ? 1 << r.range(0, 5) : r.range(1, 20);
  auto t = std::make_unique<Texture>(Texture::make_2d(format, {image(w, h)}));
  if (r.chance(60)) t->generate_mipmaps();
  return t;
}

inline SamplerState random_sampler(Rng& r) {
  SamplerState s;
  s.min_filter = r.pick<Filter>(6);
  s.mag_filter = r.chance(50) ? Filter::Nearest : Filter::Linear;
  s.wrap_s = r.pick<Wrap>(5);
  s.wrap_t = r.pick<Wrap>(5);
  s.wrap_r = r.pick<Wrap>(5);
  s.border_color = random_rgba(r);
  if (r.chance(20)) s.lod_bias = r.f(-3, 3);
  if (r.chance(15)) s.min_lod = r.f(-2, 3), s.max_lod = r.f(0, 6);
  if (r.chance(10)) s.base_level = r.range(0, 2), s.max_level = r.range(0, 6);
  return s;
}

inline TexEnv random_env(Rng& r) {
  TexEnv e;
  e.mode = r.pick<TexEnvMode>(6);
  e.env_color = random_rgba(r);
  if (e.mode != TexEnvMode::Combine) return e;
  e.combine_rgb = r.pick<CombineFunc>(10);
  e.combine_alpha = r.pick<CombineFunc>(6);
  for (int i = 0; i < 3; ++i) {
    e.source_rgb[i] = r.pick<Source>(12);
    e.source_alpha[i] = r.pick<Source>(12);
    e.operand_rgb[i] = r.pick<Operand>(4);
    e.operand_alpha[i] = r.chance(50) ? Operand::SrcAlpha : Operand::OneMinusSrcAlpha;
  }
  const int scales[3] = {1, 2, 4};
  e.rgb_scale = scales[r.below(3)];
  e.alpha_scale = scales[r.below(3)];
  return e;
}

inline glm::mat4 random_projection(Rng& r, glm::mat4& modelview) {
  modelview = glm::mat4(1.0f);
  switch (r.below(4)) {
    case 0: return glm::mat4(1.0f);
    case 1: {  // perspective looking down -z at geometry around z = -3
      modelview = glm::translate(glm::mat4(1.0f), glm::vec3(r.f(-1, 1), r.f(-1, 1), r.f(-4, -1.5)));
      modelview = glm::rotate(modelview, r.f(0, 6.28), glm::normalize(glm::vec3(r.f(-1, 1), r.f(-1, 1), 1.0f)));
      return glm::perspective(r.f(0.5, 1.5), r.f(0.5, 2), r.f(0.05, 1), r.f(5, 100));
    }
    case 2: return glm::ortho(-1.5f, 1.5f, -1.2f, 1.3f, -2.0f, 2.0f);
    default: {  // an arbitrary matrix near the identity
      glm::mat4 m(1.0f);
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) m[c][k] += r.f(-0.3, 0.3);
      return m;
    }
  }
}

// Clip-space position whose window position (identity matrices, full viewport) is (x, y).
inline glm::vec4 clip_at_window(double x, double y, double z, int w, int h) {
  return {static_cast<float>(2.0 * x / w - 1.0), static_cast<float>(2.0 * y / h - 1.0), static_cast<float>(z), 1.0f};
}

// Appends `count` triangles of random kinds to the pass.
inline void random_triangles(Rng& r, Pass& p, int count, int width, int height, bool non_finite) {
  VertexArrays& v = p.vertices;
  auto add = [&](glm::vec4 pos) {
    v.positions.push_back(pos);
    return static_cast<std::uint32_t>(v.positions.size() - 1);
  };
  for (int t = 0; t < count; ++t) {
    const int kind = r.below(non_finite ? 10 : 9);
    std::array<glm::vec4, 3> q;
    switch (kind) {
      case 0:
      case 1:  // random in and around the view volume, random positive w
        for (auto& c : q) {
          const float w = r.chance(50) ? 1.0f : r.f(0.2, 4);
          c = {r.f(-1.3, 1.3) * w, r.f(-1.3, 1.3) * w, r.f(-1, 1) * w, w};
        }
        break;
      case 2:  // vertices on pixel centres (or pixel corners, or 1/256 grid points)
        for (auto& c : q) {
          const double gx = r.chance(50) ? r.range(-2, width + 2) + 0.5 : r.range(-2 * 256, (width + 2) * 256) / 256.0;
          const double gy = r.chance(50) ? r.range(-2, height + 2) + 0.5 : r.range(-2 * 256, (height + 2) * 256) / 256.0;
          c = clip_at_window(gx, gy, r.uniform(-0.9, 0.9), width, height);
        }
        break;
      case 3: {  // sliver: nearly collinear
        const glm::vec4 a{r.f(-1, 1), r.f(-1, 1), r.f(-1, 1), 1}, b{r.f(-1, 1), r.f(-1, 1), r.f(-1, 1), 1};
        const float s = r.f(0, 1);
        q = {a, b, a + s * (b - a) + glm::vec4(r.f(-0.01, 0.01), r.f(-0.01, 0.01), 0, 0)};
        break;
      }
      case 4:  // huge
        for (auto& c : q) c = {r.f(-1e5, 1e5), r.f(-1e5, 1e5), r.f(-0.5, 0.5), 1};
        break;
      case 5:  // mostly off-screen
        for (auto& c : q) c = {r.f(-8, 8), r.f(-8, 8), r.f(-1, 1), 1};
        break;
      case 6:  // crossing the near plane (z = -w) and w = 0
        for (auto& c : q) {
          const float w = r.f(-1, 2);
          c = {r.f(-1.5, 1.5), r.f(-1.5, 1.5), r.f(-2, 2), r.chance(10) ? 0.0f : w};
        }
        break;
      case 7:  // behind the eye or beyond far
        for (auto& c : q) {
          const float w = r.f(-2, -0.1);
          c = {r.f(-1, 1) * w, r.f(-1, 1) * w, r.f(-1, 1) * w, w};
        }
        if (r.chance(50))
          for (auto& c : q) c.z = 1.5f * std::abs(c.w);
        break;
      case 8: {  // a small triangle (a few pixels)
        const double cx = r.uniform(0, width), cy = r.uniform(0, height);
        for (auto& c : q) c = clip_at_window(cx + r.uniform(-3, 3), cy + r.uniform(-3, 3), r.uniform(-1, 1), width, height);
        break;
      }
      default: {  // non-finite and enormous values
        const float bad[] = {std::nanf(""), INFINITY, -INFINITY, 1e30f, -1e30f, 3e38f, 0.0f};
        for (auto& c : q) c = {r.f(-1, 1), r.f(-1, 1), r.f(-1, 1), 1};
        q[r.below(3)][r.below(4)] = bad[r.below(7)];
        if (r.chance(50)) q[r.below(3)][r.below(4)] = bad[r.below(7)];
        break;
      }
    }
    for (auto& c : q) p.indices.push_back(add(c));
  }
}

// A mesh of (n+1)² vertices over [-1, 1]² (the border exactly on the square, interior jittered),
// two triangles per cell with a random diagonal: every interior edge is shared. `jitter` is in
// half cells; below 0.5 every cell stays convex and the mesh covers the square exactly once.
inline void random_mesh(Rng& r, Pass& p, int n, double jitter, float z) {
  VertexArrays& v = p.vertices;
  const auto base = static_cast<std::uint32_t>(v.positions.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      if (i > 0 && i < n) x += r.uniform(-jitter, jitter) / n;
      if (j > 0 && j < n) y += r.uniform(-jitter, jitter) / n;
      v.positions.push_back({static_cast<float>(x), static_cast<float>(y), z, 1.0f});
    }
  auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      const bool flip = r.chance(50);
      const std::uint32_t tri[6] = {a, b, flip ? d : c, flip ? b : a, c, d};
      for (std::uint32_t k : tri) p.indices.push_back(k);
    }
}

// Fills the per-vertex arrays the state reads, with random values.
inline void random_attributes(Rng& r, Pass& p) {
  VertexArrays& v = p.vertices;
  const std::size_t n = v.positions.size();
  const bool constant = r.chance(15);
  const glm::vec4 k = random_colour(r);
  if (r.chance(85))
    for (std::size_t i = 0; i < n; ++i) v.colors.push_back(constant ? k : random_colour(r));
  if (r.chance(70))
    for (std::size_t i = 0; i < n; ++i) v.secondary_colors.push_back(random_colour(r));
  if (r.chance(50))
    for (std::size_t i = 0; i < n; ++i) v.fog_coords.push_back(r.f(-1, 6));
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!p.state.fragment.units[u].enabled || r.chance(10)) continue;
    const double scale = r.chance(30) ? r.uniform(2, 8) : 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const float q = r.chance(70) ? 1.0f : r.f(0.3, 2);
      v.texcoords[u].push_back({static_cast<float>(r.uniform(-0.5, 1.5) * scale) * q, static_cast<float>(r.uniform(-0.5, 1.5) * scale) * q,
                                r.f(-1, 1) * q, q});
    }
  }
}

// Lighting for a pass whose geometry is made: random lights (directional, positional, spots,
// attenuation), light model, both materials, colour material, normal handling, and normals.
inline void random_lighting(Rng& r, Pass& p) {
  LightingState& L = p.state.lighting;
  L.enabled = true;
  auto col = [&](double k) { return glm::vec4(r.f(0, k), r.f(0, k), r.f(0, k), r.f(0, 1)); };
  for (LightSource& l : L.lights) {
    l.enabled = r.chance(30);
    l.ambient = col(0.3), l.diffuse = col(1), l.specular = col(1);
    l.position = {r.f(-4, 4), r.f(-4, 4), r.f(-3, 4), r.chance(50) ? 0.0f : (r.chance(80) ? 1.0f : r.f(0.5, 2))};
    l.spot_direction = {r.f(-1, 1), r.f(-1, 1), r.f(-1, 1)};
    if (r.chance(30)) l.spot_cutoff = r.f(0, 90), l.spot_exponent = r.f(0, 128);
    if (r.chance(40)) l.constant_attenuation = r.f(0.2, 2), l.linear_attenuation = r.f(0, 1), l.quadratic_attenuation = r.f(0, 0.5);
  }
  L.lights[static_cast<std::size_t>(r.range(0, kMaxLights - 1))].enabled = true;
  L.model_ambient = col(0.4);
  L.local_viewer = r.chance(50), L.two_side = r.chance(40), L.separate_specular = r.chance(50);
  for (Material& m : L.material) {
    m.ambient = col(1), m.diffuse = col(1), m.specular = col(1), m.emission = col(0.3);
    m.shininess = r.chance(20) ? 0.0f : r.f(0, 128);
  }
  L.color_material = r.chance(40);
  L.color_material_face = r.pick<MaterialFace>(3);
  L.color_material_mode = r.pick<ColorMaterialMode>(5);
  L.normalize = r.chance(40), L.rescale_normal = r.chance(30);
  VertexArrays& v = p.vertices;
  if (r.chance(85))
    for (std::size_t i = 0; i < v.positions.size(); ++i) v.normals.push_back({r.f(-1, 1), r.f(-1, 1), r.f(-1, 1)});
  else
    p.state.current_normal = {r.f(-1, 1), r.f(-1, 1), r.f(-1, 1)};
}

// Texture coordinate generation on some enabled units: every mode a coordinate allows, random
// planes, normals per vertex (or the current normal), sometimes NORMALIZE or RESCALE_NORMAL.
inline void random_texgen(Rng& r, Pass& p) {
  bool any = false;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!p.state.fragment.units[u].enabled || r.chance(40)) continue;
    TexGenState& g = p.state.texgen[u];
    for (int k = 0; k < 4; ++k) {
      if (r.chance(40)) continue;
      const int modes = k < 2 ? 5 : (k < 3 ? 4 : 2);  // q: the linear modes only; r: no sphere map
      int m = r.range(1, modes);
      if (k == 2 && m >= 3) m += 1;
      g.mode[static_cast<std::size_t>(k)] = static_cast<TexGenMode>(m);
      g.object_plane[static_cast<std::size_t>(k)] = {r.f(-2, 2), r.f(-2, 2), r.f(-2, 2), r.f(-1, 1)};
      g.eye_plane[static_cast<std::size_t>(k)] = {r.f(-2, 2), r.f(-2, 2), r.f(-2, 2), r.f(-1, 1)};
      any = true;
    }
  }
  if (!any) return;
  if (!p.state.lighting.enabled) p.state.lighting.normalize = r.chance(40), p.state.lighting.rescale_normal = r.chance(30);
  VertexArrays& v = p.vertices;
  if (v.normals.empty() && r.chance(85))
    for (std::size_t i = 0; i < v.positions.size(); ++i) v.normals.push_back({r.f(-1, 1), r.f(-1, 1), r.f(-1, 1)});
  else if (v.normals.empty())
    p.state.current_normal = {r.f(-1, 1), r.f(-1, 1), r.f(-1, 1)};
}

inline DrawState random_state(Rng& r, RandomCase& c, const CaseOptions& o) {
  DrawState s;
  s.projection = random_projection(r, s.modelview);
  if (r.chance(20)) s.viewport = {r.range(-10, c.width / 2), r.range(-10, c.height / 2), r.range(1, c.width + 10), r.range(1, c.height + 10)};
  if (r.chance(15)) s.scissor = {true, r.range(-5, c.width / 2), r.range(-5, c.height / 2), r.range(0, c.width), r.range(0, c.height)};
  s.shade_model = r.chance(25) ? ShadeModel::Flat : ShadeModel::Smooth;
  s.cull = {r.chance(30), r.pick<CullFace>(3), r.chance(50) ? FrontFace::Ccw : FrontFace::Cw};
  s.current_color = random_colour(r);
  s.current_secondary_color = random_colour(r);
  s.current_fog_coord = r.f(0, 3);
  s.depth.test = r.chance(60);
  s.depth.func = r.pick<CompareFunc>(8);
  s.depth.mask = r.chance(80);
  if (r.chance(20)) s.depth.range_near = r.uniform(0, 1), s.depth.range_far = r.uniform(0, 1);
  FragmentState& f = s.fragment;
  if (o.textures && r.chance(60)) {
    const int units = r.range(1, r.chance(20) ? 8 : 3);
    for (int u = 0; u < units; ++u) {
      if (r.chance(20)) continue;
      c.textures.push_back(random_texture(r));
      s.textures[u] = c.textures.back().get();
      s.samplers[u] = random_sampler(r);
      if (r.chance(50)) s.samplers[u].min_filter = r.chance(50) ? Filter::Nearest : Filter::Linear;  // fewer incomplete units
      f.units[u].enabled = r.chance(90);
      f.units[u].env = random_env(r);
      if (r.chance(15)) {
        glm::mat4& m = s.texture_matrix[u];
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) m[i][j] = (i == j ? 1.0f : 0.0f) + r.f(-0.5, 0.5);
      }
    }
  }
  if (o.fragment_ops) {
    f.color_sum = r.chance(30);
    f.fog = r.chance(30);
    f.fog_color = random_rgba(r);
    s.fog = {r.pick<FogMode>(3), r.chance(50) ? FogSource::FragmentDepth : FogSource::FogCoord, r.f(0, 2), r.f(-1, 2), r.f(0, 5)};
    if (r.chance(5)) s.fog.end = s.fog.start;
    f.alpha_test = {r.chance(25), r.pick<CompareFunc>(8), r.byte()};
    BlendState& b = f.blend;
    b.enabled = r.chance(50);
    b.src_rgb = r.pick<BlendFactor>(15);
    b.src_alpha = r.pick<BlendFactor>(15);
    b.dst_rgb = r.pick<BlendFactor>(14);
    b.dst_alpha = r.pick<BlendFactor>(14);
    b.equation_rgb = r.pick<BlendEquation>(5);
    b.equation_alpha = r.chance(70) ? b.equation_rgb : r.pick<BlendEquation>(5);
    b.color = random_rgba(r);
    if (r.chance(15)) f.color_mask = {r.chance(50), r.chance(50), r.chance(50), r.chance(50)};
  }
  return s;
}

inline RandomCase random_case(Rng& r, const CaseOptions& o = {}) {
  RandomCase c;
  c.width = r.range(1, o.max_size);
  c.height = r.range(1, o.max_size);
  c.clear_color = random_rgba(r);
  c.clear_depth = r.chance(70) ? 1.0 : r.uniform(0, 1);
  const int passes = r.range(1, o.max_passes);
  for (int k = 0; k < passes; ++k) {
    Pass p;
    p.state = random_state(r, c, o);
    if (r.chance(35)) {  // identity transforms: window positions are exactly what the generator chose
      p.state.modelview = p.state.projection = glm::mat4(1.0f);
      p.state.viewport = {};
    }
    if (k > 0 && r.chance(40)) {
      // A second pass over the previous pass's geometry (multi-pass: LEQUAL / EQUAL, blending).
      p.vertices.positions = c.passes.back().vertices.positions;
      for (const std::uint32_t i : c.passes.back().indices)
        if (i != kPrimitiveRestart) p.indices.push_back(i);
      p.state.modelview = c.passes.back().state.modelview;
      p.state.projection = c.passes.back().state.projection;
      p.state.viewport = c.passes.back().state.viewport;
      p.state.depth.test = true;
      p.state.depth.func = r.chance(50) ? CompareFunc::Equal : CompareFunc::Lequal;
    } else if (r.chance(25)) {
      random_mesh(r, p, r.range(1, 6), r.uniform(0, 0.9), r.f(-0.9, 0.9));
    } else {
      random_triangles(r, p, r.range(1, o.max_triangles), c.width, c.height, o.non_finite);
    }
    random_attributes(r, p);
    if (o.lighting && r.chance(60)) random_lighting(r, p);
    if (o.texgen && r.chance(50)) random_texgen(r, p);
    if (o.clip_planes && r.chance(25)) {  // polygon offset, with the clip-plane family of vertex-stage options
      p.state.polygon_offset_fill = true;
      p.state.polygon_offset_factor = r.f(-4, 4);
      p.state.polygon_offset_units = r.chance(50) ? static_cast<float>(r.range(-3, 3)) : r.f(-1e6, 1e6);
    }
    if (o.clip_planes && r.chance(15)) {  // the pass's indices as points
      p.state.primitive = Primitive::Points;
      p.state.point.size = r.chance(50) ? static_cast<float>(r.range(1, 9)) : r.f(0.3, 12);
      if (r.chance(40)) p.state.point.attenuation = {r.f(0.05, 2), r.f(0, 1), r.f(0, 0.5)};
      if (r.chance(30)) p.state.point.min_size = r.f(0, 4), p.state.point.max_size = r.f(0, 10);
    }
    if (o.lines && r.chance(30)) {  // the pass's indices as segments, or as strips with restarts
      const bool strip = r.chance(50);
      p.state.primitive = strip ? Primitive::LineStrip : Primitive::Lines;
      p.state.polygon_offset_fill = false;
      if (strip)
        for (std::size_t i = 3; i < p.indices.size(); i += 4)
          if (r.chance(30)) p.indices.insert(p.indices.begin() + static_cast<std::ptrdiff_t>(i), kPrimitiveRestart);
      p.state.line.width = r.chance(50) ? static_cast<float>(r.range(1, 6)) : r.f(0.3, 9);
      if (r.chance(30)) p.state.line.stipple = {true, static_cast<std::uint16_t>(r.range(0, 0xFFFF)), r.range(1, 4)};
      p.state.line.first_vertex_provokes = r.chance(25);
    } else if (o.lines && r.chance(20)) {  // polygon modes per face, edge flags, their offsets
      const PolygonMode modes[3] = {PolygonMode::Fill, PolygonMode::Line, PolygonMode::Point};
      p.state.polygon_mode = {modes[r.range(0, 2)], modes[r.range(0, 2)]};
      if (r.chance(50)) {
        p.vertices.edge_masks.resize(p.indices.size() / 3);
        for (auto& m : p.vertices.edge_masks) m = static_cast<std::uint8_t>(r.range(0, 7));
      }
      p.state.line.width = r.chance(50) ? 1.0f : r.f(0.5, 5);
      if (r.chance(25)) p.state.line.stipple = {true, static_cast<std::uint16_t>(r.range(0, 0xFFFF)), r.range(1, 3)};
      p.state.point.size = r.chance(50) ? 1.0f : r.f(0.5, 6);
      p.state.polygon_offset_line = r.chance(30), p.state.polygon_offset_point = r.chance(30);
      p.state.polygon_offset_factor = r.f(-4, 4);
      p.state.polygon_offset_units = static_cast<float>(r.range(-3, 3));
    }
    if (o.stencil && r.chance(40)) {
      const StencilOp ops[] = {StencilOp::Keep, StencilOp::Zero, StencilOp::Replace, StencilOp::Incr,
                               StencilOp::Decr, StencilOp::Invert, StencilOp::IncrWrap, StencilOp::DecrWrap};
      p.state.stencil = {true, static_cast<CompareFunc>(r.range(0, 7)), r.range(-2, 260), static_cast<std::uint8_t>(r.chance(50) ? 0xFF : r.range(0, 255)),
                         static_cast<std::uint8_t>(r.chance(50) ? 0xFF : r.range(0, 255)), ops[r.range(0, 7)], ops[r.range(0, 7)], ops[r.range(0, 7)]};
    }
    if (o.stencil && r.chance(15)) {  // the colour logic op, in place of blending
      p.state.fragment.logic_op_enabled = true;
      p.state.fragment.logic_op = static_cast<LogicOp>(r.range(0, 15));
    }
    if (o.lines && r.chance(15)) {  // the polygon stipple
      p.state.polygon_stipple = true;
      for (auto& row : p.state.stipple) row = static_cast<std::uint32_t>(r.range(0, 0xFFFF)) << 16 | static_cast<std::uint32_t>(r.range(0, 0xFFFF));
    }
    if (o.clip_planes && r.chance(40))
      for (ClipPlaneState& cp : p.state.clip_planes)
        if (r.chance(35)) cp = {true, glm::dvec4(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-0.5, 0.5))};
    c.passes.push_back(std::move(p));
  }
  return c;
}

inline RandomCase random_case(std::uint64_t seed, const CaseOptions& o = {}) {
  Rng r(seed * 0x9E3779B97F4A7C15ull + 1);
  return random_case(r, o);
}

// ---------------------------------------------------------------------------------------------
// Replaying one case: FFRASTER_SEED=N (decimal, or hex with 0x) makes every seeded corpus of
// the test run only seed N, with that corpus's own options, and print the case's details
// (print_replayed), e.g. FFRASTER_SEED=4711 build/tests/raster_corpus_test
// --gtest_filter='*FullStates'. Aggregate checks of a whole corpus (enough triangles, ...) are
// skipped then (replaying()).

// The seed FFRASTER_SEED names; nullopt when it is unset or empty. Throws std::invalid_argument
// for anything but a non-negative integer (GoogleTest reports it as the test's failure).
inline std::optional<std::uint64_t> replay_seed() {
  const char* v = std::getenv("FFRASTER_SEED");
  if (v == nullptr || *v == '\0') return std::nullopt;
  const std::string text(v);
  const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  char* end = nullptr;
  errno = 0;
  const unsigned long long n = std::strtoull(text.c_str(), &end, hex ? 16 : 10);
  if (text[0] == '-' || text[0] == '+' || text[0] == ' ' || errno != 0 || end == nullptr || *end != '\0' || end == text.c_str())
    throw std::invalid_argument("FFRASTER_SEED=" + text + ": expected a seed, a non-negative integer (decimal or 0x hex)");
  return static_cast<std::uint64_t>(n);
}

inline bool replaying() { return replay_seed().has_value(); }

// The seeds of a corpus: first .. first + count - 1 ...
inline std::vector<std::uint64_t> corpus_seeds_unreplayed(std::uint64_t first, std::uint64_t count) {
  std::vector<std::uint64_t> seeds(static_cast<std::size_t>(count));
  for (std::uint64_t i = 0; i < count; ++i) seeds[static_cast<std::size_t>(i)] = first + i;
  return seeds;
}
// ... or only FFRASTER_SEED's when it is set.
inline std::vector<std::uint64_t> corpus_seeds(std::uint64_t first, std::uint64_t count) {
  if (const auto n = replay_seed()) return {*n};
  return corpus_seeds_unreplayed(first, count);
}

// One case in words: its size and clear values, then per pass its geometry, the draw state
// beyond the fragment state (matrices, viewport, scissor, culling, shading, depth, fog), the
// fragment state (combiners' to_string) and each enabled unit's texture and sampler.
inline std::string describe(const RandomCase& c) {
  std::ostringstream s;
  auto mat = [&](const glm::mat4& m) {
    s << "[";
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) s << (col + row > 0 ? " " : "") << m[col][row];
    s << "]";
  };
  s << c.width << "x" << c.height << ", clear colour " << to_string(c.clear_color) << ", clear depth " << c.clear_depth << ", "
    << c.passes.size() << " pass(es), " << c.triangle_count() << " triangle(s)\n";
  for (std::size_t k = 0; k < c.passes.size(); ++k) {
    const Pass& p = c.passes[k];
    const DrawState& d = p.state;
    const VertexArrays& v = p.vertices;
    s << "pass " << k << ": " << v.positions.size() << " vertices, " << p.indices.size() / 3 << " triangles; colours " << v.colors.size()
      << ", secondary " << v.secondary_colors.size() << ", normals " << v.normals.size() << ", fog coords " << v.fog_coords.size() << "\n";
    s << "  modelview ";
    mat(d.modelview);
    s << "\n  projection ";
    mat(d.projection);
    s << "\n  viewport " << d.viewport.x << " " << d.viewport.y << " " << d.viewport.width << "x" << d.viewport.height << ", scissor "
      << (d.scissor.enabled ? "on " : "off ") << d.scissor.x << " " << d.scissor.y << " " << d.scissor.width << "x" << d.scissor.height
      << ", cull " << (d.cull.enabled ? "on" : "off") << " mode " << static_cast<int>(d.cull.mode) << " front "
      << static_cast<int>(d.cull.front) << ", shade " << static_cast<int>(d.shade_model) << "\n";
    s << "  primitive " << static_cast<int>(d.primitive) << ", polygon modes " << static_cast<int>(d.polygon_mode[0]) << "/"
      << static_cast<int>(d.polygon_mode[1]) << ", edge masks " << p.vertices.edge_masks.size() << ", line width " << d.line.width
      << " stipple " << d.line.stipple.enabled << " " << d.line.stipple.pattern << "x" << d.line.stipple.factor << ", point size "
      << d.point.size << ", offsets fill/line/point " << d.polygon_offset_fill << d.polygon_offset_line << d.polygon_offset_point << "\n";
    s << "  depth test " << d.depth.test << " func " << name(d.depth.func) << " mask " << d.depth.mask << " range [" << d.depth.range_near
      << ", " << d.depth.range_far << "]; fog mode " << static_cast<int>(d.fog.mode) << " source " << static_cast<int>(d.fog.source)
      << " density " << d.fog.density << " start " << d.fog.start << " end " << d.fog.end << "\n";
    s << "  current colour (" << d.current_color.r << ", " << d.current_color.g << ", " << d.current_color.b << ", " << d.current_color.a
      << ")\n";
    s << "  fragment state: " << to_string(d.fragment) << "\n";
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      if (!d.fragment.units[u].enabled) continue;
      const Texture* t = d.textures[u];
      const SamplerState& sm = d.samplers[u];
      s << "  unit " << u << ": ";
      if (t == nullptr) {
        s << "no texture\n";
        continue;
      }
      s << (t->target() == TextureTarget::CubeMap ? "cube map " : "2D ") << name(t->format()) << " " << t->level(0).width << "x"
        << t->level(0).height << ", " << t->level_count() << " level(s), " << (t->complete(sm) ? "complete" : "incomplete")
        << "; min " << static_cast<int>(sm.min_filter) << " mag " << static_cast<int>(sm.mag_filter) << " wrap "
        << static_cast<int>(sm.wrap_s) << static_cast<int>(sm.wrap_t) << static_cast<int>(sm.wrap_r) << " lod [" << sm.min_lod << ", "
        << sm.max_lod << "] bias " << sm.lod_bias << " levels " << sm.base_level << ".." << sm.max_level << "\n";
    }
  }
  return s.str();
}

// When replaying, prints the case under a heading naming the seed (stdout, which GoogleTest
// shows); otherwise nothing.
inline void print_replayed(std::uint64_t seed, const RandomCase& c) {
  if (!replaying()) return;
  std::printf("FFRASTER_SEED=%llu:\n%s", static_cast<unsigned long long>(seed), describe(c).c_str());
  std::fflush(stdout);
}

}  // namespace ffr::gen
