// scenes/technique.cpp — each technique as the passes it draws, with the GL state of
// docs/gl-rules.md §8 and the per-vertex CPU work of docs/article.md.
//
// Per vertex, in object space (docs/article.md §4): the light is moved into object space once with
// the inverse of the model matrix (the full inverse, so a point light's translation is right, the
// erratum of the article's code), then L = normalize(L_object - P) for a point light or
// normalize(L_direction_object) for a directional one. Tangent-space vectors are (L.T, L.B, L.N) in
// the corrected order (blue = along N).
#include "scenes/technique.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/normalmap.h"
#include "scenes/scene_json.h"
#include "scenes/tangent.h"
#include "scenes/texgen.h"

namespace ffr {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

glm::mat4 rotation(glm::vec3 axis, double radians) {
  return glm::rotate(glm::mat4(1.0f), static_cast<float>(radians), glm::normalize(axis));
}

// One object in one frame: matrices, viewport, and the light per vertex in object space.
struct ObjectFrame {
  const Scene& scene;
  const Object& object;
  const MeshDef& mesh;
  std::string label;
  glm::mat4 modelview{1.0f}, projection{1.0f};
  Viewport viewport{};
  Light light;
  std::vector<glm::vec3> to_light;       // per vertex: L_object - P (point) or L_direction (directional)
  std::vector<glm::vec3> to_light_unit;  // the same, normalised
  std::shared_ptr<const Geometry> plain; // positions, normals, uv (scaled) on unit 0, no colours
};

ObjectFrame make_frame(const Scene& scene, const Object& object, int width, int height, double time) {
  ObjectFrame f{scene, object, scene.meshes.at(object.mesh), object.pointer + " " + std::string(technique_name(object.technique)),
                glm::mat4(1.0f), glm::mat4(1.0f), Viewport{}, Light{}, {}, {}, nullptr};
  const glm::mat4 model = model_at(object, time);
  f.viewport = region_viewport(object, width, height);
  f.modelview = view_matrix(scene.camera) * model;
  f.projection = projection_matrix(scene.camera, f.viewport.width, f.viewport.height);
  f.light = light_at(scene, time);

  const glm::mat4 inverse = glm::inverse(model);
  const Mesh& m = f.mesh.mesh;
  const std::size_t n = m.vertex_count();
  f.to_light.resize(n);
  f.to_light_unit.resize(n);
  if (f.light.directional) {
    const glm::vec3 d = glm::vec3(inverse * glm::vec4(f.light.direction, 0.0f));
    const float len = glm::length(d);
    const glm::vec3 u = len > 0 ? d / len : glm::vec3(0, 0, 1);
    std::fill(f.to_light.begin(), f.to_light.end(), u);
    std::fill(f.to_light_unit.begin(), f.to_light_unit.end(), u);
  } else {
    const glm::vec4 lp = inverse * glm::vec4(f.light.position, 1.0f);
    const glm::vec3 l = glm::vec3(lp) / lp.w;
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec3 v = l - m.positions[i];
      const float len = glm::length(v);
      f.to_light[i] = v;
      f.to_light_unit[i] = len > 0 ? v / len : m.normals[i];
    }
  }

  auto g = std::make_shared<Geometry>();
  g->arrays.positions.reserve(n);
  for (const glm::vec3& p : m.positions) g->arrays.positions.emplace_back(p, 1.0f);
  g->arrays.normals = m.normals;
  if (f.mesh.has_uvs) {
    g->arrays.texcoords[0].reserve(n);
    for (const glm::vec2& uv : m.uvs) g->arrays.texcoords[0].emplace_back(uv * object.uv_scale, 0.0f, 1.0f);
  }
  g->indices = m.indices;
  f.plain = std::move(g);
  return f;
}

