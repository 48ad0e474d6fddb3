// tests/gl_pixels_test.cpp — glDrawPixels, glCopyPixels, glBitmap and glPixelZoom through GL
// (GL 1.5 §3.6.5, §3.7, §4.3.3), each pixel's expected value written here from the spec: images
// at the raster position (glRasterPos, glWindowPos) unpacked under the pixel store, zoomed and
// mirrored; bitmaps in the raster colour, the raster position's move, an invalid raster position;
// copies, overlapping ones too; the fragment operations (additive blending, the depth test
// against the raster position's depth, texturing at its coordinates); display lists holding
// them; GL_ZOOM_X/Y and GL_PIXEL_MODE_BIT; the errors. Also 1D and 3D textures, whose images
// take the same pixel path.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <vector>

namespace {

constexpr int kW = 16, kH = 12;
using Px = std::array<int, 4>;

class Pixels : public ::testing::Test {
 protected:
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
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
};

// A 3 × 2 RGBA image: pixel (i, j) = (10 + i, 20 + j, 30 + 10i + j, 255).
std::vector<std::uint8_t> image() {
  std::vector<std::uint8_t> img;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) img.insert(img.end(), {static_cast<std::uint8_t>(10 + i), static_cast<std::uint8_t>(20 + j),
                                                       static_cast<std::uint8_t>(30 + 10 * i + j), 255});
  return img;
}
Px pixel(int i, int j) { return {10 + i, 20 + j, 30 + 10 * i + j, 255}; }

