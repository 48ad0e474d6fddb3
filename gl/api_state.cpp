// gl/api_state.cpp — enables, per-fragment operation state, viewport, scissor, masks, clears,
// hints, glFinish/glFlush and the attribute stacks (GL 1.5 §2.11.1, §2.14.1, §3.10, §4.1, §4.2,
// §5.6, §6.1.14). Each call validates its arguments first and changes nothing on an error.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <optional>

#include <GL/osmesa.h>

#include "gl/api.h"
#include "gl/capture.h"
#include "gl/debug.h"
#include "raster/convert.h"
#include "raster/fixed.h"
#include "raster/pixels.h"
#include "raster/framebuffer.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

// The enable flag a capability names; nullptr for one that is not a capability.
bool* capability(Context& c, GLenum cap) {
  ServerState& s = c.s;
  switch (cap) {
    case GL_ALPHA_TEST: return &s.alpha_test;
    case GL_BLEND: return &s.blend;
    case GL_CULL_FACE: return &s.cull;
    case GL_DEPTH_TEST: return &s.depth_test;
    case GL_FOG: return &s.fog;
    case GL_SCISSOR_TEST: return &s.scissor_test;
    case GL_COLOR_SUM: return &s.color_sum;
    case GL_DITHER: return &s.dither;
    case GL_NORMALIZE: return &s.normalize;
    case GL_RESCALE_NORMAL: return &s.rescale_normal;
    case GL_LIGHTING: return &s.lighting;
    case GL_COLOR_LOGIC_OP: return &s.color_logic_op;
    case GL_STENCIL_TEST: return &s.stencil_test;
    case GL_MULTISAMPLE: return &s.multisample;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: return &s.sample_alpha_to_coverage;
    case GL_SAMPLE_ALPHA_TO_ONE: return &s.sample_alpha_to_one;
    case GL_SAMPLE_COVERAGE: return &s.sample_coverage_enable;
    case GL_POLYGON_OFFSET_FILL: return &s.polygon_offset_fill;
    case GL_POLYGON_OFFSET_LINE: return &s.polygon_offset_line;
    case GL_POLYGON_OFFSET_POINT: return &s.polygon_offset_point;
    case GL_POINT_SMOOTH: return &s.point.smooth;
    case GL_LINE_SMOOTH: return &s.line.smooth;
    case GL_LINE_STIPPLE: return &s.line.stipple.enabled;
    case GL_POLYGON_STIPPLE: return &s.polygon_stipple;
    case GL_POLYGON_SMOOTH: return &s.polygon_smooth;
    case GL_INDEX_LOGIC_OP: return &s.index_logic_op;
    case GL_TEXTURE_2D: return &c.active().enable_2d;
    case GL_TEXTURE_CUBE_MAP: return &c.active().enable_cube;
    case GL_TEXTURE_1D: return &c.active().enable_1d;
    case GL_TEXTURE_3D: return &c.active().enable_3d;
    case GL_COLOR_MATERIAL: return &s.light.color_material;
    case GL_CLIP_PLANE0: case GL_CLIP_PLANE1: case GL_CLIP_PLANE2: case GL_CLIP_PLANE3: case GL_CLIP_PLANE4: case GL_CLIP_PLANE5:
      return &s.clip_planes[cap - GL_CLIP_PLANE0].enabled;
    case GL_TEXTURE_GEN_S: return &c.active().texgen_enable[0];
    case GL_TEXTURE_GEN_T: return &c.active().texgen_enable[1];
    case GL_TEXTURE_GEN_R: return &c.active().texgen_enable[2];
    case GL_TEXTURE_GEN_Q: return &c.active().texgen_enable[3];
    case GL_AUTO_NORMAL: return &s.auto_normal;
    default:
      if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return &s.light.lights[cap - GL_LIGHT0].enabled;
      if (cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4) return &s.map1_on[cap - GL_MAP1_COLOR_4];
      if (cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4) return &s.map2_on[cap - GL_MAP2_COLOR_4];
      return nullptr;
  }
}

// Capabilities that only gate features ffraster does not have yet: setting them is recorded
// (glIsEnabled reports it) and, enabled, they have no effect; FFRASTER_GL_DEBUG says so.
bool unimplemented_effect(GLenum cap) {
  switch (cap) {
    case GL_SAMPLE_ALPHA_TO_COVERAGE: case GL_SAMPLE_ALPHA_TO_ONE: case GL_SAMPLE_COVERAGE:
      return true;
    default:
      return false;
  }
}

void set_capability(Context* ctx, GLenum cap, bool on) {
  bool* flag = capability(*ctx, cap);
  // glEnable of a client array acts as glEnableClientState: GL 1.5 names the arrays only there,
  // but Mesa and the other drivers accept them here, and programs of the era rely on it.
  if (!flag)
    if (ClientArray* a = client_array_of(*ctx, cap)) {
      a->enabled = on;
      return;
    }
  if (!flag) {
    ctx->set_error(GL_INVALID_ENUM, token_name(cap) + " is not a capability ffraster implements");
    return;
  }
  if (on && unimplemented_effect(cap) && ctx->debug)
    std::fprintf(stderr, "ffraster-gl: call %llu %s: recorded; the feature is not implemented yet and has no effect\n",
                 static_cast<unsigned long long>(ctx->call_count), call_text(ctx->current_entry, ctx->arguments).c_str());
  *flag = on;
  // The tracked material colours take the current colour from the moment tracking starts.
  if (cap == GL_COLOR_MATERIAL && on) ctx->track_color_material();
}

bool blend_factor_ok(GLenum f, bool dst) {
  if (!is_token(kBlendFactors, f)) return false;
  return !(dst && f == GL_SRC_ALPHA_SATURATE);  // GL 1.5 table 4.2: a source factor only
}

