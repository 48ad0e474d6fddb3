// tests/combiners_blend_test.cpp — framebuffer blending (GL 1.5 §4.1.8 table 4.1; EXT_blend_color,
// _minmax, _subtract, _func_separate), rounded once per equation (docs/datapath.md §6).
// Every source factor (SRC_ALPHA_SATURATE and the CONSTANT_* ones included) × every destination
// factor × every equation, over all 65,536 (source, destination) pairs in every channel at three
// fixed (source alpha, destination alpha, constant colour) settings, plus 10^6 random full
// inputs. Bit-exact, zero tolerance: FragmentPipeline::run (the chosen blend kernel) and
// run_generic against ref::blend, the rational reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "combiners/pipeline.h"
#include "combiners/reference.h"
#include "combiners_harness.h"

namespace {

using namespace ffr;
using namespace ffr::harness;

constexpr int kFactors = 15;  // every BlendFactor; SRC_ALPHA_SATURATE (the last) is source-only
constexpr std::array<BlendEquation, 5> kEquations{BlendEquation::FuncAdd, BlendEquation::FuncSubtract, BlendEquation::FuncReverseSubtract,
                                                  BlendEquation::Min, BlendEquation::Max};

struct Setting {
  std::uint8_t src_alpha, dst_alpha;
  Rgba8 constant;
};
// SRC_ALPHA_SATURATE gives min(As, 1 − Ad) = 55, 255 and 128 in turn.
constexpr std::array<Setting, 3> kSettings{{{77, 200, {10, 128, 255, 51}}, {255, 0, {255, 0, 127, 200}}, {128, 127, {1, 254, 64, 128}}}};

// The fragments of one sweep. kind 0: R, G, B of source and destination run over all (s, d)
// pairs (bijections of i >> 8 and i & 255 per channel) with the setting's fixed alphas;
// kind 1: the alphas run over all pairs, the colours vary alongside.
void fill(int kind, const Setting& set, std::vector<Rgba8>& src, std::vector<Rgba8>& dst) {
  for (int i = 0; i < 65536; ++i) {
    const int a = i >> 8, b = i & 255;
    if (kind == 0) {
      src[i] = {perm(0, a), perm(1, a), perm(2, a), set.src_alpha};
      dst[i] = {perm(0, b), perm(1, b), perm(2, b), set.dst_alpha};
    } else {
      src[i] = {perm(3, b), perm(2, a), perm(1, b), static_cast<std::uint8_t>(a)};
      dst[i] = {perm(1, a), perm(3, b), perm(0, a), static_cast<std::uint8_t>(b)};
    }
  }
}

// Blends src onto dst with run and run_generic (no texture unit: the fragment colour is the
// primary colour) and compares both with `want` (ref::blend of the same inputs).
long check_blend(const FragmentState& st, const std::vector<Rgba8>& src, const std::vector<Rgba8>& dst, const std::vector<Rgba8>& want,
                 Mismatches& mm) {
  const FragmentPipeline p = FragmentPipeline::compile(st);
  thread_local std::vector<Rgba8> fast, generic;  // reused: fresh 256 KiB buffers cost page faults
  fast = dst;
  generic = dst;
  FragmentSpan span;
  span.count = src.size();
  span.primary = src.data();
  span.color = fast.data();
  p.run(span);
  span.color = generic.data();
  p.run_generic(span);
  for (std::size_t i = 0; i < src.size(); ++i) {
    if (fast[i] == want[i] && generic[i] == want[i]) continue;
    mm.add(to_string(st) + "(blend kernel " + name(p.blend_kernel()) + ") src=" + to_string(src[i]) + " dst=" + to_string(dst[i]) +
           ": reference " + to_string(want[i]) + ", run " + to_string(fast[i]) + ", run_generic " + to_string(generic[i]));
    if (mm.full()) break;
  }
  return static_cast<long>(src.size());
}

const std::vector<Rgba8>& reference_blend(const BlendState& b, const std::vector<Rgba8>& src, const std::vector<Rgba8>& dst) {
  thread_local std::vector<Rgba8> out;
  out.resize(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) out[i] = ref::blend(b, src[i], dst[i]);
  return out;
}

// Whether a factor reads the setting: for RGB (kind 0) the fixed alphas or the constant colour,
// for alpha (kind 1, where the alphas are swept) the constant only.
bool reads_setting(int factor, int kind) {
  const auto f = static_cast<BlendFactor>(factor);
  const bool constant = f >= BlendFactor::ConstantColor && f <= BlendFactor::OneMinusConstantAlpha;
  return kind == 0 ? f >= BlendFactor::SrcAlpha : constant;
}

// FUNC_ADD, FUNC_SUBTRACT and FUNC_REVERSE_SUBTRACT with every (source, destination) factor
// pair, for the RGB factors (kind 0) and the alpha factors (kind 1), at the three settings
// where a factor of the pair reads them, else at setting 0 only (the sweep would repeat
// itself). At setting 0 the other half of the state equals this one (glBlendFunc: the
// specialised kernels get their turn); at settings 1 and 2 it is another pair and equation
// (glBlendFuncSeparate).
TEST(CombinersBlend, EveryFactorPairEveryEquationAllPairs) {
  struct Case {
    int src, dst, equation, setting, kind;
  };
  std::vector<Case> cases;
  for (int s = 0; s < kFactors; ++s)
    for (int d = 0; d < kFactors - 1; ++d)
      for (int e = 0; e < 3; ++e)
        for (int kind = 0; kind < 2; ++kind)
          for (int set = 0; set < (reads_setting(s, kind) || reads_setting(d, kind) ? 3 : 1); ++set) cases.push_back({s, d, e, set, kind});
  Mismatches mm;
  std::atomic<long> checked{0};
  std::array<std::atomic<int>, 6> blend_kernels_seen{};
  std::array<std::atomic<int>, 2> kinds{};
  parallel_for(cases.size(), [&](std::size_t k) {
    if (mm.full()) return;
    const Case c = cases[k];
    const Setting& set = kSettings[c.setting];
    FragmentState st;
    BlendState& b = st.blend;
    b.enabled = true;
    b.color = set.constant;
    const auto sf = static_cast<BlendFactor>(c.src), df = static_cast<BlendFactor>(c.dst);
    const BlendEquation eq = kEquations[c.equation];
    const auto other_sf = c.setting == 0 ? sf : static_cast<BlendFactor>((c.src + 5 * c.setting) % kFactors);
    const auto other_df = c.setting == 0 ? df : static_cast<BlendFactor>((c.dst + 3 * c.setting) % (kFactors - 1));
    const BlendEquation other_eq = c.setting == 0 ? eq : kEquations[(c.equation + c.setting + c.src) % 5];
    if (c.kind == 0) {
      b.src_rgb = sf, b.dst_rgb = df, b.equation_rgb = eq;
      b.src_alpha = other_sf, b.dst_alpha = other_df, b.equation_alpha = other_eq;
    } else {
      b.src_alpha = sf, b.dst_alpha = df, b.equation_alpha = eq;
      b.src_rgb = other_sf, b.dst_rgb = other_df, b.equation_rgb = other_eq;
    }
    thread_local std::vector<Rgba8> src(65536), dst(65536);
    fill(c.kind, set, src, dst);
    ++kinds[c.kind];
    checked += check_blend(st, src, dst, reference_blend(b, src, dst), mm);
    ++blend_kernels_seen[static_cast<int>(FragmentPipeline::compile(st).blend_kernel())];
  });
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_EQ(checked.load(), 65536L * static_cast<long>(cases.size()));
  EXPECT_GE(kinds[0].load(), 15 * 14 * 3);
  EXPECT_GE(kinds[1].load(), 15 * 14 * 3);
  for (int k = 0; k < 6; ++k) {
    if (static_cast<BlendKernel>(k) != BlendKernel::Off) {
      EXPECT_GT(blend_kernels_seen[k].load(), 0) << name(static_cast<BlendKernel>(k));
    }
  }
  std::printf("%zu sweeps of 65,536 pixels (%ld checked)\n", cases.size(), checked.load());
}

// MIN and MAX ignore the factors: every factor pair at setting 0 against one reference
// evaluation per sweep, and one pair at the other settings.
TEST(CombinersBlend, MinMaxIgnoreEveryFactorPairAllPairs) {
  Mismatches mm;
  std::atomic<long> checked{0};
  parallel_for(2 * 2 * 3, [&](std::size_t k) {
    const BlendEquation eq = k % 2 ? BlendEquation::Max : BlendEquation::Min;
    const int kind = static_cast<int>(k / 2) % 2, setting = static_cast<int>(k / 4);
    std::vector<Rgba8> src(65536), dst(65536);
    fill(kind, kSettings[setting], src, dst);
    FragmentState st;
    st.blend.enabled = true;
    st.blend.color = kSettings[setting].constant;
    st.blend.equation_rgb = st.blend.equation_alpha = eq;
    const std::vector<Rgba8> want = reference_blend(st.blend, src, dst);  // a copy: the reference's buffer is reused
    const int pairs = setting == 0 ? kFactors * (kFactors - 1) : 1;
    for (int pair = 0; pair < pairs && !mm.full(); ++pair) {
      const auto sf = static_cast<BlendFactor>(setting == 0 ? pair / (kFactors - 1) : 14);
      const auto df = static_cast<BlendFactor>(setting == 0 ? pair % (kFactors - 1) : 9);
      st.blend.src_rgb = st.blend.src_alpha = sf;
      st.blend.dst_rgb = st.blend.dst_alpha = df;
      checked += check_blend(st, src, dst, want, mm);
    }
  });
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_EQ(checked.load(), 65536L * (2 * 2 * 210 + 2 * 2 * 2));
}

// 1,000 random blend states (all four factors, both equations and the constant independent)
// × 1,000 random (source, destination) pixels.
TEST(CombinersBlend, MillionRandomFullInputs) {
  Mismatches mm;
  std::atomic<long> checked{0};
  parallel_for(1000, [&](std::size_t k) {
    if (mm.full()) return;
    std::mt19937_64 rng(0xb1e4'd000ull + k);
    auto byte = [&rng] { return static_cast<std::uint8_t>(rng()); };
    FragmentState st;
    BlendState& b = st.blend;
    b.enabled = true;
    b.src_rgb = static_cast<BlendFactor>(rng() % kFactors);
    b.src_alpha = static_cast<BlendFactor>(rng() % kFactors);
    b.dst_rgb = static_cast<BlendFactor>(rng() % (kFactors - 1));
    b.dst_alpha = static_cast<BlendFactor>(rng() % (kFactors - 1));
    b.equation_rgb = kEquations[rng() % 5];
    b.equation_alpha = kEquations[rng() % 5];
    b.color = {byte(), byte(), byte(), byte()};
    std::vector<Rgba8> src(1000), dst(1000);
    for (int i = 0; i < 1000; ++i) {
      src[i] = {byte(), byte(), byte(), byte()};
      dst[i] = {byte(), byte(), byte(), byte()};
    }
    checked += check_blend(st, src, dst, reference_blend(b, src, dst), mm);
  });
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_EQ(checked.load(), 1'000'000L);
}

}  // namespace
