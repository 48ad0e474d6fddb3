// tests/gl_accum_test.cpp — the accumulation buffer through GL (GL 1.5 §4.2.4): a context that
// asks for accumulation bits has 16 per component; random sequences of glClear, draws and every
// glAccum operation (with the scissor box and colour masks) leave the colour buffer equal to
// raster's per-pixel reference (accumulate_reference()) applied to the same pixels; glClearAccum
// and its query, GL_ACCUM_BUFFER_BIT; the errors.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "raster/accum.h"

namespace {

using namespace ffr;

constexpr int kW = 29, kH = 17;

struct Ctx {
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  explicit Ctx(int accum) {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accum, nullptr);
    EXPECT_NE(ctx, nullptr);
    EXPECT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    glDisable(GL_DITHER);
  }
  ~Ctx() {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

Framebuffer read_back() {
  Framebuffer fb(kW, kH);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, fb.color().data());
  return fb;
}

TEST(GlAccum, SequencesEqualRastersReference) {
  Ctx c(16);
  GLint bits = 0;
  glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
  EXPECT_EQ(bits, 16);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<float> u(0, 1), coord(-1.2f, 1.2f);
  const GLenum ops[] = {GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD};
  const AccumOp raster_ops[] = {AccumOp::Accum, AccumOp::Load, AccumOp::Return, AccumOp::Mult, AccumOp::Add};
  const float values[] = {0.25f, 0.5f, 1.0f, 1.0f / 3, -0.5f, 2.0f, 0.1f, 1.5f};
  int compared = 0;
  for (int seq = 0; seq < 40; ++seq) {
    AccumBuffer model(kW, kH);
    glClearAccum(0, 0, 0, 0);
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int step = 0; step < 12; ++step) {
      // Something in the colour buffer: a clear and a few smooth triangles.
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDisable(GL_SCISSOR_TEST);
      glClearColor(u(rng), u(rng), u(rng), u(rng));
      glClear(GL_COLOR_BUFFER_BIT);
      glBegin(GL_TRIANGLES);
      for (int v = 0; v < 9; ++v) {
        glColor4f(u(rng), u(rng), u(rng), u(rng));
        glVertex2f(coord(rng), coord(rng));
      }
      glEnd();
      const std::size_t k = rng() % 5;
      const float value = values[rng() % 8];
      PixelRect r{0, 0, kW, kH};
      if (rng() % 3 == 0) {
        const int x = static_cast<int>(rng() % kW), y = static_cast<int>(rng() % kH), w = static_cast<int>(rng() % 20),
                  h = static_cast<int>(rng() % 20);
        glEnable(GL_SCISSOR_TEST);
        glScissor(x, y, w, h);
        r = {x, y, std::min(kW, x + w), std::min(kH, y + h)};
      }
      std::array<bool, 4> mask{true, true, true, true};
      if (rng() % 3 == 0) {
        mask = {rng() % 2 == 0, rng() % 2 == 0, true, rng() % 2 == 0};
        glColorMask(mask[0], mask[1], mask[2], mask[3]);
      }
      Framebuffer fb = read_back();
      glAccum(ops[k], value);
      accumulate_reference(model, fb, raster_ops[k], value, r, mask);
      const Framebuffer got = read_back();
      ASSERT_TRUE(got == fb) << "sequence " << seq << " step " << step << " op " << k;
      ++compared;
    }
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::printf("%d glAccum calls compared\n", compared);
}

TEST(GlAccum, ClearValueQueriesAndTheAttributeGroup) {
  Ctx c(16);
  glClearAccum(0.5f, -2.0f, 1.0f, 0.25f);
  GLfloat v[4];
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
  EXPECT_EQ(v[0], 0.5f);
  EXPECT_EQ(v[1], -1.0f);  // clamped to [-1, 1]
  EXPECT_EQ(v[3], 0.25f);
  glPushAttrib(GL_ACCUM_BUFFER_BIT);
  glClearAccum(0, 0, 0, 0);
  glPopAttrib();
  glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
  EXPECT_EQ(v[0], 0.5f);
  // A cleared buffer returned: 0.5 -> 16384 entries -> 16384 · 255 / 32767 = 127.5… -> 128.
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
  glFinish();
  EXPECT_EQ(c.buf[0], 128);
  EXPECT_EQ(c.buf[1], 0);
  EXPECT_EQ(c.buf[2], 255);
  EXPECT_EQ(c.buf[3], 64);  // 0.25 -> 8191.75 -> 8192 -> 63.75… -> 64
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlAccum, TheErrorsGlNames) {
  {
    Ctx c(0);
    GLint bits = -1;
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    EXPECT_EQ(bits, 0);
    glAccum(GL_ACCUM, 1.0f);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
    glClear(GL_ACCUM_BUFFER_BIT);  // no buffer: nothing to clear, no error
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
  Ctx c(16);
  glAccum(GL_RGBA, 1.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glBegin(GL_TRIANGLES);
  glAccum(GL_LOAD, 1.0f);
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
}

}  // namespace
