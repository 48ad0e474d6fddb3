// tests/combiners_logicop_test.cpp — the colour logic op (GL 1.5 §4.1.10 table 4.5): every one of
// the sixteen operations over all 65,536 (source, destination) byte pairs in every channel,
// through FragmentPipeline::run (every instruction set this CPU runs), run_generic and the
// reference, against the table written out
// here; the logic op replaces blending, and the colour mask and the alpha test still apply.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "combiners/pipeline.h"
#include "combiners/reference.h"

namespace {

using namespace ffr;

// GL 1.5 table 4.5, s the fragment's value and d the framebuffer's, bitwise.
std::uint8_t table(LogicOp op, std::uint8_t s, std::uint8_t d) {
  const unsigned S = s, D = d;
  unsigned r = 0;
  switch (op) {
    case LogicOp::Clear: r = 0; break;
    case LogicOp::And: r = S & D; break;
    case LogicOp::AndReverse: r = S & ~D; break;
    case LogicOp::Copy: r = S; break;
    case LogicOp::AndInverted: r = ~S & D; break;
    case LogicOp::Noop: r = D; break;
    case LogicOp::Xor: r = S ^ D; break;
    case LogicOp::Or: r = S | D; break;
    case LogicOp::Nor: r = ~(S | D); break;
    case LogicOp::Equiv: r = ~(S ^ D); break;
    case LogicOp::Invert: r = ~D; break;
    case LogicOp::OrReverse: r = S | ~D; break;
    case LogicOp::CopyInverted: r = ~S; break;
    case LogicOp::OrInverted: r = ~S | D; break;
    case LogicOp::Nand: r = ~(S & D); break;
    case LogicOp::Set: r = 255; break;
  }
  return static_cast<std::uint8_t>(r & 0xFF);
}

TEST(CombinersLogicOp, EveryOperationOnEveryBytePair) {
  std::vector<Rgba8> src(65536), dst(65536);
  for (int i = 0; i < 65536; ++i) {
    const auto a = static_cast<std::uint8_t>(i >> 8), b = static_cast<std::uint8_t>(i & 255);
    src[static_cast<std::size_t>(i)] = {a, b, static_cast<std::uint8_t>(a ^ 0x5A), static_cast<std::uint8_t>(b ^ 0xC3)};
    dst[static_cast<std::size_t>(i)] = {b, a, static_cast<std::uint8_t>(b + 17), static_cast<std::uint8_t>(a * 3)};
  }
  long checked = 0;
  for (int k = 0; k < 16; ++k) {
    const auto op = static_cast<LogicOp>(k);
    FragmentState st;
    st.logic_op_enabled = true;
    st.logic_op = op;
    st.blend.enabled = k % 2 == 0;  // ignored while the logic op is on
    st.blend.src_rgb = BlendFactor::SrcAlpha;
    for (const Isa isa : kIsas) {
      if (!isa_supported(isa)) continue;
      const FragmentPipeline p = FragmentPipeline::compile(st, isa);
      EXPECT_FALSE(p.writes_primary());
      std::vector<Rgba8> fast = dst, generic = dst;
      FragmentSpan span;
      span.count = src.size();
      span.primary = src.data();
      span.color = fast.data();
      p.run(span);
      span.color = generic.data();
      p.run_generic(span);
      for (std::size_t i = 0; i < src.size(); ++i) {
        const Rgba8 s = src[i], d = dst[i];
        const Rgba8 want{table(op, s.r, d.r), table(op, s.g, d.g), table(op, s.b, d.b), table(op, s.a, d.a)};
        ref::Fragment f;
        f.primary = s;
        f.dst = d;
        ASSERT_EQ(fast[i], want) << "op " << k << " at " << i;
        ASSERT_EQ(generic[i], want) << "op " << k << " at " << i;
        ASSERT_EQ(ref::shade(st, f).color, want) << "op " << k << " at " << i;
        ++checked;
      }
    }
  }
  std::printf("%ld fragments\n", checked);
}

TEST(CombinersLogicOp, MaskAndAlphaTestStillApply) {
  FragmentState st;
  st.logic_op_enabled = true;
  st.logic_op = LogicOp::Xor;
  st.color_mask = {true, false, true, false};
  st.alpha_test = {true, CompareFunc::Greater, 100};
  const FragmentPipeline p = FragmentPipeline::compile(st);
  Rgba8 src[2] = {{0xF0, 0x0F, 0xAA, 200}, {0xF0, 0x0F, 0xAA, 50}};
  Rgba8 px[2] = {{0x0F, 0x0F, 0x0F, 0x0F}, {0x0F, 0x0F, 0x0F, 0x0F}};
  FragmentSpan span;
  span.count = 2;
  span.primary = src;
  span.color = px;
  p.run(span);
  EXPECT_EQ(px[0], (Rgba8{0xFF, 0x0F, 0xA5, 0x0F}));
  EXPECT_EQ(px[1], (Rgba8{0x0F, 0x0F, 0x0F, 0x0F}));  // alpha 50 fails the test
}

}  // namespace
