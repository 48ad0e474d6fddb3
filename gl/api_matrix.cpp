// gl/api_matrix.cpp — the matrix stacks (GL 1.5 §2.11.2): modelview, projection and one texture
// matrix per unit. Matrices are kept in double; every operation is a glm double product in the
// order GL gives (the current matrix C becomes C·M), and a draw rounds the top of each stack to
// float once (gl/README.md, "Matrices"), the same floats a scene file's 16 numbers give.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/api.h"
#include "raster/geometry.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

std::size_t depth_limit(GLenum mode) {
  switch (mode) {
    case GL_PROJECTION: return kProjectionStackDepth;
    case GL_TEXTURE: return kTextureStackDepth;
    default: return kModelviewStackDepth;
  }
}

template <class T>
glm::dmat4 from_column_major(const T* m) {
  glm::dmat4 r;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) r[c][k] = static_cast<double>(m[4 * c + k]);
  return r;
}

// A float matrix is stored as given (its doubles are exact); a double one is kept in double.
template <class T>
void load(Context* ctx, const T* m, bool transpose) {
  glm::dmat4 r = from_column_major(m);
  if (transpose) r = glm::transpose(r);
  ctx->matrix_stack().back() = r;
}

template <class T>
void mult(Context* ctx, const T* m, bool transpose) {
  glm::dmat4 r = from_column_major(m);
  if (transpose) r = glm::transpose(r);
  glm::dmat4& top = ctx->matrix_stack().back();
  top = top * r;
}

void mult_by(Context* ctx, const glm::dmat4& m) {
  glm::dmat4& top = ctx->matrix_stack().back();
  top = top * m;
}

void rotate(Context* ctx, double angle, double x, double y, double z) {
  const double len = std::sqrt(x * x + y * y + z * z);
  // GL 1.5 §2.11.2: the axis is normalised; a zero axis leaves GL's result undefined: identity.
  if (!(len > 0.0)) return;
  mult_by(ctx, glm::rotate(glm::dmat4(1.0), glm::radians(angle), glm::dvec3(x, y, z) / len));
}

void translate(Context* ctx, double x, double y, double z) {
  mult_by(ctx, glm::translate(glm::dmat4(1.0), glm::dvec3(x, y, z)));
}

void scale(Context* ctx, double x, double y, double z) {
  mult_by(ctx, glm::scale(glm::dmat4(1.0), glm::dvec3(x, y, z)));
}

}  // namespace

