// tests/combiners_dot3_test.cpp — DOT3_RGB, DOT3_RGBA and the EXT_texture_env_dot3 tokens
// (ARB_texture_env_dot3; docs/datapath.md §4): each per-channel term on all 65,536 pairs,
// every operand on all 4^8 combinations of the edge values {0, 127, 128, 255}, and 10^8 seeded
// random six-tuples, with RGB_SCALE / ALPHA_SCALE varied (DOT3_RGBA alpha takes ALPHA_SCALE;
// the EXT tokens never scale the dot). Bit-exact, zero tolerance: FragmentPipeline::run and
// run_generic against ref::run, and for the random sweep run against the exact integer formula
// S = Σ(2a − 255)(2b − 255), result round(k·S/255) clamped, with a sample checked by ref::shade.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "combiners/combine.h"
#include "combiners/pipeline.h"
#include "combiners/reference.h"
#include "combiners_harness.h"

namespace {

using namespace ffr;
using namespace ffr::harness;

constexpr std::array<Operand, 4> kRgbOperands{Operand::SrcColor, Operand::OneMinusSrcColor, Operand::SrcAlpha, Operand::OneMinusSrcAlpha};

struct Dot3Config {
  CombineFunc func;
  int rgb_scale, alpha_scale;
};

// Every variant at every scale, the alpha scale chosen to differ from the RGB one so a mix-up
// shows. The EXT tokens get scales > 1 to show they are ignored.
constexpr std::array<Dot3Config, 8> kConfigs{{{CombineFunc::Dot3Rgb, 1, 2},
                                              {CombineFunc::Dot3Rgb, 2, 4},
                                              {CombineFunc::Dot3Rgb, 4, 1},
                                              {CombineFunc::Dot3Rgba, 1, 4},
                                              {CombineFunc::Dot3Rgba, 2, 1},
                                              {CombineFunc::Dot3Rgba, 4, 2},
                                              {CombineFunc::Dot3RgbExt, 4, 2},
                                              {CombineFunc::Dot3RgbaExt, 2, 4}}};

// DOT3 at `unit` (lower units disabled, so PREVIOUS is the primary colour) with Arg0 = TEXTURE,
// Arg1 = PRIMARY_COLOR or PREVIOUS; alpha is MODULATE(TEXTURE, PREVIOUS) (read for DOT3_RGB).
FragmentState dot3_state(Dot3Config c, int unit, bool previous) {
  FragmentState st;
  TextureUnit& u = st.units[unit];
  u.enabled = true;
  u.env.mode = TexEnvMode::Combine;
  u.env.combine_rgb = c.func;
  u.env.combine_alpha = CombineFunc::Modulate;
  u.env.source_rgb = {Source::Texture, previous ? Source::Previous : Source::PrimaryColor, Source::Constant};
  u.env.rgb_scale = c.rgb_scale;
  u.env.alpha_scale = c.alpha_scale;
  return st;
}

// One channel's term runs over all 65,536 (a, b) pairs while the other two channels hold a
// fixed background, chosen so the sum S = term + rest covers the whole range: rest = 0
// (+65025 − 65025), 2, 65024 and −65026, i.e. S centred, shifted near saturation and near zero.
TEST(CombinersDot3, EachChannelTermAllPairs) {
  using Pair = std::array<int, 2>;  // (texel, primary) of one background channel
  constexpr std::array<std::array<Pair, 2>, 4> kBackgrounds{{{{{255, 255}, {0, 255}}},
                                                            {{{128, 128}, {128, 128}}},
                                                            {{{255, 255}, {128, 127}}},
                                                            {{{0, 255}, {127, 128}}}}};
  Mismatches mm;
  std::atomic<long> checked{0};
  parallel_for(kConfigs.size() * 3 * kBackgrounds.size(), [&](std::size_t k) {
    if (mm.full()) return;
    const Dot3Config c = kConfigs[k % kConfigs.size()];
    const int ch = static_cast<int>(k / kConfigs.size()) % 3;
    const auto& bg = kBackgrounds[k / (kConfigs.size() * 3)];
    const int unit = static_cast<int>(k % 3);
    const FragmentState st = dot3_state(c, unit, (k / kConfigs.size() + k / (kConfigs.size() * 3)) % 2 == 1);
    Inputs in(65536);
    for (int i = 0; i < 65536; ++i) {
      const int a = i >> 8, b = i & 255;
      std::array<int, 3> t{}, p{};
      t[ch] = a;
      p[ch] = b;
      t[(ch + 1) % 3] = bg[0][0], p[(ch + 1) % 3] = bg[0][1];
      t[(ch + 2) % 3] = bg[1][0], p[(ch + 2) % 3] = bg[1][1];
      in.texel[unit][i] = {static_cast<std::uint8_t>(t[0]), static_cast<std::uint8_t>(t[1]), static_cast<std::uint8_t>(t[2]), perm(3, a)};
      in.primary[i] = {static_cast<std::uint8_t>(p[0]), static_cast<std::uint8_t>(p[1]), static_cast<std::uint8_t>(p[2]), perm(1, b)};
    }
    checked += check_against_reference(st, in, mm);
  });
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_EQ(checked.load(), 8L * 3 * 4 * 65536);
}

// All 4^8 = 65,536 assignments of {0, 127, 128, 255} to the texel's and the primary colour's
// R, G, B, A, for every variant and every pair of RGB operands (SRC_ALPHA operands read the
// edge-valued alphas), scales cycling.
TEST(CombinersDot3, EdgeValuesAllOperands) {
  static constexpr std::array<std::uint8_t, 4> kEdges{0, 127, 128, 255};
  Inputs in(65536);
  for (int i = 0; i < 65536; ++i) {
    auto e = [i](int k) { return kEdges[(i >> (2 * k)) & 3]; };
    in.texel[0][i] = {e(0), e(1), e(2), e(3)};
    in.primary[i] = {e(4), e(5), e(6), e(7)};
  }
  Mismatches mm;
  std::atomic<long> checked{0};
  parallel_for(4 * 16, [&](std::size_t k) {
    if (mm.full()) return;
    const int variant = static_cast<int>(k % 4), ops = static_cast<int>(k / 4);
    const Dot3Config c{static_cast<CombineFunc>(static_cast<int>(CombineFunc::Dot3Rgb) + variant), 1 << (ops % 3), 1 << ((ops + 1) % 3)};
    FragmentState st = dot3_state(c, 0, ops % 2 == 0);
    st.units[0].env.operand_rgb = {kRgbOperands[ops & 3], kRgbOperands[ops >> 2], Operand::SrcAlpha};
    st.units[0].env.operand_alpha = {ops & 1 ? Operand::OneMinusSrcAlpha : Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha};
    checked += check_against_reference(st, in, mm);
  });
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_EQ(checked.load(), 64L * 65536);
}

// 1526 spans of 65,536 seeded random fragments (100,007,936 six-tuples), each span with its own
// variant and scales; expected values from the formula, computed here in plain integers.
TEST(CombinersDot3, HundredMillionRandomSixTuples) {
  constexpr std::size_t kSpans = 1526, kSpan = 65536;
  Mismatches mm;
  std::atomic<long> checked{0}, ref_checked{0};
  parallel_for(kSpans, [&](std::size_t task) {
    if (mm.full()) return;
    std::mt19937_64 rng(0xd073'0000'0000'0000ull + task);  // one seed per span: thread-count independent
    const Dot3Config c{static_cast<CombineFunc>(static_cast<int>(CombineFunc::Dot3Rgb) + rng() % 4), 1 << (rng() % 3), 1 << (rng() % 3)};
    const FragmentState st = dot3_state(c, 0, rng() % 2 == 0);
    const FragmentPipeline p = FragmentPipeline::compile(st);
    EXPECT_EQ(p.kernel(), PipelineKernel::Generic);  // so run_generic would repeat run exactly
    thread_local Inputs in(kSpan);
    thread_local std::vector<Rgba8> out(kSpan);
    for (std::size_t i = 0; i < kSpan; ++i) {
      const std::uint64_t r = rng();
      auto byte = [r](int k) { return static_cast<std::uint8_t>(r >> (8 * k)); };
      in.texel[0][i] = {byte(0), byte(1), byte(2), byte(3)};
      in.primary[i] = {byte(4), byte(5), byte(6), byte(7)};
    }
    p.run(in.span(out.data(), nullptr));
    const bool ext = is_dot3_ext(c.func), rgba = is_dot3_rgba(c.func);
    const long k_rgb = ext ? 1 : c.rgb_scale, k_dot_alpha = ext ? 1 : c.alpha_scale;
    for (std::size_t i = 0; i < kSpan; ++i) {
      const Rgba8 t = in.texel[0][i], q = in.primary[i];
      const long s = long{2 * t.r - 255} * (2 * q.r - 255) + long{2 * t.g - 255} * (2 * q.g - 255) + long{2 * t.b - 255} * (2 * q.b - 255);
      const long rgb = exact8(k_rgb * s);
      const long alpha = rgba ? exact8(k_dot_alpha * s) : exact8(long{c.alpha_scale} * t.a * q.a);
      const Rgba8 want{static_cast<std::uint8_t>(rgb), static_cast<std::uint8_t>(rgb), static_cast<std::uint8_t>(rgb), static_cast<std::uint8_t>(alpha)};
      if (out[i] != want) {
        mm.add(to_string(st) + " " + in.describe(st, i) + ": S = " + std::to_string(s) + ", want " + to_string(want) + ", run " + to_string(out[i]));
        if (mm.full()) return;
      }
      if (i % 4099 == task % 4099) {
        ref::Fragment f;
        f.primary = q;
        f.texel[0] = t;
        ++ref_checked;
        if (const Rgba8 r = ref::shade(st, f).color; r != want)
          mm.add(to_string(st) + " " + in.describe(st, i) + ": formula " + to_string(want) + ", ref::shade " + to_string(r));
      }
    }
    checked += static_cast<long>(kSpan);
  });
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_GE(checked.load(), 100'000'000L);
  EXPECT_GT(ref_checked.load(), 20000);
}

}  // namespace