void blend_func_separate(Context* ctx, GLenum sr, GLenum dr, GLenum sa, GLenum da) {
  if (!blend_factor_ok(sr, false) || !blend_factor_ok(dr, true) || !blend_factor_ok(sa, false) || !blend_factor_ok(da, true)) {
    ctx->set_error(GL_INVALID_ENUM, "not a blend factor (SRC_ALPHA_SATURATE is a source factor only)");
    return;
  }
  ctx->s.blend_src_rgb = sr, ctx->s.blend_dst_rgb = dr, ctx->s.blend_src_alpha = sa, ctx->s.blend_dst_alpha = da;
}

void blend_equation_separate(Context* ctx, GLenum rgb, GLenum alpha) {
  if (!is_token(kBlendEquations, rgb) || !is_token(kBlendEquations, alpha)) {
    ctx->set_error(GL_INVALID_ENUM, "not a blend equation");
    return;
  }
  ctx->s.blend_eq_rgb = rgb, ctx->s.blend_eq_alpha = alpha;
}

void fog_value(Context* ctx, GLenum pname, const float* v, bool vector) {
  ServerState& s = ctx->s;
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum m = as_enum(v[0]);
      if (!is_token(kFogModes, m)) return ctx->set_error(GL_INVALID_ENUM, "GL_FOG_MODE must be LINEAR, EXP or EXP2");
      s.fog_mode = m;
      return;
    }
    case GL_FOG_DENSITY:
      if (v[0] < 0.0f) return ctx->set_error(GL_INVALID_VALUE, "GL_FOG_DENSITY is negative");
      s.fog_density = v[0];
      return;
    case GL_FOG_START: s.fog_start = v[0]; return;
    case GL_FOG_END: s.fog_end = v[0]; return;
    case GL_FOG_INDEX: s.fog_index = v[0]; return;
    case GL_FOG_COORD_SRC: {
      const GLenum m = as_enum(v[0]);
      if (m != GL_FOG_COORD && m != GL_FRAGMENT_DEPTH)
        return ctx->set_error(GL_INVALID_ENUM, "GL_FOG_COORD_SRC must be FOG_COORD or FRAGMENT_DEPTH");
      s.fog_coord_src = m;
      return;
    }
    case GL_FOG_COLOR:
      if (!vector) return ctx->set_error(GL_INVALID_ENUM, "GL_FOG_COLOR needs the vector form");
      for (int i = 0; i < 4; ++i) s.fog_color[i] = clamp01f(v[i]);
      return;
    default:
      ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a fog parameter");
  }
}

// The fog parameters that are enums or integers, converted from integer forms without rounding.
void fog_int(Context* ctx, GLenum pname, const GLint* v, bool vector) {
  float f[4] = {static_cast<float>(v[0]), 0, 0, 0};
  if (pname == GL_FOG_COLOR && vector)
    for (int i = 0; i < 4; ++i) f[i] = convert::color_from_signed(v[i], 32);
  fog_value(ctx, pname, f, vector);
}

void clear_color(Context* ctx, float r, float g, float b, float a) {
  ctx->s.clear_color = {clamp01f(r), clamp01f(g), clamp01f(b), clamp01f(a)};
}

}  // namespace

// A compiled glPolygonStipple (gl/lists.h): the mask's bytes under the pixel store of now.
std::optional<ListCommand> ffr::gl::record_polygon_stipple(Context* ctx, const GLubyte* mask) {
  const PixelStore store = ctx->c.unpack;
  std::vector<GLubyte> bytes;
  if (mask) bytes.assign(mask, mask + pixels::bitmap_extent(32, 32, {store.lsb_first, store.row_length, store.skip_rows, store.skip_pixels, store.alignment}));
  return [store, bytes = std::move(bytes)]() {
    Context* c = current();
    if (!c) return;
    const PixelStore saved = c->c.unpack;
    c->c.unpack = store;
    glPolygonStipple(bytes.empty() ? nullptr : bytes.data());
    c->c.unpack = saved;
  };
}

