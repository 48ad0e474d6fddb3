// tests/gl_eval_test.cpp — evaluators through GL (GL 1.5 §5.1): glEvalMesh1/2 in every mode,
// glEvalPoint and glEvalCoord give the same bytes as the primitives §5.1 says they stand for,
// drawn here with glBegin/glVertex from raster's evaluate() of the same maps (colour, normal with
// lighting and AUTO_NORMAL, texture coordinates, rational VERTEX_4); the current values are not
// changed by evaluation; glGetMap returns the control points, order and domain; display lists
// hold maps and meshes; the grid queries, GL_EVAL_BIT and the errors.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "raster/evaluators.h"

namespace {

using namespace ffr;

constexpr int kW = 48, kH = 40;

class Eval : public ::testing::Test {
 protected:
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    glDisable(GL_DITHER);
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  std::vector<std::uint8_t> frame(const std::function<void()>& draw) {
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw();
    glFinish();
    return buf;
  }
};

// A bicubic patch over [0, 1]², z bulging, with a colour map and texture coordinates.
struct Patch {
  std::vector<float> vertex, color, texcoord;
  Map2 v, c, t;
  Patch() {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<float> jitter(-0.08f, 0.08f), unit(0, 1);
    v.uorder = v.vorder = 4, v.k = 3;
    c.uorder = c.vorder = 4, c.k = 4;
    t.uorder = t.vorder = 2, t.k = 2;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const float x = -0.9f + 0.6f * static_cast<float>(i) + jitter(rng), y = -0.9f + 0.6f * static_cast<float>(j) + jitter(rng), z = (i == 1 || i == 2) && (j == 1 || j == 2) ? 0.6f : -0.2f;
        vertex.insert(vertex.end(), {x, y, z});
        color.insert(color.end(), {unit(rng), unit(rng), unit(rng), 1});
      }
    texcoord = {0, 0, 0, 2, 2, 0, 2, 2};
    for (float f : vertex) v.points.push_back(f);
    for (float f : color) c.points.push_back(f);
    for (float f : texcoord) t.points.push_back(f);
  }
  void load() const {
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, vertex.data());  // point (i, j) at i·12 + j·3
    glMap2f(GL_MAP2_COLOR_4, 0, 1, 16, 4, 0, 1, 4, 4, color.data());
    glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 4, 2, 0, 1, 2, 2, texcoord.data());
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_MAP2_TEXTURE_COORD_2);
  }
  // The calls one EvalCoord2 at (u, v) stands for, from raster's evaluation.
  void point(double u, double w, bool lit) const {
    double p[3], du[3], dv[3], col[4], tc[2];
    evaluate(v, u, w, p, du, dv);
    evaluate(c, u, w, col);
    evaluate(t, u, w, tc);
    glColor4f(static_cast<float>(col[0]), static_cast<float>(col[1]), static_cast<float>(col[2]), static_cast<float>(col[3]));
    if (lit) {
      const auto n = auto_normal(3, p, du, dv);
      glNormal3f(static_cast<float>(n[0]), static_cast<float>(n[1]), static_cast<float>(n[2]));
    }
    glMultiTexCoord4f(GL_TEXTURE0, static_cast<float>(tc[0]), static_cast<float>(tc[1]), 0, 1);
    glVertex3f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
  }
};

