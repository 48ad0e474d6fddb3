// tests/gl_query_test.cpp — occlusion queries (GL 1.5 §4.1.6A, §6.1.12) as a GL program sees
// them, through the system's <GL/gl.h> and <GL/osmesa.h> only: counts of draws whose passed
// samples follow from the spec by hand (full-window quads against a known depth buffer, the
// scissor box, the alpha test, masks that do not matter), a query over many merged draws and
// over a display list, re-use of a query object, deletion of the active one; names, the
// GL_CURRENT_QUERY and GL_QUERY_COUNTER_BITS queries and every error GL names.
// (tests/gl_conformance_test.cpp counts the seeded corpus against raster's own count.)
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace {

constexpr int kW = 24, kH = 10;

class Query : public ::testing::Test {
 protected:
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  GLuint q = 0;
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    glGenQueries(1, &q);
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  static void quad(float z) {
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, z), glVertex3f(1, -1, z), glVertex3f(1, 1, z), glVertex3f(-1, 1, z);
    glEnd();
  }
  GLuint result(GLuint id) {
    GLuint available = 0, n = 12345;
    glGetQueryObjectuiv(id, GL_QUERY_RESULT_AVAILABLE, &available);
    EXPECT_EQ(available, static_cast<GLuint>(GL_TRUE));
    glGetQueryObjectuiv(id, GL_QUERY_RESULT, &n);
    return n;
  }
  GLuint counted(const std::function<void()>& draw) {
    glBeginQuery(GL_SAMPLES_PASSED, q);
    draw();
    glEndQuery(GL_SAMPLES_PASSED);
    return result(q);
  }
};

TEST_F(Query, CountsFollowTheSpecByHand) {
  const GLuint all = kW * kH;
  glClearDepth(0.5);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  EXPECT_EQ(counted([] { quad(-0.5f); }), all);  // window depth 0.25 < 0.5: all pass, and are written
  EXPECT_EQ(counted([] { quad(-0.5f); }), 0u);   // not less than themselves
  glDepthFunc(GL_LEQUAL);
  EXPECT_EQ(counted([] { quad(-0.5f); }), all);
  glDepthMask(GL_FALSE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  EXPECT_EQ(counted([] { quad(-0.5f); }), all);  // masks do not matter
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(2, 3, 5, 4);
  EXPECT_EQ(counted([] { quad(-0.9f); }), 20u);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glColor4f(1, 1, 1, 0.25f);
  EXPECT_EQ(counted([] { quad(0); }), 0u);
  glColor4f(1, 1, 1, 0.75f);
  EXPECT_EQ(counted([] { quad(0); }), all);
  glDisable(GL_ALPHA_TEST);
  // Many draws of one state merge into one; the query counts each of them.
  EXPECT_EQ(counted([] {
              for (int i = 0; i < 5; ++i) quad(0);
            }),
            5 * all);
  // A display list's draws count when the list executes inside the query.
  glNewList(1, GL_COMPILE);
  quad(0);
  quad(0);
  glEndList();
  EXPECT_EQ(counted([] { glCallList(1); }), 2 * all);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Query, ObjectsNamesAndState) {
  GLint v = -1;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
  EXPECT_GE(v, 32);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(v, 0);
  EXPECT_FALSE(glIsQuery(q));  // a name, not yet an object
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(v, static_cast<GLint>(q));
  EXPECT_TRUE(glIsQuery(q));
  quad(0);
  glEndQuery(GL_SAMPLES_PASSED);
  // Two objects, one begun after the other: each keeps its own count.
  GLuint other = 0;
  glGenQueries(1, &other);
  EXPECT_NE(other, q);
  glBeginQuery(GL_SAMPLES_PASSED, other);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 3, 3);
  quad(0);
  glEndQuery(GL_SAMPLES_PASSED);
  EXPECT_EQ(result(q), static_cast<GLuint>(kW * kH));
  EXPECT_EQ(result(other), 9u);
  GLint signed_result = -1;
  glGetQueryObjectiv(other, GL_QUERY_RESULT, &signed_result);
  EXPECT_EQ(signed_result, 9);
  // A query begun again starts from zero.
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glEndQuery(GL_SAMPLES_PASSED);
  EXPECT_EQ(result(q), 0u);
  // An unused name becomes an object when begun; deleting the active query ends it.
  glBeginQuery(GL_SAMPLES_PASSED, 77);
  EXPECT_TRUE(glIsQuery(77));
  const GLuint gone[1] = {77};
  glDeleteQueries(1, gone);
  EXPECT_FALSE(glIsQuery(77));
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Query, TheErrorsGlNames) {
  auto err = [] { return glGetError(); };
  GLuint n = 99;
  glGenQueries(-1, &n);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glDeleteQueries(-1, &n);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glBeginQuery(GL_TEXTURE_2D, q);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glBeginQuery(GL_SAMPLES_PASSED, 0);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glEndQuery(GL_SAMPLES_PASSED);  // none active
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLuint r = 5;
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &r);  // reserved, never begun: not an object
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_EQ(r, 5u);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glBeginQuery(GL_SAMPLES_PASSED, q);  // one is active
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &r);  // the active one
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glEndQuery(GL_TEXTURE_2D);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryObjectuiv(q, GL_QUERY_COUNTER_BITS, &r);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  GLint v = 0;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetQueryiv(GL_DEPTH_TEST, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glBegin(GL_TRIANGLES);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  glEnd();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
