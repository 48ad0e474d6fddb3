// tests/gl_texture_border_test.cpp — texture borders through GL (GL 1.5 §3.8.1–§3.8.2, §3.8.8):
// glTexImage1D/2D/3D with border 1 and their queries (sizes include the border), glGetTexImage of
// the whole image, sub-images and copies that reach into the border, proxies, GENERATE_MIPMAP,
// completeness, the errors; and drawing: CLAMP_TO_BORDER's NEAREST and GL_CLAMP's LINEAR lookups
// beyond [0, 1] read the border texels, each pixel's expected value written from eq. 3.17–3.21.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

namespace {

constexpr int kW = 32, kH = 4;

using Px = std::array<std::uint8_t, 4>;

class Border : public ::testing::Test {
 protected:
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  GLuint tex = 0;
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    glGenTextures(1, &tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
  }
  void TearDown() override {
    glDeleteTextures(1, &tex);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
  GLint level_param(GLenum target, GLint level, GLenum pname) {
    GLint v = -1;
    glGetTexLevelParameteriv(target, level, pname, &v);
    return v;
  }
  Px pixel(int x, int y) const {
    const std::size_t o = (static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)) * 4;
    return {buf[o], buf[o + 1], buf[o + 2], buf[o + 3]};
  }
  // A quad over the whole window with s from s0 at the left edge to s1 at the right (t = 1/2),
  // the texture replacing the fragment colour.
  void draw_s(GLenum target, float s0, float s1) {
    glEnable(target);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord3f(s0, 0.5f, 0.5f), glVertex2f(-1, -1);
    glTexCoord3f(s1, 0.5f, 0.5f), glVertex2f(1, -1);
    glTexCoord3f(s1, 0.5f, 0.5f), glVertex2f(1, 1);
    glTexCoord3f(s0, 0.5f, 0.5f), glVertex2f(-1, 1);
    glEnd();
    glFinish();
    glDisable(target);
  }
};

std::vector<std::uint8_t> ramp(std::size_t texels, int seed) {
  std::vector<std::uint8_t> v(texels * 4);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint8_t>((i * 37 + static_cast<std::size_t>(seed) * 11 + 5) & 255);
  return v;
}

TEST_F(Border, ImagesKeepTheirBorderAndReportIt) {
  // 2D: a 4 × 4 image with border 1 is a 2 × 2 level and its border.
  glBindTexture(GL_TEXTURE_2D, tex);
  const auto img2 = ramp(16, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img2.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 4);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 4);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER), 1);
  std::vector<std::uint8_t> back(16 * 4 + 4, 0xee);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(std::vector<std::uint8_t>(back.begin(), back.begin() + 64), img2);
  EXPECT_EQ(back[64], 0xee);
  // 1D: six texels are four and the two border texels.
  GLuint t1 = 0;
  glGenTextures(1, &t1);
  glBindTexture(GL_TEXTURE_1D, t1);
  const auto img1 = ramp(6, 2);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img1.data());
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH), 6);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_HEIGHT), 1);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_BORDER), 1);
  back.assign(6 * 4, 0);
  glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, img1);
  // 3D: 4 × 3 × 5 with border 1 is 2 × 1 × 3 inside.
  GLuint t3 = 0;
  glGenTextures(1, &t3);
  glBindTexture(GL_TEXTURE_3D, t3);
  const auto img3 = ramp(4 * 3 * 5, 3);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 3, 5, 1, GL_RGBA, GL_UNSIGNED_BYTE, img3.data());
  EXPECT_EQ(level_param(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH), 4);
  EXPECT_EQ(level_param(GL_TEXTURE_3D, 0, GL_TEXTURE_HEIGHT), 3);
  EXPECT_EQ(level_param(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH), 5);
  EXPECT_EQ(level_param(GL_TEXTURE_3D, 0, GL_TEXTURE_BORDER), 1);
  back.assign(img3.size(), 0);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, img3);
  // Proxies record the border too.
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 66, 34, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 66);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 34);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_BORDER), 1);
  glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 10, 6, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_DEPTH), 4);
  EXPECT_EQ(level_param(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_BORDER), 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDeleteTextures(1, &t1);
  glDeleteTextures(1, &t3);
}

