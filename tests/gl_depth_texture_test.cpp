// tests/gl_depth_texture_test.cpp — depth textures through GL (GL 1.5 §3.8.1, §3.8.4,
// §3.8.13-§3.8.14, §6.1.4; ARB_depth_texture, ARB_shadow, EXT_shadow_funcs): the DEPTH_COMPONENT
// internal formats for 1D and 2D textures and their errors (format mismatches, cube maps and 3D
// textures, packed types), level queries, glGetTexImage of depth, float data clamped, copies of
// the depth buffer bit for bit, GENERATE_MIPMAP, the three texture parameters with their errors
// and GL_TEXTURE_BIT, display lists, and shadow comparison and DEPTH_TEXTURE_MODE in a draw.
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
#include <string>
#include <vector>

namespace {

constexpr int kW = 16, kH = 8;
using Px = std::array<int, 4>;

class DepthTex : public ::testing::Test {
 protected:
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  GLint depth_bits = 24;
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  Px at(int x, int y) {
    glFinish();
    const std::uint8_t* p = &buf[static_cast<std::size_t>(y * kW + x) * 4];
    return {p[0], p[1], p[2], p[3]};
  }
  static GLint level_int(GLenum target, GLint level, GLenum pname) {
    GLint v = -1;
    glGetTexLevelParameteriv(target, level, pname, &v);
    return v;
  }
  static GLint param(GLenum pname) {
    GLint v = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, pname, &v);
    return v;
  }
};

GLenum err() { return glGetError(); }

TEST_F(DepthTex, ExtensionsAreAdvertised) {
  const std::string ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  for (const char* e : {"GL_ARB_depth_texture", "GL_ARB_shadow", "GL_EXT_shadow_funcs"})
    EXPECT_NE((" " + ext + " ").find(std::string(" ") + e + " "), std::string::npos) << e;
}

