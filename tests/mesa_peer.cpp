// tests/mesa_peer.cpp — DrawState to GL 1.5 calls on an OSMesa (llvmpipe) context.
#define GL_GLEXT_PROTOTYPES 1
#include "mesa_peer.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <map>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

namespace ffr::mesa {
namespace {

GLenum gl(BaseFormat f) {
  switch (f) {
    case BaseFormat::Alpha: return GL_ALPHA8;
    case BaseFormat::Luminance: return GL_LUMINANCE8;
    case BaseFormat::LuminanceAlpha: return GL_LUMINANCE8_ALPHA8;
    case BaseFormat::Intensity: return GL_INTENSITY8;
    case BaseFormat::Rgb: return GL_RGB8;
    case BaseFormat::Rgba: return GL_RGBA8;
  }
  return GL_RGBA8;
}

GLenum gl(TexEnvMode m) {
  switch (m) {
    case TexEnvMode::Replace: return GL_REPLACE;
    case TexEnvMode::Modulate: return GL_MODULATE;
    case TexEnvMode::Decal: return GL_DECAL;
    case TexEnvMode::Blend: return GL_BLEND;
    case TexEnvMode::Add: return GL_ADD;
    case TexEnvMode::Combine: return GL_COMBINE;
  }
  return GL_MODULATE;
}

GLenum gl(CombineFunc f) {
  switch (f) {
    case CombineFunc::Replace: return GL_REPLACE;
    case CombineFunc::Modulate: return GL_MODULATE;
    case CombineFunc::Add: return GL_ADD;
    case CombineFunc::AddSigned: return GL_ADD_SIGNED;
    case CombineFunc::Interpolate: return GL_INTERPOLATE;
    case CombineFunc::Subtract: return GL_SUBTRACT;
    case CombineFunc::Dot3Rgb: return GL_DOT3_RGB;
    case CombineFunc::Dot3Rgba: return GL_DOT3_RGBA;
    case CombineFunc::Dot3RgbExt: return GL_DOT3_RGB_EXT;
    case CombineFunc::Dot3RgbaExt: return GL_DOT3_RGBA_EXT;
  }
  return GL_MODULATE;
}

GLenum gl(Source s) {
  switch (s) {
    case Source::Texture: return GL_TEXTURE;
    case Source::Constant: return GL_CONSTANT;
    case Source::PrimaryColor: return GL_PRIMARY_COLOR;
    case Source::Previous: return GL_PREVIOUS;
    default: return GL_TEXTURE0 + static_cast<GLenum>(crossbar_unit(s));
  }
}

GLenum gl(Operand o) {
  switch (o) {
    case Operand::SrcColor: return GL_SRC_COLOR;
    case Operand::OneMinusSrcColor: return GL_ONE_MINUS_SRC_COLOR;
    case Operand::SrcAlpha: return GL_SRC_ALPHA;
    case Operand::OneMinusSrcAlpha: return GL_ONE_MINUS_SRC_ALPHA;
  }
  return GL_SRC_COLOR;
}

GLenum gl(CompareFunc f) { return GL_NEVER + static_cast<GLenum>(f); }  // same order as GL's 0x0200..0x0207

GLenum gl(BlendFactor f) {
  switch (f) {
    case BlendFactor::Zero: return GL_ZERO;
    case BlendFactor::One: return GL_ONE;
    case BlendFactor::SrcColor: return GL_SRC_COLOR;
    case BlendFactor::OneMinusSrcColor: return GL_ONE_MINUS_SRC_COLOR;
    case BlendFactor::DstColor: return GL_DST_COLOR;
    case BlendFactor::OneMinusDstColor: return GL_ONE_MINUS_DST_COLOR;
    case BlendFactor::SrcAlpha: return GL_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha: return GL_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::DstAlpha: return GL_DST_ALPHA;
    case BlendFactor::OneMinusDstAlpha: return GL_ONE_MINUS_DST_ALPHA;
    case BlendFactor::ConstantColor: return GL_CONSTANT_COLOR;
    case BlendFactor::OneMinusConstantColor: return GL_ONE_MINUS_CONSTANT_COLOR;
    case BlendFactor::ConstantAlpha: return GL_CONSTANT_ALPHA;
    case BlendFactor::OneMinusConstantAlpha: return GL_ONE_MINUS_CONSTANT_ALPHA;
    case BlendFactor::SrcAlphaSaturate: return GL_SRC_ALPHA_SATURATE;
  }
  return GL_ONE;
}

GLenum gl(BlendEquation e) {
  switch (e) {
    case BlendEquation::FuncAdd: return GL_FUNC_ADD;
    case BlendEquation::FuncSubtract: return GL_FUNC_SUBTRACT;
    case BlendEquation::FuncReverseSubtract: return GL_FUNC_REVERSE_SUBTRACT;
    case BlendEquation::Min: return GL_MIN;
    case BlendEquation::Max: return GL_MAX;
  }
  return GL_FUNC_ADD;
}

GLenum gl(Wrap w) {
  switch (w) {
    case Wrap::Repeat: return GL_REPEAT;
    case Wrap::Clamp: return GL_CLAMP;
    case Wrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case Wrap::ClampToBorder: return GL_CLAMP_TO_BORDER;
    case Wrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
  }
  return GL_REPEAT;
}

GLenum gl(Filter f) {
  switch (f) {
    case Filter::Nearest: return GL_NEAREST;
    case Filter::Linear: return GL_LINEAR;
    case Filter::NearestMipmapNearest: return GL_NEAREST_MIPMAP_NEAREST;
    case Filter::LinearMipmapNearest: return GL_LINEAR_MIPMAP_NEAREST;
    case Filter::NearestMipmapLinear: return GL_NEAREST_MIPMAP_LINEAR;
    case Filter::LinearMipmapLinear: return GL_LINEAR_MIPMAP_LINEAR;
  }
  return GL_NEAREST;
}

void color4(GLenum target, GLenum pname, Rgba8 c) {
  const GLfloat v[4] = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f};
  if (target == 0) glFogfv(pname, v);
  else glTexEnvfv(target, pname, v);
}

}  // namespace