extern "C" {

void glEnable(GLenum cap) {
  FFR_ENTER_OUTSIDE(glEnable, cap);
  set_capability(ctx, cap, true);
}
void glDisable(GLenum cap) {
  FFR_ENTER_OUTSIDE(glDisable, cap);
  set_capability(ctx, cap, false);
}

GLboolean glIsEnabled(GLenum cap) {
  FFR_ENTER_OUTSIDE_R(GL_FALSE, glIsEnabled, cap);
  switch (cap) {
    case GL_VERTEX_ARRAY: return ctx->c.vertex.enabled;
    case GL_COLOR_ARRAY: return ctx->c.color.enabled;
    case GL_SECONDARY_COLOR_ARRAY: return ctx->c.secondary_color.enabled;
    case GL_NORMAL_ARRAY: return ctx->c.normal.enabled;
    case GL_FOG_COORD_ARRAY: return ctx->c.fog_coord.enabled;
    case GL_INDEX_ARRAY: return ctx->c.index.enabled;
    case GL_EDGE_FLAG_ARRAY: return ctx->c.edge_flag.enabled;
    case GL_TEXTURE_COORD_ARRAY: return ctx->c.texcoord[ctx->c.client_active_unit].enabled;
    default: break;
  }
  bool* flag = capability(*ctx, cap);
  if (!flag) {
    ctx->set_error(GL_INVALID_ENUM, token_name(cap) + " is not a capability ffraster implements");
    return GL_FALSE;
  }
  return *flag ? GL_TRUE : GL_FALSE;
}

void glViewport(GLint x, GLint y, GLsizei w, GLsizei h) {
  FFR_ENTER_OUTSIDE(glViewport, x, y, w, h);
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative viewport size");
  // GL_MAX_VIEWPORT_DIMS: sizes are clamped to it (§2.11.1).
  ctx->s.viewport[0] = x, ctx->s.viewport[1] = y;
  ctx->s.viewport[2] = w < kMaxFramebufferSize ? w : kMaxFramebufferSize;
  ctx->s.viewport[3] = h < kMaxFramebufferSize ? h : kMaxFramebufferSize;
}

void glDepthRange(GLclampd n, GLclampd f) {
  FFR_ENTER_OUTSIDE(glDepthRange, n, f);
  ctx->s.depth_near = clamp01d(n), ctx->s.depth_far = clamp01d(f);
}

void glScissor(GLint x, GLint y, GLsizei w, GLsizei h) {
  FFR_ENTER_OUTSIDE(glScissor, x, y, w, h);
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative scissor size");
  ctx->s.scissor[0] = x, ctx->s.scissor[1] = y, ctx->s.scissor[2] = w, ctx->s.scissor[3] = h;
}

void glShadeModel(GLenum mode) {
  FFR_ENTER_OUTSIDE(glShadeModel, mode);
  if (mode != GL_FLAT && mode != GL_SMOOTH) return ctx->set_error(GL_INVALID_ENUM, "shade model must be FLAT or SMOOTH");
  ctx->s.shade_model = mode;
}

// Points (GL 1.5 §3.3, GL 1.4's point parameters), rasterized by raster (geometry.h PointState).
void glPointSize(GLfloat size) {
  FFR_ENTER_OUTSIDE(glPointSize, size);
  if (!(size > 0.0f)) return ctx->set_error(GL_INVALID_VALUE, "the point size must be positive");
  ctx->s.point.size = size;
}

// Polygon modes (GL 1.5 §3.5.4), applied by raster after culling (geometry.h PolygonMode).
void glPolygonMode(GLenum face, GLenum mode) {
  FFR_ENTER_OUTSIDE(glPolygonMode, face, mode);
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK)
    return ctx->set_error(GL_INVALID_ENUM, "the face is FRONT, BACK or FRONT_AND_BACK");
  if (mode != GL_FILL && mode != GL_LINE && mode != GL_POINT) return ctx->set_error(GL_INVALID_ENUM, "the mode is FILL, LINE or POINT");
  if (face != GL_BACK) ctx->s.polygon_mode[0] = mode;
  if (face != GL_FRONT) ctx->s.polygon_mode[1] = mode;
}

// The polygon stipple (GL 1.5 §3.5.6): a 32 × 32 bitmap unpacked with the pixel-store modes.
void glPolygonStipple(const GLubyte* mask) {
  FFR_ENTER_OUTSIDE(glPolygonStipple, mask);
  if (!mask) return ctx->set_error(GL_INVALID_VALUE, "mask is NULL");
  const PixelStore& u = ctx->c.unpack;
  std::uint8_t bits[32 * 32];
  pixels::unpack_bitmap(32, 32, mask, {u.lsb_first, u.row_length, u.skip_rows, u.skip_pixels, u.alignment}, bits);
  for (int y = 0; y < 32; ++y) {
    std::uint32_t r = 0;
    for (int x = 0; x < 32; ++x) r |= static_cast<std::uint32_t>(bits[y * 32 + x]) << x;
    ctx->s.stipple[static_cast<std::size_t>(y)] = r;
  }
}

void glGetPolygonStipple(GLubyte* mask) {
  FFR_ENTER_OUTSIDE(glGetPolygonStipple, mask);
  if (!mask) return ctx->set_error(GL_INVALID_VALUE, "mask is NULL");
  const PixelStore& p = ctx->c.pack;
  std::uint8_t bits[32 * 32];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) bits[y * 32 + x] = (ctx->s.stipple[static_cast<std::size_t>(y)] >> x) & 1u;
  pixels::pack_bitmap(32, 32, bits, {p.lsb_first, p.row_length, p.skip_rows, p.skip_pixels, p.alignment}, mask);
}

// Lines (GL 1.5 §3.4), rasterized by raster (geometry.h LineState, lines.h).
void glLineWidth(GLfloat width) {
  FFR_ENTER_OUTSIDE(glLineWidth, width);
  if (!(width > 0.0f)) return ctx->set_error(GL_INVALID_VALUE, "the line width must be positive");
  ctx->s.line.width = width;
}

void glLineStipple(GLint factor, GLushort pattern) {
  FFR_ENTER_OUTSIDE(glLineStipple, factor, pattern);
  ctx->s.line.stipple.factor = std::clamp(factor, 1, 256);  // GL clamps the factor to [1, 256]
  ctx->s.line.stipple.pattern = pattern;
}

}  // extern "C"

namespace {
void point_parameter(Context* ctx, GLenum pname, const float* v, bool vector) {
  PointState& p = ctx->s.point;
  switch (pname) {
    case GL_POINT_SIZE_MIN:
    case GL_POINT_SIZE_MAX:
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (!(v[0] >= 0.0f)) return ctx->set_error(GL_INVALID_VALUE, token_name(pname) + " is negative");
      (pname == GL_POINT_SIZE_MIN ? p.min_size : pname == GL_POINT_SIZE_MAX ? p.max_size : p.fade_threshold) = v[0];
      return;
    case GL_POINT_DISTANCE_ATTENUATION:
      if (!vector) return ctx->set_error(GL_INVALID_ENUM, "GL_POINT_DISTANCE_ATTENUATION needs the v form");
      p.attenuation = {v[0], v[1], v[2]};
      return;
    default:
      ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a point parameter");
  }
}
template <class T>
void point_parameter_v(Context* ctx, GLenum pname, const T* params) {
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  float v[3] = {static_cast<float>(params[0]), 0, 0};
  if (pname == GL_POINT_DISTANCE_ATTENUATION)
    for (int i = 1; i < 3; ++i) v[i] = static_cast<float>(params[i]);
  point_parameter(ctx, pname, v, true);
}
}  // namespace

