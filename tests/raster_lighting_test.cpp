// tests/raster_lighting_test.cpp — vertex lighting (GL 1.5 §2.14.1) and normals (§2.11.3):
// LightingPlan against a plain statement of the spec's equation in long double on random
// lights, materials and models (every channel within 1e-12 of it, so the 8-bit result can only
// differ where the exact value lies within 1e-12 of a rounding tie); values the spec fixes
// exactly; lit draws through draw() equal draw_reference() byte for byte (one- and two-sided,
// flat, clipped, every thread count).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/draw.h"
#include "raster/geometry.h"
#include "raster/lighting.h"

namespace {

using namespace ffr;
using LD = long double;

struct V3 {
  LD x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(LD k, V3 a) { return {k * a.x, k * a.y, k * a.z}; }
V3 mul(V3 a, V3 b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
LD dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 unit(V3 a) { return (1.0L / std::sqrt(dot(a, a))) * a; }
V3 v3(const glm::vec4& c) { return {c.x, c.y, c.z}; }
V3 v3(const glm::vec3& c) { return {c.x, c.y, c.z}; }
LD clamp01(LD v) { return v < 0 ? 0 : (v > 1 ? 1 : v); }

// The equation as the spec writes it, one light after another; face 1 uses the back material
// and the normal negated.
std::array<LD, 8> spec_lighting(const LightingState& s, V3 V, V3 n, const glm::vec4& colour, int face) {
  Material m = s.material[static_cast<std::size_t>(face)];
  const bool tracks = s.color_material && (s.color_material_face == MaterialFace::FrontAndBack || static_cast<int>(s.color_material_face) == face);
  if (tracks) {
    switch (s.color_material_mode) {
      case ColorMaterialMode::Emission: m.emission = colour; break;
      case ColorMaterialMode::Ambient: m.ambient = colour; break;
      case ColorMaterialMode::Diffuse: m.diffuse = colour; break;
      case ColorMaterialMode::Specular: m.specular = colour; break;
      case ColorMaterialMode::AmbientAndDiffuse: m.ambient = m.diffuse = colour; break;
    }
  }
  if (face == 1) n = -1.0L * n;
  V3 c = v3(m.emission) + mul(v3(m.ambient), v3(s.model_ambient)), sec{};
  for (const LightSource& l : s.lights) {
    if (!l.enabled) continue;
    V3 vp;
    LD att = 1;
    if (l.position.w != 0) {
      const V3 P = (1.0L / l.position.w) * v3(l.position);
      const LD d = std::sqrt(dot(P - V, P - V));
      vp = unit(P - V);
      att = 1.0L / (l.constant_attenuation + l.linear_attenuation * d + l.quadratic_attenuation * d * d);
    } else {
      vp = unit(v3(l.position));
    }
    LD spot = 1;
    if (l.spot_cutoff != 180) {
      const LD sd = dot(-1.0L * vp, unit(v3(l.spot_direction)));
      spot = sd >= std::cos(static_cast<LD>(l.spot_cutoff) * std::numbers::pi_v<LD> / 180) ? std::pow(sd, static_cast<LD>(l.spot_exponent)) : 0;
    }
    const LD nd = std::max(dot(n, vp), 0.0L);
    const V3 h = unit(vp + (s.local_viewer ? unit(-1.0L * V) : V3{0, 0, 1}));
    const LD spec = nd != 0 ? std::pow(std::max(dot(n, h), 0.0L), static_cast<LD>(m.shininess)) : 0;
    const V3 amb = mul(v3(m.ambient), v3(l.ambient)), dif = nd * mul(v3(m.diffuse), v3(l.diffuse));
    const V3 spc = spec * mul(v3(m.specular), v3(l.specular));
    c = c + (att * spot) * (amb + dif);
    if (s.separate_specular) sec = sec + (att * spot) * spc;
    else c = c + (att * spot) * spc;
  }
  return {clamp01(c.x), clamp01(c.y), clamp01(c.z), clamp01(m.diffuse.w), clamp01(sec.x), clamp01(sec.y), clamp01(sec.z), 0};
}

float uni(std::mt19937& rng, float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
glm::vec4 colour(std::mt19937& rng) { return {uni(rng, 0, 1), uni(rng, 0, 1), uni(rng, 0, 1), uni(rng, 0, 1)}; }

LightingState random_state(std::mt19937& rng) {
  LightingState s;
  s.enabled = true;
  for (LightSource& l : s.lights) {
    l.enabled = rng() % 3 == 0;
    l.ambient = 0.3f * colour(rng), l.diffuse = colour(rng), l.specular = colour(rng);
    l.position = {uni(rng, -4, 4), uni(rng, -4, 4), uni(rng, -2, 4), rng() % 2 ? 1.0f : 0.0f};
    if (rng() % 4 == 0) l.position.w = uni(rng, 0.5f, 2);
    l.spot_direction = {uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1)};
    l.spot_cutoff = rng() % 2 ? 180.0f : uni(rng, 0, 90);
    l.spot_exponent = uni(rng, 0, 128);
    l.constant_attenuation = uni(rng, 0.1f, 2), l.linear_attenuation = uni(rng, 0, 1), l.quadratic_attenuation = uni(rng, 0, 0.5f);
  }
  s.lights[rng() % kMaxLights].enabled = true;
  s.model_ambient = 0.3f * colour(rng);
  s.local_viewer = rng() % 2, s.two_side = rng() % 2, s.separate_specular = rng() % 2;
  for (Material& m : s.material) {
    m.ambient = colour(rng), m.diffuse = colour(rng), m.specular = colour(rng), m.emission = 0.2f * colour(rng);
    m.shininess = rng() % 4 == 0 ? 0.0f : uni(rng, 0, 128);
  }
  s.color_material = rng() % 2;
  s.color_material_face = static_cast<MaterialFace>(rng() % 3);
  s.color_material_mode = static_cast<ColorMaterialMode>(rng() % 5);
  return s;
}

TEST(RasterLighting, WithinOneInATrillionOfTheSpecEquation) {
  std::mt19937 rng(1234);
  LD worst = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const LightingState s = random_state(rng);
    const LightingPlan plan(s, glm::dmat4(1.0));
    const glm::dvec4 eye(uni(rng, -3, 3), uni(rng, -3, 3), uni(rng, -6, 0), 1.0);
    const glm::dvec3 n = glm::normalize(glm::dvec3(uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1)));
    const glm::vec4 c = colour(rng);
    for (int face = 0; face < 2; ++face) {
      const LitColours got = plan.light(eye, n, glm::dvec4(c), face);
      const std::array<LD, 8> want = spec_lighting(s, {eye.x, eye.y, eye.z}, {n.x, n.y, n.z}, c, face);
      for (int k = 0; k < 4; ++k) {
        worst = std::max(worst, std::fabs(static_cast<LD>(got.primary[k]) - want[static_cast<std::size_t>(k)]));
        worst = std::max(worst, std::fabs(static_cast<LD>(got.secondary[k]) - want[static_cast<std::size_t>(4 + k)]));
      }
    }
  }
  EXPECT_LT(worst, 1e-12L);
}

TEST(RasterLighting, ValuesTheSpecFixes) {
  LightingState s;  // GL's defaults: light 0 white, directional along +z; material diffuse 0.8
  s.enabled = true;
  s.lights[0].enabled = true;
  const LightingPlan plan(s, glm::dmat4(1.0));
  // n·VP = 1: e + a·a_cs + a·a_cl + d·d_cl = 0 + 0.2·0.2 + 0 + 0.8 (as floats), specular 0.
  const LitColours c = plan.light({0, 0, -5, 1}, {0, 0, 1}, {1, 1, 1, 1}, 0);
  const double want = static_cast<double>(0.2f) * static_cast<double>(0.2f) + static_cast<double>(0.8f);
  EXPECT_EQ(c.primary.x, want);
  EXPECT_EQ(c.primary.w, static_cast<double>(1.0f));
  EXPECT_EQ(c.secondary.x, 0.0);
  // Facing away from the light: the ambient terms only.
  EXPECT_EQ(plan.light({0, 0, -5, 1}, {0, 0, -1}, {1, 1, 1, 1}, 0).primary.x, static_cast<double>(0.2f) * static_cast<double>(0.2f));
  // The back face negates the normal.
  EXPECT_EQ(plan.light({0, 0, -5, 1}, {0, 0, -1}, {1, 1, 1, 1}, 1).primary.x, want);
  // A spot light outside its cone adds nothing, not even ambient.
  LightingState t = s;
  t.lights[0] = LightSource{};
  t.lights[0].enabled = true;
  t.lights[0].ambient = {1, 1, 1, 1};
  t.lights[0].position = {0, 0, 0, 1};
  t.lights[0].spot_cutoff = 10;
  t.lights[0].spot_direction = {0, 0, 1};  // pointing away from the vertex at z = -5
  EXPECT_EQ(LightingPlan(t, glm::dmat4(1.0)).light({0, 0, -5, 1}, {0, 0, 1}, {1, 1, 1, 1}, 0).primary.x,
            static_cast<double>(0.2f) * static_cast<double>(0.2f));
  // Quadratic attenuation at distance 2: 1 / (1 + 0 + 1·4).
  t.lights[0].spot_cutoff = 180;
  t.lights[0].quadratic_attenuation = 1;
  t.material[0].ambient = {1, 1, 1, 1};
  t.model_ambient = {0, 0, 0, 1};
  EXPECT_EQ(LightingPlan(t, glm::dmat4(1.0)).light({0, 0, -2, 1}, {0, 0, -1}, {1, 1, 1, 1}, 0).primary.x, 0.2);
}

TEST(RasterLighting, NormalsByTheInverseTransposeRescaledAndNormalised) {
  // A non-uniform scale: the inverse transpose keeps the normal perpendicular to the surface.
  const glm::dmat4 mv = glm::dmat4(glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1)));
  LightingState s;
  const glm::dvec3 n = LightingPlan(s, mv).eye_normal({1, 1, 0});
  EXPECT_EQ(n, glm::dvec3(0.5, 1, 0));
  // A uniform scale by 4: rescaling gives back unit normals, as normalising does.
  const glm::dmat4 mv4 = glm::dmat4(glm::scale(glm::mat4(1.0f), glm::vec3(4, 4, 4)));
  s.rescale_normal = true;
  EXPECT_EQ(LightingPlan(s, mv4).eye_normal({0, 0.6, 0.8}), glm::dvec3(0, 0.6, 0.8));
  s.rescale_normal = false;
  s.normalize = true;
  const glm::dvec3 u = LightingPlan(s, mv).eye_normal({3, 0, 4});
  EXPECT_NEAR(glm::length(u), 1.0, 1e-15);
}