// The per-vertex lit colour of the vertex-lit techniques: colour x clamp(ambient + max(0, N.L)).
std::vector<glm::vec4> lit_colors(const ObjectFrame& f) {
  const Mesh& m = f.mesh.mesh;
  std::vector<glm::vec4> c(m.vertex_count());
  for (std::size_t i = 0; i < c.size(); ++i) {
    float k = 1.0f;
    if (f.object.lighting) k = std::clamp(f.light.ambient + std::max(0.0f, glm::dot(m.normals[i], f.to_light_unit[i])), 0.0f, 1.0f);
    c[i] = glm::vec4(glm::vec3(f.object.color) * k, f.object.color.a);
  }
  return c;
}

// The state every pass of an object shares: matrices, viewport, depth LEQUAL with writes, back
// faces culled (unless the object says not), smooth shading, GL defaults elsewhere.
DrawState base_state(const ObjectFrame& f) {
  DrawState s;
  s.modelview = f.modelview;
  s.projection = f.projection;
  s.viewport = f.viewport;
  s.depth.test = true;
  s.depth.func = CompareFunc::Lequal;
  s.depth.mask = true;
  s.cull.enabled = f.object.cull;
  s.cull.mode = CullFace::Back;
  return s;
}

void bind_unit(Pass& p, int unit, const Scene& scene, const std::string& name, const TexEnv& env) {
  const TextureDef& t = scene.textures.at(name);
  p.textures[unit] = t.texture;
  p.texture_names[unit] = name;
  p.state.samplers[unit] = t.sampler;
  TextureUnit& u = p.state.fragment.units[unit];
  u.enabled = true;
  u.format = t.texture->format();
  u.env = env;
}

TexEnv legacy(TexEnvMode mode) {
  TexEnv e;
  e.mode = mode;
  return e;
}

TexEnv combine(CombineFunc rgb, std::array<Source, 3> src, std::array<Operand, 3> op = {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha}) {
  TexEnv e;
  e.mode = TexEnvMode::Combine;
  e.combine_rgb = rgb;
  e.source_rgb = src;
  e.operand_rgb = op;
  return e;
}

BlendState blend(BlendFactor src, BlendFactor dst) {
  BlendState b;
  b.enabled = true;
  b.src_rgb = b.src_alpha = src;
  b.dst_rgb = b.dst_alpha = dst;
  return b;
}

Pass make_pass(const ObjectFrame& f, std::string what, std::shared_ptr<const Geometry> g) {
  Pass p;
  p.label = f.label + " " + std::move(what);
  p.geometry = std::move(g);
  p.state = base_state(f);
  return p;
}

std::shared_ptr<Geometry> copy(const ObjectFrame& f) { return std::make_shared<Geometry>(*f.plain); }

// Emboss shift per vertex (docs/article.md §2; NeHe 22): the unit light vector projected on T and
// B, times the shift, added to the texture coordinate, so that the inverted height is sampled
// towards the light: E = 1/2 + (H(uv) - H(uv + shift)) / 2 is bright where the surface faces the
// light.
std::vector<glm::vec4> shifted_uvs(const ObjectFrame& f) {
  const Mesh& m = f.mesh.mesh;
  const auto& uv = f.plain->arrays.texcoords[0];
  std::vector<glm::vec4> out(uv.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const glm::vec3 l = f.to_light_unit[i];
    const float ds = f.object.emboss_shift * glm::dot(l, glm::vec3(m.tangents[i]));
    const float dt = f.object.emboss_shift * glm::dot(l, m.bitangents[i]);
    out[i] = uv[i] + glm::vec4(ds, dt, 0, 0);
  }
  return out;
}

void gouraud(const ObjectFrame& f, std::vector<Pass>& out) {
  auto g = copy(f);
  g->arrays.colors = lit_colors(f);
  out.push_back(make_pass(f, "(vertex-lit colour)", std::move(g)));
}