// The smooth enables do not touch pixel rectangles (§3.12 antialiases points, lines and
// polygons): with all three on and blending by alpha, the image lands unchanged.
TEST_F(Pixels, SmoothEnablesLeavePixelRectanglesAlone) {
  glEnable(GL_POINT_SMOOTH);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const auto img = image();
  glWindowPos2i(2, 3);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(at(2 + i, 3 + j), pixel(i, j)) << i << "," << j;
  glBitmap(0, 0, 0, 0, 0, 0, nullptr);
  glRasterPos2i(0, 0);
  glCopyPixels(2, 3, 3, 2, GL_COLOR);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Pixels, DrawPixelsAtTheRasterPositionZoomedAndMirrored) {
  const auto img = image();
  glWindowPos2i(4, 3);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(at(4 + i, 3 + j), pixel(i, j)) << i << "," << j;
  EXPECT_EQ(at(7, 3), (Px{0, 0, 0, 0}));
  // Zoom 2 × 3 at (1, 5): image pixel (i, j) fills columns 1 + 2i .. 2 + 2i, rows 5 + 3j .. 7 + 3j.
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelZoom(2, 3);
  GLfloat z[2];
  glGetFloatv(GL_ZOOM_X, &z[0]);
  glGetFloatv(GL_ZOOM_Y, &z[1]);
  EXPECT_EQ(z[0], 2.0f);
  EXPECT_EQ(z[1], 3.0f);
  glWindowPos2i(1, 5);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  for (int y = 5; y < 11; ++y)
    for (int x = 1; x < 7; ++x) EXPECT_EQ(at(x, y), pixel((x - 1) / 2, (y - 5) / 3)) << x << "," << y;
  // Mirrored in x: zoom -1 from x = 10: image column i covers [9 - i, 10 - i).
  glClear(GL_COLOR_BUFFER_BIT);
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelZoom(-1, 1);
  glWindowPos2i(10, 0);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glPopAttrib();
  glGetFloatv(GL_ZOOM_X, &z[0]);
  EXPECT_EQ(z[0], 2.0f);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(at(9 - i, 1), pixel(i, 1));
  // Other formats and the unpack state: BGR of unsigned shorts, rows of 4 pixels, 1 skipped.
  glClear(GL_COLOR_BUFFER_BIT);
  glPixelZoom(1, 1);
  std::vector<GLushort> bgr(4 * 3 * 2, 0);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      GLushort* p = &bgr[static_cast<std::size_t>((j * 4 + i + 1) * 3)];
      p[0] = 0xFFFF, p[1] = static_cast<GLushort>(257 * (i + 1)), p[2] = 0;  // B, G, R
    }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glWindowPos2i(0, 0);
  glDrawPixels(3, 2, GL_BGR, GL_UNSIGNED_SHORT, bgr.data());
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  EXPECT_EQ(at(2, 1), (Px{0, 3, 255, 255}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Pixels, FragmentOperationsApply) {
  const auto img = image();
  // Additive blending over a cleared grey.
  glClearColor(100.0f / 255, 0, 1, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glWindowPos2i(0, 0);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glDisable(GL_BLEND);
  EXPECT_EQ(at(1, 1), (Px{111, 21, 255, 255}));
  // The depth test against the raster position's depth: at 0.75 behind a buffer cleared to 0.5.
  glClearDepth(0.5);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glWindowPos3f(0, 0, 0.75f);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(at(0, 0), (Px{100, 0, 255, 0}));  // the clear colour stays
  glWindowPos3f(0, 0, 0.25f);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(at(0, 0), pixel(0, 0));
  glDisable(GL_DEPTH_TEST);
  // Texturing at the raster position's coordinates: REPLACE with the texel at (0.75, 0.25).
  const std::uint8_t tex[2 * 2 * 4] = {1, 2, 3, 4, 200, 201, 202, 203, 5, 6, 7, 8, 9, 10, 11, 12};
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glTexCoord2f(0.75f, 0.25f);
  glWindowPos2i(5, 5);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glDisable(GL_TEXTURE_2D);
  EXPECT_EQ(at(6, 6), (Px{200, 201, 202, 203}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Pixels, BitmapsInTheRasterColourAndTheMove) {
  // 5 × 2, rows bottom first, MSB first: row 0 = 1 0 1 1 0, row 1 = 0 1 0 0 1.
  const GLubyte bits[2] = {0xB0, 0x48};
  glColor3f(0, 1, 0);
  glWindowPos2i(3, 4);  // takes the current colour as the raster colour
  glColor3f(1, 0, 0);   // later colours do not reach it
  glBitmap(5, 2, 1, 0, 7, 1, bits);
  const int row0[5] = {1, 0, 1, 1, 0}, row1[5] = {0, 1, 0, 0, 1};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(at(2 + i, 4)[1], row0[i] ? 255 : 0) << i;
    EXPECT_EQ(at(2 + i, 5)[1], row1[i] ? 255 : 0) << i;
    EXPECT_EQ(at(2 + i, 4)[0], 0);
  }
  GLfloat pos[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  EXPECT_EQ(pos[0], 10.0f);
  EXPECT_EQ(pos[1], 5.0f);
  // A NULL bitmap only moves the raster position.
  glBitmap(0, 0, 0, 0, -4, 2, nullptr);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  EXPECT_EQ(pos[0], 6.0f);
  EXPECT_EQ(pos[1], 7.0f);
  // An invalid raster position: nothing drawn, no move.
  glRasterPos4f(0, 0, 0, -1);  // w < 0: clipped
  GLboolean valid = GL_TRUE;
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  EXPECT_FALSE(valid);
  glClear(GL_COLOR_BUFFER_BIT);
  glBitmap(5, 2, 0, 0, 3, 3, bits);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) ASSERT_EQ(at(x, y), (Px{0, 0, 0, 0}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Pixels, CopyPixelsOverlappingToo) {
  const auto img = image();
  glWindowPos2i(0, 0);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glWindowPos2i(5, 6);
  glCopyPixels(0, 0, 3, 2, GL_COLOR);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(at(5 + i, 6 + j), pixel(i, j));
  // Onto itself shifted by one: the source is read before anything is written.
  glWindowPos2i(1, 0);
  glCopyPixels(0, 0, 3, 2, GL_COLOR);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(at(1 + i, j), pixel(i, j));
  EXPECT_EQ(at(0, 0), pixel(0, 0));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Pixels, DisplayListsKeepTheImagesOfTheCompile) {
  auto img = image();
  const GLubyte bits[2] = {0xF8, 0xF8};
  glNewList(1, GL_COMPILE);
  glWindowPos2i(2, 2);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glWindowPos2i(8, 8);
  glBitmap(5, 2, 0, 0, 0, 0, bits);
  glEndList();
  img.assign(img.size(), 0);  // the client's memory changes after the compile
  glColor3f(1, 1, 1);
  glCallList(1);
  EXPECT_EQ(at(3, 3), pixel(1, 1));
  EXPECT_EQ(at(12, 9), (Px{255, 255, 255, 255}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Pixels, DepthAndStencilImagesAndCopies) {
  // Depth: 2 × 2 unsigned shorts k become k · 65537 in the 32-bit buffer; the fragments take
  // the raster colour and pass the depth test against their own depths.
  const GLushort depth[4] = {0, 1000, 65535, 32768};
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0, 0, 1);
  glWindowPos2i(2, 3);
  glDrawPixels(2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, depth);
  GLuint got[4] = {};
  glReadPixels(2, 3, 2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, got);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(got[i], depth[i] * 65537u) << i;
  EXPECT_EQ(at(3, 4), (Px{0, 0, 255, 255}));
  // Copied to (6, 0) with zoom 2: each value over 2 × 2 pixels.
  glPixelZoom(2, 2);
  glWindowPos2i(6, 0);
  glCopyPixels(2, 3, 2, 2, GL_DEPTH);
  glPixelZoom(1, 1);
  GLuint copied[16] = {};
  glReadPixels(6, 0, 4, 4, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, copied);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(copied[y * 4 + x], depth[(y / 2) * 2 + x / 2] * 65537u) << x << "," << y;
  glDisable(GL_DEPTH_TEST);
  // Stencil: indices through the write mask 0x0F over a buffer cleared to 0xA0; nothing else.
  glClearStencil(0xA0);
  glClear(GL_STENCIL_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  glStencilMask(0x0F);
  const GLubyte idx[3] = {0x12, 0xFF, 0x07};
  glWindowPos2i(1, 1);
  glDrawPixels(3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, idx);
  GLubyte st[5] = {};
  glReadPixels(0, 1, 5, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  EXPECT_EQ(st[0], 0xA0);
  EXPECT_EQ(st[1], 0xA2);
  EXPECT_EQ(st[2], 0xAF);
  EXPECT_EQ(st[3], 0xA7);
  EXPECT_EQ(at(2, 1), (Px{0, 0, 0, 0}));  // no colour written
  // Copied within the buffer (mask 0xFF), and a stencil bitmap in a display list.
  glStencilMask(0xFF);
  glWindowPos2i(1, 5);
  glCopyPixels(1, 1, 3, 1, GL_STENCIL);
  glReadPixels(1, 5, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  EXPECT_EQ(st[0], 0xA2);
  EXPECT_EQ(st[2], 0xA7);
  const GLubyte bits = 0xA0;  // 1 0 1
  glNewList(1, GL_COMPILE);
  glWindowPos2i(0, 8);
  glDrawPixels(3, 1, GL_STENCIL_INDEX, GL_BITMAP, &bits);
  glEndList();
  glCallList(1);
  glReadPixels(0, 8, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  EXPECT_EQ(st[0], 1);
  EXPECT_EQ(st[1], 0);
  EXPECT_EQ(st[2], 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glBitmap's corner is (⌊x − xorig⌋, ⌊y − yorig⌋) (§3.7); an occlusion query counts the
// fragments of pixel rectangles; a copy from partly outside the window copies the inside part.
TEST_F(Pixels, BitmapCornerQueriesAndClippedCopies) {
  const GLubyte bit = 0x80;
  glWindowPos2f(10.7f, 3.9f);
  glBitmap(1, 1, 0, 0, 0, 0, &bit);
  EXPECT_EQ(at(10, 3), (Px{255, 255, 255, 255}));
  EXPECT_EQ(at(11, 3), (Px{0, 0, 0, 0}));
  GLuint q = 0, n = 0;
  glGenQueries(1, &q);
  glBeginQuery(GL_SAMPLES_PASSED, q);
  const auto img = image();
  glWindowPos2i(0, 0);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glWindowPos2i(kW - 1, 0);  // one column of three inside the window
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glEndQuery(GL_SAMPLES_PASSED);
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &n);
  EXPECT_EQ(n, 6u + 2u);
  // Source from x = -1: its first column is outside, so the copy starts one to the right.
  glClear(GL_COLOR_BUFFER_BIT);
  glWindowPos2i(0, 0);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glWindowPos2i(5, 5);
  glCopyPixels(-1, 0, 4, 2, GL_COLOR);
  EXPECT_EQ(at(5, 5), (Px{0, 0, 0, 0}));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(at(6 + i, 5), pixel(i, 0));
  glCopyPixels(-100000, -100000, 2000000000, 2000000000, GL_COLOR);  // huge: only the window is read
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Pixel transfer (§3.6.5, §4.3.2): scale and bias, the colour maps, colour indices through the
// index maps (also as a bitmap and into a texture), depth scale and bias, index shift and
// offset of stencil indices, on draws, copies and reads; the maps' queries and GL_PIXEL_MODE_BIT.
TEST_F(Pixels, PixelTransfer) {
  auto to8 = [](float v) { v = v > 0 ? (v < 1 ? v : 1) : 0; return static_cast<int>(std::nearbyint(v * 255.0)); };
  const auto img = image();
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelTransferf(GL_BLUE_SCALE, -1.0f);
  glWindowPos2i(0, 0);
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i) {
      const Px p = pixel(i, j);
      EXPECT_EQ(at(i, j), (Px{to8(static_cast<float>(p[0]) / 255.0f * 0.5f), to8(static_cast<float>(p[1]) / 255.0f + 0.25f), 0, 255}));
    }
  // A read goes through the same transfer: red halved again.
  GLubyte px[4] = {};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], to8(static_cast<float>(at(1, 1)[0]) / 255.0f * 0.5f));
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_BLUE_SCALE, 1.0f);
  // The colour maps: red through {0, 1} (a step at one half), alpha through {1}.
  const GLfloat step[2] = {0, 1}, one[1] = {1};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, step);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 1, one);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  const GLubyte two[8] = {100, 7, 8, 9, 200, 7, 8, 9};
  glDrawPixels(2, 1, GL_RGBA, GL_UNSIGNED_BYTE, two);
  // Every component is mapped: green and blue through their initial maps, {0}.
  EXPECT_EQ(at(0, 0), (Px{0, 0, 0, 255}));
  EXPECT_EQ(at(1, 0), (Px{255, 0, 0, 255}));
  // Colour indices through the I_TO_* maps (size 4: index & 3), shifted left by one, plus one.
  const GLfloat ir[4] = {0, 0.25f, 0.5f, 1}, ig[4] = {1, 1, 0, 0}, ib[4] = {0, 0, 0, 0}, ia[4] = {1, 1, 1, 1};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, ir);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 4, ig);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, ib);
  glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 4, ia);
  glPixelTransferi(GL_INDEX_SHIFT, 1);
  glPixelTransferi(GL_INDEX_OFFSET, 1);
  const GLubyte idx[2] = {0, 1};  // -> 1 and 3
  glWindowPos2i(4, 0);
  glDrawPixels(2, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, idx);
  EXPECT_EQ(at(4, 0), (Px{64, 255, 0, 255}));
  EXPECT_EQ(at(5, 0), (Px{255, 0, 0, 255}));
  // A COLOR_INDEX bitmap into a texture: bits 1 0 -> indices 1, 0 -> shifted 3, 1.
  const GLubyte bits = 0x80;
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_COLOR_INDEX, GL_BITMAP, &bits);
  GLubyte texels[8] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  EXPECT_EQ(texels[0], 255);  // index 3
  EXPECT_EQ(texels[4], 64);   // index 1
  glPopAttrib();
  GLint shift = -1;
  glGetIntegerv(GL_INDEX_SHIFT, &shift);
  EXPECT_EQ(shift, 0);
  GLint size = 0;
  glGetIntegerv(GL_PIXEL_MAP_I_TO_R_SIZE, &size);  // the maps stay
  EXPECT_EQ(size, 4);
  GLushort us[4] = {};
  glGetPixelMapusv(GL_PIXEL_MAP_I_TO_R, us);
  EXPECT_EQ(us[1], 16384);  // 0.25 · 65535 = 16383.75
  GLuint ui[4] = {};
  glGetPixelMapuiv(GL_PIXEL_MAP_I_TO_R, ui);
  EXPECT_EQ(ui[3], 4294967295u);
  // Depth scale and bias on a depth image; stencil indices shifted and offset.
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
  const GLfloat d[1] = {0.5f};
  glWindowPos2i(8, 8);
  glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
  glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
  GLfloat got = 0;
  glReadPixels(8, 8, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &got);
  EXPECT_NEAR(got, 0.5f, 1e-7f);
  glDisable(GL_DEPTH_TEST);
  glPixelTransferi(GL_INDEX_SHIFT, 2);
  glPixelTransferi(GL_INDEX_OFFSET, 1);
  const GLubyte sidx[1] = {3};  // -> 13
  glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sidx);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_INDEX_OFFSET, 0);
  GLubyte sv = 0;
  glReadPixels(8, 8, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &sv);
  EXPECT_EQ(sv, 13);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  auto err = [] { return glGetError(); };
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, ir);  // not a power of two
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, ir);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glPixelMapfv(GL_TEXTURE_2D, 1, ir);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glPixelTransferf(GL_TEXTURE_2D, 1);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
}