extern "C" {

void glMatrixMode(GLenum mode) {
  FFR_ENTER_OUTSIDE(glMatrixMode, mode);
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
    return ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a matrix mode");
  ctx->matrix_mode = mode;
}

void glLoadIdentity() {
  FFR_ENTER_OUTSIDE(glLoadIdentity);
  ctx->matrix_stack().back() = glm::dmat4(1.0);
}

void glLoadMatrixf(const GLfloat* m) {
  FFR_ENTER_OUTSIDE(glLoadMatrixf, m);
  load(ctx, m, false);
}
void glLoadMatrixd(const GLdouble* m) {
  FFR_ENTER_OUTSIDE(glLoadMatrixd, m);
  load(ctx, m, false);
}
void glMultMatrixf(const GLfloat* m) {
  FFR_ENTER_OUTSIDE(glMultMatrixf, m);
  mult(ctx, m, false);
}
void glMultMatrixd(const GLdouble* m) {
  FFR_ENTER_OUTSIDE(glMultMatrixd, m);
  mult(ctx, m, false);
}
void glLoadTransposeMatrixf(const GLfloat m[16]) {
  FFR_ENTER_OUTSIDE(glLoadTransposeMatrixf, m);
  load(ctx, m, true);
}
void glLoadTransposeMatrixd(const GLdouble m[16]) {
  FFR_ENTER_OUTSIDE(glLoadTransposeMatrixd, m);
  load(ctx, m, true);
}
void glMultTransposeMatrixf(const GLfloat m[16]) {
  FFR_ENTER_OUTSIDE(glMultTransposeMatrixf, m);
  mult(ctx, m, true);
}
void glMultTransposeMatrixd(const GLdouble m[16]) {
  FFR_ENTER_OUTSIDE(glMultTransposeMatrixd, m);
  mult(ctx, m, true);
}

void glPushMatrix() {
  FFR_ENTER_OUTSIDE(glPushMatrix);
  auto& st = ctx->matrix_stack();
  if (st.size() >= depth_limit(ctx->matrix_mode)) return ctx->set_error(GL_STACK_OVERFLOW, "the matrix stack is full");
  st.push_back(st.back());
}

void glPopMatrix() {
  FFR_ENTER_OUTSIDE(glPopMatrix);
  auto& st = ctx->matrix_stack();
  if (st.size() <= 1) return ctx->set_error(GL_STACK_UNDERFLOW, "the matrix stack has one matrix");
  st.pop_back();
}

void glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) {
  FFR_ENTER_OUTSIDE(glRotatef, a, x, y, z);
  rotate(ctx, a, x, y, z);
}
void glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) {
  FFR_ENTER_OUTSIDE(glRotated, a, x, y, z);
  rotate(ctx, a, x, y, z);
}
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) {
  FFR_ENTER_OUTSIDE(glTranslatef, x, y, z);
  translate(ctx, x, y, z);
}
void glTranslated(GLdouble x, GLdouble y, GLdouble z) {
  FFR_ENTER_OUTSIDE(glTranslated, x, y, z);
  translate(ctx, x, y, z);
}
void glScalef(GLfloat x, GLfloat y, GLfloat z) {
  FFR_ENTER_OUTSIDE(glScalef, x, y, z);
  scale(ctx, x, y, z);
}
void glScaled(GLdouble x, GLdouble y, GLdouble z) {
  FFR_ENTER_OUTSIDE(glScaled, x, y, z);
  scale(ctx, x, y, z);
}

void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  FFR_ENTER_OUTSIDE(glOrtho, l, r, b, t, n, f);
  if (l == r || b == t || n == f) return ctx->set_error(GL_INVALID_VALUE, "glOrtho with l = r, b = t or n = f");
  mult_by(ctx, glm::ortho(l, r, b, t, n, f));
}

void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  FFR_ENTER_OUTSIDE(glFrustum, l, r, b, t, n, f);
  if (n <= 0 || f <= 0 || l == r || b == t || n == f)
    return ctx->set_error(GL_INVALID_VALUE, "glFrustum needs near, far > 0, l != r, b != t, n != f");
  mult_by(ctx, glm::frustum(l, r, b, t, n, f));
}

}  // extern "C"

// ---- the raster position (GL 1.5 §2.13, GL 1.4's glWindowPos) -----------------------------------

namespace {

glm::vec4 clamp01v(const glm::vec4& c) { return {clamp01f(c.r), clamp01f(c.g), clamp01f(c.b), clamp01f(c.a)}; }

void raster_pos(Context* ctx, double x, double y, double z, double w) {
  std::vector<std::shared_ptr<const Texture>> unused;
  DrawState st = ctx->draw_state(unused);
  st.current_normal = ctx->current_normal;
  const RasterPosition r = raster_position(st, ctx->width, ctx->height,
                                           glm::vec4(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), static_cast<float>(w)));
  Context::RasterPos& rp = ctx->raster_pos;
  rp.valid = r.valid;
  if (!r.valid) return;  // the other raster state is left as it was (§2.13)
  if (ctx->render_mode == GL_SELECT) ctx->record_hit(r.window.z, r.window.z);  // §5.2: a valid raster position is a hit
  rp.window = r.window;
  rp.distance = r.distance;
  rp.color = r.lit ? r.color : clamp01v(ctx->current_color);
  rp.secondary = r.lit ? r.secondary : clamp01v(ctx->current_secondary);
  rp.texcoord = r.texcoord;
  rp.index = ctx->current_index;
}