void textured(const ObjectFrame& f, std::vector<Pass>& out) {
  auto g = copy(f);
  g->arrays.colors = lit_colors(f);
  Pass p = make_pass(f, "(unit 0 MODULATE base x vertex-lit colour)", std::move(g));
  bind_unit(p, 0, f.scene, f.object.base, legacy(TexEnvMode::Modulate));
  out.push_back(std::move(p));
}

// NeHe 22's single-unit path (doMesh1TexelUnits), as in the article: 1) H/2, no blending;
// 2) (1 - H)/2 at shifted coordinates, blended ONE/ONE; 3) the base texture modulated by the
// vertex-lit colour, blended DST_COLOR/SRC_COLOR (= 2 src dst).
void emboss(const ObjectFrame& f, std::vector<Pass>& out) {
  const Object& o = f.object;
  const std::string halved = derived_texture_name(Derived::HalvedHeights, o.height),
                    inverted = derived_texture_name(Derived::HalvedHeights, o.height, true);
  if (o.stage != EmbossStage::Inverted) {
    Pass p = make_pass(f, "pass 1 (halved height H/2, REPLACE, no blending)", f.plain);
    bind_unit(p, 0, f.scene, halved, legacy(TexEnvMode::Replace));
    out.push_back(std::move(p));
  }
  if (o.stage != EmbossStage::Halved) {
    auto g = copy(f);
    g->arrays.texcoords[0] = shifted_uvs(f);
    const bool alone = o.stage == EmbossStage::Inverted;
    Pass p = make_pass(f, alone ? "pass 2 alone (inverted height (1-H)/2 at shifted texcoords, no blending)"
                                : "pass 2 (inverted height (1-H)/2 at shifted texcoords, blend ONE/ONE)",
                       std::move(g));
    bind_unit(p, 0, f.scene, inverted, legacy(TexEnvMode::Replace));
    if (!alone) p.state.fragment.blend = blend(BlendFactor::One, BlendFactor::One);
    out.push_back(std::move(p));
  }
  if (o.stage == EmbossStage::Full) {
    auto g = copy(f);
    g->arrays.colors = lit_colors(f);
    Pass p = make_pass(f, "pass 3 (base MODULATE vertex-lit colour, blend DST_COLOR/SRC_COLOR)", std::move(g));
    bind_unit(p, 0, f.scene, o.base, legacy(TexEnvMode::Modulate));
    p.state.fragment.blend = blend(BlendFactor::DstColor, BlendFactor::SrcColor);
    out.push_back(std::move(p));
  }
}

// Emboss in one pass with GL_COMBINE and the crossbar (ARB_texture_env_crossbar, core in 1.4):
//   unit 0: H at uv; REPLACE(PRIMARY_COLOR) — its texel is read by unit 1 through TEXTURE0
//   unit 1: H' at uv + shift; ADD_SIGNED(TEXTURE0, 1 - TEXTURE) = 1/2 + H - H'
//   unit 2: base; MODULATE(TEXTURE, PREVIOUS) x RGB_SCALE 2 (the 2 src dst of the blend)
//   unit 3: MODULATE(PREVIOUS, PRIMARY_COLOR), the vertex-lit colour (the base is bound only to
//           enable the unit; its texel is not read)
// ADD_SIGNED's -1/2 takes the place of the halving, so the relief has twice the contrast of the
// multipass emboss at the same shift.
void emboss_combine(const ObjectFrame& f, std::vector<Pass>& out) {
  const Object& o = f.object;
  auto g = copy(f);
  g->arrays.colors = lit_colors(f);
  const auto uv = g->arrays.texcoords[0];
  g->arrays.texcoords[1] = shifted_uvs(f);
  g->arrays.texcoords[2] = uv;
  g->arrays.texcoords[3] = uv;
  Pass p = make_pass(f, "(ADD_SIGNED(TEXTURE0, 1-TEXTURE) x base x2 x vertex-lit colour)", std::move(g));
  TexEnv e0 = combine(CombineFunc::Replace, {Source::PrimaryColor, Source::Previous, Source::Constant});
  e0.combine_alpha = CombineFunc::Replace;
  e0.source_alpha = {Source::PrimaryColor, Source::Previous, Source::Constant};
  bind_unit(p, 0, f.scene, o.height, e0);
  TexEnv e1 = combine(CombineFunc::AddSigned, {Source::Texture0, Source::Texture, Source::Constant},
                      {Operand::SrcColor, Operand::OneMinusSrcColor, Operand::SrcAlpha});
  e1.combine_alpha = CombineFunc::Replace;
  e1.source_alpha = {Source::Previous, Source::Previous, Source::Constant};
  bind_unit(p, 1, f.scene, o.height, e1);
  TexEnv e2 = combine(CombineFunc::Modulate, {Source::Texture, Source::Previous, Source::Constant});
  e2.rgb_scale = 2;
  bind_unit(p, 2, f.scene, o.base, e2);
  TexEnv e3 = combine(CombineFunc::Modulate, {Source::Previous, Source::PrimaryColor, Source::Constant});
  e3.combine_alpha = CombineFunc::Replace;
  e3.source_alpha = {Source::Previous, Source::Previous, Source::Constant};
  bind_unit(p, 3, f.scene, o.base, e3);
  out.push_back(std::move(p));
}

