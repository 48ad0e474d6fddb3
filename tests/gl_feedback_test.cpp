// tests/gl_feedback_test.cpp — feedback (GL 1.5 §5.3) through GL: the tokens and the values of
// each feedback type (table 5.2), points, independent lines and strips with their reset tokens,
// polygons clipped to the view volume with their attributes interpolated, culling, polygon modes
// with edge flags, flat shading, lighting, unit 0's coordinates after texgen and the texture
// matrix with the unit off, the pixel tokens with the raster position, glPassThrough (also
// from a display list), overflow, the queries and the errors; nothing is drawn. Every expected
// value is written here from the spec's formulas (window x = x_ndc·w/2 + w/2 and so on). Built
// against Mesa's libOSMesa, the tests of flat shading, clipped polygons, reset tokens, polygon
// modes and generated coordinates fail: llvmpipe reports those otherwise (gl/README.md).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

constexpr int kW = 16, kH = 16;

class Feedback : public ::testing::Test {
 protected:
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  std::vector<GLfloat> fb = std::vector<GLfloat>(512, -1.0f);
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    // Window coordinates equal object x, y; window z = (1 − z)/2.
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, kW, 0, kH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  // Runs `draw` in feedback mode with `type`; returns the values written.
  template <class F>
  std::vector<GLfloat> run(GLenum type, F draw) {
    std::fill(fb.begin(), fb.end(), -1.0f);
    glFeedbackBuffer(static_cast<GLsizei>(fb.size()), type, fb.data());
    EXPECT_EQ(glRenderMode(GL_FEEDBACK), 0);
    draw();
    const GLint n = glRenderMode(GL_RENDER);
    EXPECT_GE(n, 0);
    return {fb.begin(), fb.begin() + std::max(n, 0)};
  }
};

void expect_values(const std::vector<GLfloat>& got, const std::vector<GLfloat>& want, float tolerance = 1e-5f) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], tolerance) << "value " << i;
}

constexpr GLfloat kPolygon = GL_POLYGON_TOKEN, kPoint = GL_POINT_TOKEN, kLine = GL_LINE_TOKEN, kReset = GL_LINE_RESET_TOKEN;

const GLfloat kPos[] = {1, 2, 0.4f, 1, 3, 4, 0.6f, 1, 5, 6, 0.8f, 1};
const GLfloat kCol[] = {0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f, 0.07f, 0.08f, 0.09f, 0.10f, 0.11f, 0.12f};
const GLfloat kTex[] = {101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112};

void arrays() {
  glVertexPointer(4, GL_FLOAT, 0, kPos);
  glColorPointer(4, GL_FLOAT, 0, kCol);
  glTexCoordPointer(4, GL_FLOAT, 0, kTex);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
}