// Texture coordinate generation as the spec writes it, in long double.
std::array<LD, 4> spec_texgen(const TexGenState& g, const glm::vec4& obj, V3 eye, LD eye_w, V3 n, std::array<LD, 4> t) {
  auto dot4 = [](const glm::vec4& p, V3 v, LD w) { return p.x * v.x + p.y * v.y + p.z * v.z + p.w * w; };
  const V3 u = unit(eye);
  const V3 r = u - (2 * dot(n, u)) * n;
  const LD m = 2 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
  const LD rv[3] = {r.x, r.y, r.z}, nv[3] = {n.x, n.y, n.z};
  for (int k = 0; k < 4; ++k) {
    switch (g.mode[static_cast<std::size_t>(k)]) {
      case TexGenMode::Off: break;
      case TexGenMode::ObjectLinear: t[static_cast<std::size_t>(k)] = dot4(g.object_plane[static_cast<std::size_t>(k)], {obj.x, obj.y, obj.z}, obj.w); break;
      case TexGenMode::EyeLinear: t[static_cast<std::size_t>(k)] = dot4(g.eye_plane[static_cast<std::size_t>(k)], eye, eye_w); break;
      case TexGenMode::SphereMap: t[static_cast<std::size_t>(k)] = rv[k] / m + 0.5L; break;
      case TexGenMode::ReflectionMap: t[static_cast<std::size_t>(k)] = rv[k]; break;
      case TexGenMode::NormalMap: t[static_cast<std::size_t>(k)] = nv[k]; break;
    }
  }
  return t;
}

