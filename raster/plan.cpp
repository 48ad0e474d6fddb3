// raster/plan.cpp — DrawState -> DrawPlan (see plan.h).
#include "raster/plan.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ffr {
namespace {

[[noreturn]] void reject(const std::string& what) { throw std::invalid_argument("draw: " + what); }

// Whether units a and b get the same (s, t, r, q) at every vertex: the same texture matrix and
// the same coordinates (arrays or current values), bit for bit. The vertex stage computes each
// unit's coordinates by the same operations, so the two then have the same planes and gradients
// in every triangle, and one evaluation of s/q, t/q (and one pair kernel) serves both.
bool same_coords(const VertexArrays& v, const DrawState& state, int a, int b) {
  if (std::memcmp(&state.texture_matrix[a], &state.texture_matrix[b], sizeof(glm::mat4)) != 0) return false;
  if (!(state.texgen[a] == state.texgen[b])) return false;
  const std::vector<glm::vec4>& A = v.texcoords[a];
  const std::vector<glm::vec4>& B = v.texcoords[b];
  if (A.empty() || B.empty())
    return A.empty() && B.empty() && std::memcmp(&state.current_texcoord[a], &state.current_texcoord[b], sizeof(glm::vec4)) == 0;
  // Both hold at least one entry per position (checked above).
  return A.data() == B.data() || std::memcmp(A.data(), B.data(), v.positions.size() * sizeof(glm::vec4)) == 0;
}

void check_size(std::size_t have, std::size_t need, const char* what) {
  if (have != 0 && have < need)
    reject(std::string(what) + " has " + std::to_string(have) + " entries, positions has " + std::to_string(need));
}

}  // namespace

