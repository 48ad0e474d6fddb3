// tests/raster_stencil_test.cpp — the stencil test and operations (GL 1.5 §4.1.5): the test and
// every operation against the specification's table, written out here, over every stored value,
// write mask and a spread of references and value masks; draws against a per-pixel model built
// from each triangle's coverage alone (the stencil buffer after a sequence of random
// operations, and which pixels a stencil-tested pass colours); the alpha test's discards leave
// the buffer; draw() == draw_reference() with the depth test, the alpha test and every path.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "raster/draw.h"
#include "raster/stencil.h"

namespace {

using namespace ffr;

constexpr StencilOp kOps[] = {StencilOp::Keep, StencilOp::Zero,   StencilOp::Replace,  StencilOp::Incr,
                              StencilOp::Decr, StencilOp::Invert, StencilOp::IncrWrap, StencilOp::DecrWrap};
constexpr CompareFunc kFuncs[] = {CompareFunc::Never, CompareFunc::Less,     CompareFunc::Equal,  CompareFunc::Lequal,
                                  CompareFunc::Greater, CompareFunc::Notequal, CompareFunc::Gequal, CompareFunc::Always};

// GL 1.5 table 4.1 with s = 8 bits, then the write mask: bits where it is 1 take the new value.
int spec_op(StencilOp op, int old, int ref, int wmask) {
  int v = 0;
  switch (op) {
    case StencilOp::Keep: v = old; break;
    case StencilOp::Zero: v = 0; break;
    case StencilOp::Replace: v = ref; break;
    case StencilOp::Incr: v = std::min(old + 1, 255); break;
    case StencilOp::Decr: v = std::max(old - 1, 0); break;
    case StencilOp::Invert: v = 255 - old; break;
    case StencilOp::IncrWrap: v = (old + 1) % 256; break;
    case StencilOp::DecrWrap: v = (old + 255) % 256; break;
  }
  int r = 0;
  for (int b = 0; b < 8; ++b) r |= ((wmask >> b) & 1 ? (v >> b) & 1 : (old >> b) & 1) << b;
  return r;
}

bool spec_test(CompareFunc f, int ref, int mask, int stored) {
  const int a = ref & mask, b = stored & mask;
  switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return a < b;
    case CompareFunc::Equal: return a == b;
    case CompareFunc::Lequal: return a <= b;
    case CompareFunc::Greater: return a > b;
    case CompareFunc::Notequal: return a != b;
    case CompareFunc::Gequal: return a >= b;
    case CompareFunc::Always: return true;
  }
  return false;
}

TEST(RasterStencil, OperationsAndTestAreTheSpecsTable) {
  const int refs[] = {0, 1, 2, 127, 128, 200, 254, 255};
  long checked = 0;
  for (const StencilOp op : kOps)
    for (const int ref : refs)
      for (int old = 0; old < 256; ++old)
        for (int wm = 0; wm < 256; ++wm) {
          ASSERT_EQ(stencil_apply(op, static_cast<std::uint8_t>(old), static_cast<std::uint8_t>(ref), static_cast<std::uint8_t>(wm)),
                    spec_op(op, old, ref, wm));
          ++checked;
        }
  const int masks[] = {0, 1, 0x0F, 0x80, 0xAA, 0xF0, 0x7F, 0xFF};
  for (const CompareFunc f : kFuncs)
    for (const int mask : masks)
      for (int ref = 0; ref < 256; ++ref)
        for (int stored = 0; stored < 256; ++stored) {
          ASSERT_EQ(stencil_passes(f, static_cast<std::uint8_t>(ref), static_cast<std::uint8_t>(mask), static_cast<std::uint8_t>(stored)),
                    spec_test(f, ref, mask, stored));
          ++checked;
        }
  // The reference is clamped to the buffer's range.
  StencilState s;
  s.ref = -5;
  EXPECT_EQ(s.clamped_ref(), 0);
  s.ref = 1000;
  EXPECT_EQ(s.clamped_ref(), 255);
  std::printf("%ld cases\n", checked);
}

