// gl/api_lighting.cpp — lights, the light model, materials and colour material (GL 1.5
// §2.14.1–2.14.3). The state is raster's LightingState; a light's position and spot direction
// are taken to eye coordinates by raster's eye_position()/eye_direction() with the modelview
// current at the call, as GL keeps them. Each call validates first and changes nothing on an
// error. Queries (glGetLight*, glGetMaterial*) are in api_get.cpp.
#include <cstdio>

#include "gl/api.h"
#include "gl/debug.h"
#include "raster/convert.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

LightSource* light_of(Context* ctx, GLenum light) {
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) {
    ctx->set_error(GL_INVALID_ENUM, token_name(light) + " is not a light (GL_LIGHT0 .. GL_LIGHT7)");
    return nullptr;
  }
  return &ctx->s.light.lights[light - GL_LIGHT0];
}

bool scalar_light_param(GLenum p) {
  return p == GL_SPOT_EXPONENT || p == GL_SPOT_CUTOFF || p == GL_CONSTANT_ATTENUATION || p == GL_LINEAR_ATTENUATION ||
         p == GL_QUADRATIC_ATTENUATION;
}

// v: the parameter's values as floats (integer forms converted by the caller); vector: whether
// the call was a v form (only those take the colours, the position and the direction).
void light_value(Context* ctx, GLenum light, GLenum pname, const float* v, bool vector) {
  LightSource* l = light_of(ctx, light);
  if (!l) return;
  if (!vector && !scalar_light_param(pname))
    return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a scalar light parameter (it needs the v form)");
  switch (pname) {
    case GL_AMBIENT: l->ambient = {v[0], v[1], v[2], v[3]}; return;
    case GL_DIFFUSE: l->diffuse = {v[0], v[1], v[2], v[3]}; return;
    case GL_SPECULAR: l->specular = {v[0], v[1], v[2], v[3]}; return;
    case GL_POSITION: l->position = eye_position(ctx->modelview.back(), {v[0], v[1], v[2], v[3]}); return;
    case GL_SPOT_DIRECTION: l->spot_direction = eye_direction(ctx->modelview.back(), {v[0], v[1], v[2]}); return;
    case GL_SPOT_EXPONENT:
      if (!(v[0] >= 0.0f && v[0] <= 128.0f)) return ctx->set_error(GL_INVALID_VALUE, "GL_SPOT_EXPONENT must lie in [0, 128]");
      l->spot_exponent = v[0];
      return;
    case GL_SPOT_CUTOFF:
      if (!((v[0] >= 0.0f && v[0] <= 90.0f) || v[0] == 180.0f))
        return ctx->set_error(GL_INVALID_VALUE, "GL_SPOT_CUTOFF must lie in [0, 90] or be 180");
      l->spot_cutoff = v[0];
      return;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: {
      if (!(v[0] >= 0.0f)) return ctx->set_error(GL_INVALID_VALUE, token_name(pname) + " is negative");
      float& k = pname == GL_CONSTANT_ATTENUATION ? l->constant_attenuation
                 : pname == GL_LINEAR_ATTENUATION ? l->linear_attenuation
                                                  : l->quadratic_attenuation;
      k = v[0];
      return;
    }
    default:
      ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a light parameter");
  }
}

// Integer forms: colours are signed normalised (GL 1.5 table 2.9), everything else as is.
// light_value() reads as many values as the parameter has, so these convert that many.
void light_int(Context* ctx, GLenum light, GLenum pname, const GLint* v, bool vector) {
  const bool colour = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR;
  const int n = !vector ? 1 : pname == GL_SPOT_DIRECTION ? 3 : (colour || pname == GL_POSITION) ? 4 : 1;
  float f[4] = {0, 0, 0, 0};
  for (int i = 0; i < n; ++i) f[i] = colour ? convert::color_from_signed(v[i], 32) : static_cast<float>(v[i]);
  light_value(ctx, light, pname, f, vector);
}