TEST(RasterTexGen, WithinOneInATrillionOfTheSpecFormulas) {
  std::mt19937 rng(77);
  LD worst = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    TexGenState g;
    for (int k = 0; k < 4; ++k) {
      const int modes = k < 2 ? 5 : (k < 3 ? 4 : 2);
      int m = static_cast<int>(rng() % static_cast<unsigned>(modes + 1));  // 0: off
      if (k == 2 && m >= 3) m += 1;
      g.mode[static_cast<std::size_t>(k)] = static_cast<TexGenMode>(m);
      g.object_plane[static_cast<std::size_t>(k)] = {uni(rng, -2, 2), uni(rng, -2, 2), uni(rng, -2, 2), uni(rng, -1, 1)};
      g.eye_plane[static_cast<std::size_t>(k)] = {uni(rng, -2, 2), uni(rng, -2, 2), uni(rng, -2, 2), uni(rng, -1, 1)};
    }
    const glm::vec4 obj(uni(rng, -3, 3), uni(rng, -3, 3), uni(rng, -3, 3), 1.0f);
    const glm::dvec4 eye(uni(rng, -3, 3), uni(rng, -3, 3), uni(rng, -6, -0.5f), 1.0);
    const glm::dvec3 n = glm::normalize(glm::dvec3(uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1)));
    const glm::vec4 given(uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1), 1.0f);
    glm::dvec4 t(given);
    generate_texcoords(g, glm::dvec4(obj), eye, n, t);
    const std::array<LD, 4> want = spec_texgen(g, obj, {eye.x, eye.y, eye.z}, eye.w, {n.x, n.y, n.z}, {given.x, given.y, given.z, given.w});
    for (int k = 0; k < 4; ++k) {
      if (g.mode[static_cast<std::size_t>(k)] == TexGenMode::Off) EXPECT_EQ(t[k], static_cast<double>(given[k]));
      worst = std::max(worst, std::fabs(static_cast<LD>(t[k]) - want[static_cast<std::size_t>(k)]));
    }
  }
  EXPECT_LT(worst, 1e-12L);
}