// The object colour as a last unit MODULATE(PREVIOUS, CONSTANT), only when it is not white.
void modulate_by_color(Pass& p, int unit, const ObjectFrame& f) {
  if (f.object.color == glm::vec4(1, 1, 1, 1)) return;
  TexEnv e = combine(CombineFunc::Modulate, {Source::Previous, Source::Constant, Source::Constant});
  e.combine_alpha = CombineFunc::Modulate;
  e.source_alpha = {Source::Previous, Source::Constant, Source::Constant};
  const glm::vec4 c = f.object.color;
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::nearbyint(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  e.env_color = {byte(c.r), byte(c.g), byte(c.b), byte(c.a)};
  bind_unit(p, unit, f.scene, f.object.base, e);
}

// The article's DOT3 (docs/article.md §5): the tangent-space unit light vector per vertex,
// range-compressed into the primary colour (0.5 + 0.5 c); unit 0 the normal map,
// DOT3_RGB(PRIMARY_COLOR, TEXTURE); unit 1 the base texture, MODULATE.
void dot3(const ObjectFrame& f, std::vector<Pass>& out) {
  const Mesh& m = f.mesh.mesh;
  auto g = copy(f);
  g->arrays.colors.resize(m.vertex_count());
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const glm::vec3 c = to_tangent_space(m, i, f.to_light_unit[i]);
    g->arrays.colors[i] = glm::vec4(glm::clamp(0.5f * c + 0.5f, 0.0f, 1.0f), 1.0f);
  }
  g->arrays.texcoords[1] = g->arrays.texcoords[0];
  g->arrays.texcoords[2] = g->arrays.texcoords[0];
  Pass p = make_pass(f, "(unit 0 DOT3_RGB(PRIMARY_COLOR, normal map), unit 1 MODULATE base)", std::move(g));
  bind_unit(p, 0, f.scene, f.object.normal, combine(CombineFunc::Dot3Rgb, {Source::PrimaryColor, Source::Texture, Source::Constant}));
  bind_unit(p, 1, f.scene, f.object.base, legacy(TexEnvMode::Modulate));
  modulate_by_color(p, 2, f);
  out.push_back(std::move(p));
}