// 1D textures (GL 1.5 §3.8): a 1D texture samples by s alone. Quads with t varying wildly, under
// every filter and wrap, give the same bytes as a 2D texture of height 1 sampled at t = 1/2 (the
// same texels, the same λ from s); glTexSubImage1D, glCopyTexImage1D and glCopyTexSubImage1D
// write the level; the queries and errors.
TEST_F(Pixels, OneDimensionalTextures) {
  std::vector<std::uint8_t> texels(16 * 4);
  for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<std::uint8_t>(37 * i + 11);
  const GLenum filters[][2] = {{GL_NEAREST, GL_NEAREST}, {GL_LINEAR, GL_LINEAR}, {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR},
                               {GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST}};
  const GLenum wraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP};
  GLuint t1 = 0, t2 = 0;
  glGenTextures(1, &t1);
  glGenTextures(1, &t2);
  glBindTexture(GL_TEXTURE_1D, t1);
  glTexParameteri(GL_TEXTURE_1D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  glBindTexture(GL_TEXTURE_2D, t2);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_1D, &bound);
  EXPECT_EQ(bound, static_cast<GLint>(t1));
  auto draw = [&](bool one_d) {
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(one_d ? GL_TEXTURE_1D : GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    const float s0 = -0.7f, s1 = 2.3f;
    glTexCoord2f(s0, one_d ? -3.0f : 0.5f), glVertex2f(-1, -1);
    glTexCoord2f(s1, one_d ? 5.0f : 0.5f), glVertex2f(1, -1);
    glTexCoord2f(s1 * 0.5f, one_d ? 0.25f : 0.5f), glVertex2f(1, 1);
    glTexCoord2f(s0 * 2.0f, one_d ? 9.0f : 0.5f), glVertex2f(-1, 1);
    glEnd();
    glDisable(one_d ? GL_TEXTURE_1D : GL_TEXTURE_2D);
    glFinish();
    return buf;
  };
  for (const auto& f : filters)
    for (const GLenum w : wraps) {
      for (const GLenum target : {GL_TEXTURE_1D, GL_TEXTURE_2D}) {
        glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(f[0]));
        glTexParameteri(target, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(f[1]));
        glTexParameteri(target, GL_TEXTURE_WRAP_S, static_cast<GLint>(w));
      }
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      EXPECT_EQ(draw(true), draw(false)) << f[0] << " " << w;
    }
  // glTexSubImage1D and the copies write the level.
  const GLubyte red[8] = {255, 0, 0, 255, 255, 0, 0, 255};
  glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, red);
  std::vector<GLubyte> back(16 * 4);
  glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back[3 * 4], 255);
  EXPECT_EQ(back[4 * 4 + 1], 0);
  EXPECT_EQ(back[2 * 4], texels[2 * 4]);
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 0, 0, 0, 2);
  glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back[1], 255);
  EXPECT_EQ(back[0], 0);
  glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, 0, 0, 8, 0);
  GLint width = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 8);
  glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 64);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glBindTexture(GL_TEXTURE_2D, t1);  // first bound as 1D
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

