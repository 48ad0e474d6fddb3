// gl/api_eval.cpp — evaluators (GL 1.5 §5.1): glMap1/2, glGetMap, glEvalCoord, glMapGrid,
// glEvalMesh, glEvalPoint. The polynomials are raster's (raster/evaluators.h); an evaluated
// point becomes the glColor, glIndex, glNormal, glTexCoord and glVertex calls of the enabled
// maps, made through the entry points with the current values kept as they were (Mesa does the
// same: evaluation does not change them).
// In: the calls. Out: the maps (Context::map1/map2), and the vertices of the primitive being built.
#include <cstring>

#include "gl/api.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

constexpr int kColor4 = 0, kIndex = 1, kNormal = 2, kTex1 = 3, kTex4 = 6, kVertex3 = 7, kVertex4 = 8;

int map_index(GLenum target, GLenum first) {
  return target >= first && target <= first + 8 ? static_cast<int>(target - first) : -1;
}

// The enabled maps' values as their commands, the current values restored afterwards.
void emit(Context* ctx, const std::array<bool, 9>& on, const std::array<std::array<double, 4>, 9>& value,
          const std::array<double, 3>* auto_normal) {
  const glm::vec4 color = ctx->current_color;
  const glm::vec3 normal = ctx->current_normal;
  const glm::vec4 tc = ctx->s.units[0].current_texcoord;
  const float index = ctx->current_index;
  const std::uint64_t call = ctx->call_count;  // the calls below are this one's
  auto f = [&](int m, int c) { return static_cast<float>(value[static_cast<std::size_t>(m)][static_cast<std::size_t>(c)]); };
  if (on[kColor4]) glColor4f(f(kColor4, 0), f(kColor4, 1), f(kColor4, 2), f(kColor4, 3));
  if (on[kIndex]) glIndexf(f(kIndex, 0));
  if (auto_normal) {
    glNormal3f(static_cast<float>((*auto_normal)[0]), static_cast<float>((*auto_normal)[1]), static_cast<float>((*auto_normal)[2]));
  } else if (on[kNormal]) {
    glNormal3f(f(kNormal, 0), f(kNormal, 1), f(kNormal, 2));
  }
  // The texture coordinate map of most components that is enabled (§5.1).
  for (int m = kTex4; m >= kTex1; --m) {
    if (!on[m]) continue;
    glMultiTexCoord4f(GL_TEXTURE0, f(m, 0), m >= kTex1 + 1 ? f(m, 1) : 0.0f, m >= kTex1 + 2 ? f(m, 2) : 0.0f,
                      m == kTex4 ? f(m, 3) : 1.0f);
    break;
  }
  if (on[kVertex4]) glVertex4f(f(kVertex4, 0), f(kVertex4, 1), f(kVertex4, 2), f(kVertex4, 3));
  else if (on[kVertex3]) glVertex3f(f(kVertex3, 0), f(kVertex3, 1), f(kVertex3, 2));
  ctx->call_count = call;
  ctx->current_color = color;
  ctx->current_normal = normal;
  ctx->s.units[0].current_texcoord = tc;
  ctx->current_index = index;
  if (ctx->s.light.color_material) ctx->track_color_material();
}

void eval1(Context* ctx, double u) {
  std::array<std::array<double, 4>, 9> value{};
  for (int m = 0; m < 9; ++m)
    if (ctx->s.map1_on[m]) evaluate(ctx->map1[m], u, value[m].data());
  emit(ctx, ctx->s.map1_on, value, nullptr);
}

void eval2(Context* ctx, double u, double v) {
  std::array<std::array<double, 4>, 9> value{};
  std::array<double, 3> n{};
  bool normal = false;
  for (int m = 0; m < 9; ++m) {
    if (!ctx->s.map2_on[m]) continue;
    const bool vertex = m == kVertex4 || (m == kVertex3 && !ctx->s.map2_on[kVertex4]);
    if (vertex && ctx->s.auto_normal) {
      double du[4], dv[4];
      evaluate(ctx->map2[m], u, v, value[m].data(), du, dv);
      n = auto_normal(ctx->map2[m].k, value[m].data(), du, dv);
      normal = true;
    } else {
      evaluate(ctx->map2[m], u, v, value[m].data());
    }
  }
  emit(ctx, ctx->s.map2_on, value, normal ? &n : nullptr);
}