extern "C" {

void glPointParameterf(GLenum pname, GLfloat param) {
  FFR_ENTER_OUTSIDE(glPointParameterf, pname, param);
  point_parameter(ctx, pname, &param, false);
}
void glPointParameterfv(GLenum pname, const GLfloat* params) {
  FFR_ENTER_OUTSIDE(glPointParameterfv, pname, params);
  point_parameter_v(ctx, pname, params);
}
void glPointParameteri(GLenum pname, GLint param) {
  FFR_ENTER_OUTSIDE(glPointParameteri, pname, param);
  const float v = static_cast<float>(param);
  point_parameter(ctx, pname, &v, false);
}
void glPointParameteriv(GLenum pname, const GLint* params) {
  FFR_ENTER_OUTSIDE(glPointParameteriv, pname, params);
  point_parameter_v(ctx, pname, params);
}

// Polygon offset (GL 1.5 §3.5.5): raster adds factor·m + units to each fragment's depth in units
// of the 32-bit depth buffer (interpolate.h DepthOffset).
void glPolygonOffset(GLfloat factor, GLfloat units) {
  FFR_ENTER_OUTSIDE(glPolygonOffset, factor, units);
  ctx->s.polygon_offset_factor = factor;
  ctx->s.polygon_offset_units = units;
}

// A user clip plane (GL 1.5 §2.12), stored in eye coordinates.
void glClipPlane(GLenum plane, const GLdouble* equation) {
  FFR_ENTER_OUTSIDE(glClipPlane, plane, equation);
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes)
    return ctx->set_error(GL_INVALID_ENUM, token_name(plane) + " is not a clip plane (GL_CLIP_PLANE0 .. 5)");
  if (!equation) return ctx->set_error(GL_INVALID_VALUE, "equation is NULL");
  const glm::dvec4 p(equation[0], equation[1], equation[2], equation[3]);
  ctx->s.clip_planes[plane - GL_CLIP_PLANE0].plane = eye_clip_plane(ctx->modelview.back(), p);
}

// GL_EXT_provoking_vertex (core in GL 3.2; the EXT name forwards here).
void glProvokingVertex(GLenum mode) {
  FFR_ENTER_OUTSIDE(glProvokingVertex, mode);
  if (mode != GL_FIRST_VERTEX_CONVENTION && mode != GL_LAST_VERTEX_CONVENTION)
    return ctx->set_error(GL_INVALID_ENUM, "the provoking vertex is FIRST_VERTEX_CONVENTION or LAST_VERTEX_CONVENTION");
  ctx->s.provoking_first = mode == GL_FIRST_VERTEX_CONVENTION;
}

void glCullFace(GLenum mode) {
  FFR_ENTER_OUTSIDE(glCullFace, mode);
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK)
    return ctx->set_error(GL_INVALID_ENUM, "cull face must be FRONT, BACK or FRONT_AND_BACK");
  ctx->s.cull_face = mode;
}

void glFrontFace(GLenum mode) {
  FFR_ENTER_OUTSIDE(glFrontFace, mode);
  if (mode != GL_CW && mode != GL_CCW) return ctx->set_error(GL_INVALID_ENUM, "front face must be CW or CCW");
  ctx->s.front_face = mode;
}

void glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  FFR_ENTER_OUTSIDE(glColorMask, r, g, b, a);
  ctx->s.color_mask = {r != 0, g != 0, b != 0, a != 0};
}

void glDepthMask(GLboolean flag) {
  FFR_ENTER_OUTSIDE(glDepthMask, flag);
  ctx->s.depth_mask = flag != 0;
}

void glStencilMask(GLuint mask) {
  FFR_ENTER_OUTSIDE(glStencilMask, mask);
  ctx->s.stencil_writemask = mask;
}

void glIndexMask(GLuint mask) {
  FFR_ENTER_OUTSIDE(glIndexMask, mask);
  ctx->s.index_mask = mask;
}

void glHint(GLenum target, GLenum mode) {
  FFR_ENTER_OUTSIDE(glHint, target, mode);
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE)
    return ctx->set_error(GL_INVALID_ENUM, "hint mode must be FASTEST, NICEST or DONT_CARE");
  ServerState& s = ctx->s;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: s.hint_perspective = mode; return;
    case GL_POINT_SMOOTH_HINT: s.hint_point = mode; return;
    case GL_LINE_SMOOTH_HINT: s.hint_line = mode; return;
    case GL_POLYGON_SMOOTH_HINT: s.hint_polygon = mode; return;
    case GL_FOG_HINT: s.hint_fog = mode; return;
    case GL_GENERATE_MIPMAP_HINT: s.hint_mipmap = mode; return;
    case GL_TEXTURE_COMPRESSION_HINT: s.hint_compression = mode; return;
    default: ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a hint target");
  }
}

void glDrawBuffer(GLenum mode) {
  FFR_ENTER_OUTSIDE(glDrawBuffer, mode);
  // A single-buffered context without stereo or aux buffers (as OSMesa's): the front buffers.
  switch (mode) {
    case GL_FRONT: case GL_FRONT_LEFT: case GL_LEFT: case GL_FRONT_AND_BACK: case GL_NONE: ctx->s.draw_buffer = mode; return;
    case GL_BACK: case GL_BACK_LEFT: case GL_BACK_RIGHT: case GL_FRONT_RIGHT: case GL_RIGHT: case GL_AUX0: case GL_AUX1:
    case GL_AUX2: case GL_AUX3:
      return ctx->set_error(GL_INVALID_OPERATION, token_name(mode) + ": the context has no such buffer");
    default: ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a draw buffer");
  }
}

