// gl/context.cpp — the context's shared operations: errors, the draw state of a draw issued now,
// recording and executing draws, and the copies between the caller's buffer and the framebuffer.
#include "gl/context.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>

#include "gl/capture.h"
#include "gl/debug.h"
#include "gl/enums.h"
#include "raster/feedback.h"
#include "raster/fixed.h"
#include "raster/select.h"

namespace ffr::gl {
namespace {

// A draw is recorded until its state changes, something reads the framebuffer, or it holds this
// many vertices (then the copy costs more than a fresh draw saves).
constexpr std::size_t kMaxPendingVertices = 1u << 20;

// A frame executes early once it holds this many set-up triangles (a few hundred bytes each),
// so that a program that never reads the framebuffer keeps bounded memory.
constexpr std::size_t kMaxFrameTriangles = std::size_t{1} << 20;

Rgba8 rgba8(const std::array<float, 4>& c) {
  return {to_unorm8_unit(c[0]), to_unorm8_unit(c[1]), to_unorm8_unit(c[2]), to_unorm8_unit(c[3])};
}

glm::mat4 to_float(const glm::dmat4& m) { return glm::mat4(m); }

int bytes_per_pixel(GLenum format) { return (format == GL_RGB || format == OSMESA_BGR) ? 3 : 4; }

// Where each of R, G, B, A sits in a pixel of the caller's format (-1: not stored).
std::array<int, 4> channel_offsets(GLenum format) {
  switch (format) {
    case OSMESA_BGRA: return {2, 1, 0, 3};
    case OSMESA_ARGB: return {1, 2, 3, 0};
    case GL_RGB: return {0, 1, 2, -1};
    case OSMESA_BGR: return {2, 1, 0, -1};
    default: return {0, 1, 2, 3};
  }
}

}  // namespace

__thread Context* current_context __attribute__((tls_model("initial-exec"))) = nullptr;
void make_current(Context* ctx) { current_context = ctx; }

Context::Context(GLenum format_, int depth, int stencil_, int accum)
    : format(format_), depth_bits(depth), stencil_bits(stencil_), accum_bits(accum) {
  for (auto& u : s.units) u.env = TexEnv{};
  for (auto& t : raster_pos.texcoord) t = {0, 0, 0, 1};
  default_2d.target = GL_TEXTURE_2D;
  default_cube.target = GL_TEXTURE_CUBE_MAP;
  default_1d.target = GL_TEXTURE_1D;
  default_3d.target = GL_TEXTURE_3D;
  const char* dbg = std::getenv("FFRASTER_GL_DEBUG");
  debug = dbg && *dbg && std::strcmp(dbg, "0") != 0;
  if (const char* dir = std::getenv("FFRASTER_CAPTURE"); dir && *dir) capture = std::make_unique<Capture>(dir);
  if (const char* tp = std::getenv("FFRASTER_TRACE_PIXEL")) {
    int x = 0, y = 0;
    if (std::sscanf(tp, "%d,%d", &x, &y) == 2) trace_pixel = std::array{x, y};
  }
}

Context::~Context() = default;
Context::Context(Context&&) noexcept = default;

void Context::end_frame() {
  if (capture) capture->end_frame(width, height, depth_bits > 0);
}

void Context::set_error(GLenum e, const std::string& why) {
  if (debug)
    std::fprintf(stderr, "ffraster-gl: call %llu %s: %s: %s\n", static_cast<unsigned long long>(call_count),
                 call_text(current_entry, arguments).c_str(), token_name(e).c_str(), why.c_str());
  if (error == GL_NO_ERROR) error = e;
}

std::vector<glm::dmat4>& Context::matrix_stack() {
  switch (matrix_mode) {
    case GL_PROJECTION: return projection;
    case GL_TEXTURE: return active().matrix;
    default: return modelview;
  }
}

TextureObject* Context::texture_object(GLenum target, GLuint name) {
  if (name == 0) {
    switch (target) {
      case GL_TEXTURE_CUBE_MAP: return &default_cube;
      case GL_TEXTURE_1D: return &default_1d;
      case GL_TEXTURE_3D: return &default_3d;
      default: return &default_2d;
    }
  }
  auto it = textures.find(name);
  return it == textures.end() ? nullptr : &it->second;
}

TextureObject* Context::bound_texture(GLenum target) {
  UnitState& u = active();
  switch (target) {
    case GL_TEXTURE_2D: return texture_object(GL_TEXTURE_2D, u.binding_2d);
    case GL_TEXTURE_CUBE_MAP: return texture_object(GL_TEXTURE_CUBE_MAP, u.binding_cube);
    case GL_TEXTURE_1D: return texture_object(GL_TEXTURE_1D, u.binding_1d);
    case GL_TEXTURE_3D: return texture_object(GL_TEXTURE_3D, u.binding_3d);
    default: return nullptr;
  }
}

const std::shared_ptr<const Texture>& Context::built(TextureObject& t) {
  if (t.built_valid) return t.built;
  t.built_valid = true;
  t.built.reset();
  const int faces = t.target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
  if (!t.faces[0][0]) return t.built;
  const BaseFormat format = t.faces[0][0]->format;
  const bool depth = t.faces[0][0]->depth;
  // Each face's chain: levels 0.. up to the first missing level or one of another format
  // (such a chain is incomplete for mipmapping, §3.8.10, as raster decides from its sizes).
  std::array<std::vector<TexImage>, 6> chains;
  for (int f = 0; f < faces; ++f) {
    for (int l = 0; l < kMaxTextureLevels; ++l) {
      const auto& lv = t.faces[f][l];
      if (!lv || lv->format != format || lv->depth != depth) break;
      chains[f].push_back(lv->image);
    }
    if (chains[f].empty()) return t.built;
  }
  try {
    if (depth && t.target == GL_TEXTURE_1D) t.built = std::make_shared<const Texture>(Texture::make_depth_1d(std::move(chains[0])));
    else if (depth) t.built = std::make_shared<const Texture>(Texture::make_depth_2d(std::move(chains[0])));
    else if (t.target == GL_TEXTURE_1D) t.built = std::make_shared<const Texture>(Texture::make_1d(format, std::move(chains[0])));
    else if (t.target == GL_TEXTURE_3D) t.built = std::make_shared<const Texture>(Texture::make_3d(format, std::move(chains[0])));
    else if (faces == 1) t.built = std::make_shared<const Texture>(Texture::make_2d(format, std::move(chains[0])));
    else t.built = std::make_shared<const Texture>(Texture::make_cube(format, std::move(chains)));
  } catch (const std::invalid_argument&) {
    t.built.reset();  // e.g. cube faces of different sizes: not cube complete, the unit is disabled
  }
  return t.built;
}

namespace {

// The material colours colour material tracks (face and mode of l) set to `colour`.
void apply_color_material(LightingState& l, const glm::vec4& current_color) {
  for (int face = 0; face < 2; ++face) {
    if (!(l.color_material_face == MaterialFace::FrontAndBack || static_cast<int>(l.color_material_face) == face)) continue;
    Material& m = l.material[static_cast<std::size_t>(face)];
    switch (l.color_material_mode) {
      case ColorMaterialMode::Emission: m.emission = current_color; break;
      case ColorMaterialMode::Ambient: m.ambient = current_color; break;
      case ColorMaterialMode::Diffuse: m.diffuse = current_color; break;
      case ColorMaterialMode::Specular: m.specular = current_color; break;
      case ColorMaterialMode::AmbientAndDiffuse: m.ambient = m.diffuse = current_color; break;
    }
  }
}

}  // namespace

void Context::track_color_material() { apply_color_material(s.light, current_color); }

DrawState Context::draw_state(std::vector<std::shared_ptr<const Texture>>& used) {
  DrawState d;
  d.modelview = to_float(modelview.back());
  d.projection = to_float(projection.back());
  d.viewport = {s.viewport[0], s.viewport[1], s.viewport[2], s.viewport[3]};
  d.scissor = {s.scissor_test, s.scissor[0], s.scissor[1], s.scissor[2], s.scissor[3]};
  d.shade_model = s.shade_model == GL_FLAT ? ShadeModel::Flat : ShadeModel::Smooth;
  d.cull.enabled = s.cull;
  d.cull.mode = s.cull_face == GL_FRONT ? CullFace::Front : s.cull_face == GL_BACK ? CullFace::Back : CullFace::FrontAndBack;
  d.cull.front = s.front_face == GL_CW ? FrontFace::Cw : FrontFace::Ccw;
  d.current_color = current_color;
  d.current_secondary_color = current_secondary;
  d.current_fog_coord = current_fog_coord;
  // Unlit, the lighting state is left at its default, so that it never keeps equal draws apart.
  // Lit, every vertex carries its normal (gl/api_vertex.cpp), so current_normal stays default.
  for (int i = 0; i < kMaxClipPlanes; ++i)
    if (s.clip_planes[i].enabled) d.clip_planes[i] = s.clip_planes[i];
  bool texgen = false;
  for (int u = 0; u < kUnits; ++u) {
    const UnitState& us = s.units[u];
    if (!us.texgen_any()) continue;
    texgen = true;
    TexGenState& g = d.texgen[u];
    for (int k = 0; k < 4; ++k) {
      if (!us.texgen_enable[k]) continue;
      const GLenum m = us.texgen_mode[k];
      g.mode[k] = m == GL_OBJECT_LINEAR   ? TexGenMode::ObjectLinear
                  : m == GL_EYE_LINEAR    ? TexGenMode::EyeLinear
                  : m == GL_SPHERE_MAP    ? TexGenMode::SphereMap
                  : m == GL_REFLECTION_MAP ? TexGenMode::ReflectionMap
                                          : TexGenMode::NormalMap;
      if (m == GL_OBJECT_LINEAR) g.object_plane[k] = us.texgen_planes.object_plane[k];
      if (m == GL_EYE_LINEAR) g.eye_plane[k] = us.texgen_planes.eye_plane[k];
    }
  }
  if (texgen) {
    d.lighting.normalize = s.normalize;
    d.lighting.rescale_normal = s.rescale_normal;
  }
  if (s.lighting) {
    d.lighting = s.light;
    d.lighting.enabled = true;
    d.lighting.normalize = s.normalize;
    d.lighting.rescale_normal = s.rescale_normal;
    // Raster replaces the colours colour material tracks by each vertex's colour: blanked here,
    // so that the glColor calls between draws (which update them) do not keep the draws apart.
    if (d.lighting.color_material) apply_color_material(d.lighting, glm::vec4(0.0f));
  }
  FragmentState& f = d.fragment;
  for (int u = 0; u < kUnits; ++u) {
    UnitState& us = s.units[u];
    d.current_texcoord[u] = us.current_texcoord;
    d.texture_matrix[u] = to_float(us.matrix.back());
    TextureObject* obj = nullptr;
    // GL 1.5 §3.8.15: the cube map's enable wins over 3D's, 3D's over 2D's, 2D's over 1D's.
    if (us.enable_cube) obj = texture_object(GL_TEXTURE_CUBE_MAP, us.binding_cube);
    else if (us.enable_3d) obj = texture_object(GL_TEXTURE_3D, us.binding_3d);
    else if (us.enable_2d) obj = texture_object(GL_TEXTURE_2D, us.binding_2d);
    else if (us.enable_1d) obj = texture_object(GL_TEXTURE_1D, us.binding_1d);
    f.units[u].env = us.env;
    f.units[u].env.env_color = rgba8(us.env_color);
    if (!obj) continue;
    const auto& tex = built(*obj);
    if (!tex) continue;
    used.push_back(tex);
    d.textures[u] = tex.get();
    d.samplers[u] = obj->sampler;
    d.samplers[u].border_color = rgba8(obj->border_color);
    d.samplers[u].border_depth = depth_from_unit(obj->border_color[0]);  // a depth texture's border (ARB_depth_texture)
    d.samplers[u].lod_bias = obj->sampler.lod_bias + us.lod_bias;
    f.units[u].enabled = true;
  }
  f.color_sum = s.color_sum;
  f.fog = s.fog;
  f.fog_color = rgba8(s.fog_color);
  f.alpha_test.enabled = s.alpha_test;
  from_gl(kCompareFuncs, s.alpha_func, f.alpha_test.func);
  f.alpha_test.ref = to_unorm8_unit(s.alpha_ref);
  BlendState& b = f.blend;
  b.enabled = s.blend;
  from_gl(kBlendFactors, s.blend_src_rgb, b.src_rgb);
  from_gl(kBlendFactors, s.blend_dst_rgb, b.dst_rgb);
  from_gl(kBlendFactors, s.blend_src_alpha, b.src_alpha);
  from_gl(kBlendFactors, s.blend_dst_alpha, b.dst_alpha);
  from_gl(kBlendEquations, s.blend_eq_rgb, b.equation_rgb);
  from_gl(kBlendEquations, s.blend_eq_alpha, b.equation_alpha);
  b.color = rgba8(s.blend_color);
  f.color_mask = s.color_mask;
  if (s.color_logic_op) {
    f.logic_op_enabled = true;
    f.logic_op = static_cast<LogicOp>(s.logic_op - GL_CLEAR);  // GL's tokens run CLEAR .. SET in LogicOp's order
  }
  // A buffer without alpha: alpha stays 1 (255, set when it is copied in), which is what
  // DST_ALPHA reads where there are no alpha bitplanes (GL 1.5 §4.1.8).
  if (bytes_per_pixel(format) == 3) f.color_mask[3] = false;
  from_gl(kFogModes, s.fog_mode, d.fog.mode);
  d.fog.source = s.fog_coord_src == GL_FOG_COORD ? FogSource::FogCoord : FogSource::FragmentDepth;
  d.fog.density = s.fog_density;
  d.fog.start = s.fog_start;
  d.fog.end = s.fog_end;
  d.depth.test = s.depth_test && depth_bits > 0;  // no depth buffer: the test always passes
  from_gl(kCompareFuncs, s.depth_func, d.depth.func);
  d.depth.mask = s.depth_mask;
  d.depth.range_near = s.depth_near;
  d.depth.range_far = s.depth_far;
  // Without the depth test the offset changes nothing (nothing reads or writes depth); left at
  // its default then, it keeps no draws apart.
  if (s.polygon_offset_fill && d.depth.test) {
    d.polygon_offset_fill = true;
    d.polygon_offset_factor = s.polygon_offset_factor;
    d.polygon_offset_units = s.polygon_offset_units;
  }
  if (s.stencil_test && stencil_bits > 0) {
    StencilState& st = d.stencil;
    st.test = true;
    from_gl(kCompareFuncs, s.stencil_func, st.func);
    st.ref = s.stencil_ref;
    st.value_mask = static_cast<std::uint8_t>(s.stencil_value_mask & 0xff);
    st.write_mask = static_cast<std::uint8_t>(s.stencil_writemask & 0xff);
    from_gl(kStencilOps, s.stencil_fail, st.fail);
    from_gl(kStencilOps, s.stencil_zfail, st.depth_fail);
    from_gl(kStencilOps, s.stencil_zpass, st.depth_pass);
  }
  d.polygon_smooth = s.polygon_smooth;
  if (s.polygon_stipple) {
    d.polygon_stipple = true;
    d.stipple = s.stipple;
  }
  // Polygon modes: their lines and points take the line and point state and the LINE / POINT
  // offsets.
  if (s.outlines()) {
    const auto mode = [](GLenum m) { return m == GL_LINE ? PolygonMode::Line : m == GL_POINT ? PolygonMode::Point : PolygonMode::Fill; };
    d.polygon_mode = {mode(s.polygon_mode[0]), mode(s.polygon_mode[1])};
    d.line = s.line;
    d.point = s.point;
    if (d.depth.test && (s.polygon_offset_line || s.polygon_offset_point)) {
      d.polygon_offset_line = s.polygon_offset_line, d.polygon_offset_point = s.polygon_offset_point;
      d.polygon_offset_factor = s.polygon_offset_factor;
      d.polygon_offset_units = s.polygon_offset_units;
    }
  }
  return d;
}

void Context::submit(DrawState state, std::vector<std::shared_ptr<const Texture>> used, VertexArrays v,
                     std::vector<std::uint32_t> indices, std::uint64_t call, const char* entry) {
  if (indices.empty() || (state.primitive == Primitive::Triangles && indices.size() < 3) || width == 0) return;
  if (render_mode == GL_SELECT) {
    // Selection rasterizes nothing: the primitives that would be rasterized are hits.
    try {
      const SelectionDepths d = selection_depths(v, indices, state);
      if (d.hit) record_hit(d.min, d.max);
    } catch (const std::invalid_argument&) {
    }
    return;
  }
  if (s.viewport[2] == 0 || s.viewport[3] == 0) return;  // an empty viewport draws nothing
  if (render_mode == GL_FEEDBACK) {
    // Feedback rasterizes nothing either: raster reports what would be rasterized.
    try {
      feedback_records(feedback(width, height, v, indices, state));
    } catch (const std::invalid_argument&) {
    } catch (const std::bad_alloc&) {
      set_error(GL_OUT_OF_MEMORY, "out of memory for the feedback records");
    }
    return;
  }
  // A current value that every vertex of the draw overrides with its own reaches no pixel: set
  // to GL's default, so that consecutive glBegin/glEnd batches, whose current colour has moved
  // on with their last vertex, merge into one draw.
  // So is one that the state does not read: the secondary colour without colour sum (or lit),
  // the fog coordinate without fog from it, the coordinates of a disabled unit.
  if (!v.colors.empty()) state.current_color = {1, 1, 1, 1};
  if (!v.secondary_colors.empty() || !state.fragment.color_sum || state.lighting.enabled) state.current_secondary_color = {0, 0, 0, 1};
  if (!v.fog_coords.empty() || !state.fragment.fog || state.fog.source != FogSource::FogCoord) state.current_fog_coord = 0.0f;
  if (!v.normals.empty()) state.current_normal = {0, 0, 1};
  for (int u = 0; u < kUnits; ++u)
    if (!v.texcoords[u].empty() || !state.fragment.units[u].enabled) state.current_texcoord[u] = {0, 0, 0, 1};
  // A traced pixel names the GL call of each fragment: then every call is its own draw.
  if (!trace_pixel && pending && pending->state == state && pending->samples == query_samples &&
      pending->vertices.positions.size() + v.positions.size() <= kMaxPendingVertices) {
    PendingDraw& p = *pending;
    const auto base = static_cast<std::uint32_t>(p.vertices.positions.size());
    auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    // Attributes an earlier draw had and this one has not (or the reverse) cannot be merged.
    bool same_layout = p.vertices.colors.empty() == v.colors.empty() &&
                       p.vertices.secondary_colors.empty() == v.secondary_colors.empty() &&
                       p.vertices.fog_coords.empty() == v.fog_coords.empty() && p.vertices.normals.empty() == v.normals.empty() &&
                       p.vertices.edge_masks.empty() == v.edge_masks.empty() && p.vertices.materials.empty() == v.materials.empty();
    for (int u = 0; u < kUnits; ++u) same_layout = same_layout && p.vertices.texcoords[u].empty() == v.texcoords[u].empty();
    if (same_layout) {
      append(p.vertices.positions, v.positions);
      append(p.vertices.colors, v.colors);
      append(p.vertices.secondary_colors, v.secondary_colors);
      append(p.vertices.fog_coords, v.fog_coords);
      append(p.vertices.normals, v.normals);
      append(p.vertices.edge_masks, v.edge_masks);
      append(p.vertices.materials, v.materials);
      for (int u = 0; u < kUnits; ++u) append(p.vertices.texcoords[u], v.texcoords[u]);
      // Strips stay apart: the restart index between them (it is not a vertex).
      if (state.primitive == Primitive::LineStrip) p.indices.push_back(kPrimitiveRestart);
      for (auto i : indices) p.indices.push_back(i == kPrimitiveRestart ? i : i + base);
      return;
    }
  }
  record_pending();
  pending = PendingDraw{std::move(state), std::move(v), std::move(indices), std::move(used), call, entry, query_samples};
}

void Context::record_hit(double lo, double hi) {
  hit = true;
  hit_min = std::min(hit_min, lo);
  hit_max = std::max(hit_max, hi);
}

void Context::feedback_value(GLfloat v) {
  if (feedback_used >= feedback_size) {
    feedback_overflow = true;
    return;
  }
  feedback_buffer[feedback_used++] = v;
}

void Context::feedback_vertex(const glm::dvec4& window, const glm::dvec4& color, const glm::dvec4& texcoord) {
  // GL 1.5 table 5.2: the values each feedback type returns per vertex.
  const bool z = feedback_type != GL_2D, w = feedback_type == GL_4D_COLOR_TEXTURE;
  const bool c = feedback_type == GL_3D_COLOR || feedback_type == GL_3D_COLOR_TEXTURE || w;
  const bool t = feedback_type == GL_3D_COLOR_TEXTURE || w;
  feedback_value(static_cast<GLfloat>(window.x));
  feedback_value(static_cast<GLfloat>(window.y));
  if (z) feedback_value(static_cast<GLfloat>(window.z));
  if (w) feedback_value(static_cast<GLfloat>(window.w));
  for (int k = 0; c && k < 4; ++k) feedback_value(static_cast<GLfloat>(color[k]));
  for (int k = 0; t && k < 4; ++k) feedback_value(static_cast<GLfloat>(texcoord[k]));
}

void Context::feedback_records(const FeedbackRecords& f) {
  std::size_t next = 0;
  for (const FeedbackRecord& r : f.records) {
    switch (r.token) {
      case FeedbackToken::Point: feedback_value(static_cast<GLfloat>(GL_POINT_TOKEN)); break;
      case FeedbackToken::Line: feedback_value(static_cast<GLfloat>(GL_LINE_TOKEN)); break;
      case FeedbackToken::LineReset: feedback_value(static_cast<GLfloat>(GL_LINE_RESET_TOKEN)); break;
      case FeedbackToken::Polygon:
        feedback_value(static_cast<GLfloat>(GL_POLYGON_TOKEN));
        feedback_value(static_cast<GLfloat>(r.count));
        break;
    }
    for (std::uint32_t k = 0; k < r.count; ++k, ++next) {
      const FeedbackVertex& v = f.vertices[next];
      feedback_vertex(v.window, v.color, v.texcoord);
    }
  }
}

void Context::feedback_raster_position(GLenum token) {
  if (!raster_pos.valid) return;
  feedback_value(static_cast<GLfloat>(token));
  feedback_vertex(raster_pos.window, glm::dvec4(raster_pos.color), glm::dvec4(raster_pos.texcoord[0]));
}

void Context::write_hit_record() {
  if (!hit) return;
  hit = false;
  // {names, z min, z max, the names}, z scaled to [0, 2^32 − 1] (GL 1.5 §5.2).
  auto z = [](double v) { return static_cast<GLuint>(std::llround(std::clamp(v, 0.0, 1.0) * 4294967295.0)); };
  const GLuint head[3] = {static_cast<GLuint>(name_stack.size()), z(hit_min), z(hit_max)};
  hit_min = 1.0, hit_max = 0.0;
  auto put = [&](GLuint w) {
    if (select_used >= select_size) return select_overflow = true, false;
    select_buffer[select_used++] = w;
    return true;
  };
  for (const GLuint w : head)
    if (!put(w)) return;
  for (const GLuint w : name_stack)
    if (!put(w)) return;
  ++hit_records;
}

void Context::record_pending() {
  if (!pending) return;
  ensure_fb();
  PendingDraw p = std::move(*pending);
  pending.reset();
  if (capture) capture->draw(std::make_shared<const PendingDraw>(p));
  if (!frame) {
    FrameOptions o;
    o.trace_pixel = trace_pixel;
    frame = std::make_unique<Frame>(fb, o);
  }
  std::vector<FragmentTrace> trace;
  try {
    if (p.samples) frame_samples.push_back(p.samples);  // alive until the frame has executed
    frame->draw(p.vertices, p.indices, p.state, trace_pixel ? &trace : nullptr, p.samples.get());
    for (auto& t : p.textures) frame_textures.push_back(std::move(t));
    // A traced pixel prints each call's fragments as it is drawn; a frame too large to keep
    // executes early (the bytes are the same).
    if (trace_pixel || frame->triangles() > kMaxFrameTriangles) flush_pending();
  } catch (const std::bad_alloc&) {
    set_error(GL_OUT_OF_MEMORY, "out of memory while drawing");
  } catch (const std::exception& e) {
    set_error(GL_INVALID_OPERATION, std::string("the draw was refused: ") + e.what());
  }
  // Keep the largest arrays' memory for the next glBegin (a frame of immediate mode otherwise
  // grows and page-faults fresh vectors for every primitive batch).
  if (p.vertices.positions.capacity() > spare.positions.capacity()) {
    spare = std::move(p.vertices);
    spare.positions.clear(), spare.colors.clear(), spare.secondary_colors.clear(), spare.normals.clear(), spare.fog_coords.clear();
    spare.edge_masks.clear(), spare.materials.clear();
    for (auto& t : spare.texcoords) t.clear();
  }
  if (p.indices.capacity() > spare_indices.capacity()) spare_indices = std::move(p.indices);
  for (const FragmentTrace& t : trace)
    std::printf("ffraster-gl: pixel %d,%d: draw from call %llu (%s)\n%s\n", (*trace_pixel)[0], (*trace_pixel)[1],
                static_cast<unsigned long long>(p.call), p.entry, to_string(t).c_str());
}

void Context::flush_pending() {
  record_pending();
  if (!frame) return;
  try {
    frame->flush();
  } catch (const std::bad_alloc&) {
    set_error(GL_OUT_OF_MEMORY, "out of memory while drawing");
  }
  frame.reset();
  frame_textures.clear();
  frame_samples.clear();
}

void Context::clear(const ClearOp& op) {
  record_pending();
  ensure_fb();
  if (capture) capture->clear(op);
  if (frame) {
    if (op.color) frame->clear_color(op.clear_color, op.color_mask, op.x0, op.y0, op.x1, op.y1);
    if (op.depth) frame->clear_depth(op.clear_depth, op.x0, op.y0, op.x1, op.y1);
    if (op.stencil) frame->clear_stencil(op.clear_stencil, op.stencil_mask, op.x0, op.y0, op.x1, op.y1);
    return;
  }
  if (op.color) fb.clear_color(op.clear_color, op.color_mask, op.x0, op.y0, op.x1, op.y1);
  if (op.depth) fb.clear_depth(op.clear_depth, op.x0, op.y0, op.x1, op.y1);
  if (op.stencil) fb.clear_stencil(op.clear_stencil, op.stencil_mask, op.x0, op.y0, op.x1, op.y1);
}

void Context::ensure_fb() {
  if (fb_valid || !buffer || width == 0) return;
  const int bpp = bytes_per_pixel(format);
  const auto off = channel_offsets(format);
  const std::size_t stride = static_cast<std::size_t>(row_length > 0 ? row_length : width) * bpp;
  const auto* src = static_cast<const std::uint8_t*>(buffer);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = src + stride * static_cast<std::size_t>(y_up ? y : height - 1 - y);
    Rgba8* out = fb.color_row(y);
    for (int x = 0; x < width; ++x, row += bpp)
      out[x] = {row[off[0]], row[off[1]], row[off[2]], off[3] >= 0 ? row[off[3]] : std::uint8_t{255}};
  }
  fb_valid = true;
}

void Context::finish() {
  flush_pending();
  if (!fb_valid || !buffer) return;
  const int bpp = bytes_per_pixel(format);
  const auto off = channel_offsets(format);
  const std::size_t stride = static_cast<std::size_t>(row_length > 0 ? row_length : width) * bpp;
  auto* dst = static_cast<std::uint8_t*>(buffer);
  for (int y = 0; y < height; ++y) {
    std::uint8_t* row = dst + stride * static_cast<std::size_t>(y_up ? y : height - 1 - y);
    const Rgba8* in = fb.color_row(y);
    for (int x = 0; x < width; ++x, row += bpp) {
      row[off[0]] = in[x].r;
      row[off[1]] = in[x].g;
      row[off[2]] = in[x].b;
      if (off[3] >= 0) row[off[3]] = in[x].a;
    }
  }
  fb_valid = false;
}

}  // namespace ffr::gl
