// tests/gl_lists_test.cpp — display lists (GL 1.5 §5.4) as a GL program sees them, through the
// system's <GL/gl.h> and <GL/osmesa.h> only:
//   * GL_COMPILE compiles without executing, GL_COMPILE_AND_EXECUTE does both, and a list's
//     calls made again give the same state and the same bytes as the calls made directly;
//   * the commands GL executes immediately (client state, pixel store, names, reads) are not
//     compiled; errors of compiled commands are raised when the list executes, not before;
//   * what a compiled command read from client memory is copied when it is compiled: arrays
//     (dereferenced into vertices), images under the pixel store of the compile, vectors;
//   * names (glGenLists, glIsList, glDeleteLists), glCallLists with every name type and the list
//     base, GL_LIST_BIT, the queries, the nesting limit, redefinition at glEndList, the errors.
// (tests/gl_conformance_test.cpp draws the seeded corpus through lists: byte for byte ffr::draw.)
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

namespace {

constexpr int kW = 16, kH = 16;

class Lists : public ::testing::Test {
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
  std::vector<std::uint8_t> frame() {
    glFinish();
    return buf;
  }
  std::array<float, 4> clear_color() {
    std::array<float, 4> c{};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, c.data());
    return c;
  }
  GLint integer(GLenum p) {
    GLint v = -12345;
    glGetIntegerv(p, &v);
    return v;
  }
};

using Color = std::array<float, 4>;