// 3D textures (GL 1.5 §3.8: glTexImage3D, glTexSubImage3D, glCopyTexSubImage3D, GL_TEXTURE_3D).
// What is drawn is held to what follows from the spec without a second implementation: a quad
// at a slice's r (also divided by a q that is not 1) equals the 2D texture of that slice drawn
// with the same s, t and q, under every filter and wrap; a depth-1 texture at any constant r
// equals its 2D texture under every filter (mipmaps generated); r's derivatives choose the
// level. Then the pixel store's IMAGE_HEIGHT and SKIP_IMAGES on unpack and pack, sub-images,
// copies into a slice, the proxy, the enable's priority, attribute groups, display lists, the
// queries and the errors (the level unchanged).

// Texels replace the fragment's colour; images pack without row padding.
void volume_setup() {
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

// A quad over the window with (s, t) from the corners given and r constant, each coordinate
// of a vertex multiplied by its q (so that s/q, t/q, r/q are the values given at the vertices);
// the colour buffer's bytes after it.
std::vector<std::uint8_t> textured_quad(const std::vector<std::uint8_t>& buf, GLenum enable, float r, const std::array<float, 4>& q,
                                        float s0 = -0.6f, float s1 = 1.7f) {
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(enable);
  const float st[4][2] = {{s0, -0.3f}, {s1, 0.2f}, {s1 * 0.7f, 1.9f}, {s0 * 2.0f, 1.1f}};
  const float xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    glTexCoord4f(st[i][0] * q[i], st[i][1] * q[i], r * q[i], q[i]);
    glVertex2f(xy[i][0], xy[i][1]);
  }
  glEnd();
  glDisable(enable);
  glFinish();
  return buf;
}