void light_model_value(Context* ctx, GLenum pname, const float* v, bool vector) {
  LightingState& l = ctx->s.light;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      if (!vector) return ctx->set_error(GL_INVALID_ENUM, "GL_LIGHT_MODEL_AMBIENT needs the v form");
      l.model_ambient = {v[0], v[1], v[2], v[3]};
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: l.local_viewer = v[0] != 0.0f; return;
    case GL_LIGHT_MODEL_TWO_SIDE: l.two_side = v[0] != 0.0f; return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      const GLenum m = as_enum(v[0]);
      if (m != GL_SINGLE_COLOR && m != GL_SEPARATE_SPECULAR_COLOR)
        return ctx->set_error(GL_INVALID_ENUM, "GL_LIGHT_MODEL_COLOR_CONTROL must be SINGLE_COLOR or SEPARATE_SPECULAR_COLOR");
      l.separate_specular = m == GL_SEPARATE_SPECULAR_COLOR;
      return;
    }
    default:
      ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a light model parameter");
  }
}

void light_model_int(Context* ctx, GLenum pname, const GLint* v, bool vector) {
  float f[4] = {static_cast<float>(v[0]), 0, 0, 0};
  if (pname == GL_LIGHT_MODEL_AMBIENT && vector)
    for (int i = 0; i < 4; ++i) f[i] = convert::color_from_signed(v[i], 32);
  light_model_value(ctx, pname, f, vector);
}

bool material_face(GLenum face) { return face == GL_FRONT || face == GL_BACK || face == GL_FRONT_AND_BACK; }

void material_value(Context* ctx, GLenum face, GLenum pname, const float* v, bool vector) {
  if (!material_face(face)) return ctx->set_error(GL_INVALID_ENUM, token_name(face) + " is not FRONT, BACK or FRONT_AND_BACK");
  if (!vector && pname != GL_SHININESS) return ctx->set_error(GL_INVALID_ENUM, "the scalar glMaterial forms take GL_SHININESS only");
  const bool known = pname == GL_AMBIENT || pname == GL_DIFFUSE || pname == GL_SPECULAR || pname == GL_EMISSION || pname == GL_SHININESS ||
                     pname == GL_AMBIENT_AND_DIFFUSE || pname == GL_COLOR_INDEXES;
  if (!known) return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a material parameter");
  if (pname == GL_SHININESS && !(v[0] >= 0.0f && v[0] <= 128.0f)) return ctx->set_error(GL_INVALID_VALUE, "GL_SHININESS must lie in [0, 128]");
  if (ctx->in_begin && !ctx->immediate_materials) {
    // The first change within the primitive: from here on each vertex carries its materials.
    try {
      ctx->immediate.materials.assign(ctx->immediate.positions.size(), ctx->begin_materials);
    } catch (const std::bad_alloc&) {
      return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for per-vertex materials");
    }
    ctx->immediate_materials = true;
  }
  for (int f = 0; f < 2; ++f) {
    if (!(face == GL_FRONT_AND_BACK || (face == GL_FRONT) == (f == 0))) continue;
    Material& m = ctx->s.light.material[static_cast<std::size_t>(f)];
    // Four values only for the colours (the scalar forms pass one: SHININESS).
    const glm::vec4 c = pname == GL_SHININESS || pname == GL_COLOR_INDEXES ? glm::vec4(0.0f) : glm::vec4(v[0], v[1], v[2], v[3]);
    switch (pname) {
      case GL_AMBIENT: m.ambient = c; break;
      case GL_DIFFUSE: m.diffuse = c; break;
      case GL_SPECULAR: m.specular = c; break;
      case GL_EMISSION: m.emission = c; break;
      case GL_AMBIENT_AND_DIFFUSE: m.ambient = m.diffuse = c; break;
      case GL_SHININESS: m.shininess = v[0]; break;
      case GL_COLOR_INDEXES:
        for (int i = 0; i < 3; ++i) ctx->s.material_indexes[f][static_cast<std::size_t>(i)] = as_int_clamped(v[i], -2147483647 - 1, 2147483647);
        break;
      default: break;
    }
  }
  // A property colour material tracks keeps following the current colour (§2.14.3).
  if (ctx->s.light.color_material) ctx->track_color_material();
}