void glReadBuffer(GLenum mode) {
  FFR_ENTER_OUTSIDE(glReadBuffer, mode);
  switch (mode) {
    case GL_FRONT: case GL_FRONT_LEFT: case GL_LEFT: ctx->s.read_buffer = mode; return;
    case GL_BACK: case GL_BACK_LEFT: case GL_BACK_RIGHT: case GL_FRONT_RIGHT: case GL_RIGHT: case GL_AUX0: case GL_AUX1:
    case GL_AUX2: case GL_AUX3:
      return ctx->set_error(GL_INVALID_OPERATION, token_name(mode) + ": the context has no such buffer");
    default: ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a read buffer");
  }
}

void glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  FFR_ENTER_OUTSIDE(glClearColor, r, g, b, a);
  clear_color(ctx, r, g, b, a);
}

void glClearDepth(GLclampd d) {
  FFR_ENTER_OUTSIDE(glClearDepth, d);
  ctx->s.clear_depth = clamp01d(d);
}

void glClearStencil(GLint s) {
  FFR_ENTER_OUTSIDE(glClearStencil, s);
  ctx->s.clear_stencil = s;
}

void glClearIndex(GLfloat c) {
  FFR_ENTER_OUTSIDE(glClearIndex, c);
  ctx->s.clear_index = c;
}

void glClearAccum(GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  FFR_ENTER_OUTSIDE(glClearAccum, r, g, b, a);
  auto c = [](float v) { return v != v ? 0.0f : std::clamp(v, -1.0f, 1.0f); };  // NaN -> 0
  ctx->s.clear_accum = {c(r), c(g), c(b), c(a)};
}

// GL 1.5 §4.2.4, raster/accum.h's arithmetic. ACCUM and LOAD read the colour buffer, RETURN
// writes it (through the colour mask), all within the scissor box: what is recorded executes
// first.
void glAccum(GLenum op, GLfloat value) {
  FFR_ENTER_OUTSIDE(glAccum, op, value);
  AccumOp o;
  switch (op) {
    case GL_ACCUM: o = AccumOp::Accum; break;
    case GL_LOAD: o = AccumOp::Load; break;
    case GL_RETURN: o = AccumOp::Return; break;
    case GL_MULT: o = AccumOp::Mult; break;
    case GL_ADD: o = AccumOp::Add; break;
    default: return ctx->set_error(GL_INVALID_ENUM, token_name(op) + " is not an accumulation operation");
  }
  if (!ctx->accum) return ctx->set_error(GL_INVALID_OPERATION, "the context has no accumulation buffer");
  if (!ctx->buffer || ctx->render_mode != GL_RENDER) return;
  const ServerState& s = ctx->s;
  if (o == AccumOp::Return && s.draw_buffer == GL_NONE) return;
  ctx->flush_pending();
  ctx->ensure_fb();
  const PixelRect r = clear_rect(ctx->width, ctx->height,
                                 s.scissor_test ? std::optional<std::array<int, 4>>({s.scissor[0], s.scissor[1], s.scissor[2], s.scissor[3]})
                                                : std::nullopt);
  std::array<bool, 4> mask = s.color_mask;
  if (ctx->format == GL_RGB || ctx->format == OSMESA_BGR) mask[3] = false;
  accumulate(*ctx->accum, ctx->fb, o, value, r, mask);
  if (o == AccumOp::Return && ctx->capture)
    ctx->capture->note("glAccum(GL_RETURN) wrote colours from the accumulation buffer, which scene files do not hold: the replay lacks them");
}

void glClear(GLbitfield mask) {
  FFR_ENTER_OUTSIDE(glClear, mask);
  if (mask & ~static_cast<GLbitfield>(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT))
    return ctx->set_error(GL_INVALID_VALUE, "glClear mask has bits other than the four buffer bits");
  if (ctx->render_mode != GL_RENDER) return;  // selection renders nothing (as Mesa: no clear either)
  if (!ctx->buffer) return;
  ServerState& s = ctx->s;
  // The clear honours the scissor box (§4.2.3) and the colour and depth masks.
  const PixelRect r = clear_rect(ctx->width, ctx->height,
                                 s.scissor_test ? std::optional<std::array<int, 4>>({s.scissor[0], s.scissor[1], s.scissor[2], s.scissor[3]})
                                                : std::nullopt);
  const int x0 = r.x0, y0 = r.y0, x1 = r.x1, y1 = r.y1;
  ClearOp op;
  op.color = (mask & GL_COLOR_BUFFER_BIT) && s.draw_buffer != GL_NONE;
  op.depth = (mask & GL_DEPTH_BUFFER_BIT) && ctx->depth_bits > 0 && s.depth_mask;
  op.clear_color = {to_unorm8_unit(s.clear_color[0]), to_unorm8_unit(s.clear_color[1]), to_unorm8_unit(s.clear_color[2]),
                    to_unorm8_unit(s.clear_color[3])};
  op.color_mask = s.color_mask;
  if (ctx->format == GL_RGB || ctx->format == OSMESA_BGR) op.color_mask[3] = false;
  op.clear_depth = s.clear_depth;
  op.stencil = (mask & GL_STENCIL_BUFFER_BIT) && ctx->stencil_bits > 0 && (s.stencil_writemask & 0xff) != 0;
  op.clear_stencil = static_cast<std::uint8_t>(s.clear_stencil & 0xff);
  op.stencil_mask = static_cast<std::uint8_t>(s.stencil_writemask & 0xff);
  op.x0 = x0, op.y0 = y0, op.x1 = x1, op.y1 = y1;
  ctx->clear(op);
  // The accumulation buffer is not part of the recorded frame (draws do not touch it): cleared now.
  if ((mask & GL_ACCUM_BUFFER_BIT) && ctx->accum) clear_accum(*ctx->accum, s.clear_accum, r);
}