TEST(RasterTexGen, EyePlanesAndRasterPosition) {
  // EYE_PLANE is p·M⁻¹: a translation by (0, 0, -5) turns the plane z = 0 into z = -5 in eye space.
  const glm::dmat4 mv = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -5));
  EXPECT_EQ(eye_plane(mv, {0, 0, 1, 0}), glm::vec4(0, 0, 1, 5));
  // The raster position's texture coordinate is generated too: object-linear s = x.
  DrawState s;
  s.texgen[0].mode[0] = TexGenMode::ObjectLinear;
  const RasterPosition r = raster_position(s, 8, 8, {0.25f, 0.5f, 0, 1});
  EXPECT_EQ(r.texcoord[0].s, 0.25f);
  EXPECT_EQ(r.texcoord[0].t, 0.0f);  // t is not generated: the current coordinate
  // With lighting, the raster colour is the lit current colour.
  s.lighting.enabled = true;
  s.lighting.lights[0].enabled = true;
  EXPECT_EQ(raster_position(s, 8, 8, {0, 0, 0, 1}).color.r, static_cast<float>(static_cast<double>(0.2f) * static_cast<double>(0.2f) + static_cast<double>(0.8f)));
}

TEST(RasterLighting, DrawEqualsReferenceOnLitMeshes) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 24; ++trial) {
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    const int nv = 90;
    for (int i = 0; i < nv; ++i) {
      // Some vertices behind the eye or beyond the far plane: clipping interpolates the colours.
      v.positions.push_back({uni(rng, -1.5f, 1.5f), uni(rng, -1.5f, 1.5f), uni(rng, -1.8f, 1.8f), 1});
      v.normals.push_back({uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1)});
      v.colors.push_back(colour(rng));
    }
    for (int i = 0; i < 3 * 60; ++i) idx.push_back(static_cast<std::uint32_t>(rng() % nv));
    DrawState s;
    s.lighting = random_state(rng);
    s.lighting.normalize = trial % 3 == 0;
    s.lighting.rescale_normal = trial % 3 == 1;
    s.projection = glm::frustum(-0.1f, 0.1f, -0.1f, 0.1f, 0.1f, 4.0f);
    s.modelview = glm::rotate(glm::scale(glm::mat4(1.0f), glm::vec3(1, 1.5f, 1)), 0.3f * static_cast<float>(trial), glm::vec3(0.3f, 1, 0.2f));
    s.modelview[3][2] = -2.0f;
    s.shade_model = trial % 4 == 3 ? ShadeModel::Flat : ShadeModel::Smooth;
    s.depth.test = true;
    s.depth.func = CompareFunc::Lequal;
    if (trial % 5 == 4) v.normals.clear(), s.current_normal = {0.2f, 0.3f, 0.9f};
    Framebuffer ref(96, 80), fast(96, 80);
    draw_reference(ref, v, idx, s);
    for (int threads : {1, 2, 3}) {
      fast.clear_color({0, 0, 0, 0});
      fast.clear_depth(1.0);
      DrawOptions options;
      options.threads = threads;
      draw(fast, v, idx, s, options);
      ASSERT_TRUE(ref == fast) << "trial " << trial << " threads " << threads;
    }
    // Something was lit: not every pixel is the clear colour.
    int lit = 0;
    for (const Rgba8& p : ref.color()) lit += p.r | p.g | p.b;
    EXPECT_GT(lit, 0) << trial;
  }
}