std::string environment() {
  std::string out;
  for (const char* var : {"LP_NUM_THREADS", "LP_PERF", "LP_DEBUG", "GALLIVM_PERF", "GALLIUM_DRIVER"}) {
    const char* v = std::getenv(var);
    if (!out.empty()) out += ' ';
    out += std::string(var) + "=" + (v ? v : "(unset)");
  }
  return out;
}

void set_threads(int n) { setenv("LP_NUM_THREADS", std::to_string(n).c_str(), 1); }

namespace {

// A texture is known to the context by its address and a hash of its contents: a test may
// destroy one Texture and build another at the same address.
std::uint64_t fingerprint(const Texture& t) {
  std::uint64_t h = 1469598103934665603ull ^ (static_cast<std::uint64_t>(t.format()) << 8) ^ static_cast<std::uint64_t>(t.target());
  for (int face = 0; face < t.face_count(); ++face) {
    for (int lvl = 0; lvl < t.level_count(); ++lvl) {
      const TexImage& im = t.level(lvl, face);
      h = (h ^ static_cast<std::uint64_t>(im.width) << 32 ^ static_cast<std::uint64_t>(im.height) ^ static_cast<std::uint64_t>(im.depth) << 16) *
          1099511628211ull;
      for (const Rgba8 c : im.texels)
        h = (h ^ (static_cast<std::uint64_t>(c.r) | c.g << 8 | c.b << 16 | static_cast<std::uint64_t>(c.a) << 24)) * 1099511628211ull;
      for (const std::uint32_t d : im.depth_texels) h = (h ^ (static_cast<std::uint64_t>(d) | std::uint64_t{1} << 40)) * 1099511628211ull;
    }
  }
  return h;
}

}  // namespace