void window_pos(Context* ctx, double x, double y, double z) {
  Context::RasterPos& rp = ctx->raster_pos;
  // GL 1.4 §2.13: x and y as given, z mapped into the depth range, valid, no transformation.
  const double n = ctx->s.depth_near, f = ctx->s.depth_far, zc = clamp01d(z);
  rp.valid = true;
  rp.window = {x, y, n + zc * (f - n), 1.0};
  if (ctx->render_mode == GL_SELECT) ctx->record_hit(rp.window.z, rp.window.z);
  rp.distance = ctx->s.fog_coord_src == GL_FOG_COORD ? ctx->current_fog_coord : 0.0;
  rp.color = clamp01v(ctx->current_color);
  rp.secondary = clamp01v(ctx->current_secondary);
  for (int u = 0; u < kUnits; ++u) rp.texcoord[u] = ctx->s.units[u].current_texcoord;
  rp.index = ctx->current_index;
}

}  // namespace

#define FFR_RASTER_POS_FORMS(T, s)                                                                        \
  void glRasterPos2##s(T x, T y) {                                                                          \
    FFR_ENTER_OUTSIDE(glRasterPos2##s, x, y);                                                               \
    raster_pos(ctx, x, y, 0, 1);                                                                            \
  }                                                                                                         \
  void glRasterPos3##s(T x, T y, T z) {                                                                     \
    FFR_ENTER_OUTSIDE(glRasterPos3##s, x, y, z);                                                            \
    raster_pos(ctx, x, y, z, 1);                                                                            \
  }                                                                                                         \
  void glRasterPos4##s(T x, T y, T z, T w) {                                                                \
    FFR_ENTER_OUTSIDE(glRasterPos4##s, x, y, z, w);                                                         \
    raster_pos(ctx, x, y, z, w);                                                                            \
  }                                                                                                         \
  void glRasterPos2##s##v(const T* v) {                                                                     \
    FFR_ENTER_OUTSIDE(glRasterPos2##s##v, v);                                                               \
    raster_pos(ctx, v[0], v[1], 0, 1);                                                                      \
  }                                                                                                         \
  void glRasterPos3##s##v(const T* v) {                                                                     \
    FFR_ENTER_OUTSIDE(glRasterPos3##s##v, v);                                                               \
    raster_pos(ctx, v[0], v[1], v[2], 1);                                                                   \
  }                                                                                                         \
  void glRasterPos4##s##v(const T* v) {                                                                     \
    FFR_ENTER_OUTSIDE(glRasterPos4##s##v, v);                                                               \
    raster_pos(ctx, v[0], v[1], v[2], v[3]);                                                                \
  }                                                                                                         \
  void glWindowPos2##s(T x, T y) {                                                                          \
    FFR_ENTER_OUTSIDE(glWindowPos2##s, x, y);                                                               \
    window_pos(ctx, x, y, 0);                                                                               \
  }                                                                                                         \
  void glWindowPos3##s(T x, T y, T z) {                                                                     \
    FFR_ENTER_OUTSIDE(glWindowPos3##s, x, y, z);                                                            \
    window_pos(ctx, x, y, z);                                                                               \
  }                                                                                                         \
  void glWindowPos2##s##v(const T* v) {                                                                     \
    FFR_ENTER_OUTSIDE(glWindowPos2##s##v, v);                                                               \
    window_pos(ctx, v[0], v[1], 0);                                                                         \
  }                                                                                                         \
  void glWindowPos3##s##v(const T* v) {                                                                     \
    FFR_ENTER_OUTSIDE(glWindowPos3##s##v, v);                                                               \
    window_pos(ctx, v[0], v[1], v[2]);                                                                      \
  }

extern "C" {
FFR_RASTER_POS_FORMS(GLshort, s)
FFR_RASTER_POS_FORMS(GLint, i)
FFR_RASTER_POS_FORMS(GLfloat, f)
FFR_RASTER_POS_FORMS(GLdouble, d)
}  // extern "C"