// The colour logic op (GL 1.5 §4.1.10), applied by the combiners in place of blending.
void glLogicOp(GLenum opcode) {
  FFR_ENTER_OUTSIDE(glLogicOp, opcode);
  if (opcode < GL_CLEAR || opcode > GL_SET) return ctx->set_error(GL_INVALID_ENUM, token_name(opcode) + " is not a logic op");
  ctx->s.logic_op = opcode;
}

// The stencil test (GL 1.5 §4.1.5), applied by raster (raster/stencil.h).
void glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  FFR_ENTER_OUTSIDE(glStencilFunc, func, ref, mask);
  CompareFunc f;
  if (!from_gl(kCompareFuncs, func, f)) return ctx->set_error(GL_INVALID_ENUM, token_name(func) + " is not a comparison function");
  ctx->s.stencil_func = func, ctx->s.stencil_ref = ref, ctx->s.stencil_value_mask = mask;
}

void glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  FFR_ENTER_OUTSIDE(glStencilOp, fail, zfail, zpass);
  StencilOp o;
  if (!from_gl(kStencilOps, fail, o) || !from_gl(kStencilOps, zfail, o) || !from_gl(kStencilOps, zpass, o))
    return ctx->set_error(GL_INVALID_ENUM, "a stencil operation is KEEP, ZERO, REPLACE, INCR, DECR, INVERT, INCR_WRAP or DECR_WRAP");
  ctx->s.stencil_fail = fail, ctx->s.stencil_zfail = zfail, ctx->s.stencil_zpass = zpass;
}

void glFinish() {
  FFR_ENTER_OUTSIDE(glFinish);
  ctx->finish();
  ctx->end_frame();
}

void glFlush() {
  FFR_ENTER_OUTSIDE(glFlush);
  ctx->finish();
}

void glAlphaFunc(GLenum func, GLclampf ref) {
  FFR_ENTER_OUTSIDE(glAlphaFunc, func, ref);
  if (!is_token(kCompareFuncs, func)) return ctx->set_error(GL_INVALID_ENUM, token_name(func) + " is not a comparison function");
  ctx->s.alpha_func = func;
  ctx->s.alpha_ref = clamp01f(ref);
}

void glDepthFunc(GLenum func) {
  FFR_ENTER_OUTSIDE(glDepthFunc, func);
  if (!is_token(kCompareFuncs, func)) return ctx->set_error(GL_INVALID_ENUM, token_name(func) + " is not a comparison function");
  ctx->s.depth_func = func;
}

void glBlendFunc(GLenum src, GLenum dst) {
  FFR_ENTER_OUTSIDE(glBlendFunc, src, dst);
  blend_func_separate(ctx, src, dst, src, dst);
}
void glBlendFuncSeparate(GLenum sr, GLenum dr, GLenum sa, GLenum da) {
  FFR_ENTER_OUTSIDE(glBlendFuncSeparate, sr, dr, sa, da);
  blend_func_separate(ctx, sr, dr, sa, da);
}
void glBlendEquation(GLenum mode) {
  FFR_ENTER_OUTSIDE(glBlendEquation, mode);
  blend_equation_separate(ctx, mode, mode);
}
void glBlendEquationSeparate(GLenum rgb, GLenum alpha) {
  FFR_ENTER_OUTSIDE(glBlendEquationSeparate, rgb, alpha);
  blend_equation_separate(ctx, rgb, alpha);
}
void glBlendEquationSeparateATI(GLenum rgb, GLenum alpha) {
  FFR_ENTER_OUTSIDE(glBlendEquationSeparateATI, rgb, alpha);
  blend_equation_separate(ctx, rgb, alpha);
}

void glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  FFR_ENTER_OUTSIDE(glBlendColor, r, g, b, a);
  ctx->s.blend_color = {clamp01f(r), clamp01f(g), clamp01f(b), clamp01f(a)};
}

void glFogf(GLenum pname, GLfloat param) {
  FFR_ENTER_OUTSIDE(glFogf, pname, param);
  fog_value(ctx, pname, &param, false);
}
void glFogfv(GLenum pname, const GLfloat* params) {
  FFR_ENTER_OUTSIDE(glFogfv, pname, params);
  fog_value(ctx, pname, params, true);
}
void glFogi(GLenum pname, GLint param) {
  FFR_ENTER_OUTSIDE(glFogi, pname, param);
  fog_int(ctx, pname, &param, false);
}
void glFogiv(GLenum pname, const GLint* params) {
  FFR_ENTER_OUTSIDE(glFogiv, pname, params);
  fog_int(ctx, pname, params, true);
}

void glSampleCoverage(GLclampf value, GLboolean invert) {
  FFR_ENTER_OUTSIDE(glSampleCoverage, value, invert);
  ctx->s.sample_coverage = clamp01f(value);
  ctx->s.sample_coverage_invert = invert != 0;
}

GLenum glGetError() {
  FFR_ENTER_OUTSIDE_R(GL_NO_ERROR, glGetError);
  const GLenum e = ctx->error;
  ctx->error = GL_NO_ERROR;
  return e;
}

// ---- attribute stacks (§6.1.14): the groups this layer implements, saved whole ---------------

void glPushAttrib(GLbitfield mask) {
  FFR_ENTER_OUTSIDE(glPushAttrib, mask);
  if (ctx->attrib_stack.size() >= static_cast<std::size_t>(kAttribStackDepth))
    return ctx->set_error(GL_STACK_OVERFLOW, "the attribute stack is full");
  try {
    AttribFrame f{mask, ctx->s, {}};
    if (mask & GL_TEXTURE_BIT) {
      for (int u = 0; u < kUnits; ++u)
        for (const GLenum target : kTextureTargets) {
          const GLuint name = unit_binding(ctx->s.units[u], target);
          if (const TextureObject* t = ctx->texture_object(target, name))
            f.textures.push_back({target, name, t->sampler, t->border_color, t->generate_mipmap, t->priority});
        }
    }
    ctx->attrib_stack.push_back(std::move(f));
  } catch (const std::bad_alloc&) {
    ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for the attribute stack");
  }
}