// Per-vertex materials (VertexArrays::materials, glMaterial between glBegin and glEnd): each
// vertex is lit with its own. Points drawn in one draw with a material per vertex are the same
// bytes as each point drawn alone with its material as the state's; meshes with per-vertex
// materials: draw() == draw_reference().
TEST(RasterLighting, PerVertexMaterialsLightEachVertexWithItsOwn) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    VertexArrays v;
    DrawState s;
    s.lighting = random_state(rng);
    s.lighting.two_side = trial % 2 == 1;
    s.primitive = Primitive::Points;
    s.point.size = 3;
    const int n = 40;
    std::vector<std::uint32_t> idx;
    for (int i = 0; i < n; ++i) {
      v.positions.push_back({uni(rng, -0.9f, 0.9f), uni(rng, -0.9f, 0.9f), uni(rng, -0.5f, 0.5f), 1});
      v.normals.push_back({uni(rng, -1, 1), uni(rng, -1, 1), 1});
      v.colors.push_back(colour(rng));
      std::array<Material, 2> m = random_state(rng).material;
      v.materials.push_back(m);
      idx.push_back(static_cast<std::uint32_t>(i));
    }
    Framebuffer together(64, 64), alone(64, 64);
    draw(together, v, idx, s);
    for (int i = 0; i < n; ++i) {
      VertexArrays one;
      one.positions = {v.positions[i]};
      one.normals = {v.normals[i]};
      one.colors = {v.colors[i]};
      DrawState si = s;
      si.lighting.material = v.materials[i];
      const std::uint32_t zero = 0;
      draw(alone, one, std::span<const std::uint32_t>(&zero, 1), si);
    }
    ASSERT_TRUE(together == alone) << "trial " << trial;
    // Triangles: the fast path and the reference light every vertex with its material.
    s.primitive = Primitive::Triangles;
    idx.resize(39);
    Framebuffer ref(64, 64), fast(64, 64);
    draw_reference(ref, v, idx, s);
    draw(fast, v, idx, s);
    ASSERT_TRUE(ref == fast) << "trial " << trial;
  }
}

TEST(RasterLighting, TwoSidedLightingPicksTheBackColoursOfABackFacingTriangle) {
  VertexArrays v;
  v.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {0, 1, 0, 1}};
  v.normals.assign(3, {0, 0, 1});
  const std::vector<std::uint32_t> ccw = {0, 1, 2}, cw = {0, 2, 1};
  DrawState s;
  s.lighting.enabled = true;
  s.lighting.lights[0].enabled = true;
  s.lighting.two_side = true;
  s.lighting.material[0].diffuse = {1, 0, 0, 1};
  s.lighting.material[1].diffuse = {0, 0, 1, 1};
  s.lighting.material[0].ambient = s.lighting.material[1].ambient = {0, 0, 0, 1};
  Framebuffer fb(16, 16);
  draw(fb, v, ccw, s);
  EXPECT_EQ(fb.color()[8 * 16 + 8], (Rgba8{255, 0, 0, 255}));
  // Clockwise: the back face, lit with the back material and the normal negated (away from
  // the light): black. One-sided, the same triangle shows the front colour.
  draw(fb, v, cw, s);
  EXPECT_EQ(fb.color()[8 * 16 + 8], (Rgba8{0, 0, 0, 255}));
  s.lighting.two_side = false;
  draw(fb, v, cw, s);
  EXPECT_EQ(fb.color()[8 * 16 + 8], (Rgba8{255, 0, 0, 255}));
  s.lighting.two_side = true;
  s.lighting.lights[0].position = {0, 0, -1, 0};  // behind: lights the back face
  draw(fb, v, cw, s);
  EXPECT_EQ(fb.color()[8 * 16 + 8], (Rgba8{0, 0, 255, 255}));
  Framebuffer ref(16, 16);
  draw_reference(ref, v, cw, s);
  EXPECT_EQ(ref.color()[8 * 16 + 8], (Rgba8{0, 0, 255, 255}));
}

}  // namespace
