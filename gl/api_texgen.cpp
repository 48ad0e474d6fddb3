// gl/api_texgen.cpp — texture coordinate generation (GL 1.5 §2.11.4) per active texture unit:
// glTexGen's modes and planes, the EYE_PLANE taken to eye coordinates by raster's eye_plane()
// with the modelview current at the call. Validates first and changes nothing on an error; the
// queries (glGetTexGen*) are in api_get.cpp.
#include "gl/api.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

// The coordinate index of GL_S .. GL_Q, or -1 (with the error).
int coord_index(Context* ctx, GLenum coord) {
  switch (coord) {
    case GL_S: return 0;
    case GL_T: return 1;
    case GL_R: return 2;
    case GL_Q: return 3;
    default: ctx->set_error(GL_INVALID_ENUM, token_name(coord) + " is not a texture coordinate (S, T, R or Q)"); return -1;
  }
}

// v holds one value (the scalar forms) or four (the v forms).
void tex_gen(Context* ctx, GLenum coord, GLenum pname, const double* v, bool vector) {
  const int k = coord_index(ctx, coord);
  if (k < 0) return;
  UnitState& u = ctx->active();
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum m = as_enum(v[0]);
      const bool ok = m == GL_OBJECT_LINEAR || m == GL_EYE_LINEAR || (m == GL_SPHERE_MAP && k < 2) ||
                      ((m == GL_REFLECTION_MAP || m == GL_NORMAL_MAP) && k < 3);
      if (!ok) return ctx->set_error(GL_INVALID_ENUM, token_name(m) + " is not a texture generation mode for " + token_name(coord));
      u.texgen_mode[static_cast<std::size_t>(k)] = m;
      return;
    }
    case GL_OBJECT_PLANE:
    case GL_EYE_PLANE: {
      if (!vector) return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " needs the v form");
      const glm::vec4 p(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]), static_cast<float>(v[3]));
      if (pname == GL_OBJECT_PLANE) u.texgen_planes.object_plane[static_cast<std::size_t>(k)] = p;
      else u.texgen_planes.eye_plane[static_cast<std::size_t>(k)] = eye_plane(ctx->modelview.back(), p);
      return;
    }
    default:
      ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a texture generation parameter");
  }
}

template <class T>
void tex_gen_v(Context* ctx, GLenum coord, GLenum pname, const T* params) {
  if (!params) return ctx->set_error(GL_INVALID_VALUE, "params is NULL");
  double v[4] = {static_cast<double>(params[0]), 0, 0, 0};
  if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE)
    for (int i = 1; i < 4; ++i) v[i] = static_cast<double>(params[i]);
  tex_gen(ctx, coord, pname, v, true);
}

}  // namespace

extern "C" {

void glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  FFR_ENTER_OUTSIDE(glTexGend, coord, pname, param);
  tex_gen(ctx, coord, pname, &param, false);
}
void glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  FFR_ENTER_OUTSIDE(glTexGenf, coord, pname, param);
  const double v = param;
  tex_gen(ctx, coord, pname, &v, false);
}
void glTexGeni(GLenum coord, GLenum pname, GLint param) {
  FFR_ENTER_OUTSIDE(glTexGeni, coord, pname, param);
  const double v = param;
  tex_gen(ctx, coord, pname, &v, false);
}
void glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  FFR_ENTER_OUTSIDE(glTexGendv, coord, pname, params);
  tex_gen_v(ctx, coord, pname, params);
}
void glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  FFR_ENTER_OUTSIDE(glTexGenfv, coord, pname, params);
  tex_gen_v(ctx, coord, pname, params);
}
void glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  FFR_ENTER_OUTSIDE(glTexGeniv, coord, pname, params);
  tex_gen_v(ctx, coord, pname, params);
}

}  // extern "C"