void glPopAttrib() {
  FFR_ENTER_OUTSIDE(glPopAttrib);
  if (ctx->attrib_stack.empty()) return ctx->set_error(GL_STACK_UNDERFLOW, "the attribute stack is empty");
  const AttribFrame f = std::move(ctx->attrib_stack.back());
  ctx->attrib_stack.pop_back();
  const GLbitfield m = f.mask;
  ServerState& s = ctx->s;
  const ServerState& o = f.state;
  if (m & GL_COLOR_BUFFER_BIT) {
    s.alpha_test = o.alpha_test, s.alpha_func = o.alpha_func, s.alpha_ref = o.alpha_ref;
    s.blend = o.blend, s.blend_src_rgb = o.blend_src_rgb, s.blend_dst_rgb = o.blend_dst_rgb;
    s.blend_src_alpha = o.blend_src_alpha, s.blend_dst_alpha = o.blend_dst_alpha;
    s.blend_eq_rgb = o.blend_eq_rgb, s.blend_eq_alpha = o.blend_eq_alpha, s.blend_color = o.blend_color;
    s.dither = o.dither, s.color_logic_op = o.color_logic_op, s.index_logic_op = o.index_logic_op, s.draw_buffer = o.draw_buffer, s.logic_op = o.logic_op;
    s.color_mask = o.color_mask, s.clear_color = o.clear_color, s.index_mask = o.index_mask, s.clear_index = o.clear_index;
  }
  if (m & GL_DEPTH_BUFFER_BIT)
    s.depth_test = o.depth_test, s.depth_func = o.depth_func, s.depth_mask = o.depth_mask, s.clear_depth = o.clear_depth;
  if (m & GL_ENABLE_BIT) {
    s.alpha_test = o.alpha_test, s.blend = o.blend, s.cull = o.cull, s.depth_test = o.depth_test, s.fog = o.fog;
    s.scissor_test = o.scissor_test, s.color_sum = o.color_sum, s.dither = o.dither, s.normalize = o.normalize;
    s.rescale_normal = o.rescale_normal, s.lighting = o.lighting, s.color_logic_op = o.color_logic_op;
    s.stencil_test = o.stencil_test, s.multisample = o.multisample, s.polygon_offset_fill = o.polygon_offset_fill;
    s.polygon_offset_line = o.polygon_offset_line, s.polygon_offset_point = o.polygon_offset_point;
    s.point.smooth = o.point.smooth;
    s.line.smooth = o.line.smooth, s.line.stipple.enabled = o.line.stipple.enabled;
    s.polygon_stipple = o.polygon_stipple, s.polygon_smooth = o.polygon_smooth, s.index_logic_op = o.index_logic_op;
    s.sample_alpha_to_coverage = o.sample_alpha_to_coverage, s.sample_alpha_to_one = o.sample_alpha_to_one;
    s.sample_coverage_enable = o.sample_coverage_enable;
    for (int u = 0; u < kUnits; ++u) {
      s.units[u].enable_2d = o.units[u].enable_2d, s.units[u].enable_cube = o.units[u].enable_cube;
      s.units[u].enable_1d = o.units[u].enable_1d, s.units[u].enable_3d = o.units[u].enable_3d;
      s.units[u].texgen_enable = o.units[u].texgen_enable;
    }
    s.light.color_material = o.light.color_material;
    for (int i = 0; i < kMaxClipPlanes; ++i) s.clip_planes[i].enabled = o.clip_planes[i].enabled;
    for (int i = 0; i < kMaxLights; ++i) s.light.lights[i].enabled = o.light.lights[i].enabled;
  }
  if (m & GL_FOG_BIT) {
    s.fog = o.fog, s.fog_mode = o.fog_mode, s.fog_coord_src = o.fog_coord_src, s.fog_density = o.fog_density;
    s.fog_start = o.fog_start, s.fog_end = o.fog_end, s.fog_index = o.fog_index, s.fog_color = o.fog_color;
  }
  if (m & GL_HINT_BIT) {
    s.hint_perspective = o.hint_perspective, s.hint_point = o.hint_point, s.hint_line = o.hint_line;
    s.hint_polygon = o.hint_polygon, s.hint_fog = o.hint_fog, s.hint_mipmap = o.hint_mipmap;
    s.hint_compression = o.hint_compression;
  }
  if (m & GL_LIGHTING_BIT) {
    s.shade_model = o.shade_model, s.lighting = o.lighting, s.light = o.light, s.provoking_first = o.provoking_first;
    s.material_indexes[0] = o.material_indexes[0], s.material_indexes[1] = o.material_indexes[1];
  }
  if (m & GL_LIST_BIT) s.list_base = o.list_base;
  if (m & GL_PIXEL_MODE_BIT) {
    // The transfer's parameters; the maps belong to no attribute group and stay.
    s.pixel_zoom = o.pixel_zoom;
    pixels::PixelTransfer t = o.transfer;
    t.rgba_maps = s.transfer.rgba_maps, t.index_maps = s.transfer.index_maps, t.stencil_map = s.transfer.stencil_map;
    s.transfer = std::move(t);
  }
  if (m & (GL_EVAL_BIT | GL_ENABLE_BIT)) s.map1_on = o.map1_on, s.map2_on = o.map2_on, s.auto_normal = o.auto_normal;
  if (m & GL_EVAL_BIT) {
    s.grid1_n = o.grid1_n, s.grid1_u1 = o.grid1_u1, s.grid1_u2 = o.grid1_u2;
    s.grid2_un = o.grid2_un, s.grid2_u1 = o.grid2_u1, s.grid2_u2 = o.grid2_u2;
    s.grid2_vn = o.grid2_vn, s.grid2_v1 = o.grid2_v1, s.grid2_v2 = o.grid2_v2;
  }
  if (m & GL_POINT_BIT) s.point = o.point;
  if (m & GL_LINE_BIT) s.line = o.line;
  if (m & GL_POLYGON_BIT) {
    s.cull = o.cull, s.cull_face = o.cull_face, s.front_face = o.front_face, s.polygon_offset_fill = o.polygon_offset_fill;
    s.polygon_offset_line = o.polygon_offset_line, s.polygon_offset_point = o.polygon_offset_point;
    s.polygon_offset_factor = o.polygon_offset_factor, s.polygon_offset_units = o.polygon_offset_units;
    s.polygon_mode[0] = o.polygon_mode[0], s.polygon_mode[1] = o.polygon_mode[1];
  }
  if (m & GL_POLYGON_STIPPLE_BIT) s.stipple = o.stipple;
  if (m & GL_POLYGON_BIT) s.polygon_stipple = o.polygon_stipple, s.polygon_smooth = o.polygon_smooth;
  if (m & GL_SCISSOR_BIT) {
    s.scissor_test = o.scissor_test;
    std::memcpy(s.scissor, o.scissor, sizeof s.scissor);
  }
  if (m & GL_ACCUM_BUFFER_BIT) s.clear_accum = o.clear_accum;
  if (m & GL_STENCIL_BUFFER_BIT) {
    s.stencil_test = o.stencil_test, s.clear_stencil = o.clear_stencil, s.stencil_writemask = o.stencil_writemask;
    s.stencil_func = o.stencil_func, s.stencil_ref = o.stencil_ref, s.stencil_value_mask = o.stencil_value_mask;
    s.stencil_fail = o.stencil_fail, s.stencil_zfail = o.stencil_zfail, s.stencil_zpass = o.stencil_zpass;
  }
  if (m & GL_TEXTURE_BIT) {
    s.active_unit = o.active_unit;
    for (int u = 0; u < kUnits; ++u) {
      UnitState& d = s.units[u];
      const UnitState& src = o.units[u];
      // A binding comes back only to a texture that still exists with that target (a name deleted
      // or reused for another target since the push reverts to 0, as deletion unbinds it).
      auto live = [&](GLuint name, GLenum target) {
        if (name == 0) return name;
        auto it = ctx->textures.find(name);
        return it != ctx->textures.end() && it->second.target == target ? name : 0u;
      };
      d.enable_2d = src.enable_2d, d.enable_cube = src.enable_cube, d.enable_1d = src.enable_1d;
      d.binding_2d = live(src.binding_2d, GL_TEXTURE_2D), d.binding_cube = live(src.binding_cube, GL_TEXTURE_CUBE_MAP);
      d.binding_1d = live(src.binding_1d, GL_TEXTURE_1D);
      d.enable_3d = src.enable_3d, d.binding_3d = live(src.binding_3d, GL_TEXTURE_3D);
      d.env = src.env, d.env_color = src.env_color, d.lod_bias = src.lod_bias;
      d.texgen_enable = src.texgen_enable, d.texgen_mode = src.texgen_mode, d.texgen_planes = src.texgen_planes;
    }
    // The objects' parameters go back into the objects that still exist with their target.
    for (const SavedTextureParams& p : f.textures) {
      TextureObject* t = ctx->texture_object(p.target, p.name);
      if (!t || (p.name != 0 && t->target != p.target)) continue;
      t->sampler = p.sampler, t->border_color = p.border_color, t->generate_mipmap = p.generate_mipmap, t->priority = p.priority;
      t->built_valid = false;
    }
  }
  if (m & GL_TRANSFORM_BIT) s.normalize = o.normalize, s.rescale_normal = o.rescale_normal, s.clip_planes = o.clip_planes;
  if (m & GL_VIEWPORT_BIT) {
    std::memcpy(s.viewport, o.viewport, sizeof s.viewport);
    s.depth_near = o.depth_near, s.depth_far = o.depth_far;
  }
  if (m & GL_MULTISAMPLE_BIT) {
    s.multisample = o.multisample, s.sample_alpha_to_coverage = o.sample_alpha_to_coverage;
    s.sample_alpha_to_one = o.sample_alpha_to_one, s.sample_coverage_enable = o.sample_coverage_enable;
    s.sample_coverage = o.sample_coverage, s.sample_coverage_invert = o.sample_coverage_invert;
  }
}

void glPushClientAttrib(GLbitfield mask) {
  FFR_ENTER_OUTSIDE(glPushClientAttrib, mask);
  if (ctx->client_attrib_stack.size() >= static_cast<std::size_t>(kAttribStackDepth))
    return ctx->set_error(GL_STACK_OVERFLOW, "the client attribute stack is full");
  ctx->client_attrib_stack.push_back({mask, ctx->c});
}

void glPopClientAttrib() {
  FFR_ENTER_OUTSIDE(glPopClientAttrib);
  if (ctx->client_attrib_stack.empty()) return ctx->set_error(GL_STACK_UNDERFLOW, "the client attribute stack is empty");
  const ClientAttribFrame f = ctx->client_attrib_stack.back();
  ctx->client_attrib_stack.pop_back();
  if (f.mask & GL_CLIENT_PIXEL_STORE_BIT) ctx->c.pack = f.state.pack, ctx->c.unpack = f.state.unpack;
  if (f.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    const PixelStore pack = ctx->c.pack, unpack = ctx->c.unpack;
    ctx->c = f.state;
    ctx->c.pack = pack, ctx->c.unpack = unpack;
  }
}

}  // extern "C"