// A W × H × D RGBA volume whose texels differ from slice to slice.
std::vector<std::uint8_t> volume(int w, int h, int d, int seed) {
  std::vector<std::uint8_t> v;
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i)
        v.insert(v.end(), {static_cast<std::uint8_t>(37 * i + 11 * j + 71 * k + seed), static_cast<std::uint8_t>(13 * i * j + 29 * k),
                           static_cast<std::uint8_t>(200 - 9 * i + 5 * k * k), static_cast<std::uint8_t>(255 - 17 * k - j)});
  return v;
}

std::array<int, 4> texel(const std::vector<std::uint8_t>& v, int w, int h, int i, int j, int k) {
  const std::uint8_t* p = &v[(static_cast<std::size_t>(k * h + j) * w + i) * 4];
  return {p[0], p[1], p[2], p[3]};
}

void set_filters(GLenum target, GLenum min, GLenum mag, GLenum wrap) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min));
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(mag));
  glTexParameteri(target, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
  glTexParameteri(target, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
}

// A quad at slice k's centre r reads slice k alone (γ = 0 for LINEAR): the 2D texture of that
// slice, byte for byte, for NEAREST and LINEAR under every wrap, with q = 1 and with q varying
// per vertex (r/q must be formed as s/q and t/q are: without the division r·q picks another slice).
TEST_F(Pixels, VolumeEachSliceIsItsTwoDimensionalTexture) {
  volume_setup();
  constexpr int w = 5, h = 4, d = 6;
  const auto v = volume(w, h, d, 3);
  GLuint t3 = 0, t2 = 0;
  glGenTextures(1, &t3);
  glGenTextures(1, &t2);
  glBindTexture(GL_TEXTURE_3D, t3);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, t2);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  const GLenum wraps[] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
  const std::array<float, 4> unit{1, 1, 1, 1}, varying{1.0f, 2.5f, 0.75f, 3.0f};
  int compared = 0, differ_from_other_slice = 0;
  for (int k = 0; k < d; ++k) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, &v[static_cast<std::size_t>(k) * w * h * 4]);
    const float r = (static_cast<float>(k) + 0.5f) / d;
    for (const GLenum f : {GL_NEAREST, GL_LINEAR})
      for (const GLenum wrap : wraps)
        for (const auto& q : {unit, varying}) {
          glBindTexture(GL_TEXTURE_3D, t3);
          set_filters(GL_TEXTURE_3D, f, f, wrap);
          set_filters(GL_TEXTURE_2D, f, f, wrap);
          const auto a = textured_quad(buf, GL_TEXTURE_3D, r, q), b = textured_quad(buf, GL_TEXTURE_2D, 0.0f, q);
          EXPECT_EQ(a, b) << "slice " << k << " filter " << f << " wrap " << wrap << " q " << q[1];
          ++compared;
          // The same quad at the next slice's r draws other bytes.
          if (textured_quad(buf, GL_TEXTURE_3D, (static_cast<float>((k + 1) % d) + 0.5f) / d, q) != b) ++differ_from_other_slice;
        }
  }
  EXPECT_EQ(differ_from_other_slice, compared);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::printf("%d slice draws == their 2D textures\n", compared);
}

// A depth-1 3D texture with WRAP_R CLAMP_TO_EDGE reads its one slice with weight 1 at every r, and
// with r constant its λ is the 2D one: the 2D texture's bytes under every filter (the chains
// generated by GENERATE_MIPMAP, the 3D one halving its 1-texel depth as a size-1 side).
TEST_F(Pixels, VolumeDepthOneIsTheTwoDimensionalTexture) {
  volume_setup();
  constexpr int w = 16, h = 8;
  const auto v = volume(w, h, 1, 7);
  GLuint t3 = 0, t2 = 0;
  glGenTextures(1, &t3);
  glGenTextures(1, &t2);
  glBindTexture(GL_TEXTURE_3D, t3);
  glTexParameteri(GL_TEXTURE_3D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, w, h, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  glBindTexture(GL_TEXTURE_2D, t2);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  GLint depth = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 3, GL_TEXTURE_DEPTH, &depth);
  EXPECT_EQ(depth, 1);
  const GLenum filters[][2] = {{GL_NEAREST, GL_NEAREST},
                               {GL_LINEAR, GL_LINEAR},
                               {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR},
                               {GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST},
                               {GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR},
                               {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR}};
  const GLenum wraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP};
  int compared = 0;
  for (const auto& f : filters)
    for (const GLenum wrap : wraps) {
      set_filters(GL_TEXTURE_2D, f[0], f[1], wrap);
      glBindTexture(GL_TEXTURE_3D, t3);
      set_filters(GL_TEXTURE_3D, f[0], f[1], wrap);
      for (const float r : {0.5f, -3.25f, 7.0f}) {
        // s over several repeats: minified, so that the mipmap filters read levels past 0.
        EXPECT_EQ(textured_quad(buf, GL_TEXTURE_3D, r, {1, 1, 1, 1}, -3.0f, 5.5f), textured_quad(buf, GL_TEXTURE_2D, 0.0f, {1, 1, 1, 1}, -3.0f, 5.5f))
            << f[0] << " " << wrap << " r " << r;
        ++compared;
      }
    }
  std::printf("%d depth-1 draws == 2D\n", compared);
}