// Table 5.2: each type's values per vertex; the texture coordinates as given (unit 0 off, q not
// divided out), z = (1 − z)/2, w the clip w.
TEST_F(Feedback, EachTypeReportsItsValues) {
  arrays();
  auto draw = [] { glDrawArrays(GL_TRIANGLES, 0, 3); };
  expect_values(run(GL_2D, draw), {kPolygon, 3, 1, 2, 3, 4, 5, 6});
  expect_values(run(GL_3D, draw), {kPolygon, 3, 1, 2, 0.3f, 3, 4, 0.2f, 5, 6, 0.1f});
  expect_values(run(GL_3D_COLOR, draw),
                {kPolygon, 3, 1, 2, 0.3f, 0.01f, 0.02f, 0.03f, 0.04f, 3, 4, 0.2f, 0.05f, 0.06f, 0.07f, 0.08f, 5, 6, 0.1f, 0.09f, 0.10f, 0.11f, 0.12f});
  expect_values(run(GL_3D_COLOR_TEXTURE, draw), {kPolygon, 3, 1, 2, 0.3f, 0.01f, 0.02f, 0.03f, 0.04f, 101, 102, 103, 104,
                                                 3,        4, 0.2f, 0.05f, 0.06f, 0.07f, 0.08f, 105, 106, 107, 108,
                                                 5,        6, 0.1f, 0.09f, 0.10f, 0.11f, 0.12f, 109, 110, 111, 112});
  expect_values(run(GL_4D_COLOR_TEXTURE, draw), {kPolygon, 3, 1, 2, 0.3f, 1, 0.01f, 0.02f, 0.03f, 0.04f, 101, 102, 103, 104,
                                                 3,        4, 0.2f, 1, 0.05f, 0.06f, 0.07f, 0.08f, 105, 106, 107, 108,
                                                 5,        6, 0.1f, 1, 0.09f, 0.10f, 0.11f, 0.12f, 109, 110, 111, 112});
  // Flat shading: every vertex takes the provoking (last) vertex's colour.
  glShadeModel(GL_FLAT);
  expect_values(run(GL_3D_COLOR, draw),
                {kPolygon, 3, 1, 2, 0.3f, 0.09f, 0.10f, 0.11f, 0.12f, 3, 4, 0.2f, 0.09f, 0.10f, 0.11f, 0.12f, 5, 6, 0.1f, 0.09f, 0.10f, 0.11f, 0.12f});
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Points, independent lines (each restarts the stipple: reset tokens), a strip (one reset, then
// line tokens) and a loop, whose closing segment continues the strip.
TEST_F(Feedback, PointsLinesStripsAndLoops) {
  const std::vector<GLfloat> got = run(GL_2D, [] {
    glBegin(GL_POINTS);
    glVertex2f(1, 1), glVertex2f(20, 1), glVertex2f(2, 3);  // the second is outside the view volume
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(1, 1), glVertex2f(2, 2), glVertex2f(3, 3), glVertex2f(4, 4);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glVertex2f(1, 1), glVertex2f(2, 1), glVertex2f(2, 2);
    glEnd();
    glBegin(GL_LINE_LOOP);
    glVertex2f(5, 5), glVertex2f(6, 5), glVertex2f(6, 6);
    glEnd();
  });
  expect_values(got, {kPoint, 1, 1, kPoint, 2, 3,                                 //
                      kReset, 1, 1, 2, 2, kReset, 3, 3, 4, 4,                     //
                      kReset, 1, 1, 2, 1, kLine, 2, 1, 2, 2,                      //
                      kReset, 5, 5, 6, 5, kLine, 6, 5, 6, 6, kLine, 6, 6, 5, 5});
}

// A triangle across the right edge of the view volume is clipped there: its record holds the
// clipped polygon, the new vertices' colours interpolated along the cut edges.
TEST_F(Feedback, PolygonsAreClippedToTheViewVolume) {
  const std::vector<GLfloat> got = run(GL_3D_COLOR, [] {
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1), glVertex2f(8, 2);
    glColor4f(0, 1, 0, 1), glVertex2f(24, 2);  // x = 24: outside (the volume ends at 16)
    glColor4f(0, 0, 1, 1), glVertex2f(8, 10);
    glEnd();
  });
  // Edge 8,2 -> 24,2 leaves at x = 16 (t = 1/2); edge 24,2 -> 8,10 enters at x = 16 (t = 1/2 from
  // the inside end), y = 6.
  expect_values(got, {kPolygon, 4,                        //
                      8,        2, 0.5f, 1,   0,   0, 1,  //
                      16,       2, 0.5f, 0.5f, 0.5f, 0, 1,  //
                      16,       6, 0.5f, 0, 0.5f, 0.5f, 1,  //
                      8,        10, 0.5f, 0, 0,   1, 1});
}

// Culling drops a back face; polygon mode LINE reports the boundary edges as lines (the quad's
// diagonal is none; a flag set off drops its edge), POINT the vertices starting one.
TEST_F(Feedback, CullingAndPolygonModes) {
  auto clockwise = [] {
    glBegin(GL_TRIANGLES);
    glVertex2f(1, 1), glVertex2f(1, 3), glVertex2f(3, 1);
    glEnd();
  };
  glEnable(GL_CULL_FACE);
  EXPECT_TRUE(run(GL_2D, clockwise).empty());
  glDisable(GL_CULL_FACE);
  expect_values(run(GL_2D, clockwise), {kPolygon, 3, 1, 1, 1, 3, 3, 1});
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  auto quad = [] {
    glBegin(GL_QUADS);
    glVertex2f(1, 1), glVertex2f(3, 1), glVertex2f(3, 3);
    glEdgeFlag(GL_FALSE);
    glVertex2f(1, 3);  // the edge from here back to the first vertex is no boundary
    glEdgeFlag(GL_TRUE);
    glEnd();
  };
  // The quad reaches raster as two triangles, (1,1) (3,1) (1,3) and (3,1) (3,3) (1,3), and the
  // outline's stipple restarts with each (GL: with the polygon; gl/README.md).
  expect_values(run(GL_2D, quad), {kReset, 1, 1, 3, 1, kReset, 3, 1, 3, 3, kLine, 3, 3, 1, 3});
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  expect_values(run(GL_2D, quad), {kPoint, 1, 1, kPoint, 3, 1, kPoint, 3, 3});
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Lit colours (here emission + global ambient × material ambient, no light on) and unit 0's
// coordinates generated and transformed while the unit is off.
TEST_F(Feedback, LitColoursAndGeneratedTextureCoordinates) {
  glEnable(GL_LIGHTING);
  const GLfloat emission[] = {0.25f, 0, 0, 1}, ambient[] = {0.5f, 0.5f, 0.5f, 0.75f}, global[] = {0.5f, 1, 0.25f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, emission);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global);
  const GLfloat plane_s[] = {1, 0, 0, 0}, plane_t[] = {0, 0.5f, 0, 1};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, plane_t);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0, 0, 2);  // r = 0 + 2·q
  glMatrixMode(GL_MODELVIEW);
  glTexCoord4f(0, 0, 0, 1);
  const std::vector<GLfloat> got = run(GL_3D_COLOR_TEXTURE, [] {
    glBegin(GL_POINTS);
    glVertex2f(4, 6);
    glEnd();
  });
  // Diffuse alpha (GL's default 1) is the lit alpha; r, g, b = emission + global·ambient.
  expect_values(got, {kPoint, 4, 6, 0.5f, 0.25f + 0.25f, 0.5f, 0.125f, 1, 4, 4, 2, 1});
}

