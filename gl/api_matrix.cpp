// gl/api_matrix.cpp — the matrix stacks (GL 1.5 §2.11.2): modelview, projection and one texture
// matrix per unit. Matrices are kept in double; every operation is a glm double product in the
// order GL gives (the current matrix C becomes C·M), and a draw rounds the top of each stack to
// float once (gl/README.md, "Matrices"), the same floats a scene file's 16 numbers give.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gl/api.h"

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
void load(const char* entry, const T* m, bool transpose) {
  FFR_ENTER_OUTSIDE(entry);
  glm::dmat4 r = from_column_major(m);
  if (transpose) r = glm::transpose(r);
  ctx->matrix_stack().back() = r;
}

template <class T>
void mult(const char* entry, const T* m, bool transpose) {
  FFR_ENTER_OUTSIDE(entry);
  glm::dmat4 r = from_column_major(m);
  if (transpose) r = glm::transpose(r);
  glm::dmat4& top = ctx->matrix_stack().back();
  top = top * r;
}

void mult_by(Context* ctx, const glm::dmat4& m) {
  glm::dmat4& top = ctx->matrix_stack().back();
  top = top * m;
}

void rotate(const char* entry, double angle, double x, double y, double z) {
  FFR_ENTER_OUTSIDE(entry);
  const double len = std::sqrt(x * x + y * y + z * z);
  // GL 1.5 §2.11.2: the axis is normalised; a zero axis leaves GL's result undefined: identity.
  if (!(len > 0.0)) return;
  mult_by(ctx, glm::rotate(glm::dmat4(1.0), glm::radians(angle), glm::dvec3(x, y, z) / len));
}

void translate(const char* entry, double x, double y, double z) {
  FFR_ENTER_OUTSIDE(entry);
  mult_by(ctx, glm::translate(glm::dmat4(1.0), glm::dvec3(x, y, z)));
}

void scale(const char* entry, double x, double y, double z) {
  FFR_ENTER_OUTSIDE(entry);
  mult_by(ctx, glm::scale(glm::dmat4(1.0), glm::dvec3(x, y, z)));
}

}  // namespace

extern "C" {

void glMatrixMode(GLenum mode) {
  FFR_ENTER_OUTSIDE("glMatrixMode");
  if (mode != GL_MODELVIEW && mode != GL_PROJECTION && mode != GL_TEXTURE)
    return ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a matrix mode");
  ctx->matrix_mode = mode;
}

void glLoadIdentity() {
  FFR_ENTER_OUTSIDE("glLoadIdentity");
  ctx->matrix_stack().back() = glm::dmat4(1.0);
}

void glLoadMatrixf(const GLfloat* m) { load("glLoadMatrixf", m, false); }
void glLoadMatrixd(const GLdouble* m) { load("glLoadMatrixd", m, false); }
void glMultMatrixf(const GLfloat* m) { mult("glMultMatrixf", m, false); }
void glMultMatrixd(const GLdouble* m) { mult("glMultMatrixd", m, false); }
void glLoadTransposeMatrixf(const GLfloat m[16]) { load("glLoadTransposeMatrixf", m, true); }
void glLoadTransposeMatrixd(const GLdouble m[16]) { load("glLoadTransposeMatrixd", m, true); }
void glMultTransposeMatrixf(const GLfloat m[16]) { mult("glMultTransposeMatrixf", m, true); }
void glMultTransposeMatrixd(const GLdouble m[16]) { mult("glMultTransposeMatrixd", m, true); }

void glPushMatrix() {
  FFR_ENTER_OUTSIDE("glPushMatrix");
  auto& st = ctx->matrix_stack();
  if (st.size() >= depth_limit(ctx->matrix_mode)) return ctx->set_error(GL_STACK_OVERFLOW, "the matrix stack is full");
  st.push_back(st.back());
}

void glPopMatrix() {
  FFR_ENTER_OUTSIDE("glPopMatrix");
  auto& st = ctx->matrix_stack();
  if (st.size() <= 1) return ctx->set_error(GL_STACK_UNDERFLOW, "the matrix stack has one matrix");
  st.pop_back();
}

void glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { rotate("glRotatef", a, x, y, z); }
void glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) { rotate("glRotated", a, x, y, z); }
void glTranslatef(GLfloat x, GLfloat y, GLfloat z) { translate("glTranslatef", x, y, z); }
void glTranslated(GLdouble x, GLdouble y, GLdouble z) { translate("glTranslated", x, y, z); }
void glScalef(GLfloat x, GLfloat y, GLfloat z) { scale("glScalef", x, y, z); }
void glScaled(GLdouble x, GLdouble y, GLdouble z) { scale("glScaled", x, y, z); }

void glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  FFR_ENTER_OUTSIDE("glOrtho");
  if (l == r || b == t || n == f) return ctx->set_error(GL_INVALID_VALUE, "glOrtho with l = r, b = t or n = f");
  mult_by(ctx, glm::ortho(l, r, b, t, n, f));
}

void glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) {
  FFR_ENTER_OUTSIDE("glFrustum");
  if (n <= 0 || f <= 0 || l == r || b == t || n == f)
    return ctx->set_error(GL_INVALID_VALUE, "glFrustum needs near, far > 0, l != r, b != t, n != f");
  mult_by(ctx, glm::frustum(l, r, b, t, n, f));
}

}  // extern "C"