// λ takes ρ from ∂w/∂x too (w = depth·r): with levels of constant colours the level read shows
// it. r runs 0..R across the window while s and t stay almost constant.
TEST_F(Pixels, VolumeRDerivativesChooseTheLevel) {
  volume_setup();
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_3D, t);
  for (int l = 0, n = 16; n >= 1; ++l, n /= 2) {
    std::vector<std::uint8_t> lv(static_cast<std::size_t>(n) * n * n * 4);
    for (std::size_t i = 0; i < lv.size(); i += 4) lv[i] = static_cast<std::uint8_t>(40 * l), lv[i + 3] = 255;
    glTexImage3D(GL_TEXTURE_3D, l, GL_RGBA, n, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, lv.data());
  }
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int level = 0; level <= 3; ++level) {
    // ∂r/∂x = R / kW, ρ = 16·R/kW = 2^level: λ = level exactly.
    const float R = static_cast<float>(kW) * static_cast<float>(1 << level) / 16.0f;
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_3D);
    glBegin(GL_QUADS);
    glTexCoord3f(0.25f, 0.25f, 0.0f), glVertex2f(-1, -1);
    glTexCoord3f(0.25f, 0.25f, R), glVertex2f(1, -1);
    glTexCoord3f(0.25f, 0.25f, R), glVertex2f(1, 1);
    glTexCoord3f(0.25f, 0.25f, 0.0f), glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_3D);
    glFinish();
    for (int p = 0; p < kW * kH; ++p) ASSERT_EQ(buf[static_cast<std::size_t>(p) * 4], 40 * level) << "pixel " << p << " level " << level;
  }
}

// The cube map's enable wins over 3D's, 3D's over 2D's and 2D's over 1D's (§3.8.15).
TEST_F(Pixels, VolumeEnablePriority) {
  volume_setup();
  const std::uint8_t red[4] = {255, 0, 0, 255}, green[4] = {0, 255, 0, 255}, blue[4] = {0, 0, 255, 255}, white[4] = {255, 255, 255, 255};
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, green);
  for (GLenum face = GL_TEXTURE_CUBE_MAP_POSITIVE_X; face <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z; ++face)
    glTexImage2D(face, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
  for (const GLenum t : {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP}) {
    glTexParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  auto centre = [&](std::initializer_list<GLenum> enables) {
    for (const GLenum e : enables) glEnable(e);
    glBegin(GL_QUADS);
    glTexCoord3f(0.5f, 0.5f, 0.5f);
    glVertex2f(-1, -1), glVertex2f(1, -1), glVertex2f(1, 1), glVertex2f(-1, 1);
    glEnd();
    for (const GLenum e : enables) glDisable(e);
    glFinish();
    const std::uint8_t* p = &buf[static_cast<std::size_t>((kH / 2) * kW + kW / 2) * 4];
    return std::array<int, 4>{p[0], p[1], p[2], p[3]};
  };
  EXPECT_EQ(centre({GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D}), (std::array<int, 4>{0, 255, 0, 255}));
  EXPECT_EQ(centre({GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP}), (std::array<int, 4>{0, 0, 255, 255}));
  EXPECT_EQ(centre({GL_TEXTURE_1D, GL_TEXTURE_2D}), (std::array<int, 4>{255, 0, 0, 255}));
  EXPECT_EQ(centre({GL_TEXTURE_1D, GL_TEXTURE_3D}), (std::array<int, 4>{0, 255, 0, 255}));
  glEnable(GL_TEXTURE_3D);
  EXPECT_TRUE(glIsEnabled(GL_TEXTURE_3D));
  GLboolean on = GL_FALSE;
  glGetBooleanv(GL_TEXTURE_3D, &on);
  EXPECT_TRUE(on);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// UNPACK_IMAGE_HEIGHT, UNPACK_SKIP_IMAGES (with ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS and ALIGNMENT):
// image k of a 3D image starts (skip_images + k) · image_height · row stride bytes in (§3.8.1).
// glGetTexImage packs under PACK_IMAGE_HEIGHT and PACK_SKIP_IMAGES the same way, and writes
// nothing else.
TEST_F(Pixels, VolumeImageHeightAndSkipImages) {
  volume_setup();
  constexpr int w = 3, h = 2, d = 3;
  const auto v = volume(w, h, d, 5);
  // RGB bytes: row_length 4 (12 bytes, aligned to 4), image_height 5 rows, skip 2 images, 1 row,
  // 1 pixel.
  const std::size_t row = 12, image = 5 * row;
  std::vector<std::uint8_t> client(7 * image, 0xEE);
  auto at = [&](int i, int j, int k) { return (2 + static_cast<std::size_t>(k)) * image + (1 + static_cast<std::size_t>(j)) * row + (1 + static_cast<std::size_t>(i)) * 3; };
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const auto c = texel(v, w, h, i, j, k);
        for (int n = 0; n < 3; ++n) client[at(i, j, k) + static_cast<std::size_t>(n)] = static_cast<std::uint8_t>(c[static_cast<std::size_t>(n)]);
      }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 5);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  GLint got = 0;
  glGetIntegerv(GL_UNPACK_IMAGE_HEIGHT, &got);
  EXPECT_EQ(got, 5);
  glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &got);
  EXPECT_EQ(got, 2);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, w, h, d, 0, GL_RGB, GL_UNSIGNED_BYTE, client.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // Back with the default pack store (alignment 1 from SetUp): w·h·d RGBA texels, alpha 255.
  std::vector<std::uint8_t> back(static_cast<std::size_t>(w) * h * d * 4);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  for (int k = 0; k < d; ++k)
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        auto c = texel(v, w, h, i, j, k);
        c[3] = 255;
        ASSERT_EQ(texel(back, w, h, i, j, k), c) << i << " " << j << " " << k;
      }
  // Packed: image_height 4 rows of 3 RGBA pixels, skip 1 image: image k at (1 + k)·48 bytes;
  // the rows past the image's 2 and the skipped image keep their bytes.
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 4);
  glPixelStorei(GL_PACK_SKIP_IMAGES, 1);
  std::vector<std::uint8_t> packed(5 * 48, 0xAB);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, packed.data());
  for (std::size_t b = 0; b < packed.size(); ++b) {
    const std::size_t img = b / 48, in = b % 48;
    if (img >= 1 && img <= 3 && in < 24) {
      const int k = static_cast<int>(img) - 1, j = static_cast<int>(in / 12), i = static_cast<int>(in % 12 / 4);
      ASSERT_EQ(packed[b], back[(static_cast<std::size_t>(k * h + j) * w + i) * 4 + in % 4]) << b;
    } else {
      ASSERT_EQ(packed[b], 0xAB) << b;
    }
  }
  // 2D images ignore both (§3.6.4): a 2D upload under the same store reads the first image.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, client.data() + 2 * image);
  std::vector<std::uint8_t> flat(static_cast<std::size_t>(w) * h * 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, flat.data());
  EXPECT_EQ(std::vector<std::uint8_t>(back.begin(), back.begin() + w * h * 4), flat);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glTexSubImage3D writes its box alone; glCopyTexSubImage3D copies a framebuffer rectangle into