// Random triangles, each drawn with a random stencil state (no depth or alpha test): the buffer
// and the colours equal a model that applies the state at every pixel the triangle covers alone.
TEST(RasterStencil, SequencesOfOperationsMatchThePerPixelModel) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> u(-1.1f, 1.1f);
  std::uniform_int_distribution<int> byte(0, 255), pick(0, 7);
  const int W = 48, H = 40;
  long updates = 0, coloured = 0;
  for (int n = 0; n < 40; ++n) {
    Framebuffer fb(W, H), ref(W, H);
    std::vector<int> model(static_cast<std::size_t>(W * H), 0);
    std::vector<Rgba8> colours(static_cast<std::size_t>(W * H), Rgba8{0, 0, 0, 0});
    for (int k = 0; k < 8; ++k) {
      VertexArrays v;
      v.positions = {{u(rng), u(rng), 0, 1}, {u(rng), u(rng), 0, 1}, {u(rng), u(rng), 0, 1}};
      const std::vector<std::uint32_t> idx = {0, 1, 2};
      const Rgba8 c{static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)), static_cast<std::uint8_t>(byte(rng)), 255};
      DrawState s;
      s.current_color = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f};
      s.cull.enabled = false;
      s.stencil = {true, kFuncs[pick(rng)], byte(rng) - 20, static_cast<std::uint8_t>(byte(rng) | 0x03), static_cast<std::uint8_t>(byte(rng)),
                   kOps[pick(rng)], kOps[pick(rng)], kOps[pick(rng)]};
      // The triangle's coverage alone.
      Framebuffer alone(W, H);
      DrawState plain;
      plain.current_color = {1, 1, 1, 1};
      draw(alone, v, idx, plain);
      DrawOptions o;
      o.threads = k % 2 ? 2 : 1;
      draw(fb, v, idx, s, o);
      draw_reference(ref, v, idx, s);
      const StencilState& st = s.stencil;
      for (int i = 0; i < W * H; ++i) {
        if (alone.color()[static_cast<std::size_t>(i)].a == 0) continue;
        int& sv = model[static_cast<std::size_t>(i)];
        const bool pass = spec_test(st.func, st.clamped_ref(), st.value_mask, sv);
        const int next = spec_op(pass ? st.depth_pass : st.fail, sv, st.clamped_ref(), st.write_mask);
        updates += next != sv;
        sv = next;
        if (pass) colours[static_cast<std::size_t>(i)] = c, ++coloured;
      }
    }
    ASSERT_TRUE(fb == ref) << n;
    for (int i = 0; i < W * H; ++i) {
      ASSERT_EQ(fb.stencil()[static_cast<std::size_t>(i)], model[static_cast<std::size_t>(i)]) << n << " pixel " << i;
      ASSERT_EQ(fb.color()[static_cast<std::size_t>(i)], colours[static_cast<std::size_t>(i)]) << n << " pixel " << i;
    }
  }
  std::printf("%ld stencil values changed, %ld fragments coloured\n", updates, coloured);
  EXPECT_GT(updates, 5000);
}

// With the depth and alpha tests: a fragment the alpha test discards changes nothing; one
// failing the depth test takes depth_fail. A quad at depth 0.5 drawn first; then a textured-free
// quad of alpha varying left to right, in front on the left half and behind on the right.
TEST(RasterStencil, AlphaDiscardsChangeNothingAndDepthFailsTakeTheirOperation) {
  const int W = 32, H = 8;
  Framebuffer fb(W, H), ref(W, H);
  VertexArrays q;
  q.positions = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
  const std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
  DrawState first;
  first.depth.test = true;
  first.depth.func = CompareFunc::Always;
  draw(fb, q, idx, first);
  draw(ref, q, idx, first);
  VertexArrays v = q;
  v.positions = {{-1, -1, -0.5f, 1}, {1, -1, 0.5f, 1}, {1, 1, 0.5f, 1}, {-1, 1, -0.5f, 1}};  // z from -0.5 to 0.5
  v.colors = {{1, 1, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {1, 1, 1, 0}};                      // alpha from 0 to 1
  DrawState s;
  s.depth.test = true;
  s.depth.func = CompareFunc::Less;
  s.fragment.alpha_test = {true, CompareFunc::Gequal, 128};
  s.stencil = {true, CompareFunc::Always, 7, 0xFF, 0xFF, StencilOp::Zero, StencilOp::Replace, StencilOp::Incr};
  draw(fb, v, idx, s);
  draw_reference(ref, v, idx, s);
  ASSERT_TRUE(fb == ref);
  for (int x = 0; x < W; ++x) {
    const double xc = (x + 0.5) / W;  // alpha and depth both grow with x
    const std::uint8_t sv = fb.stencil()[static_cast<std::size_t>(3 * W + x)];
    if (xc < 0.48) EXPECT_EQ(sv, 0) << x;          // alpha < 128/255: discarded, unchanged
    else if (xc > 0.52 && xc < 0.98) EXPECT_EQ(sv, 7) << x;  // alpha passes, depth fails: REPLACE
  }
  // Failing the stencil test itself: NEVER with fail = INVERT, where the alpha test passes.
  s.stencil = {true, CompareFunc::Never, 0, 0xFF, 0x0F, StencilOp::Invert, StencilOp::Keep, StencilOp::Keep};
  draw(fb, v, idx, s);
  draw_reference(ref, v, idx, s);
  ASSERT_TRUE(fb == ref);
  EXPECT_EQ(fb.stencil()[static_cast<std::size_t>(3 * W + 0)], 0x00);  // discarded by alpha: unchanged
  EXPECT_EQ(fb.stencil()[static_cast<std::size_t>(3 * W + 28)], 7 ^ 0x0F);
}

}  // namespace
