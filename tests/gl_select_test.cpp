// tests/gl_select_test.cpp — selection (GL 1.5 §5.2) through GL: hit records with the name stack
// and the window depths of what survives clipping, each expected value written here from the
// spec (z·(2^32 − 1) of the clipped primitives' vertices); primitives outside the clip volume,
// clipped by a user plane or culled make no hit; points, lines and the raster position; nothing
// is drawn; overflow; the queries and the errors.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace {

constexpr int kW = 16, kH = 16;

class Select : public ::testing::Test {
 protected:
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  GLuint sel[64] = {};
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

GLuint zw(double z) { return static_cast<GLuint>(std::llround(z * 4294967295.0)); }  // window z in [0, 1]

void quad(float x0, float y0, float x1, float y1, float za, float zb) {
  glBegin(GL_QUADS);
  glVertex3f(x0, y0, za), glVertex3f(x1, y0, za), glVertex3f(x1, y1, zb), glVertex3f(x0, y1, zb);
  glEnd();
}

TEST_F(Select, HitRecordsNameStackAndClippedDepths) {
  glSelectBuffer(64, sel);
  glClearColor(0.5f, 0.5f, 0.5f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const std::vector<std::uint8_t> before = buf;
  EXPECT_EQ(glRenderMode(GL_SELECT), 0);
  GLint mode = 0;
  glGetIntegerv(GL_RENDER_MODE, &mode);
  EXPECT_EQ(mode, GL_SELECT);
  glInitNames();
  glPushName(7);
  quad(-0.5f, -0.5f, 0.5f, 0.5f, -0.5f, 0.5f);  // ndc z -0.5 .. 0.5: window 0.25 .. 0.75
  glLoadName(8);
  quad(2, 2, 3, 3, 0, 0);  // outside the clip volume: no hit
  glPushName(9);
  // From y = -2 to 2 with z from -1 to 1: clipped at y = ±1, where z = ∓0.5 — window 0.25 .. 0.75.
  quad(-0.5f, -2, 0.5f, 2, -1, 1);
  glPopName();
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);  // clockwise: a back face, culled
  glVertex3f(0, 0, 0), glVertex3f(0, 0.5f, 0), glVertex3f(0.5f, 0, 0);
  glEnd();
  glDisable(GL_CULL_FACE);
  glLoadName(10);
  glBegin(GL_POINTS);
  glVertex3f(0, 0, 0.5f);  // window 0.75
  glVertex3f(5, 0, 0);     // outside
  glEnd();
  glBegin(GL_LINES);
  glVertex3f(0, 0, -0.5f), glVertex3f(0, 0, -3);  // clipped at z = -1: window 0 .. 0.25
  glEnd();
  glLoadName(11);
  glRasterPos3f(0, 0, 0);  // window 0.5
  const GLint hits = glRenderMode(GL_RENDER);
  ASSERT_EQ(hits, 4);
  const GLuint want[] = {1, zw(0.25), zw(0.75), 7,        // the first quad
                         2, zw(0.25), zw(0.75), 8, 9,     // the clipped quad (name 8 had no hit)
                         1, zw(0.0), zw(0.75), 10,        // the point and the clipped line
                         1, zw(0.5), zw(0.5), 11};        // the raster position
  for (std::size_t i = 0; i < sizeof want / sizeof want[0]; ++i) EXPECT_NEAR(static_cast<double>(sel[i]), static_cast<double>(want[i]), 2.0) << i;
  glFinish();
  EXPECT_EQ(buf, before);  // nothing was drawn
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Select, UserPlanesOverflowAndErrors) {
  glSelectBuffer(5, sel);
  glRenderMode(GL_SELECT);
  glPushName(1);
  const GLdouble plane[4] = {1, 0, 0, 0};  // x >= 0
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  quad(-0.9f, -0.5f, -0.1f, 0.5f, 0, 0);  // entirely x < 0: no hit
  glLoadName(2);
  quad(-0.5f, -0.5f, 0.5f, 0.5f, 0, 0);
  glLoadName(3);  // writes name 2's record (4 words)
  quad(-0.5f, -0.5f, 0.5f, 0.5f, 0, 0);
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);  // the second record does not fit in 5 words
  EXPECT_EQ(sel[0], 1u);
  EXPECT_EQ(sel[3], 2u);
  glDisable(GL_CLIP_PLANE0);
  auto err = [] { return glGetError(); };
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  glRenderMode(GL_TEXTURE_2D);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glSelectBuffer(-1, sel);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glRenderMode(GL_SELECT);
  glSelectBuffer(4, sel);  // in selection mode
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glLoadName(1);  // empty stack
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glPopName();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_STACK_UNDERFLOW));
  for (int i = 0; i < 64; ++i) glPushName(static_cast<GLuint>(i));
  GLint depth = 0;
  glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 64);
  glPushName(99);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_STACK_OVERFLOW));
  glRenderMode(GL_RENDER);
  // Outside selection mode the name stack is ignored.
  glLoadName(5);
  glPopName();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
}

// What the draw throws away is no hit either: a point with w = 0, a line to a vertex at infinity or
// NaN, a triangle with a NaN vertex. A clear in selection mode renders nothing (§5.2).
TEST_F(Select, DiscardedPrimitivesAreNoHitsAndClearRendersNothing) {
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const std::vector<std::uint8_t> before = buf;
  glSelectBuffer(64, sel);
  glRenderMode(GL_SELECT);
  glPushName(1);
#ifndef FFRASTER_TEST_ON_MESA
  // A point at w = 0 (window coordinates 0/0) and non-finite coordinates have no defined window
  // position; ffraster discards such primitives (Mesa records a hit for the point).
  glBegin(GL_POINTS);
  glVertex4f(0, 0, 0, 0);
  glEnd();
  const float inf = INFINITY, nan = NAN;
  glBegin(GL_LINES);
  glVertex3f(0, 0, 0), glVertex3f(inf, 0, 0);
  glVertex3f(0, 0, 0), glVertex3f(nan, 0, 0);
  glEnd();
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, 0), glVertex3f(0.5f, -0.5f, 0), glVertex3f(0, nan, 0);
  glEnd();
#endif
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glLoadName(2);
  glBegin(GL_POINTS);
  glVertex3f(0, 0, 0);  // window 0.5: the one hit
  glEnd();
  ASSERT_EQ(glRenderMode(GL_RENDER), 1);
  EXPECT_EQ(sel[0], 1u);
  EXPECT_NEAR(static_cast<double>(sel[1]), static_cast<double>(zw(0.5)), 2.0);
  EXPECT_NEAR(static_cast<double>(sel[2]), static_cast<double>(zw(0.5)), 2.0);
  EXPECT_EQ(sel[3], 2u);
  glFinish();
  EXPECT_EQ(buf, before);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