struct Context::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<Rgba8> buffer;
  std::map<std::pair<const Texture*, std::uint64_t>, GLuint> textures;
  bool by_address = false;
  unsigned list_mode = 0;
  GLuint query = 0;
};

void Context::cache_textures_by_address(bool on) { impl_->by_address = on; }

// Each call that reaches GL first makes this context current: a test may create and destroy
// another (an accumulation-buffer context), which leaves none current.
void Context::make_current() const {
  if (OSMesaGetCurrentContext() != impl_->ctx && !OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

Context::Context(int width, int height, int accum_bits) : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accum_bits, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesaCreateContextExt failed");
  impl_->buffer.resize(static_cast<std::size_t>(width) * height);
  make_current();
  glDisable(GL_DITHER);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glViewport(0, 0, width, height);
}

Context::~Context() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

std::string Context::renderer() const {
  make_current();
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

void Context::clear(Rgba8 c, double depth) {
  make_current();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glDisable(GL_SCISSOR_TEST);  // a clear of the whole buffer
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  glClearDepth(depth);
  glStencilMask(0xFF);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

namespace {
// Per-triangle edge masks as GL's per-vertex edge flags: every triangle's corners become vertices
// of their own, corner k flagged with bit k.
VertexArrays corners(const VertexArrays& v, std::span<const std::uint32_t> indices, std::vector<GLboolean>& flags) {
  VertexArrays e;
  const auto copy = [&](const auto& from, auto& to, std::uint32_t i) {
    if (!from.empty()) to.push_back(from[i]);
  };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = indices[t + static_cast<std::size_t>(k)];
      copy(v.positions, e.positions, i);
      copy(v.colors, e.colors, i);
      copy(v.secondary_colors, e.secondary_colors, i);
      copy(v.normals, e.normals, i);
      copy(v.fog_coords, e.fog_coords, i);
      for (int u = 0; u < kMaxTextureUnits; ++u) copy(v.texcoords[u], e.texcoords[u], i);
      flags.push_back(((v.edge_masks[t / 3] >> k) & 1) ? GL_TRUE : GL_FALSE);
    }
  return e;
}
}  // namespace

void Context::use_display_lists(unsigned mode) { impl_->list_mode = mode; }

void Context::accum(AccumOp op, float value) {
  make_current();
  const GLenum ops[] = {GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD};
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glAccum(ops[static_cast<int>(op)], value);
}

void Context::clear_accum(std::array<float, 4> c) {
  make_current();
  glDisable(GL_SCISSOR_TEST);
  glClearAccum(c[0], c[1], c[2], c[3]);
  glClear(GL_ACCUM_BUFFER_BIT);
}

void Context::begin_samples() {
  make_current();
  if (!impl_->query) glGenQueries(1, &impl_->query);
  glBeginQuery(GL_SAMPLES_PASSED, impl_->query);
}

std::uint64_t Context::end_samples() {
  make_current();
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint n = 0;
  glGetQueryObjectuiv(impl_->query, GL_QUERY_RESULT, &n);
  return n;
}

void Context::draw(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& s) {
  make_current();
  if (!impl_->list_mode) return draw_calls(v, indices, s);
  const GLuint list = glGenLists(1);
  glNewList(list, impl_->list_mode);
  draw_calls(v, indices, s);
  glEndList();
  if (impl_->list_mode == GL_COMPILE) glCallList(list);
  glDeleteLists(list, 1);
}

void Context::draw_calls(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& s) {
  if (!v.edge_masks.empty() && s.primitive == Primitive::Triangles) {
    std::vector<GLboolean> flags;
    const VertexArrays e = corners(v, indices, flags);
    std::vector<std::uint32_t> all(e.positions.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
    glEnableClientState(GL_EDGE_FLAG_ARRAY);
    glEdgeFlagPointer(0, flags.data());
    draw_calls(e, all, s);
    glDisableClientState(GL_EDGE_FLAG_ARRAY);
    glEdgeFlag(GL_TRUE);  // the array left the current flag undefined (GL 1.5 §2.8)
    return;
  }
  const Viewport vp = s.viewport.width > 0 ? s.viewport : Viewport{0, 0, width_, height_};
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glDepthRange(s.depth.range_near, s.depth.range_far);
  if (s.scissor.enabled) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height);
  } else {
    glDisable(GL_SCISSOR_TEST);
  }
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(s.projection));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(glm::value_ptr(s.modelview));
  glShadeModel(s.shade_model == ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
  const LightingState& L = s.lighting;
  if (L.enabled) {
    // Positions and spot directions are already in eye coordinates: given under the identity.
    glLoadIdentity();
    for (int i = 0; i < kMaxLights; ++i) {
      const LightSource& l = L.lights[static_cast<std::size_t>(i)];
      const GLenum id = GL_LIGHT0 + static_cast<GLenum>(i);
      if (!l.enabled) {
        glDisable(id);
        continue;
      }
      glEnable(id);
      glLightfv(id, GL_AMBIENT, glm::value_ptr(l.ambient));
      glLightfv(id, GL_DIFFUSE, glm::value_ptr(l.diffuse));
      glLightfv(id, GL_SPECULAR, glm::value_ptr(l.specular));
      glLightfv(id, GL_POSITION, glm::value_ptr(l.position));
      glLightfv(id, GL_SPOT_DIRECTION, glm::value_ptr(l.spot_direction));
      glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
      glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
      glLightf(id, GL_CONSTANT_ATTENUATION, l.constant_attenuation);
      glLightf(id, GL_LINEAR_ATTENUATION, l.linear_attenuation);
      glLightf(id, GL_QUADRATIC_ATTENUATION, l.quadratic_attenuation);
    }
    glLoadMatrixf(glm::value_ptr(s.modelview));
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(L.model_ambient));
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, L.local_viewer);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, L.two_side);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, L.separate_specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glDisable(GL_COLOR_MATERIAL);  // the materials first: enabling it copies the current colour
    for (int face = 0; face < 2; ++face) {
      const Material& m = L.material[static_cast<std::size_t>(face)];
      const GLenum f = face == 0 ? GL_FRONT : GL_BACK;
      glMaterialfv(f, GL_AMBIENT, glm::value_ptr(m.ambient));
      glMaterialfv(f, GL_DIFFUSE, glm::value_ptr(m.diffuse));
      glMaterialfv(f, GL_SPECULAR, glm::value_ptr(m.specular));
      glMaterialfv(f, GL_EMISSION, glm::value_ptr(m.emission));
      glMaterialf(f, GL_SHININESS, m.shininess);
    }
    if (L.color_material) {
      static constexpr GLenum kFace[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
      static constexpr GLenum kMode[] = {GL_EMISSION, GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_AMBIENT_AND_DIFFUSE};
      glColorMaterial(kFace[static_cast<int>(L.color_material_face)], kMode[static_cast<int>(L.color_material_mode)]);
      glEnable(GL_COLOR_MATERIAL);
    }
    if (L.normalize) glEnable(GL_NORMALIZE);
    else glDisable(GL_NORMALIZE);
    if (L.rescale_normal) glEnable(GL_RESCALE_NORMAL);
    else glDisable(GL_RESCALE_NORMAL);
    glEnable(GL_LIGHTING);
  } else {
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
  }
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  if (s.cull.enabled) glEnable(GL_CULL_FACE);
  else glDisable(GL_CULL_FACE);
  glCullFace(s.cull.mode == CullFace::Front ? GL_FRONT : s.cull.mode == CullFace::Back ? GL_BACK : GL_FRONT_AND_BACK);
  glFrontFace(s.cull.front == FrontFace::Ccw ? GL_CCW : GL_CW);

  const FragmentState& f = s.fragment;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    glActiveTexture(GL_TEXTURE0 + u);
    glClientActiveTexture(GL_TEXTURE0 + u);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_3D);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(glm::value_ptr(s.texture_matrix[u]));
    glMatrixMode(GL_MODELVIEW);
    const Texture* tex = s.textures[u];
    if (!f.units[u].enabled || tex == nullptr) {
      glDisableClientState(GL_TEXTURE_COORD_ARRAY);
      continue;
    }
    const GLenum target = tex->target() == TextureTarget::CubeMap     ? GL_TEXTURE_CUBE_MAP
                          : tex->target() == TextureTarget::Texture3D ? GL_TEXTURE_3D
                                                                      : GL_TEXTURE_2D;
    auto [it, fresh] = impl_->textures.try_emplace({tex, impl_->by_address ? 0 : fingerprint(*tex)}, 0);
    if (fresh) {
      glGenTextures(1, &it->second);
      glBindTexture(target, it->second);
      for (int face = 0; face < tex->face_count(); ++face) {
        const GLenum img_target = target == GL_TEXTURE_CUBE_MAP ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + face : GL_TEXTURE_2D;
        for (int lvl = 0; lvl < tex->level_count(); ++lvl) {
          const TexImage& im = tex->level(lvl, face);
          // Texels keep L and I in r and A in a; GL's RGBA -> L/I/A conversion takes exactly those.
          const auto internal = static_cast<GLint>(gl(tex->format()));
          if (tex->is_depth())  // 32-bit values as they are; Mesa picks its own depth format for DEPTH_COMPONENT32
            glTexImage2D(img_target, lvl, GL_DEPTH_COMPONENT32, im.width, im.height, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, im.depth_texels.data());
          else if (target == GL_TEXTURE_3D)
            glTexImage3D(GL_TEXTURE_3D, lvl, internal, im.width, im.height, im.depth, 0, GL_RGBA, GL_UNSIGNED_BYTE, im.texels.data());
          else glTexImage2D(img_target, lvl, internal, im.width, im.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, im.texels.data());
        }
      }
    }
    glBindTexture(target, it->second);
    const SamplerState& sm = s.samplers[u];
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(gl(sm.min_filter)));
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(gl(sm.mag_filter)));
    glTexParameteri(target, GL_TEXTURE_WRAP_S, static_cast<GLint>(gl(sm.wrap_s)));
    glTexParameteri(target, GL_TEXTURE_WRAP_T, static_cast<GLint>(gl(sm.wrap_t)));
    glTexParameteri(target, GL_TEXTURE_WRAP_R, static_cast<GLint>(gl(sm.wrap_r)));
    GLfloat border[4] = {sm.border_color.r / 255.0f, sm.border_color.g / 255.0f, sm.border_color.b / 255.0f, sm.border_color.a / 255.0f};
    if (tex->is_depth()) {
      border[0] = static_cast<GLfloat>(sm.border_depth / 4294967295.0);
      glTexParameteri(target, GL_DEPTH_TEXTURE_MODE, sm.depth_mode == DepthMode::Intensity ? GL_INTENSITY : sm.depth_mode == DepthMode::Alpha ? GL_ALPHA : GL_LUMINANCE);
      glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, sm.compare ? GL_COMPARE_R_TO_TEXTURE : GL_NONE);
      glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(GL_NEVER + static_cast<int>(sm.compare_func)));
    }
    glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameterf(target, GL_TEXTURE_MIN_LOD, sm.min_lod);
    glTexParameterf(target, GL_TEXTURE_MAX_LOD, sm.max_lod);
    glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, sm.base_level);
    glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, sm.max_level);
    glTexParameterf(target, GL_TEXTURE_LOD_BIAS, sm.lod_bias);
    glEnable(target);

    const TexEnv& e = f.units[u].env;
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, static_cast<GLint>(gl(e.mode)));
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, static_cast<GLint>(gl(e.combine_rgb)));
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, static_cast<GLint>(gl(e.combine_alpha)));
    for (int i = 0; i < 3; ++i) {
      glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB + i, static_cast<GLint>(gl(e.source_rgb[i])));
      glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_ALPHA + i, static_cast<GLint>(gl(e.source_alpha[i])));
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + i, static_cast<GLint>(gl(e.operand_rgb[i])));
      glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + i, static_cast<GLint>(gl(e.operand_alpha[i])));
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, static_cast<GLfloat>(e.rgb_scale));
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, static_cast<GLfloat>(e.alpha_scale));
    color4(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, e.env_color);

    const auto& tc = v.texcoords[u];
    if (!tc.empty()) {
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      glTexCoordPointer(4, GL_FLOAT, 0, tc.data());
    } else {
      glDisableClientState(GL_TEXTURE_COORD_ARRAY);
      glMultiTexCoord4fv(GL_TEXTURE0 + u, glm::value_ptr(s.current_texcoord[u]));
    }
  }
  // Texture coordinate generation, the eye planes (already in eye coordinates) under the identity.
  glLoadIdentity();
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    glActiveTexture(GL_TEXTURE0 + u);
    const TexGenState& g = s.texgen[u];
    static constexpr GLenum kCoord[] = {GL_S, GL_T, GL_R, GL_Q};
    static constexpr GLenum kEnable[] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    static constexpr GLenum kMode[] = {0, GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_NORMAL_MAP};
    for (int k = 0; k < 4; ++k) {
      const TexGenMode m = g.mode[static_cast<std::size_t>(k)];
      if (m == TexGenMode::Off || !f.units[u].enabled) {
        glDisable(kEnable[k]);
        continue;
      }
      glTexGeni(kCoord[k], GL_TEXTURE_GEN_MODE, static_cast<GLint>(kMode[static_cast<int>(m)]));
      glTexGenfv(kCoord[k], GL_OBJECT_PLANE, glm::value_ptr(g.object_plane[static_cast<std::size_t>(k)]));
      glTexGenfv(kCoord[k], GL_EYE_PLANE, glm::value_ptr(g.eye_plane[static_cast<std::size_t>(k)]));
      glEnable(kEnable[k]);
    }
  }
  for (int i = 0; i < kMaxClipPlanes; ++i) {  // in eye coordinates, under the identity too
    const ClipPlaneState& p = s.clip_planes[static_cast<std::size_t>(i)];
    const GLenum id = GL_CLIP_PLANE0 + static_cast<GLenum>(i);
    if (!p.enabled) {
      glDisable(id);
      continue;
    }
    const GLdouble eq[4] = {p.plane.x, p.plane.y, p.plane.z, p.plane.w};
    glClipPlane(id, eq);
    glEnable(id);
  }
  glLoadMatrixf(glm::value_ptr(s.modelview));
  glActiveTexture(GL_TEXTURE0);
  glClientActiveTexture(GL_TEXTURE0);
  if (!L.enabled) {  // texgen's normals are transformed with the same enables
    if (L.normalize) glEnable(GL_NORMALIZE);
    else glDisable(GL_NORMALIZE);
    if (L.rescale_normal) glEnable(GL_RESCALE_NORMAL);
    else glDisable(GL_RESCALE_NORMAL);
  }

  if (f.color_sum) glEnable(GL_COLOR_SUM);
  else glDisable(GL_COLOR_SUM);
  if (f.fog) {
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, s.fog.mode == FogMode::Linear ? GL_LINEAR : s.fog.mode == FogMode::Exp ? GL_EXP : GL_EXP2);
    glFogi(GL_FOG_COORD_SRC, s.fog.source == FogSource::FogCoord ? GL_FOG_COORD : GL_FRAGMENT_DEPTH);
    glFogf(GL_FOG_DENSITY, s.fog.density);
    glFogf(GL_FOG_START, s.fog.start);
    glFogf(GL_FOG_END, s.fog.end);
    color4(0, GL_FOG_COLOR, f.fog_color);
  } else {
    glDisable(GL_FOG);
  }
  if (f.alpha_test.enabled) {
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(gl(f.alpha_test.func), f.alpha_test.ref / 255.0f);
  } else {
    glDisable(GL_ALPHA_TEST);
  }
  if (s.depth.test) glEnable(GL_DEPTH_TEST);
  else glDisable(GL_DEPTH_TEST);
  glDepthFunc(gl(s.depth.func));
  glDepthMask(s.depth.mask ? GL_TRUE : GL_FALSE);
  if (s.polygon_offset_fill) glEnable(GL_POLYGON_OFFSET_FILL);
  else glDisable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(s.polygon_offset_factor, s.polygon_offset_units);
  if (f.logic_op_enabled) {
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(static_cast<GLenum>(GL_CLEAR + static_cast<int>(f.logic_op)));
  } else {
    glDisable(GL_COLOR_LOGIC_OP);
  }
  if (s.stencil.test) {
    const auto op = [](StencilOp o) -> GLenum {
      switch (o) {
        case StencilOp::Keep: return GL_KEEP;
        case StencilOp::Zero: return GL_ZERO;
        case StencilOp::Replace: return GL_REPLACE;
        case StencilOp::Incr: return GL_INCR;
        case StencilOp::Decr: return GL_DECR;
        case StencilOp::Invert: return GL_INVERT;
        case StencilOp::IncrWrap: return GL_INCR_WRAP;
        case StencilOp::DecrWrap: return GL_DECR_WRAP;
      }
      return GL_KEEP;
    };
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(gl(s.stencil.func), s.stencil.ref, s.stencil.value_mask);
    glStencilOp(op(s.stencil.fail), op(s.stencil.depth_fail), op(s.stencil.depth_pass));
    glStencilMask(s.stencil.write_mask);
  } else {
    glDisable(GL_STENCIL_TEST);
  }
  if (s.polygon_stipple) {
    GLubyte mask[128];
    for (int y = 0; y < 32; ++y)
      for (int b = 0; b < 4; ++b) {
        GLubyte v = 0;
        for (int k = 0; k < 8; ++k) v = static_cast<GLubyte>(v | (((s.stipple[static_cast<std::size_t>(y)] >> (8 * b + k)) & 1u) << (7 - k)));
        mask[y * 4 + b] = v;
      }
    glPolygonStipple(mask);
    glEnable(GL_POLYGON_STIPPLE);
  } else {
    glDisable(GL_POLYGON_STIPPLE);
  }
  (s.polygon_offset_line ? glEnable : glDisable)(GL_POLYGON_OFFSET_LINE);
  (s.polygon_offset_point ? glEnable : glDisable)(GL_POLYGON_OFFSET_POINT);
  const auto mode = [](PolygonMode m) { return m == PolygonMode::Fill ? GL_FILL : m == PolygonMode::Line ? GL_LINE : GL_POINT; };
  (s.polygon_smooth ? glEnable : glDisable)(GL_POLYGON_SMOOTH);
  (s.point.smooth ? glEnable : glDisable)(GL_POINT_SMOOTH);
  (s.line.smooth ? glEnable : glDisable)(GL_LINE_SMOOTH);
  glPolygonMode(GL_FRONT, static_cast<GLenum>(mode(s.polygon_mode[0])));
  glPolygonMode(GL_BACK, static_cast<GLenum>(mode(s.polygon_mode[1])));
  if (s.primitive == Primitive::Triangles && (s.polygon_mode[0] != PolygonMode::Fill || s.polygon_mode[1] != PolygonMode::Fill)) {
    glLineWidth(s.line.width);
    glLineStipple(s.line.stipple.factor, s.line.stipple.pattern);
    (s.line.stipple.enabled ? glEnable : glDisable)(GL_LINE_STIPPLE);
    glPointSize(s.point.size);
    glPointParameterf(GL_POINT_SIZE_MIN, s.point.min_size);
    glPointParameterf(GL_POINT_SIZE_MAX, s.point.max_size);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, s.point.attenuation.data());
  }
  const BlendState& b = f.blend;
  if (b.enabled) glEnable(GL_BLEND);
  else glDisable(GL_BLEND);
  glBlendFuncSeparate(gl(b.src_rgb), gl(b.dst_rgb), gl(b.src_alpha), gl(b.dst_alpha));
  glBlendEquationSeparate(gl(b.equation_rgb), gl(b.equation_alpha));
  glBlendColor(b.color.r / 255.0f, b.color.g / 255.0f, b.color.b / 255.0f, b.color.a / 255.0f);
  glColorMask(f.color_mask[0], f.color_mask[1], f.color_mask[2], f.color_mask[3]);

  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(4, GL_FLOAT, 0, v.positions.data());
  if (!v.colors.empty()) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FLOAT, 0, v.colors.data());
  } else {
    glDisableClientState(GL_COLOR_ARRAY);
    glColor4fv(glm::value_ptr(s.current_color));
  }
  std::vector<glm::vec3> sec;
  if (!v.secondary_colors.empty()) {
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    sec.resize(v.secondary_colors.size());
    for (std::size_t i = 0; i < sec.size(); ++i) sec[i] = glm::vec3(v.secondary_colors[i]);
    glSecondaryColorPointer(3, GL_FLOAT, 0, sec.data());
  } else {
    glSecondaryColor3fv(glm::value_ptr(glm::vec3(s.current_secondary_color)));
  }
  if (!v.normals.empty()) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, v.normals.data());
  } else {
    glDisableClientState(GL_NORMAL_ARRAY);
    glNormal3fv(glm::value_ptr(s.current_normal));
  }
  glFogCoordf(s.current_fog_coord);
  if (!v.fog_coords.empty()) {
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glFogCoordPointer(GL_FLOAT, 0, v.fog_coords.data());
  }
  if (s.primitive == Primitive::Points) {
    glPointSize(s.point.size);
    glPointParameterf(GL_POINT_SIZE_MIN, s.point.min_size);
    glPointParameterf(GL_POINT_SIZE_MAX, s.point.max_size);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, s.point.attenuation.data());
  }
  if (s.primitive == Primitive::Lines || s.primitive == Primitive::LineStrip) {
    glLineWidth(s.line.width);
    glLineStipple(s.line.stipple.factor, s.line.stipple.pattern);
    (s.line.stipple.enabled ? glEnable : glDisable)(GL_LINE_STIPPLE);  // a polygon mode's draw may have left it on
    glProvokingVertexEXT(s.line.first_vertex_provokes ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
    if (s.primitive == Primitive::Lines) {
      glDrawElements(GL_LINES, static_cast<GLsizei>(indices.size() / 2 * 2), GL_UNSIGNED_INT, indices.data());
    } else {
      // One glDrawElements per strip: GL 1.5 has no primitive restart.
      std::size_t start = 0;
      for (std::size_t i = 0; i <= indices.size(); ++i)
        if (i == indices.size() || indices[i] == kPrimitiveRestart) {
          if (i - start >= 2) glDrawElements(GL_LINE_STRIP, static_cast<GLsizei>(i - start), GL_UNSIGNED_INT, indices.data() + start);
          start = i + 1;
        }
    }
    glDisable(GL_LINE_STIPPLE);
    glProvokingVertexEXT(GL_LAST_VERTEX_CONVENTION);
  } else {
    glDrawElements(s.primitive == Primitive::Points ? GL_POINTS : GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT,
                   indices.data());
  }
  glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
  glDisableClientState(GL_FOG_COORD_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
}

std::span<const Rgba8> Context::pixels() {
  make_current();
  glFinish();
  return impl_->buffer;
}

std::vector<std::uint8_t> Context::stencil() {
  make_current();
  std::vector<std::uint8_t> s(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s.data());
  return s;
}

void Context::read(Framebuffer& fb) {
  const auto px = pixels();
  auto out = fb.color();
  for (std::size_t i = 0; i < out.size() && i < px.size(); ++i) out[i] = px[i];
}

}  // namespace ffr::mesa