// glMap1's checks and the copy of its points; T float or double.
template <class T>
void map1(Context* ctx, GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
  const int m = map_index(target, GL_MAP1_COLOR_4);
  if (m < 0) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a MAP1 target");
  const int k = kMapComponents[m];
  if (!(u1 != u2)) return ctx->set_error(GL_INVALID_VALUE, "u1 = u2");
  if (stride < k) return ctx->set_error(GL_INVALID_VALUE, "stride below the map's components");
  if (order < 1 || order > kMaxEvalOrder) return ctx->set_error(GL_INVALID_VALUE, "order outside [1, GL_MAX_EVAL_ORDER]");
  if (ctx->s.active_unit != 0) return ctx->set_error(GL_INVALID_OPERATION, "the active texture unit is not GL_TEXTURE0");
  if (!points) return ctx->set_error(GL_INVALID_VALUE, "points is NULL");
  Map1 map;
  map.order = order, map.k = k, map.u1 = u1, map.u2 = u2;
  map.points.resize(static_cast<std::size_t>(order * k));
  for (int i = 0; i < order; ++i)
    for (int c = 0; c < k; ++c) map.points[static_cast<std::size_t>(i * k + c)] = points[static_cast<std::size_t>(i) * stride + c];
  ctx->map1[m] = std::move(map);
}

template <class T>
void map2(Context* ctx, GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2, GLint vstride, GLint vorder,
          const T* points) {
  const int m = map_index(target, GL_MAP2_COLOR_4);
  if (m < 0) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a MAP2 target");
  const int k = kMapComponents[m];
  if (!(u1 != u2) || !(v1 != v2)) return ctx->set_error(GL_INVALID_VALUE, "u1 = u2 or v1 = v2");
  if (ustride < k || vstride < k) return ctx->set_error(GL_INVALID_VALUE, "a stride below the map's components");
  if (uorder < 1 || uorder > kMaxEvalOrder || vorder < 1 || vorder > kMaxEvalOrder)
    return ctx->set_error(GL_INVALID_VALUE, "an order outside [1, GL_MAX_EVAL_ORDER]");
  if (ctx->s.active_unit != 0) return ctx->set_error(GL_INVALID_OPERATION, "the active texture unit is not GL_TEXTURE0");
  if (!points) return ctx->set_error(GL_INVALID_VALUE, "points is NULL");
  Map2 map;
  map.uorder = uorder, map.vorder = vorder, map.k = k, map.u1 = u1, map.u2 = u2, map.v1 = v1, map.v2 = v2;
  map.points.resize(static_cast<std::size_t>(uorder * vorder * k));
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j)
      for (int c = 0; c < k; ++c)
        map.points[static_cast<std::size_t>((i * vorder + j) * k + c)] =
            points[static_cast<std::size_t>(i) * ustride + static_cast<std::size_t>(j) * vstride + c];
  ctx->map2[m] = std::move(map);
}

// glGetMap: COEFF (every control point, u-major for MAP2), ORDER, DOMAIN.
template <class T>
void get_map(Context* ctx, GLenum target, GLenum query, T* v) {
  const int m1 = map_index(target, GL_MAP1_COLOR_4), m2 = map_index(target, GL_MAP2_COLOR_4);
  if (m1 < 0 && m2 < 0) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a map target");
  if (query != GL_COEFF && query != GL_ORDER && query != GL_DOMAIN)
    return ctx->set_error(GL_INVALID_ENUM, token_name(query) + " is not COEFF, ORDER or DOMAIN");
  if (!v) return ctx->set_error(GL_INVALID_VALUE, "v is NULL");
  auto put = [&](std::size_t i, double x) {
    if constexpr (std::is_integral_v<T>) v[i] = static_cast<T>(std::lround(std::clamp(x, -2147483648.0, 2147483647.0)));
    else v[i] = static_cast<T>(x);
  };
  if (m1 >= 0) {
    const Map1& m = ctx->map1[m1];
    if (query == GL_COEFF)
      for (std::size_t i = 0; i < m.points.size(); ++i) put(i, m.points[i]);
    else if (query == GL_ORDER) put(0, m.order);
    else put(0, m.u1), put(1, m.u2);
    return;
  }
  const Map2& m = ctx->map2[m2];
  if (query == GL_COEFF)
    for (std::size_t i = 0; i < m.points.size(); ++i) put(i, m.points[i]);
  else if (query == GL_ORDER) put(0, m.uorder), put(1, m.vorder);
  else put(0, m.u1), put(1, m.u2), put(2, m.v1), put(3, m.v2);
}