TEST_F(Lists, CompileDefersAndCompileAndExecuteRuns) {
  glNewList(1, GL_COMPILE);
  EXPECT_EQ(integer(GL_LIST_INDEX), 1);
  EXPECT_EQ(integer(GL_LIST_MODE), GL_COMPILE);
  glClearColor(0, 1, 0, 1);
  glEndList();
  EXPECT_EQ(clear_color(), (Color{0, 0, 0, 0}));
  EXPECT_EQ(integer(GL_LIST_INDEX), 0);
  EXPECT_EQ(integer(GL_LIST_MODE), 0);
  glCallList(1);
  EXPECT_EQ(clear_color(), (Color{0, 1, 0, 1}));

  glNewList(2, GL_COMPILE_AND_EXECUTE);
  EXPECT_EQ(integer(GL_LIST_MODE), GL_COMPILE_AND_EXECUTE);
  glClearColor(0, 0, 1, 1);
  glEndList();
  EXPECT_EQ(clear_color(), (Color{0, 0, 1, 1}));
  glClearColor(1, 1, 1, 1);
  glCallList(2);
  EXPECT_EQ(clear_color(), (Color{0, 0, 1, 1}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// A frame drawn by `draw` directly, compiled then called, and compiled while executed: the same
// bytes (and a list called twice draws the second frame equal to the first).
void expect_same_frames(Lists& t, const std::function<void()>& draw, const std::function<std::vector<std::uint8_t>()>& frame) {
  auto fresh = [] {
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  };
  fresh();
  draw();
  const std::vector<std::uint8_t> direct = frame();
  fresh();
  glNewList(7, GL_COMPILE);
  draw();
  glEndList();
  EXPECT_NE(frame(), direct) << "GL_COMPILE drew";
  glCallList(7);
  EXPECT_EQ(frame(), direct) << "the called list";
  fresh();
  glCallList(7);
  EXPECT_EQ(frame(), direct) << "the list called again";
  fresh();
  glNewList(8, GL_COMPILE_AND_EXECUTE);
  draw();
  glEndList();
  EXPECT_EQ(frame(), direct) << "GL_COMPILE_AND_EXECUTE";
  fresh();
  glCallList(8);
  EXPECT_EQ(frame(), direct) << "the list compiled while executed";
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  (void)t;
}

TEST_F(Lists, ImmediateModeLightingAndTexturesGiveTheSameBytes) {
  const std::uint8_t texels[4 * 4 * 3] = {200, 10, 30, 40, 250, 60, 70, 80, 240, 255, 255, 0, 1, 2, 3, 99, 98, 97, 5, 150, 5,
                                          250, 250, 250, 12, 34, 56, 78, 90, 12, 34, 56, 78, 90, 12, 34, 56, 78, 90, 12,
                                          0, 0, 0, 255, 0, 255, 128, 128};
  GLuint tex = 0;
  glGenTextures(1, &tex);
  auto draw = [&] {
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    const GLfloat env[4] = {0.25f, 0.5f, 0.75f, 1};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {0.3f, 0.5f, 1, 0}, diffuse[4] = {0.9f, 0.7f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialf(GL_FRONT, GL_SHININESS, 12);
    const GLdouble m[16] = {0.9, 0.1, 0, 0, -0.1, 0.9, 0, 0, 0, 0, 1, 0, 0.05, -0.02, 0, 1};
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(m);
    glBegin(GL_TRIANGLE_FAN);
    const GLfloat n[3] = {0, 0.3f, 1};
    glNormal3fv(n);
    glTexCoord2f(0, 0), glVertex2f(-0.9f, -0.8f);
    glTexCoord2f(1, 0), glVertex2f(0.8f, -0.9f);
    glNormal3f(0.2f, 0, 1);
    glTexCoord2f(1, 1), glVertex2f(0.7f, 0.9f);
    const GLfloat v[3] = {-0.8f, 0.6f, 0.1f};
    glTexCoord2f(0, 1), glVertex3fv(v);
    glEnd();
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glLoadIdentity();
  };
  expect_same_frames(*this, draw, [&] { return frame(); });
}

TEST_F(Lists, ArrayDrawsAreDereferencedWhenCompiled) {
  std::vector<GLfloat> pos = {-1, -1, 1, -1, 1, 1, -1, 1, 0, 0.2f};
  std::vector<GLubyte> col = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128, 255, 255, 0, 255, 10, 20, 30, 40};
  const GLushort idx[6] = {0, 1, 4, 2, 3, 4};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, pos.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, col.data());
  auto draw = [&] {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
    glDrawArrays(GL_LINE_LOOP, 0, 4);
    glDisable(GL_BLEND);
  };
  expect_same_frames(*this, draw, [&] { return frame(); });

  // The list keeps the values of the compile: new array contents and pointers do not reach it.
  glClear(GL_COLOR_BUFFER_BIT);
  draw();
  const std::vector<std::uint8_t> before = frame();
  glNewList(9, GL_COMPILE);
  draw();
  glEndList();
  std::vector<GLfloat> other(pos.size(), 0.0f);
  glVertexPointer(2, GL_FLOAT, 0, other.data());
  std::fill(pos.begin(), pos.end(), 0.0f);
  glDisableClientState(GL_COLOR_ARRAY);
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(9);
  EXPECT_EQ(frame(), before);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Lists, ImagesAreUnpackedWithThePixelStoreOfTheCompile) {
  // A 2x2 image in a 3-pixel row with one skipped row and pixel, alignment 1.
  std::vector<std::uint8_t> client(4 * 3 * 3);
  for (std::size_t i = 0; i < client.size(); ++i) client[i] = static_cast<std::uint8_t>(17 * i + 3);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, client.data());
  std::uint8_t direct[16] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, direct);

  glNewList(3, GL_COMPILE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, client.data());
  glEndList();
  // glPixelStore is not compiled: it took effect at once and its state is the program's.
  glNewList(4, GL_COMPILE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glEndList();
  EXPECT_EQ(integer(GL_UNPACK_ALIGNMENT), 4);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glCallList(4);
  EXPECT_EQ(integer(GL_UNPACK_ALIGNMENT), 2);

  std::fill(client.begin(), client.end(), std::uint8_t{0});
  const std::uint8_t zero[16] = {};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, zero);
  glCallList(3);
  std::uint8_t replayed[16] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, replayed);
  EXPECT_EQ(0, std::memcmp(direct, replayed, 16));
  EXPECT_EQ(direct[0], static_cast<std::uint8_t>(17 * (4 * 3 + 4) + 3));  // row 1, pixel 1 of the client image
  EXPECT_EQ(integer(GL_UNPACK_ALIGNMENT), 2);     // the replay's store did not stay
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Lists, VectorsAreCopiedWhenCompiled) {
  GLfloat c[4] = {0.5f, 0.25f, 1, 1};
  GLfloat fog[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  glNewList(1, GL_COMPILE);
  glColor4fv(c);
  glFogfv(GL_FOG_COLOR, fog);
  glEndList();
  c[0] = c[1] = c[2] = c[3] = 0;
  fog[0] = 1;
  glCallList(1);
  GLfloat cur[4], f[4];
  glGetFloatv(GL_CURRENT_COLOR, cur);
  glGetFloatv(GL_FOG_COLOR, f);
  EXPECT_EQ((Color{cur[0], cur[1], cur[2], cur[3]}), (Color{0.5f, 0.25f, 1, 1}));
  EXPECT_EQ((Color{f[0], f[1], f[2], f[3]}), (Color{0.1f, 0.2f, 0.3f, 0.4f}));
}

TEST_F(Lists, ImmediateCommandsAreNotCompiled) {
  glNewList(1, GL_COMPILE);
  glEnableClientState(GL_VERTEX_ARRAY);
  GLuint t = 0;
  glGenTextures(1, &t);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glEndList();
  EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
  EXPECT_TRUE(glIsTexture(t) || t != 0);
  EXPECT_EQ(integer(GL_PACK_ALIGNMENT), 1);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glCallList(1);  // nothing of it was compiled
  EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
  EXPECT_EQ(integer(GL_PACK_ALIGNMENT), 4);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Lists, ErrorsOfCompiledCommandsComeOnExecution) {
  glNewList(1, GL_COMPILE);
  glEnable(0x1234);
  glMatrixMode(GL_TEXTURE + 7);
  glEndList();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glCallList(1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(integer(GL_MATRIX_MODE), GL_MODELVIEW);
}

TEST_F(Lists, NamesAndDeletion) {
  const GLuint a = glGenLists(3);
  EXPECT_EQ(a, 1u);
  EXPECT_TRUE(glIsList(1) && glIsList(2) && glIsList(3));
  EXPECT_FALSE(glIsList(4));
  glNewList(5, GL_COMPILE);
  glEndList();
  EXPECT_EQ(glGenLists(2), 6u);      // the first run of two unused names
  EXPECT_EQ(glGenLists(1), 4u);
  EXPECT_EQ(glGenLists(0), 0u);
  glDeleteLists(2, 4);              // 2, 3, 4, 5
  EXPECT_TRUE(glIsList(1));
  EXPECT_FALSE(glIsList(2) || glIsList(3) || glIsList(4) || glIsList(5));
  EXPECT_TRUE(glIsList(6) && glIsList(7));
  glDeleteLists(0, 0x7FFFFFFF);
  EXPECT_FALSE(glIsList(1) || glIsList(6) || glIsList(7));
  glCallList(6);  // no list: nothing
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// A huge reservation costs nothing and splits when a part of it is deleted.
TEST_F(Lists, HugeRangesOfNames) {
  const GLuint first = glGenLists(0x7FFFFFFF);
  EXPECT_EQ(first, 1u);
  EXPECT_TRUE(glIsList(1) && glIsList(0x7FFFFFFF));
  EXPECT_FALSE(glIsList(0x80000000u));
  glDeleteLists(1000, 10);
  EXPECT_TRUE(glIsList(999) && glIsList(1010));
  EXPECT_FALSE(glIsList(1000) || glIsList(1009));
  EXPECT_EQ(glGenLists(10), 1000u);  // the hole
  EXPECT_EQ(glGenLists(11), 0x80000000u);
  EXPECT_EQ(glGenLists(0x7FFFFFFF), 0u);  // no room left above
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_OUT_OF_MEMORY));
  glDeleteLists(0, 0x7FFFFFFF);
  glDeleteLists(0x7FFFFFFF, 0x7FFFFFFF);
  EXPECT_FALSE(glIsList(5) || glIsList(0x80000005u));
  EXPECT_EQ(glGenLists(3), 1u);
}

TEST_F(Lists, TheErrorsGlNames) {
  auto err = [] { return glGetError(); };
  EXPECT_EQ(glGenLists(-1), 0u);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glDeleteLists(1, -1);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glNewList(0, GL_COMPILE);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glNewList(1, GL_RGBA);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glEndList();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glNewList(1, GL_COMPILE);
  glNewList(2, GL_COMPILE);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(integer(GL_LIST_INDEX), 1);
  glEndList();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  glBegin(GL_TRIANGLES);
  glNewList(3, GL_COMPILE);
  glEnd();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(integer(GL_LIST_INDEX), 0);
  EXPECT_FALSE(glIsList(3));
  const GLuint one = 1;
  glCallLists(-1, GL_UNSIGNED_INT, &one);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glCallLists(1, GL_DOUBLE, &one);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
}

// glCallLists' names of every type, offset by the list base: list n (1..300) translates the
// modelview matrix by n in x, so the x translation after a call is the sum of the names run.
TEST_F(Lists, CallListsReadsEveryTypeAndAddsTheBase) {
  for (GLuint n = 1; n <= 300; ++n) {
    glNewList(n, GL_COMPILE);
    glTranslatef(static_cast<float>(n), 0, 0);
    glEndList();
  }
  auto x_after = [&](GLsizei count, GLenum type, const void* names) {
    glLoadIdentity();
    glCallLists(count, type, names);
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    return m[12];
  };
  const GLbyte b[2] = {3, -1};  // -1 + base 0 names no list
  EXPECT_EQ(x_after(2, GL_BYTE, b), 3);
  const GLubyte ub[2] = {200, 7};
  EXPECT_EQ(x_after(2, GL_UNSIGNED_BYTE, ub), 207);
  const GLshort s[2] = {260, 1};
  EXPECT_EQ(x_after(2, GL_SHORT, s), 261);
  const GLushort us[1] = {299};
  EXPECT_EQ(x_after(1, GL_UNSIGNED_SHORT, us), 299);
  const GLint i[2] = {10, 20};
  EXPECT_EQ(x_after(2, GL_INT, i), 30);
  const GLuint ui[2] = {100, 5};
  EXPECT_EQ(x_after(2, GL_UNSIGNED_INT, ui), 105);
  const GLfloat f[2] = {2.0f, 40.0f};
  EXPECT_EQ(x_after(2, GL_FLOAT, f), 42);
  const GLubyte two[4] = {1, 2, 0, 9};  // big-endian 0x0102 = 258, 0x0009 = 9
  EXPECT_EQ(x_after(2, GL_2_BYTES, two), 267);
  const GLubyte three[3] = {0, 1, 2};  // 0x000102 = 258
  EXPECT_EQ(x_after(1, GL_3_BYTES, three), 258);
  const GLubyte four[4] = {0, 0, 1, 0};  // 256
  EXPECT_EQ(x_after(1, GL_4_BYTES, four), 256);
  glListBase(100);
  EXPECT_EQ(integer(GL_LIST_BASE), 100);
  EXPECT_EQ(x_after(2, GL_BYTE, b), 103 + 99);  // 100 + 3 and 100 - 1
  glPushAttrib(GL_LIST_BIT);
  glListBase(5);
  glPopAttrib();
  EXPECT_EQ(integer(GL_LIST_BASE), 100);
  // glListBase is compiled; glCallLists inside a list reads the base of its execution.
  glNewList(400, GL_COMPILE);
  glListBase(200);
  glCallLists(1, GL_UNSIGNED_BYTE, ub + 1);
  glEndList();
  glListBase(0);
  const GLuint outer[1] = {400};
  EXPECT_EQ(x_after(1, GL_UNSIGNED_INT, outer), 207);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Lists, NestingStopsAtTheLimitAndRedefinitionWaitsForEndList) {
  EXPECT_EQ(integer(GL_MAX_LIST_NESTING), 64);
  // list k translates by 1 and calls list k + 1: a chain longer than the limit.
  for (GLuint k = 1; k <= 100; ++k) {
    glNewList(k, GL_COMPILE);
    glTranslatef(1, 0, 0);
    glCallList(k + 1);
    glEndList();
  }
  glLoadIdentity();
  glCallList(1);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 64);
  // A list calling itself stops there too.
  glNewList(200, GL_COMPILE);
  glTranslatef(0, 1, 0);
  glCallList(200);
  glEndList();
  glLoadIdentity();
  glCallList(200);
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[13], 64);
  // While list 1 is recompiled, calling it runs the old one (compiled as a call, executed now).
  glNewList(1, GL_COMPILE_AND_EXECUTE);
  glLoadIdentity();
  glCallList(1);
  glEndList();
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 64);
  glLoadIdentity();
  glCallList(1);  // the new list 1 calls itself: 63 more identities then the chain's nothing
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  EXPECT_EQ(m[12], 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Lists, OutOfRangeBufferElementsFailOnExecution) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  const GLfloat v[6] = {-1, -1, 1, -1, 0, 1};
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glNewList(1, GL_COMPILE);
  glDrawArrays(GL_TRIANGLES, 0, 6);  // elements 3..5 are past the buffer's end
  glEndList();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glCallList(1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

// A list's glRect or array draw executed between glBegin and glEnd fails as the call would
// (GL_INVALID_OPERATION) and adds nothing to the primitive being built.
TEST_F(Lists, DrawsOfAListInsideBeginEndFail) {
  const GLfloat quad[8] = {-1, -1, 1, -1, 1, 1, -1, 1};
  glVertexPointer(2, GL_FLOAT, 0, quad);
  glEnableClientState(GL_VERTEX_ARRAY);
  glNewList(1, GL_COMPILE);
  glColor3f(1, 0, 0);
  glRectf(-1, -1, 1, 1);
  glEndList();
  glNewList(2, GL_COMPILE);
  glColor3f(1, 0, 0);
  glDrawArrays(GL_QUADS, 0, 4);
  glEndList();
  glDisableClientState(GL_VERTEX_ARRAY);
  glNewList(3, GL_COMPILE);
  glDrawArrays(GL_QUADS, 0, 4);  // no vertex array: draws nothing, and fails inside glBegin
  glEndList();
  for (GLuint list : {1u, 2u, 3u}) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glColor3f(0, 1, 0);
    glVertex2f(-1, -1), glVertex2f(1, -1), glVertex2f(1, 1), glVertex2f(-1, 1);
    glCallList(list);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION)) << list;
    const std::vector<std::uint8_t> f = frame();
    const std::size_t centre = (kH / 2 * kW + kW / 2) * 4;
    EXPECT_EQ(f[centre], 0) << list;
    EXPECT_EQ(f[centre + 1], 255) << list;
  }
}

}  // namespace