// one slice; the errors leave the level as it was.
TEST_F(Pixels, VolumeSubImagesAndCopies) {
  volume_setup();
  constexpr int w = 4, h = 3, d = 5;
  auto v = volume(w, h, d, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  const auto sub = volume(2, 2, 3, 99);
  glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 2, 2, 2, 3, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        std::copy_n(&sub[(static_cast<std::size_t>(k * 2 + j) * 2 + i) * 4], 4, &v[(static_cast<std::size_t>((k + 2) * h + j + 1) * w + i + 1) * 4]);
  std::vector<std::uint8_t> back(v.size());
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, v);
  // Errors: outside the level, negative sizes, no level, another target; nothing changes.
  glTexSubImage3D(GL_TEXTURE_3D, 0, 3, 0, 0, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 4, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, -1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexSubImage3D(GL_TEXTURE_3D, 1, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexSubImage3D(GL_TEXTURE_3D, 12, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, sub.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));  // depth data for a colour texture (GL 1.5 §3.8.1)
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, v);

  // The copy: the window's lower-left 3 × 2 pixels, cleared to a colour, into slice 4 at (1, 1).
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 4, 0, 0, 3, 2);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int j = 1; j < 3; ++j)
    for (int i = 1; i < 4; ++i) {
      std::uint8_t* p = &v[(static_cast<std::size_t>(4 * h + j) * w + i) * 4];
      p[0] = 51, p[1] = 102, p[2] = 153, p[3] = 255;
    }
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, v);
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 5, 0, 0, 1, 1);  // slice 5 of 5
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 2, 0, 0, 0, 0, 3, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, -1, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glCopyTexSubImage3D(GL_TEXTURE_3D, 2, 0, 0, 0, 0, 0, 1, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glCopyTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 0, 1, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1 << 30, 1 << 30);  // refused before any read
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, v);
}

// glTexImage3D's errors (§3.8.1) leave the texture as it was; the proxy records what could be
// made; the queries.
TEST_F(Pixels, VolumeImageErrorsProxyAndQueries) {
  volume_setup();
  const auto v = volume(2, 2, 2, 0);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  struct Case {
    GLenum target;
    GLint level, internal;
    GLsizei w, h, d;
    GLint border;
    GLenum format, type, error;
  };
  const Case cases[] = {
      {GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
      {GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
      {GL_TEXTURE_3D, -1, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_3D, 12, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_3D, 0, 0x1234, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_3D, 0, GL_RGBA, -1, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, -2, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_3D, 0, GL_RGBA, 4096, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 2049, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},
      {GL_TEXTURE_3D, 0, GL_RGBA, 3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, GL_INVALID_VALUE},  // d < 2·border
      {GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, 0x1234, GL_UNSIGNED_BYTE, GL_INVALID_ENUM},
      {GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, 0x1234, GL_INVALID_ENUM},
      {GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, GL_INVALID_OPERATION},
      // Sizes within MAX_3D_TEXTURE_SIZE whose texels would take 32 GiB: out of memory, never a crash.
      {GL_TEXTURE_3D, 0, GL_RGBA, 2048, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE, GL_OUT_OF_MEMORY},
  };
  std::vector<std::uint8_t> back(v.size());
  for (const Case& c : cases) {
    glTexImage3D(c.target, c.level, c.internal, c.w, c.h, c.d, c.border, c.format, c.type, nullptr);
    EXPECT_EQ(glGetError(), c.error) << c.target << " level " << c.level << " " << c.w << "x" << c.h << "x" << c.d;
    glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
    ASSERT_EQ(back, v);
  }
  // The 2D entry points refuse 3D targets.
  glTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexImage2D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glCopyTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 1, 1, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glCopyTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 1, 1);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, v);

  // Queries.
  GLint n = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &n);
  EXPECT_EQ(n, 2048);
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &n);
  EXPECT_EQ(n, 2);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH, &n);
  EXPECT_EQ(n, 0);  // no 2D image
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, v.data());
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH, &n);
  EXPECT_EQ(n, 1);
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 12, GL_TEXTURE_WIDTH, &n);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &n);
  EXPECT_EQ(n, GL_MIRRORED_REPEAT);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_NEAREST);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));

  // The proxy: a size that can be made is recorded, one that cannot reads back 0, no error.
  auto proxy = [&](GLsizei w, GLsizei h, GLsizei d, GLint level = 0) {
    glTexImage3D(GL_PROXY_TEXTURE_3D, level, GL_RGB, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    std::array<GLint, 3> s{-1, -1, -1};
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, level, GL_TEXTURE_WIDTH, &s[0]);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, level, GL_TEXTURE_HEIGHT, &s[1]);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, level, GL_TEXTURE_DEPTH, &s[2]);
    return s;
  };
  EXPECT_EQ(proxy(64, 32, 16), (std::array<GLint, 3>{64, 32, 16}));
  GLint internal = 0;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
  EXPECT_EQ(internal, GL_RGB);
  EXPECT_EQ(proxy(4096, 1, 1), (std::array<GLint, 3>{0, 0, 0}));
  EXPECT_EQ(proxy(2048, 2048, 2048), (std::array<GLint, 3>{0, 0, 0}));
  EXPECT_EQ(proxy(2048, 2048, 64, 3), (std::array<GLint, 3>{2048, 2048, 64}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGB, 4, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));  // a border other than 0 or 1 is an error, proxy or not
  // The real texture is untouched by its proxy.
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &n);
  EXPECT_EQ(n, 2);
}