TEST_F(DepthTex, InternalFormatsAndLevelQueries) {
  const GLenum formats[] = {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
  for (GLenum f : formats) {
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(f), 4, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, nullptr);
    ASSERT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), static_cast<GLint>(f));
    EXPECT_EQ(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE), 32);
    for (GLenum p : {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE,
                     GL_TEXTURE_INTENSITY_SIZE})
      EXPECT_EQ(level_int(GL_TEXTURE_2D, 0, p), 0);
    EXPECT_EQ(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 4);
    glTexImage1D(GL_TEXTURE_1D, 0, static_cast<GLint>(f), 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    ASSERT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
    EXPECT_EQ(level_int(GL_TEXTURE_1D, 0, GL_TEXTURE_DEPTH_SIZE), 32);
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE), 0);
  // Proxies record a depth level like any other (GL 1.5 §3.8.1); a proxy cube map takes none.
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 64, 32, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(level_int(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 64);
  EXPECT_EQ(level_int(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE), 32);
  glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, 1 << 20, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(level_int(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 0);  // too large: zeroed
  glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST_F(DepthTex, ImageErrorsLeaveTheStateUnchanged) {
  const std::vector<float> d(16, 0.5f);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  ASSERT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  // Mismatches (GL 1.5 §3.8.1): INVALID_OPERATION.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  // Types: packed ones with DEPTH_COMPONENT are INVALID_OPERATION, BITMAP INVALID_ENUM.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_BITMAP, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, 0x1234, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  // Targets: GL 1.5 has depth textures for 1D and 2D only.
  glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_DEPTH_COMPONENT16, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  // Sub-images and reads of the other kind.
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  std::vector<std::uint8_t> out(64, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_8_8_8_8, out.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  // The level is still the 2 × 2 depth image of 0.5.
  EXPECT_EQ(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 2);
  EXPECT_EQ(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT), GL_DEPTH_COMPONENT);
  std::array<GLuint, 4> back{};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, back.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  for (GLuint v : back) EXPECT_EQ(v, 0x80000000u);  // round(0.5·(2^32 − 1)), ties to even

  // A colour texture refuses DEPTH_COMPONENT data and reads.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, out.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

TEST_F(DepthTex, ImagesRoundTripAndFloatsAreClamped) {
  const GLuint u[6] = {0u, 1u, 0x12345678u, 0x80000000u, 0xFFFFFFFEu, 0xFFFFFFFFu};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 3, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
  GLuint back[6] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, back);
  EXPECT_EQ(std::memcmp(u, back, sizeof u), 0);
  const float f[4] = {-0.5f, 0.0f, 1.0f, 7.0f};
  glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
  GLuint b1[4] = {};
  glGetTexImage(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, b1);
  EXPECT_EQ(b1[0], 0u);
  EXPECT_EQ(b1[1], 0u);
  EXPECT_EQ(b1[2], 0xFFFFFFFFu);
  EXPECT_EQ(b1[3], 0xFFFFFFFFu);
  // Unsigned shorts scale exactly: k·(2^32 − 1)/(2^16 − 1) = k·65537.
  const GLushort s[2] = {1, 0xFFFF};
  glTexSubImage1D(GL_TEXTURE_1D, 0, 1, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, s);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  glGetTexImage(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, b1);
  EXPECT_EQ(b1[1], 65537u);
  EXPECT_EQ(b1[2], 0xFFFFFFFFu);
  float fb[4] = {};
  glGetTexImage(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, fb);
  EXPECT_EQ(fb[0], 0.0f);
  EXPECT_EQ(fb[3], 1.0f);
}

// The depth buffer's values, written by glDrawPixels, copied into DEPTH_COMPONENT32 textures
// (whole and in part) and read back: every bit kept.
TEST_F(DepthTex, CopiesOfTheDepthBufferAreExact) {
  std::vector<GLuint> z(static_cast<std::size_t>(kW * kH));
  std::uint64_t x = 0x9e3779b97f4a7c15ull;
  for (GLuint& v : z) {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    v = static_cast<GLuint>(x >> 16);
  }
  z[0] = 0, z[1] = 0xFFFFFFFFu;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glWindowPos2i(0, 0);
  glDrawPixels(kW, kH, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z.data());
  glDisable(GL_DEPTH_TEST);
  std::vector<GLuint> fbz(z.size());
  glReadPixels(0, 0, kW, kH, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, fbz.data());
  ASSERT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 0, 0, kW, kH, 0);
  ASSERT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(level_int(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE), 32);
  std::vector<GLuint> tex(z.size());
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, tex.data());
  EXPECT_EQ(tex, fbz);
  // A sub-rectangle: texels (2..5, 1..3) from the window's (7.., 4..).
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 7, 4, 4, 3);
  ASSERT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, tex.data());
  for (int j = 0; j < kH; ++j)
    for (int i = 0; i < kW; ++i) {
      const bool in = i >= 2 && i < 6 && j >= 1 && j < 4;
      const GLuint want = in ? fbz[static_cast<std::size_t>((j - 1 + 4) * kW + (i - 2 + 7))] : fbz[static_cast<std::size_t>(j * kW + i)];
      ASSERT_EQ(tex[static_cast<std::size_t>(j * kW + i)], want) << i << "," << j;
    }
  // 1D: one row.
  glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT24, 3, 5, 8, 0);
  glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 6, 0, 2, 2);
  ASSERT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  std::vector<GLuint> row(8);
  glGetTexImage(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, row.data());
  for (int i = 0; i < 6; ++i) EXPECT_EQ(row[static_cast<std::size_t>(i)], fbz[static_cast<std::size_t>(5 * kW + 3 + i)]);
  EXPECT_EQ(row[6], fbz[static_cast<std::size_t>(2 * kW + 0)]);
  EXPECT_EQ(row[7], fbz[static_cast<std::size_t>(2 * kW + 1)]);
  // DEPTH_SCALE and DEPTH_BIAS apply to the copy as to every transfer (GL 1.5 §3.6.5).
  glPixelTransferf(GL_DEPTH_SCALE, 0.0f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 1, 0);
  GLuint two[2] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, two);
  EXPECT_EQ(two[0], 0x40000000u);  // round(0.25·(2^32 − 1)) = 2^30 (1073741823.75)
  EXPECT_EQ(two[1], 0x40000000u);
}