// Paul's Projects "Simple Bump Mapping" (docs/gl-rules.md §8.2): the unnormalised tangent-space
// light vector per vertex as unit 1's (s, t, r) into the normalisation cube map, which normalises
// it per fragment. Pass 1: unit 0 normal map REPLACE, unit 1 cube map DOT3_RGB(TEXTURE, PREVIOUS),
// no blending. Pass 2: the base texture MODULATE (white), blend DST_COLOR/ZERO.
void dot3_cubemap(const ObjectFrame& f, std::vector<Pass>& out) {
  const Mesh& m = f.mesh.mesh;
  auto g = copy(f);
  g->arrays.texcoords[1].resize(m.vertex_count());
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    g->arrays.texcoords[1][i] = glm::vec4(to_tangent_space(m, i, f.to_light[i]), 1.0f);
  Pass p1 = make_pass(f, "pass 1 (unit 0 normal map REPLACE, unit 1 cube map DOT3_RGB(TEXTURE, PREVIOUS))", std::move(g));
  bind_unit(p1, 0, f.scene, f.object.normal, combine(CombineFunc::Replace, {Source::Texture, Source::Previous, Source::Constant}));
  bind_unit(p1, 1, f.scene, f.object.cube, combine(CombineFunc::Dot3Rgb, {Source::Texture, Source::Previous, Source::Constant}));
  out.push_back(std::move(p1));

  auto g2 = copy(f);
  g2->arrays.texcoords[1] = g2->arrays.texcoords[0];
  Pass p2 = make_pass(f, "pass 2 (base MODULATE, blend DST_COLOR/ZERO)", std::move(g2));
  p2.state.current_color = f.object.color;
  bind_unit(p2, 0, f.scene, f.object.base, legacy(TexEnvMode::Modulate));
  p2.state.fragment.blend = blend(BlendFactor::DstColor, BlendFactor::Zero);
  out.push_back(std::move(p2));
}

// The mesh, vertex-lit, with each vertex's tangent (red), bitangent (green) and normal (blue)
// drawn as GL lines `frame_width` pixels wide (GL 1.5 §3.4, the article's figure 6). The lines
// are placed in clip space (identity matrices), pulled towards the eye by a small depth bias so
// that they win over the surface they start on.
void tangent_frames(const ObjectFrame& f, std::vector<Pass>& out) {
  gouraud(f, out);
  const Mesh& m = f.mesh.mesh;
  const glm::mat4 mvp = f.projection * f.modelview;
  constexpr float kDepthBias = 2e-4f;  // in NDC z; a few depth steps at the default near/far
  auto g = std::make_shared<Geometry>();
  const glm::vec4 colors[3] = {{1, 0.15f, 0.15f, 1}, {0.15f, 1, 0.15f, 1}, {0.3f, 0.5f, 1, 1}};
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const glm::vec3 axes[3] = {glm::vec3(m.tangents[i]), m.bitangents[i], m.normals[i]};
    for (int a = 0; a < 3; ++a) {
      const glm::vec4 c0 = mvp * glm::vec4(m.positions[i], 1.0f);
      const glm::vec4 c1 = mvp * glm::vec4(m.positions[i] + f.object.frame_length * axes[a], 1.0f);
      const auto base = static_cast<std::uint32_t>(g->arrays.positions.size());
      for (const glm::vec4& c : {c0, c1}) {
        g->arrays.positions.emplace_back(c.x, c.y, c.z - kDepthBias * c.w, c.w);
        g->arrays.colors.push_back(colors[a]);
      }
      g->indices.push_back(base);
      g->indices.push_back(base + 1);
    }
  }
  Pass p;
  p.label = f.label + " frames (T red, B green, N blue)";
  p.geometry = std::move(g);
  p.state.viewport = f.viewport;
  p.state.primitive = Primitive::Lines;
  p.state.line.width = f.object.frame_width_px;
  p.state.depth.test = true;
  p.state.depth.func = CompareFunc::Lequal;
  out.push_back(std::move(p));
}