TEST_F(Border, SubImagesAndCopiesReachIntoTheBorder) {
  glBindTexture(GL_TEXTURE_2D, tex);
  std::vector<std::uint8_t> img = ramp(36, 4);  // 6 × 6 with border: 4 × 4 inside
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  // A 2 × 2 region at (−1, −1): the corner, two border texels and texel (0, 0).
  const std::uint8_t sub[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  glTexSubImage2D(GL_TEXTURE_2D, 0, -1, -1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      for (int c = 0; c < 4; ++c) img[static_cast<std::size_t>((y * 6 + x) * 4 + c)] = sub[(y * 2 + x) * 4 + c];
  std::vector<std::uint8_t> back(img.size());
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, img);
  // Beyond the border: GL_INVALID_VALUE, the image unchanged.
  glTexSubImage2D(GL_TEXTURE_2D, 0, -2, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub);  // the far corner: fine
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int c = 0; c < 4; ++c) img[static_cast<std::size_t>(35 * 4 + c)] = sub[c];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, img);
  // glCopyTexImage2D with border 1 takes the whole w × h rectangle, border included.
  std::vector<std::uint8_t> drawn = ramp(6 * 3, 5);
  glWindowPos2i(3, 1);
  glDrawPixels(6, 3, GL_RGBA, GL_UNSIGNED_BYTE, drawn.data());
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 1, 6, 3, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 6);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT), 3);
  back.assign(drawn.size(), 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, drawn);
  // glCopyTexSubImage2D into the border row −1.
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, -1, -1, 3, 2, 6, 1);  // window row 2 → texture row −1
  for (int i = 0; i < 6 * 4; ++i) drawn[static_cast<std::size_t>(i)] = drawn[static_cast<std::size_t>(6 * 4 + i)];
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, drawn);
  // 3D: a sub-image into slice −1.
  glBindTexture(GL_TEXTURE_3D, tex + 100);  // an unused name: a new 3D object
  std::vector<std::uint8_t> vol = ramp(3 * 3 * 3, 6);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 3, 3, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, vol.data());
  glTexSubImage3D(GL_TEXTURE_3D, 0, -1, -1, -1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int c = 0; c < 4; ++c) vol[static_cast<std::size_t>(c)] = sub[c];
  back.assign(vol.size(), 0);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, vol);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub);  // z = 1, one slice inside: the far border
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 2, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  GLuint extra = tex + 100;
  glDeleteTextures(1, &extra);
}

TEST_F(Border, Errors) {
  glBindTexture(GL_TEXTURE_2D, tex);
  const auto img = ramp(64, 7);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());  // w < 2·border
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, -1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());  // d < 2·border
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));

  // The level is what the first call made.
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 4);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER), 0);
  // A proxy with a bad border is an error, not a zeroed level.
  glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 6, 6, 2, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
}

// CLAMP_TO_BORDER with NEAREST beyond [0, 1] reads the border texels (index −1 or N, eq. 3.17
// clamped to [−1, N]); without a border the same draw reads TEXTURE_BORDER_COLOR.
TEST_F(Border, ClampToBorderReadsTheBorderTexels) {
  glBindTexture(GL_TEXTURE_1D, tex);
  const std::vector<std::uint8_t> img = {10, 0, 0, 255, 20, 0, 0, 255, 30, 0, 0, 255, 40, 0, 0, 255, 50, 0, 0, 255, 60, 0, 0, 255};
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  const GLfloat border[4] = {1, 1, 1, 1};
  glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, border);
  // s = −1/2 at the left edge to 3/2 at the right: pixel x's centre is s = −1/2 + (x + 1/2)/16,
  // never on a texel boundary (a multiple of 1/4).
  draw_s(GL_TEXTURE_1D, -0.5f, 1.5f);
  for (int x = 0; x < kW; ++x) {
    const double s = -0.5 + (x + 0.5) / 16.0;
    const int i = s < 0 ? -1 : s >= 1 ? 4 : static_cast<int>(s * 4);
    EXPECT_EQ(pixel(x, 1)[0], img[static_cast<std::size_t>((i + 1) * 4)]) << "x " << x << " s " << s;
  }
  // The same texels without a border: beyond [0, 1] the border colour.
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data() + 4);
  draw_s(GL_TEXTURE_1D, -0.5f, 1.5f);
  for (int x = 0; x < kW; ++x) {
    const double s = -0.5 + (x + 0.5) / 16.0;
    const int want = s < 0 || s >= 1 ? 255 : img[static_cast<std::size_t>((static_cast<int>(s * 4) + 1) * 4)];
    EXPECT_EQ(pixel(x, 1)[0], want) << "x " << x;
  }
}