TEST(DepthTexNoDepthBuffer, CopyNeedsADepthBuffer) {
  std::vector<std::uint8_t> buf(4 * 4 * 4, 0);
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(OSMesaMakeCurrent(c, buf.data(), GL_UNSIGNED_BYTE, 4, 4), GL_TRUE);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 2, 2, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLint w = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 0);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST_F(DepthTex, ParametersQueriesErrorsAndTextureBit) {
  EXPECT_EQ(param(GL_DEPTH_TEXTURE_MODE), GL_LUMINANCE);
  EXPECT_EQ(param(GL_TEXTURE_COMPARE_MODE), GL_NONE);
  EXPECT_EQ(param(GL_TEXTURE_COMPARE_FUNC), GL_LEQUAL);
  for (GLenum m : {GL_INTENSITY, GL_ALPHA, GL_LUMINANCE}) {
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, static_cast<GLint>(m));
    EXPECT_EQ(param(GL_DEPTH_TEXTURE_MODE), static_cast<GLint>(m));
  }
  for (GLenum f : {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS}) {
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, static_cast<GLfloat>(f));
    EXPECT_EQ(param(GL_TEXTURE_COMPARE_FUNC), static_cast<GLint>(f));
  }
  const GLint cm = GL_COMPARE_R_TO_TEXTURE;
  glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &cm);
  GLfloat fv = 0;
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &fv);
  EXPECT_EQ(fv, static_cast<GLfloat>(GL_COMPARE_R_TO_TEXTURE));
  ASSERT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
  // Bad values: INVALID_ENUM, nothing changes.
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_COMPARE_R_TO_TEXTURE);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, 0.5f);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_EQ(param(GL_DEPTH_TEXTURE_MODE), GL_LUMINANCE);
  EXPECT_EQ(param(GL_TEXTURE_COMPARE_MODE), GL_COMPARE_R_TO_TEXTURE);
  EXPECT_EQ(param(GL_TEXTURE_COMPARE_FUNC), GL_ALWAYS);
  // GL_TEXTURE_BIT saves them as texture object state (table 6.20).
  glPushAttrib(GL_TEXTURE_BIT);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
  glPopAttrib();
  EXPECT_EQ(param(GL_DEPTH_TEXTURE_MODE), GL_LUMINANCE);
  EXPECT_EQ(param(GL_TEXTURE_COMPARE_MODE), GL_COMPARE_R_TO_TEXTURE);
  EXPECT_EQ(param(GL_TEXTURE_COMPARE_FUNC), GL_ALWAYS);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(DepthTex, GeneratedMipmapsAreBoxMeans) {
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  const GLuint z[4] = {1, 1, 2, 2};  // mean 1.5 → 2 (ties to even)
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 2, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
  EXPECT_EQ(level_int(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 1);
  EXPECT_EQ(level_int(GL_TEXTURE_2D, 1, GL_TEXTURE_DEPTH_SIZE), 32);
  GLuint one = 0;
  glGetTexImage(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &one);
  EXPECT_EQ(one, 2u);
  const GLuint w[2] = {0xFFFFFFFFu, 0xFFFFFFFDu};  // the top row; level 1 follows level 0
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 1, 2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, w);
  glGetTexImage(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &one);
  EXPECT_EQ(one, 2147483648u);  // (1 + 1 + (2^32 − 1) + (2^32 − 3)) / 4 = 2147483647.5 → 2147483648 (even)
}

TEST_F(DepthTex, DisplayListsKeepTheImage) {
  const GLuint z[2] = {7, 9};
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, 2, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
  glEndList();
  EXPECT_EQ(level_int(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 0);
  glCallList(list);
  GLuint back[2] = {};
  glGetTexImage(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, back);
  EXPECT_EQ(back[0], 7u);
  EXPECT_EQ(back[1], 9u);
}

// A 2 × 1 depth texture (1/4, 3/4) over the window, r = 1/2 everywhere: NEAREST shadow
// comparison splits the window at x = 8, each function its way; DEPTH_TEXTURE_MODE places it.
TEST_F(DepthTex, ShadowComparisonInADraw) {
  const float z[2] = {0.25f, 0.75f};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 2, 1, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  auto draw = [] {
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, 0.5f), glVertex2f(-1, -1);
    glTexCoord3f(1, 0, 0.5f), glVertex2f(1, -1);
    glTexCoord3f(1, 1, 0.5f), glVertex2f(1, 1);
    glTexCoord3f(0, 1, 0.5f), glVertex2f(-1, 1);
    glEnd();
  };
  // No comparison, LUMINANCE: round(255/4) = 64 and round(3·255/4) = 191.
  draw();
  EXPECT_EQ(at(2, 3), (Px{64, 64, 64, 255}));
  EXPECT_EQ(at(12, 3), (Px{191, 191, 191, 255}));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  struct Case {
    GLenum f;
    int left, right;  // r = 1/2 against 1/4 (left) and 3/4 (right)
  };
  for (const Case& c : {Case{GL_LEQUAL, 0, 255}, Case{GL_GEQUAL, 255, 0}, Case{GL_LESS, 0, 255}, Case{GL_GREATER, 255, 0},
                        Case{GL_EQUAL, 0, 0}, Case{GL_NOTEQUAL, 255, 255}, Case{GL_ALWAYS, 255, 255}, Case{GL_NEVER, 0, 0}}) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, static_cast<GLint>(c.f));
    draw();
    EXPECT_EQ(at(2, 3), (Px{c.left, c.left, c.left, 255})) << c.f;
    EXPECT_EQ(at(12, 3), (Px{c.right, c.right, c.right, 255})) << c.f;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
  glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
  draw();  // REPLACE with an ALPHA texture: the fragment's colour, the texture's alpha
  EXPECT_EQ(at(2, 3), (Px{128, 128, 128, 0}));
  EXPECT_EQ(at(12, 3), (Px{128, 128, 128, 255}));
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
  draw();
  EXPECT_EQ(at(2, 3), (Px{0, 0, 0, 0}));
  EXPECT_EQ(at(12, 3), (Px{255, 255, 255, 255}));
  EXPECT_EQ(err(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