void lit_state(bool lit) {
  glEnable(GL_DEPTH_TEST);
  if (!lit) return;
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  const GLfloat pos[4] = {0.3f, 0.4f, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
}

TEST_F(Eval, MeshesAreThePrimitivesTheyStandFor) {
  const Patch patch;
  for (const bool lit : {false, true})
    for (const GLenum mode : {GL_FILL, GL_LINE, GL_POINT}) {
      const int un = 7, vn = 5, i1 = 1, i2 = 6, j1 = 0, j2 = 5;
      const auto evaluated = frame([&] {
        lit_state(lit);
        if (lit) glEnable(GL_AUTO_NORMAL);
        patch.load();
        glMapGrid2f(un, 0.0f, 1.0f, vn, 0.0f, 1.0f);
        glEvalMesh2(mode, i1, i2, j1, j2);
        glDisable(GL_AUTO_NORMAL);
        glDisable(GL_MAP2_VERTEX_3);
      });
      const auto explicit_ = frame([&] {
        lit_state(lit);
        auto u = [&](int i) { return grid_value(0.0, 1.0, un, i); };
        auto w = [&](int j) { return grid_value(0.0, 1.0, vn, j); };
        if (mode == GL_FILL) {
          for (int j = j1; j < j2; ++j) {
            glBegin(GL_QUAD_STRIP);
            for (int i = i1; i <= i2; ++i) patch.point(u(i), w(j), lit), patch.point(u(i), w(j + 1), lit);
            glEnd();
          }
        } else if (mode == GL_LINE) {
          for (int j = j1; j <= j2; ++j) {
            glBegin(GL_LINE_STRIP);
            for (int i = i1; i <= i2; ++i) patch.point(u(i), w(j), lit);
            glEnd();
          }
          for (int i = i1; i <= i2; ++i) {
            glBegin(GL_LINE_STRIP);
            for (int j = j1; j <= j2; ++j) patch.point(u(i), w(j), lit);
            glEnd();
          }
        } else {
          glBegin(GL_POINTS);
          for (int j = j1; j <= j2; ++j)
            for (int i = i1; i <= i2; ++i) patch.point(u(i), w(j), lit);
          glEnd();
        }
      });
      EXPECT_EQ(evaluated, explicit_) << "mode " << mode << (lit ? " lit" : "");
      int drawn = 0;
      for (std::size_t i = 0; i < evaluated.size(); i += 4) drawn += evaluated[i] != 25 || evaluated[i + 1] != 25;
      EXPECT_GT(drawn, 20);
      glDisable(GL_LIGHTING);
      glDisable(GL_COLOR_MATERIAL);
    }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Eval, OneDimensionRationalVerticesAndPoints) {
  // A rational quadratic (VERTEX_4) arc with a colour ramp, as a line strip and as points.
  const GLfloat arc[12] = {-0.8f, -0.6f, 0, 1, 0, 0.9f * 0.7071f, 0, 0.7071f, 0.8f, -0.6f, 0, 1};
  const GLfloat ramp[8] = {1, 0, 0, 1, 0, 0, 1, 1};
  Map1 v, c;
  v.order = 3, v.k = 4, v.u1 = 2, v.u2 = 4;
  c.order = 2, c.k = 4, c.u1 = 2, c.u2 = 4;
  for (float f : arc) v.points.push_back(f);
  for (float f : ramp) c.points.push_back(f);
  auto emit = [&](double u) {
    double p[4], col[4];
    evaluate(v, u, p);
    evaluate(c, u, col);
    glColor4f(static_cast<float>(col[0]), static_cast<float>(col[1]), static_cast<float>(col[2]), static_cast<float>(col[3]));
    glVertex4f(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]), static_cast<float>(p[3]));
  };
  auto load = [&] {
    glMap1f(GL_MAP1_VERTEX_4, 2, 4, 4, 3, arc);
    glMap1f(GL_MAP1_COLOR_4, 2, 4, 4, 2, ramp);
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_COLOR_4);
  };
  const auto mesh = frame([&] {
    load();
    glMapGrid1f(16, 2, 4);
    glEvalMesh1(GL_LINE, 0, 16);
    glPointSize(3);
    glBegin(GL_POINTS);
    glEvalPoint1(3);
    glEvalCoord1f(3.5f);
    glEnd();
  });
  const auto direct = frame([&] {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 16; ++i) emit(grid_value(2, 4, 16, i));
    glEnd();
    glBegin(GL_POINTS);
    emit(grid_value(2, 4, 16, 3));
    emit(3.5);
    glEnd();
  });
  EXPECT_EQ(mesh, direct);
  // Evaluation does not change the current values.
  glColor4f(0.25f, 0.5f, 0.75f, 1);
  glNormal3f(0, 1, 0);
  glEvalCoord1f(3);
  GLfloat cur[4];
  glGetFloatv(GL_CURRENT_COLOR, cur);
  EXPECT_EQ(cur[0], 0.25f);
  EXPECT_EQ(cur[2], 0.75f);
  // A display list holding the maps and the mesh draws the same bytes after the maps change.
  glNewList(1, GL_COMPILE);
  load();
  glMapGrid1f(16, 2, 4);
  glEvalMesh1(GL_LINE, 0, 16);
  glEndList();
  const GLfloat other[12] = {};
  glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 3, other);
  const auto listed = frame([&] { glCallList(1); });
  glPointSize(1);
  const auto line_only = frame([&] {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i <= 16; ++i) emit(grid_value(2, 4, 16, i));
    glEnd();
  });
  EXPECT_EQ(listed, line_only);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Eval, GetMapGridStateAndErrors) {
  const GLdouble pts[2 * 3 * 3] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18};
  glMap2d(GL_MAP2_NORMAL, -1, 1, 9, 2, 0, 2, 3, 3, pts);  // (i, j) at 9i + 3j
  GLint order[2] = {};
  glGetMapiv(GL_MAP2_NORMAL, GL_ORDER, order);
  EXPECT_EQ(order[0], 2);
  EXPECT_EQ(order[1], 3);
  GLdouble dom[4] = {};
  glGetMapdv(GL_MAP2_NORMAL, GL_DOMAIN, dom);
  EXPECT_EQ(dom[0], -1.0);
  EXPECT_EQ(dom[3], 2.0);
  GLfloat coeff[18] = {};
  glGetMapfv(GL_MAP2_NORMAL, GL_COEFF, coeff);
  for (int i = 0; i < 18; ++i) EXPECT_EQ(coeff[i], static_cast<float>(i + 1));
  GLfloat def[4] = {};
  glGetMapfv(GL_MAP1_VERTEX_4, GL_COEFF, def);  // the initial map: one point, (0, 0, 0, 1)
  EXPECT_EQ(def[3], 1.0f);
  glMapGrid2f(3, 0, 1, 5, -1, 1);
  GLint seg[2] = {};
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, seg);
  EXPECT_EQ(seg[0], 3);
  EXPECT_EQ(seg[1], 5);
  glPushAttrib(GL_EVAL_BIT);
  glEnable(GL_MAP2_NORMAL);
  glEnable(GL_AUTO_NORMAL);
  glMapGrid2f(9, 0, 1, 9, 0, 1);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_MAP2_NORMAL));
  EXPECT_FALSE(glIsEnabled(GL_AUTO_NORMAL));
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, seg);
  EXPECT_EQ(seg[0], 3);
  GLint max_order = 0;
  glGetIntegerv(GL_MAX_EVAL_ORDER, &max_order);
  EXPECT_GE(max_order, 8);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  auto err = [] { return glGetError(); };
  const GLfloat p[8] = {};
  glMap1f(GL_TEXTURE_2D, 0, 1, 4, 2, p);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, p);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, p);  // stride below 3
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, p);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, max_order + 1, p);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glActiveTexture(GL_TEXTURE1);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, p);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glActiveTexture(GL_TEXTURE0);
  glMapGrid1f(0, 0, 1);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glEvalMesh1(GL_FILL, 0, 1);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glEvalMesh2(GL_TRIANGLES, 0, 1, 0, 1);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetMapiv(GL_MAP1_VERTEX_3, GL_TEXTURE_2D, order);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glBegin(GL_POINTS);
  glEvalMesh1(GL_POINT, 0, 1);
  glEnd();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

}  // namespace