// The grid's parameter i of n (GL 1.5 §5.1: u1 + i·(u2 − u1)/n).
double grid1(const ServerState& s, long long i) { return grid_value(s.grid1_u1, s.grid1_u2, s.grid1_n, i); }
double grid2u(const ServerState& s, long long i) { return grid_value(s.grid2_u1, s.grid2_u2, s.grid2_un, i); }
double grid2v(const ServerState& s, long long j) { return grid_value(s.grid2_v1, s.grid2_v2, s.grid2_vn, j); }

// The mesh's mode: POINT, LINE or (2D) FILL.
bool mesh_mode(Context* ctx, GLenum mode, bool fill_allowed) {
  if (mode == GL_POINT || mode == GL_LINE || (fill_allowed && mode == GL_FILL)) return true;
  ctx->set_error(GL_INVALID_ENUM, token_name(mode) + " is not a mesh mode");
  return false;
}

}  // namespace

extern "C" {

void glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  FFR_ENTER_OUTSIDE(glMap1f, target, u1, u2, stride, order, points);
  map1(ctx, target, u1, u2, stride, order, points);
}
void glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points) {
  FFR_ENTER_OUTSIDE(glMap1d, target, u1, u2, stride, order, points);
  map1(ctx, target, u1, u2, stride, order, points);
}
void glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2, GLint vstride, GLint vorder,
             const GLfloat* points) {
  FFR_ENTER_OUTSIDE(glMap2f, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
  map2(ctx, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
void glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1, GLdouble v2, GLint vstride,
             GLint vorder, const GLdouble* points) {
  FFR_ENTER_OUTSIDE(glMap2d, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
  map2(ctx, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

void glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
  FFR_ENTER_OUTSIDE(glGetMapdv, target, query, v);
  get_map(ctx, target, query, v);
}
void glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
  FFR_ENTER_OUTSIDE(glGetMapfv, target, query, v);
  get_map(ctx, target, query, v);
}
void glGetMapiv(GLenum target, GLenum query, GLint* v) {
  FFR_ENTER_OUTSIDE(glGetMapiv, target, query, v);
  get_map(ctx, target, query, v);
}

void glEvalCoord1d(GLdouble u) {
  FFR_ENTER(glEvalCoord1d, u);
  eval1(ctx, u);
}
void glEvalCoord1f(GLfloat u) {
  FFR_ENTER(glEvalCoord1f, u);
  eval1(ctx, u);
}
void glEvalCoord1dv(const GLdouble* u) {
  FFR_ENTER(glEvalCoord1dv, u);
  eval1(ctx, u[0]);
}
void glEvalCoord1fv(const GLfloat* u) {
  FFR_ENTER(glEvalCoord1fv, u);
  eval1(ctx, u[0]);
}
void glEvalCoord2d(GLdouble u, GLdouble v) {
  FFR_ENTER(glEvalCoord2d, u, v);
  eval2(ctx, u, v);
}
void glEvalCoord2f(GLfloat u, GLfloat v) {
  FFR_ENTER(glEvalCoord2f, u, v);
  eval2(ctx, u, v);
}
void glEvalCoord2dv(const GLdouble* u) {
  FFR_ENTER(glEvalCoord2dv, u);
  eval2(ctx, u[0], u[1]);
}
void glEvalCoord2fv(const GLfloat* u) {
  FFR_ENTER(glEvalCoord2fv, u);
  eval2(ctx, u[0], u[1]);
}

void glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) {
  FFR_ENTER_OUTSIDE(glMapGrid1d, un, u1, u2);
  if (un <= 0) return ctx->set_error(GL_INVALID_VALUE, "un <= 0");
  ctx->s.grid1_n = un, ctx->s.grid1_u1 = u1, ctx->s.grid1_u2 = u2;
}
void glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
  FFR_ENTER_OUTSIDE(glMapGrid1f, un, u1, u2);
  if (un <= 0) return ctx->set_error(GL_INVALID_VALUE, "un <= 0");
  ctx->s.grid1_n = un, ctx->s.grid1_u1 = u1, ctx->s.grid1_u2 = u2;
}
void glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  FFR_ENTER_OUTSIDE(glMapGrid2d, un, u1, u2, vn, v1, v2);
  if (un <= 0 || vn <= 0) return ctx->set_error(GL_INVALID_VALUE, "un or vn <= 0");
  ServerState& s = ctx->s;
  s.grid2_un = un, s.grid2_u1 = u1, s.grid2_u2 = u2, s.grid2_vn = vn, s.grid2_v1 = v1, s.grid2_v2 = v2;
}
void glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  FFR_ENTER_OUTSIDE(glMapGrid2f, un, u1, u2, vn, v1, v2);
  if (un <= 0 || vn <= 0) return ctx->set_error(GL_INVALID_VALUE, "un or vn <= 0");
  ServerState& s = ctx->s;
  s.grid2_un = un, s.grid2_u1 = u1, s.grid2_u2 = u2, s.grid2_vn = vn, s.grid2_v1 = v1, s.grid2_v2 = v2;
}