// GL_CLAMP with LINEAR: s is clamped to [0, 1], so wherever s <= 0, u = 0, i0 = −1, i1 = 0 and
// α = 1/2 exactly: (τ_−1 + τ_0)/2 rounded to even; wherever s >= 1, (τ_3 + τ_4)/2. A 2D level,
// t on row 0's centre (β = 0).
TEST_F(Border, ClampLinearMixesTheBorderTexels) {
  glBindTexture(GL_TEXTURE_2D, tex);
  // 6 × 3 with border: 4 × 1 inside; row −1 and row 1 are the other border rows.
  std::vector<std::uint8_t> img(6 * 3 * 4, 0);
  const std::uint8_t row0[6] = {11, 20, 30, 40, 50, 61};
  for (int x = 0; x < 6; ++x) {
    img[static_cast<std::size_t>((6 + x) * 4)] = row0[x];
    img[static_cast<std::size_t>(x * 4)] = 200;          // row −1
    img[static_cast<std::size_t>((12 + x) * 4)] = 220;   // row 1
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
  draw_s(GL_TEXTURE_2D, -1.0f, 2.0f);  // t = 1/2: row 0's centre of a 1-texel-high level
  int left = 0, right = 0;
  for (int x = 0; x < kW; ++x) {
    const double s = -1.0 + 3.0 * (x + 0.5) / kW;
    if (s < -0.05) {
      EXPECT_EQ(pixel(x, 1)[0], 16) << x;  // (11 + 20)/2 = 15.5 → 16
      ++left;
    }
    if (s > 1.05) {
      EXPECT_EQ(pixel(x, 1)[0], 56) << x;  // (50 + 61)/2 = 55.5 → 56
      ++right;
    }
  }
  EXPECT_GT(left, 5);
  EXPECT_GT(right, 5);
}

// GENERATE_MIPMAP keeps the border on every level; a chain mixing bordered and borderless levels
// is incomplete, so the unit is disabled (the fragment keeps its colour).
TEST_F(Border, MipmapsAndCompleteness) {
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  const auto img = ramp(10 * 10, 8);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 10, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH), 6);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 1, GL_TEXTURE_BORDER), 1);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 3, GL_TEXTURE_WIDTH), 3);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 4, GL_TEXTURE_WIDTH), 0);
  // 1D too.
  GLuint t1 = 0;
  glGenTextures(1, &t1);
  glBindTexture(GL_TEXTURE_1D, t1);
  glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 10, 1, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 1, GL_TEXTURE_WIDTH), 6);
  EXPECT_EQ(level_param(GL_TEXTURE_1D, 3, GL_TEXTURE_WIDTH), 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDeleteTextures(1, &t1);
  // Level 1 replaced without a border: not mipmap complete.
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glColor4ub(1, 2, 3, 4);
  draw_s(GL_TEXTURE_2D, 0.0f, 1.0f);
  EXPECT_EQ(pixel(5, 1), (Px{1, 2, 3, 4}));
  // With the border back on level 1 it is complete again and the texture is read.
  std::vector<std::uint8_t> l1(6 * 6 * 4, 90);
  glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, l1.data());
  draw_s(GL_TEXTURE_2D, 0.0f, 1.0f);
  EXPECT_NE(pixel(5, 1), (Px{1, 2, 3, 4}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Depth textures with a border (ARB_depth_texture images are ordinary 1D/2D images): the
// border's depths are kept, read back and reached by CLAMP_TO_BORDER; compared too.
TEST_F(Border, DepthTexturesKeepTheirBorder) {
  glBindTexture(GL_TEXTURE_2D, tex);
  // 6 × 3 with border: 4 × 1 inside. Depths k·2^24 + k so that every value is distinct.
  std::vector<GLuint> img(18);
  for (std::size_t k = 0; k < img.size(); ++k) img[k] = static_cast<GLuint>((k + 1) * 0x0E000000u / 18u * 16u + k);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 6, 3, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, img.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH), 6);
  EXPECT_EQ(level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_BORDER), 1);
  std::vector<GLuint> back(18, 0);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, back.data());
  EXPECT_EQ(back, img);
  // A sub-image into the border corner (−1, −1), read back.
  const GLuint one = 0x12345678u;
  glTexSubImage2D(GL_TEXTURE_2D, 0, -1, -1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &one);
  img[0] = one;
  glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, back.data());
  EXPECT_EQ(back, img);
  // CLAMP_TO_BORDER NEAREST, no comparison, DEPTH_TEXTURE_MODE LUMINANCE: beyond s = 1 the
  // border texel of row 0 (image index 11), rounded to 8 bits: round(D·255 / (2^32 − 1)).
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  draw_s(GL_TEXTURE_2D, -0.5f, 1.5f);
  const auto lum = [](GLuint d) { return static_cast<int>((static_cast<unsigned long long>(d) * 255 * 2 + 0xFFFFFFFFull) / (2ull * 0xFFFFFFFFull)); };
  EXPECT_EQ(pixel(kW - 1, 1)[0], lum(img[11]));
  EXPECT_EQ(pixel(0, 1)[0], lum(img[6]));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