// Meshes with coordinates near the float range (OBJ files may have 1e30) can overflow the
// per-vertex arithmetic above; a non-finite colour or texture coordinate becomes 0 rather than
// reaching raster/ (positions are raster's to clip or reject).
void sanitize(Pass& p) {
  bool bad = false;
  auto finite = [](const glm::vec4& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w); };
  for (const auto& c : p.geometry->arrays.colors) bad |= !finite(c);
  for (const auto& set : p.geometry->arrays.texcoords)
    for (const auto& t : set) bad |= !finite(t);
  if (!bad) return;
  auto g = std::make_shared<Geometry>(*p.geometry);
  for (auto& c : g->arrays.colors)
    if (!finite(c)) c = glm::vec4(0, 0, 0, 1);
  for (auto& set : g->arrays.texcoords)
    for (auto& t : set)
      if (!finite(t)) t = glm::vec4(0, 0, 0, 1);
  p.geometry = std::move(g);
}

}  // namespace

Light light_at(const Scene& scene, double time) {
  Light l = scene.light.value_or(Light{});
  if (l.orbit) {
    const Orbit& o = *l.orbit;
    const double angle = kTwoPi * o.turns * time + o.phase_degrees * std::numbers::pi / 180.0;
    const glm::mat4 r = rotation(o.axis, angle);
    if (l.directional)
      l.direction = glm::vec3(r * glm::vec4(l.direction, 0.0f));
    else
      l.position = o.center + glm::vec3(r * glm::vec4(l.position - o.center, 0.0f));
  }
  return l;
}

glm::mat4 model_at(const Object& object, double time) {
  if (!object.spin) return object.model;
  const Spin& s = *object.spin;
  return object.model * rotation(s.axis, kTwoPi * s.turns * time + s.phase_degrees * std::numbers::pi / 180.0);
}

glm::mat4 view_matrix(const Camera& c) { return glm::lookAt(c.eye, c.target, c.up); }

glm::mat4 projection_matrix(const Camera& c, int viewport_width, int viewport_height) {
  const float aspect = static_cast<float>(viewport_width) / static_cast<float>(std::max(1, viewport_height));
  if (c.perspective) return glm::perspective(glm::radians(c.fov_y_degrees), aspect, c.near, c.far);
  const float h = 0.5f * c.ortho_height, w = h * aspect;
  return glm::ortho(-w, w, -h, h, c.near, c.far);
}

Viewport region_viewport(const Object& o, int width, int height) {
  auto px = [](float frac, int size) { return static_cast<int>(std::lround(static_cast<double>(frac) * size)); };
  const int x0 = px(o.region[0], width), x1 = px(o.region[0] + o.region[2], width);
  const int top0 = px(o.region[1], height), top1 = px(o.region[1] + o.region[3], height);
  Viewport v;
  v.x = x0;
  v.width = std::max(1, x1 - x0);
  v.y = height - top1;
  v.height = std::max(1, top1 - top0);
  return v;
}

// ---------------------------------------------------------------------------------------------
// The descriptor table

