// tests/combiners_coverage_test.cpp — antialiasing application (GL 1.5 §3.12): the fragment's
// alpha times its 8-bit coverage, A = round(A·c/255), after fog and before the alpha test and
// blending. Every (alpha, coverage) pair, through FragmentPipeline::run (every instruction set
// this CPU runs), run_generic and the reference, against the integer formula written here, for
// the passthrough and MODULATE kernels with fog, the alpha test and SRC_ALPHA blending; RGB is
// untouched.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "combiners/pipeline.h"
#include "combiners/reference.h"

namespace {

using namespace ffr;

// round(a·c/255): a·c/255 is never halfway between integers (255 is odd), so no tie rule.
std::uint8_t times(unsigned a, unsigned c) { return static_cast<std::uint8_t>((2 * a * c + 255) / 510); }

TEST(CombinersCoverage, AlphaTimesCoverageForEveryPair) {
  constexpr std::size_t kN = 65536;
  std::vector<Rgba8> primary(kN), texel(kN), dst(kN);
  std::vector<std::uint8_t> cov(kN), fog(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    const auto a = static_cast<std::uint8_t>(i >> 8), c = static_cast<std::uint8_t>(i & 255);
    primary[i] = {static_cast<std::uint8_t>(i * 7), static_cast<std::uint8_t>(i * 13), static_cast<std::uint8_t>(i * 29), a};
    texel[i] = {200, 100, 50, 255};  // alpha 255: MODULATE keeps the primary alpha
    dst[i] = {static_cast<std::uint8_t>(c ^ 0x55), static_cast<std::uint8_t>(a ^ 0x33), 90, 17};
    cov[i] = c;
    fog[i] = static_cast<std::uint8_t>(i * 31);
  }
  long checked = 0;
  for (int variant = 0; variant < 4; ++variant) {
    FragmentState st;
    st.coverage = true;
    st.fog = variant & 1;
    st.fog_color = {10, 20, 30, 40};  // fog leaves alpha alone
    if (variant & 2) {
      st.units[0].enabled = true;  // MODULATE(TEXTURE, PREVIOUS), the Modulate kernel
      st.alpha_test = {true, CompareFunc::Greater, 64};
      st.blend.enabled = true;
      st.blend.src_rgb = st.blend.src_alpha = BlendFactor::SrcAlpha;
      st.blend.dst_rgb = st.blend.dst_alpha = BlendFactor::OneMinusSrcAlpha;
    }
    for (const Isa isa : kIsas) {
      if (!isa_supported(isa)) continue;
      const FragmentPipeline p = FragmentPipeline::compile(st, isa);
      EXPECT_FALSE(p.writes_primary());
      std::vector<Rgba8> fast = dst, generic = dst, reference = dst;
      std::vector<std::uint8_t> passed(kN);
      FragmentSpan span;
      span.count = kN;
      span.primary = primary.data();
      span.texel[0] = texel.data();
      span.fog = fog.data();
      span.coverage = cov.data();
      span.color = fast.data();
      span.passed = passed.data();
      p.run(span);
      span.color = generic.data();
      p.run_generic(span);
      span.color = reference.data();
      ref::run(st, span);
      for (std::size_t i = 0; i < kN; ++i) {
        ASSERT_EQ(fast[i], reference[i]) << "variant " << variant << " at " << i;
        ASSERT_EQ(generic[i], reference[i]) << "variant " << variant << " at " << i;
        // The alpha that leaves the coverage stage, by the formula.
        const std::uint8_t a = times(primary[i].a, cov[i]);
        if (!(variant & 2)) {
          ASSERT_EQ(fast[i].a, a) << i;  // no blending: written as it is
          if (!st.fog) ASSERT_EQ(fast[i].r, primary[i].r) << i;
        } else {
          ASSERT_EQ(passed[i] != 0, a > 64) << i;  // the alpha test sees the covered alpha
          if (a <= 64) ASSERT_EQ(fast[i], dst[i]) << i;
        }
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 4 * 65536);
}

}  // namespace