// Bindings, GL_TEXTURE_BIT and GL_ENABLE_BIT, deletion, a name first bound to another target.
TEST_F(Pixels, VolumeBindingsAndAttributeGroups) {
  volume_setup();
  GLuint t[2] = {0, 0};
  glGenTextures(2, t);
  glBindTexture(GL_TEXTURE_3D, t[0]);
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_3D, &bound);
  EXPECT_EQ(bound, static_cast<GLint>(t[0]));
  EXPECT_TRUE(glIsTexture(t[0]));
  glPushAttrib(GL_TEXTURE_BIT | GL_ENABLE_BIT);
  glBindTexture(GL_TEXTURE_3D, t[1]);
  glEnable(GL_TEXTURE_3D);
  glPopAttrib();
  glGetIntegerv(GL_TEXTURE_BINDING_3D, &bound);
  EXPECT_EQ(bound, static_cast<GLint>(t[0]));
  EXPECT_FALSE(glIsEnabled(GL_TEXTURE_3D));
  glEnable(GL_TEXTURE_3D);
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_TEXTURE_3D);
  glPopAttrib();
  EXPECT_TRUE(glIsEnabled(GL_TEXTURE_3D));
  glBindTexture(GL_TEXTURE_2D, t[0]);  // first bound as 3D
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glDeleteTextures(1, &t[0]);
  glGetIntegerv(GL_TEXTURE_BINDING_3D, &bound);
  EXPECT_EQ(bound, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Display lists (§5.4): glTexImage3D and glTexSubImage3D keep the bytes of the compile under its
// pixel store; glCopyTexSubImage3D is compiled; the proxy executes at once.
TEST_F(Pixels, VolumeDisplayLists) {
  volume_setup();
  constexpr int w = 2, h = 2, d = 3;
  auto v = volume(w, h, d, 4);
  std::vector<std::uint8_t> client(static_cast<std::size_t>(w) * h * (d + 1) * 4, 0);
  std::copy(v.begin(), v.end(), client.begin() + w * h * 4);  // one image skipped
  std::uint8_t one[8] = {0, 0, 0, 0, 9, 8, 7, 6};  // a 1 × 1 × 1 image after one skipped image
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, client.data());
  glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 2, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
  glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 0, 1, 1);
  glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glEndList();
  GLint pw = 0, width = -1;
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &pw);
  EXPECT_EQ(pw, 2);  // executed while compiling
  glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &width);
  EXPECT_EQ(width, 0);  // compiled, not executed
  std::fill(client.begin(), client.end(), 7);
  std::fill(std::begin(one), std::end(one), 7);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glClearColor(1, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glCallList(list);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // The sub-image at (1, 1, 2) is the compile's bytes past the skipped image.
  const std::uint8_t kept[4] = {9, 8, 7, 6};
  std::copy_n(kept, 4, &v[(static_cast<std::size_t>(2 * h + 1) * w + 1) * 4]);
  v[0] = 255, v[1] = 0, v[2] = 255, v[3] = 255;  // the copied window pixel
  std::vector<std::uint8_t> back(v.size());
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
  EXPECT_EQ(back, v);
  GLint skip = -1;
  glGetIntegerv(GL_UNPACK_SKIP_IMAGES, &skip);
  EXPECT_EQ(skip, 0);  // the list restores the store of now
}

TEST_F(Pixels, TheErrorsGlNames) {
  const auto img = image();
  auto err = [] { return glGetError(); };
  glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glDrawPixels(3, 2, GL_TEXTURE_2D, GL_UNSIGNED_BYTE, img.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glDrawPixels(3, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img.data());
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  glBitmap(-1, 1, 0, 0, 0, 0, nullptr);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glCopyPixels(0, 0, 1, 1, GL_RGBA);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_ENUM));
  glCopyPixels(0, 0, -1, 1, GL_COLOR);
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_VALUE));
  glBegin(GL_POINTS);
  glPixelZoom(2, 2);
  glEnd();
  EXPECT_EQ(err(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLfloat z = 0;
  glGetFloatv(GL_ZOOM_X, &z);
  EXPECT_EQ(z, 1.0f);
}

}  // namespace