namespace {

using Expand = void (*)(const ObjectFrame&, std::vector<Pass>&);

bool is_mipmap_filter(Filter f) { return f != Filter::Nearest && f != Filter::Linear; }

// The passes of each technique, in Technique order (as the descriptor table below).
constexpr Expand kExpand[] = {gouraud, textured, emboss, emboss_combine, dot3, dot3_cubemap, tangent_frames};

constexpr std::uint8_t kVertexLit = param_bit(TechniqueParam::Lighting);
constexpr std::uint8_t kEmboss = kVertexLit | param_bit(TechniqueParam::EmbossShift);

std::vector<TechniqueDescriptor> make_descriptors() {
  using R = TextureRole;
  using P = TechniqueParam;
  std::vector<TechniqueDescriptor> d;
  d.push_back({Technique::Gouraud, false, false, {}, {}, kVertexLit, {}});
  d.push_back({Technique::Textured, true, false, {R::Base}, {{R::Base, Need::Always}}, kVertexLit, {}});
  d.push_back({Technique::Emboss, true, true, {R::Base, R::Height}, {{R::Height, Need::Always}, {R::Base, Need::FullEmboss}},
               static_cast<std::uint8_t>(kEmboss | param_bit(P::Stage)), {Derived::HalvedHeights}});
  d.push_back({Technique::EmbossCombine, true, true, {R::Base, R::Height}, {{R::Base, Need::Always}, {R::Height, Need::Always}}, kEmboss, {}});
  d.push_back({Technique::Dot3, true, true, {R::Base, R::Normal, R::Height}, {{R::Base, Need::Always}, {R::Normal, Need::NormalOrHeight}}, 0,
               {Derived::NormalFromHeight}});
  d.push_back({Technique::Dot3Cubemap, true, true, {R::Base, R::Normal, R::Height, R::Cube},
               {{R::Base, Need::Always}, {R::Normal, Need::NormalOrHeight}}, 0, {Derived::NormalFromHeight, Derived::NormalizationCube}});
  d.push_back({Technique::TangentFrames, true, true, {}, {}, static_cast<std::uint8_t>(kVertexLit | param_bit(P::FrameLength) | param_bit(P::FrameWidth)),
               {}});
  return d;
}

// NeHe 22 uploads the bump map with a pixel-transfer scale of 0.5 (H/2, at most 127) and its
// inverse (255 - H)/2; here both are computed exactly in integers, rounding down, so that
// halved + inverted = 127 wherever the height is flat (H/2 + (255 - H)/2 with one of the two
// odd). The height is the texture's first component (red, or luminance).
TextureDef derived_height(const TextureDef& h, bool invert) {
  TexImage img = h.texture->level(0);
  for (Rgba8& t : img.texels) {
    const std::uint8_t v = static_cast<std::uint8_t>((invert ? 255 - t.r : t.r) >> 1);
    t = {v, v, v, 255};
  }
  Texture tex = Texture::make_2d(BaseFormat::Luminance, {std::move(img)});
  if (is_mipmap_filter(h.sampler.min_filter)) tex.generate_mipmaps();
  return TextureDef{h.pointer, std::make_shared<const Texture>(std::move(tex)), h.sampler};
}

}  // namespace

std::string_view role_name(TextureRole role) {
  switch (role) {
    case TextureRole::Base: return "base";
    case TextureRole::Height: return "height";
    case TextureRole::Normal: return "normal";
    case TextureRole::Cube: return "cube";
  }
  return "?";
}

std::string& role_texture(Object& o, TextureRole role) {
  switch (role) {
    case TextureRole::Base: return o.base;
    case TextureRole::Height: return o.height;
    case TextureRole::Normal: return o.normal;
    case TextureRole::Cube: break;
  }
  return o.cube;
}

bool TechniqueDescriptor::takes(TextureRole r) const { return std::find(roles.begin(), roles.end(), r) != roles.end(); }

const std::vector<TechniqueDescriptor>& technique_descriptors() {
  static const std::vector<TechniqueDescriptor> table = [] {
    std::vector<TechniqueDescriptor> d = make_descriptors();
    if (d.size() != std::size(kExpand)) throw std::logic_error("technique descriptors: one per technique");
    for (std::size_t i = 0; i < d.size(); ++i)
      if (static_cast<std::size_t>(d[i].technique) != i) throw std::logic_error("technique descriptors: not in Technique order");
    return d;
  }();
  return table;
}

const TechniqueDescriptor& technique_descriptor(Technique t) { return technique_descriptors().at(static_cast<std::size_t>(t)); }

std::string_view param_name(TechniqueParam p) {
  switch (p) {
    case TechniqueParam::Lighting: return "lighting";
    case TechniqueParam::EmbossShift: return "emboss_shift";
    case TechniqueParam::Stage: return "stage";
    case TechniqueParam::FrameLength: return "frame_length";
    case TechniqueParam::FrameWidth: return "frame_width";
  }
  return "?";
}