// glBitmap, glDrawPixels and glCopyPixels report their token and the raster position (its
// colour and unit 0's coordinates); the bitmap still moves it; glPassThrough, also from a
// display list; nothing is drawn, not even by a clear.
TEST_F(Feedback, PixelTokensPassThroughAndNothingDrawn) {
  glClearColor(0.25f, 0.5f, 0.75f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const std::vector<std::uint8_t> before = buf;
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPassThrough(7.5f);
  glEndList();
  glPassThrough(1);  // not in feedback mode: nothing
  const GLubyte bits[4] = {0xff, 0, 0, 0};
  const GLubyte pixel[4] = {1, 2, 3, 4};
  const std::vector<GLfloat> got = run(GL_3D_COLOR_TEXTURE, [&] {
    glColor4f(0.5f, 0.25f, 1, 1);
    glTexCoord4f(1, 2, 3, 4);
    glRasterPos3f(2, 3, 0.5f);  // window z (1 − 0.5)/2
    glBitmap(8, 1, 0, 0, 4, 1, bits);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    glPassThrough(3);
    glCallList(list);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  });
  expect_values(got, {GL_BITMAP_TOKEN,     2, 3, 0.25f, 0.5f, 0.25f, 1, 1, 1, 2, 3, 4,  //
                      GL_DRAW_PIXEL_TOKEN, 6, 4, 0.25f, 0.5f, 0.25f, 1, 1, 1, 2, 3, 4,  //
                      GL_COPY_PIXEL_TOKEN, 6, 4, 0.25f, 0.5f, 0.25f, 1, 1, 1, 2, 3, 4,  //
                      GL_PASS_THROUGH_TOKEN, 3, GL_PASS_THROUGH_TOKEN, 7.5f});
  glFinish();
  EXPECT_EQ(buf, before);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// A full buffer: the values that fit are written and glRenderMode returns −1; the queries; the
// errors, each leaving the state as it was.
TEST_F(Feedback, OverflowQueriesAndErrors) {
  auto err = [] { return glGetError(); };
  glRenderMode(GL_FEEDBACK);  // before any glFeedbackBuffer
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLint mode = 0;
  glGetIntegerv(GL_RENDER_MODE, &mode);
  EXPECT_EQ(mode, GL_RENDER);
  GLfloat small[5];
  for (GLfloat& f : small) f = -1;
  glFeedbackBuffer(4, GL_2D, small);
  GLint v = 0;
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
  EXPECT_EQ(v, 4);
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
  EXPECT_EQ(v, GL_2D);
  void* p = nullptr;
  glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
  EXPECT_EQ(p, small);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_POINTS);
  glVertex2f(1, 2), glVertex2f(3, 4);  // six values, four fit
  glEnd();
  glFeedbackBuffer(4, GL_3D, small);  // in feedback mode
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(glRenderMode(GL_RENDER), -1);
  EXPECT_EQ(small[0], kPoint);
  EXPECT_EQ(small[1], 1.0f);
  EXPECT_EQ(small[2], 2.0f);
  EXPECT_EQ(small[3], kPoint);
  EXPECT_EQ(small[4], -1.0f);
  glFeedbackBuffer(4, GL_RGBA, small);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glFeedbackBuffer(-1, GL_2D, small);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glFeedbackBuffer(4, GL_2D, nullptr);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
  EXPECT_EQ(v, GL_2D);  // unchanged by the refused calls
  glBegin(GL_POINTS);
  glFeedbackBuffer(4, GL_2D, small);
  glEnd();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

}  // namespace