DrawPlan prepare(int fb_width, int fb_height, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
                 PrepareFor purpose) {
  DrawPlan plan;
  if (const std::string e = validate(state.fragment); !e.empty()) reject(e);
  const Viewport& vp = state.viewport;
  if (vp.width < 0 || vp.height < 0) reject("negative viewport size");
  if (!(state.fog.density >= 0.0f)) reject("negative fog density");
  if (state.scissor.width < 0 || state.scissor.height < 0) reject("negative scissor size");

  const std::size_t nv = v.positions.size();
  check_size(v.colors.size(), nv, "colors");
  check_size(v.secondary_colors.size(), nv, "secondary_colors");
  check_size(v.fog_coords.size(), nv, "fog_coords");
  check_size(v.normals.size(), nv, "normals");
  check_size(v.materials.size(), nv, "materials");
  if (!v.edge_masks.empty() && state.primitive == Primitive::Triangles && v.edge_masks.size() < indices.size() / 3)
    reject("edge_masks has " + std::to_string(v.edge_masks.size()) + " entries for " + std::to_string(indices.size() / 3) + " triangles");
  for (int u = 0; u < kMaxTextureUnits; ++u) check_size(v.texcoords[u].size(), nv, "texcoords");
  const Primitive prim = state.primitive;
  const bool strip = prim == Primitive::LineStrip;
  const std::size_t per = prim == Primitive::Points ? 1 : prim == Primitive::Lines ? 2 : 3;
  plan.triangles = strip ? (indices.size() >= 2 ? indices.size() - 1 : 0) : indices.size() / per;
  const std::size_t used = strip ? indices.size() : plan.triangles * per;
  for (std::size_t i = 0; i < used; ++i)
    if (indices[i] >= nv && !(strip && indices[i] == kPrimitiveRestart))
      reject("index " + std::to_string(indices[i]) + " at " + std::to_string(i) + " >= " + std::to_string(nv) + " vertices");
  // A stippled strip's counter runs through the whole strip: the draw is one chunk.
  if (strip && state.line.stipple.enabled) plan.per_chunk = std::max<std::size_t>(plan.triangles, 1);

  // Viewport: {0,0,0,0} (the default) is the whole framebuffer; sizes are clamped to
  // kMaxFramebufferSize like GL's MAX_VIEWPORT_DIMS.
  int vx = vp.x, vy = vp.y, vw = vp.width, vh = vp.height;
  if (vw == 0 && vh == 0) vx = 0, vy = 0, vw = fb_width, vh = fb_height;
  vw = std::min(vw, kMaxFramebufferSize);
  vh = std::min(vh, kMaxFramebufferSize);
  plan.scissor = {std::max(vx, 0), std::max(vy, 0), static_cast<int>(std::min<long long>(static_cast<long long>(vx) + vw, fb_width)),
                  static_cast<int>(std::min<long long>(static_cast<long long>(vy) + vh, fb_height))};
  if (state.scissor.enabled) {
    const ScissorState& s = state.scissor;
    Scissor& p = plan.scissor;
    p.x0 = static_cast<int>(std::max<long long>(p.x0, s.x));
    p.y0 = static_cast<int>(std::max<long long>(p.y0, s.y));
    p.x1 = static_cast<int>(std::min<long long>(p.x1, static_cast<long long>(s.x) + s.width));
    p.y1 = static_cast<int>(std::min<long long>(p.y1, static_cast<long long>(s.y) + s.height));
  }
  plan.empty = plan.scissor.empty() || plan.triangles == 0 || fb_width == 0;

  // Effective texture units: flagged, bound and complete (§3.8.10); the format is the texture's.
  ShadeState& sh = plan.shade;
  sh.fragment = state.fragment;
  // Antialiasing's coverage stage only in draws that can make a smooth primitive (raster/smooth.h):
  // every other draw keeps the pipeline it had.
  {
    const auto faces = [&](PolygonMode m) { return state.polygon_mode[0] == m || state.polygon_mode[1] == m; };
    const Primitive p = state.primitive;
    sh.fragment.coverage = p == Primitive::Points ? state.point.smooth
                           : p != Primitive::Triangles ? state.line.smooth
                                                       : (state.polygon_smooth && faces(PolygonMode::Fill)) ||
                                                             (state.line.smooth && faces(PolygonMode::Line)) ||
                                                             (state.point.smooth && faces(PolygonMode::Point));
  }
  // Lit, colour sum adds the specular colour (GL 1.5 §3.9); SINGLE_COLOR's secondary colour is 0,
  // and adding 0 changes nothing.
  const LightingState& lights = state.lighting;
  if (lights.enabled) sh.fragment.color_sum = lights.separate_specular;
  AttributeLayout& L = sh.layout;
  L.count = 4;
  if (sh.fragment.color_sum) L.secondary = L.count, L.count += 4;
  if (state.fragment.fog) L.fog = L.count, L.count += 1;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    TextureUnit& unit = sh.fragment.units[u];
    const Texture* tex = state.textures[u];
    unit.enabled = unit.enabled && tex != nullptr && tex->complete(state.samplers[u]);
    if (!unit.enabled) {
      if (u == 0 && purpose == PrepareFor::Feedback) L.texcoord[0] = L.count, L.count += 4;
      continue;
    }
    unit.format = sampled_format(*tex, state.samplers[u]);
    sh.textures[u] = tex;
    sh.samplers[u] = state.samplers[u];
    const SamplerState& smp = state.samplers[u];
    sh.derivatives[u] = !(smp.min_filter == smp.mag_filter && (smp.min_filter == Filter::Nearest || smp.min_filter == Filter::Linear));
    const TexImage& base = tex->level(smp.base_level);
    const bool pot = std::has_single_bit(static_cast<unsigned>(base.width)) && std::has_single_bit(static_cast<unsigned>(base.height));
    TexStep& step = sh.steps[static_cast<std::size_t>(sh.step_count++)];
    step.unit = static_cast<std::int8_t>(u);
    if (!sh.derivatives[u] && tex->target() == TextureTarget::Texture2D && smp.wrap_s == Wrap::Repeat && smp.wrap_t == Wrap::Repeat && pot &&
        tex->packed()) {
      step.fetch = smp.min_filter == Filter::Linear ? TexFetch::Linear : TexFetch::Nearest;
      sh.tex_level[u] = {tex->packed() + tex->packed_offset(smp.base_level), std::countr_zero(static_cast<unsigned>(base.width)),
                         std::countr_zero(static_cast<unsigned>(base.height))};
    } else if (repeat_pot_chain(*tex, smp, sh.tex_chain[u])) {
      step.fetch = TexFetch::Trilinear;
    }
    L.texcoord[u] = L.count;
    L.count += 4;
    L.gradient[u] = L.textured++;
  }
  // The span program's sharing and pairing (fragment.h TexStep), decided here for the draw.
  const auto st_fetch = [](TexFetch f) { return f == TexFetch::Linear || f == TexFetch::Nearest; };
  int last_st = -1;  // the unit of the last Linear or Nearest step
  for (int i = 0; i < sh.step_count; ++i) {
    TexStep& k = sh.steps[static_cast<std::size_t>(i)];
    const int u = k.unit;
    if (st_fetch(k.fetch)) {
      k.st_held = last_st >= 0 && same_coords(v, state, last_st, u);
      last_st = u;
    }
    if (k.fetch == TexFetch::General || k.fetch == TexFetch::Trilinear) sh.needs_inv_p = true;
    if (i + 1 == sh.step_count || k.fetch == TexFetch::General) continue;
    const TexStep& next = sh.steps[static_cast<std::size_t>(i + 1)];
    const int w = next.unit;
    const bool same = k.fetch == TexFetch::Trilinear
                          ? same_layout(sh.tex_chain[u], sh.tex_chain[w])
                          : sh.tex_level[w].w_log2 == sh.tex_level[u].w_log2 && sh.tex_level[w].h_log2 == sh.tex_level[u].h_log2;
    if (next.fetch == k.fetch && same && same_coords(v, state, u, w)) k.pair = static_cast<std::int8_t>(w);
  }
  sh.pipeline = FragmentPipeline::compile(sh.fragment);
  sh.shade_chunk = chunk_shader(Isa::Auto);
  sh.fog = {static_cast<int>(state.fog.mode), state.fog.density, state.fog.start, state.fog.end};
  sh.depth_test = state.depth.test;
  sh.depth_func = state.depth.func;
  sh.depth_write = state.depth.test && state.depth.mask;
  sh.writes_primary = !sh.depth_test && !state.stencil.test && sh.pipeline.writes_primary();
  sh.stencil = state.stencil.test;
  if (sh.stencil) {
    sh.stencil_state = state.stencil;
    const StencilState& st = state.stencil;
    sh.stencil_probe = state.fragment.alpha_test.enabled && (st.fail != StencilOp::Keep || st.depth_fail != StencilOp::Keep);
  }
  sh.stipple = state.polygon_stipple && state.primitive == Primitive::Triangles;
  if (sh.stipple) sh.stipple_rows = state.stipple;
  sh.cut_spans = sh.stipple || sh.fragment.coverage;

  GeometryState& g = plan.geometry;
  g.modelview = glm::dmat4(state.modelview);
  g.projection = glm::dmat4(state.projection);
  g.modelview_identity = state.modelview == glm::mat4(1.0f);
  g.projection_identity = state.projection == glm::mat4(1.0f);
  const double near = std::clamp(state.depth.range_near, 0.0, 1.0), far = std::clamp(state.depth.range_far, 0.0, 1.0);
  set_viewport(g, vx, vy, std::max(vw, 1), std::max(vh, 1), near, far);
  g.flat = state.shade_model == ShadeModel::Flat;
  g.front_ccw = state.cull.front == FrontFace::Ccw;
  g.cull = !state.cull.enabled                      ? Cull::None
           : state.cull.mode == CullFace::Front     ? Cull::Front
           : state.cull.mode == CullFace::Back      ? Cull::Back
                                                    : Cull::Both;
  g.fog_from_coord = state.fog.source == FogSource::FogCoord;
  g.layout = L;
  g.color = glm::dvec4(state.current_color);
  g.secondary = glm::dvec4(state.current_secondary_color);
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    g.texcoord[u] = glm::dvec4(state.current_texcoord[u]);
    g.texture_matrix[u] = glm::dmat4(state.texture_matrix[u]);
    g.texture_identity[u] = state.texture_matrix[u] == glm::mat4(1.0f);
  }
  g.fog_coord = state.current_fog_coord;
  g.clip_count = L.count;
  g.primitive = state.primitive;
  g.point = state.point;
  if (!(state.point.size > 0.0f)) reject("point size must be positive");
  g.line = state.line;
  g.polygon_smooth = state.polygon_smooth && state.primitive == Primitive::Triangles;
  if (!(state.line.width > 0.0f)) reject("line width must be positive");
  if (state.line.stipple.factor < 1 || state.line.stipple.factor > 256) reject("line stipple factor must be in [1, 256]");
  if (state.primitive == Primitive::Triangles) {
    const DepthOffset o{true, state.polygon_offset_factor, state.polygon_offset_units};
    if (state.polygon_offset_fill) g.depth_offset = o;
    g.polygon_mode = state.polygon_mode;
    if (state.polygon_offset_line) g.offset_line = o;
    if (state.polygon_offset_point) g.offset_point = o;
    if (!v.edge_masks.empty()) g.edge_masks = v.edge_masks.data();
  }
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (L.texcoord[u] < 0 || !state.texgen[u].any()) continue;
    g.texgen[u] = state.texgen[u];
    g.texgen_on[u] = true;
    g.needs_normal |= state.texgen[u].needs_normal();
  }
  g.needs_normal |= lights.enabled;
  for (const ClipPlaneState& p : state.clip_planes)
    if (p.enabled) g.user_plane[static_cast<std::size_t>(g.user_planes++)] = p.plane;
  if (g.needs_normal) {
    g.lighting = LightingPlan(lights, g.modelview);
    g.normal = glm::dvec3(state.current_normal);
  }
  if (lights.enabled) {
    g.lit = true;
    if (lights.two_side) {
      g.back_primary = g.clip_count, g.clip_count += 4;
      if (L.secondary >= 0) g.back_secondary = g.clip_count, g.clip_count += 4;
    }
  }
  // The eye position rides through clipping for the user planes, and for the points of polygon
  // mode POINT, whose size may depend on their distance.
  const bool polygon_points = g.polygon_mode[0] == PolygonMode::Point || g.polygon_mode[1] == PolygonMode::Point;
  if (g.user_planes > 0 || polygon_points) g.eye_slot = g.clip_count, g.clip_count += 4;
  return plan;
}

}  // namespace ffr