std::string param_refusal(TechniqueParam p, Technique t) {
  if (technique_descriptor(t).takes(p)) return {};
  const std::string tname(technique_name(t));
  // Only the per-pixel techniques lack lighting: say why rather than list the others.
  if (p == TechniqueParam::Lighting) return "lighting is not a parameter of technique " + tname + " (its lighting is per pixel)";
  std::vector<std::string_view> takers;
  for (const TechniqueDescriptor& d : technique_descriptors())
    if (d.takes(p)) takers.push_back(technique_name(d.technique));
  std::string list;
  for (std::size_t i = 0; i < takers.size(); ++i) list += (i == 0 ? "" : i + 1 == takers.size() ? " and " : ", ") + std::string(takers[i]);
  return std::string(param_name(p)) + " is a parameter of " + list + ", not " + tname;
}

std::string derived_texture_name(Derived d, const std::string& source, bool inverted) {
  switch (d) {
    case Derived::HalvedHeights: return (inverted ? "#inverted:" : "#halved:") + source;
    case Derived::NormalFromHeight: return "#normal:" + source;
    case Derived::NormalizationCube: break;
  }
  return "#cube";
}

void derive_textures(Scene& scene, Object& o) {
  for (const Derived d : technique_descriptor(o.technique).derived) {
    switch (d) {
      case Derived::HalvedHeights: {
        const std::string halved = derived_texture_name(d, o.height), inverted = derived_texture_name(d, o.height, true);
        if (!scene.textures.contains(halved)) {
          const TextureDef& h = scene.textures.at(o.height);
          scene.textures[halved] = derived_height(h, false);
          scene.textures[inverted] = derived_height(h, true);
        }
        break;
      }
      case Derived::NormalFromHeight: {
        if (!o.normal.empty()) break;
        const std::string name = derived_texture_name(d, o.height);
        if (!scene.textures.contains(name)) {
          const TextureDef& h = scene.textures.at(o.height);
          const Image normals = height_to_normal_map(image_from_teximage(h.texture->level(0)));
          TextureDef def{h.pointer, nullptr, h.sampler};
          Texture tex = Texture::make_2d(BaseFormat::Rgb, {to_teximage(normals, BaseFormat::Rgb)});
          if (is_mipmap_filter(h.sampler.min_filter)) tex.generate_mipmaps();
          def.texture = std::make_shared<const Texture>(std::move(tex));
          scene.textures[name] = std::move(def);
        }
        o.normal = name;
        break;
      }
      case Derived::NormalizationCube: {
        if (!o.cube.empty()) break;
        // PaulSB's cube map: LINEAR, CLAMP_TO_EDGE, bytes truncated; 64 texels a side.
        const std::string name = derived_texture_name(d, "");
        if (!scene.textures.contains(name)) {
          std::array<std::vector<TexImage>, 6> faces;
          auto images = normalization_cube_map(64, CubeMapRounding::Truncate);
          for (std::size_t f = 0; f < 6; ++f) faces[f].push_back(std::move(images[f]));
          TextureDef def;
          def.pointer = o.pointer;
          def.texture = std::make_shared<const Texture>(Texture::make_cube(BaseFormat::Rgb, std::move(faces)));
          def.sampler.min_filter = Filter::Linear;
          def.sampler.mag_filter = Filter::Linear;
          def.sampler.wrap_s = def.sampler.wrap_t = def.sampler.wrap_r = Wrap::ClampToEdge;
          scene.textures[name] = std::move(def);
        }
        o.cube = name;
        break;
      }
    }
  }
}

std::vector<Pass> expand_object(const Scene& scene, const Object& object, int width, int height, double time) {
  const ObjectFrame f = make_frame(scene, object, width, height, time);
  std::vector<Pass> out;
  kExpand[static_cast<std::size_t>(object.technique)](f, out);
  for (Pass& p : out) {
    p.bind_textures();
    sanitize(p);
  }
  return out;
}

}  // namespace ffr