void material_int(Context* ctx, GLenum face, GLenum pname, const GLint* v, bool vector) {
  const bool colour = pname != GL_SHININESS && pname != GL_COLOR_INDEXES;
  const int n = !vector ? 1 : pname == GL_SHININESS ? 1 : pname == GL_COLOR_INDEXES ? 3 : 4;
  float f[4] = {0, 0, 0, 0};
  for (int i = 0; i < n; ++i) f[i] = colour ? convert::color_from_signed(v[i], 32) : static_cast<float>(v[i]);
  material_value(ctx, face, pname, f, vector);
}

}  // namespace

extern "C" {

void glLightf(GLenum light, GLenum pname, GLfloat param) {
  FFR_ENTER_OUTSIDE(glLightf, light, pname, param);
  light_value(ctx, light, pname, &param, false);
}
// The v forms hand their parameters on as they are: each setter reads only as many values as
// the parameter has.
void glLightfv(GLenum light, GLenum pname, const GLfloat* params) {
  FFR_ENTER_OUTSIDE(glLightfv, light, pname, params);
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  light_value(ctx, light, pname, params, true);
}
void glLighti(GLenum light, GLenum pname, GLint param) {
  FFR_ENTER_OUTSIDE(glLighti, light, pname, param);
  light_int(ctx, light, pname, &param, false);
}
void glLightiv(GLenum light, GLenum pname, const GLint* params) {
  FFR_ENTER_OUTSIDE(glLightiv, light, pname, params);
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  light_int(ctx, light, pname, params, true);
}

void glLightModelf(GLenum pname, GLfloat param) {
  FFR_ENTER_OUTSIDE(glLightModelf, pname, param);
  light_model_value(ctx, pname, &param, false);
}
void glLightModelfv(GLenum pname, const GLfloat* params) {
  FFR_ENTER_OUTSIDE(glLightModelfv, pname, params);
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  light_model_value(ctx, pname, params, true);
}
void glLightModeli(GLenum pname, GLint param) {
  FFR_ENTER_OUTSIDE(glLightModeli, pname, param);
  light_model_int(ctx, pname, &param, false);
}
void glLightModeliv(GLenum pname, const GLint* params) {
  FFR_ENTER_OUTSIDE(glLightModeliv, pname, params);
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  light_model_int(ctx, pname, params, true);
}

// glMaterial is allowed between glBegin and glEnd (GL 1.5 §2.6.3).
void glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  FFR_ENTER(glMaterialf, face, pname, param);
  material_value(ctx, face, pname, &param, false);
}
void glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) {
  FFR_ENTER(glMaterialfv, face, pname, params);
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  material_value(ctx, face, pname, params, true);
}
void glMateriali(GLenum face, GLenum pname, GLint param) {
  FFR_ENTER(glMateriali, face, pname, param);
  material_int(ctx, face, pname, &param, false);
}
void glMaterialiv(GLenum face, GLenum pname, const GLint* params) {
  FFR_ENTER(glMaterialiv, face, pname, params);
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  material_int(ctx, face, pname, params, true);
}

void glColorMaterial(GLenum face, GLenum mode) {
  FFR_ENTER_OUTSIDE(glColorMaterial, face, mode);
  if (!material_face(face)) return ctx->set_error(GL_INVALID_ENUM, token_name(face) + " is not FRONT, BACK or FRONT_AND_BACK");
  ColorMaterialMode m;
  switch (mode) {
    case GL_EMISSION: m = ColorMaterialMode::Emission; break;
    case GL_AMBIENT: m = ColorMaterialMode::Ambient; break;
    case GL_DIFFUSE: m = ColorMaterialMode::Diffuse; break;
    case GL_SPECULAR: m = ColorMaterialMode::Specular; break;
    case GL_AMBIENT_AND_DIFFUSE: m = ColorMaterialMode::AmbientAndDiffuse; break;
    default: return ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a colour material mode");
  }
  LightingState& l = ctx->s.light;
  l.color_material_face = face == GL_FRONT ? MaterialFace::Front : face == GL_BACK ? MaterialFace::Back : MaterialFace::FrontAndBack;
  l.color_material_mode = m;
  if (l.color_material) ctx->track_color_material();
}

}  // extern "C"