void glEvalPoint1(GLint i) {
  FFR_ENTER(glEvalPoint1, i);
  eval1(ctx, grid1(ctx->s, i));
}
void glEvalPoint2(GLint i, GLint j) {
  FFR_ENTER(glEvalPoint2, i, j);
  eval2(ctx, grid2u(ctx->s, i), grid2v(ctx->s, j));
}

// §5.1's equivalents: POINT as points, LINE as one strip (and for 2D one per row and column),
// FILL (2D) as a quad strip per pair of rows.
void glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  FFR_ENTER_OUTSIDE(glEvalMesh1, mode, i1, i2);
  if (!mesh_mode(ctx, mode, false)) return;
  const std::uint64_t call = ctx->call_count;
  glBegin(mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
  ctx->begin_call = call;
  for (long long i = i1; i <= i2; ++i) eval1(ctx, grid1(ctx->s, i));
  glEnd();
  ctx->call_count = call;
}

void glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  FFR_ENTER_OUTSIDE(glEvalMesh2, mode, i1, i2, j1, j2);
  if (!mesh_mode(ctx, mode, true)) return;
  const ServerState& s = ctx->s;
  const std::uint64_t call = ctx->call_count;
  auto begin = [&](GLenum prim) {
    glBegin(prim);
    ctx->begin_call = call;
  };
  if (mode == GL_POINT) {
    begin(GL_POINTS);
    for (long long j = j1; j <= j2; ++j)
      for (long long i = i1; i <= i2; ++i) eval2(ctx, grid2u(s, i), grid2v(s, j));
    glEnd();
  } else if (mode == GL_LINE) {
    for (long long j = j1; j <= j2; ++j) {
      begin(GL_LINE_STRIP);
      for (long long i = i1; i <= i2; ++i) eval2(ctx, grid2u(s, i), grid2v(s, j));
      glEnd();
    }
    for (long long i = i1; i <= i2; ++i) {
      begin(GL_LINE_STRIP);
      for (long long j = j1; j <= j2; ++j) eval2(ctx, grid2u(s, i), grid2v(s, j));
      glEnd();
    }
  } else {
    for (long long j = j1; j < j2; ++j) {
      begin(GL_QUAD_STRIP);
      for (long long i = i1; i <= i2; ++i) {
        eval2(ctx, grid2u(s, i), grid2v(s, j));
        eval2(ctx, grid2u(s, i), grid2v(s, j + 1));
      }
      glEnd();
    }
  }
  ctx->call_count = call;
}

}  // extern "C"
