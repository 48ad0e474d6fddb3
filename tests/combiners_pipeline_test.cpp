// tests/combiners_pipeline_test.cpp — the span pipeline (combiners/pipeline.h) against the
// rational reference on random whole states: 1-4 enabled texture units at random unit indices
// with random modes, formats, COMBINE functions, sources (crossbar to enabled and to disabled
// units), operands, scales and environment colours, then colour sum, fog, alpha test, blending,
// colour mask and a live mask; and every specialised kernel on >= 10^6 fragments, with the
// kernel compile() picked asserted. Bit-exact, zero tolerance: FragmentPipeline::run,
// run_generic and ref::run must produce the same pixels and passed flags. All seeded.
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

using Rng = std::mt19937_64;

// A random byte, one in eight times one of the edge values 0, 127, 128, 255.
std::uint8_t byte(Rng& rng) {
  const std::uint64_t r = rng();
  if ((r & 7) == 0) return std::array<std::uint8_t, 4>{0, 127, 128, 255}[(r >> 3) & 3];
  return static_cast<std::uint8_t>(r >> 8);
}
Rgba8 colour(Rng& rng) { return {byte(rng), byte(rng), byte(rng), byte(rng)}; }
bool chance(Rng& rng, int percent) { return static_cast<int>(rng() % 100) < percent; }
template <class E>
E pick(Rng& rng, int count) {
  return static_cast<E>(rng() % static_cast<std::uint64_t>(count));
}

// Any valid texture environment (every field random, whatever the mode reads).
TexEnv random_env(Rng& rng) {
  TexEnv e;
  e.mode = chance(rng, 60) ? TexEnvMode::Combine : pick<TexEnvMode>(rng, 5);
  e.combine_rgb = pick<CombineFunc>(rng, 10);
  e.combine_alpha = pick<CombineFunc>(rng, 6);  // no DOT3 for alpha
  for (int i = 0; i < 3; ++i) {
    e.source_rgb[i] = pick<Source>(rng, 12);
    e.source_alpha[i] = pick<Source>(rng, 12);
    e.operand_rgb[i] = pick<Operand>(rng, 4);
    e.operand_alpha[i] = chance(rng, 50) ? Operand::SrcAlpha : Operand::OneMinusSrcAlpha;
  }
  e.rgb_scale = 1 << (rng() % 3);
  e.alpha_scale = 1 << (rng() % 3);
  e.env_color = colour(rng);
  return e;
}

BlendState random_blend(Rng& rng) {
  BlendState b;
  b.enabled = true;
  b.src_rgb = pick<BlendFactor>(rng, 15);
  b.src_alpha = pick<BlendFactor>(rng, 15);
  b.dst_rgb = pick<BlendFactor>(rng, 14);  // SRC_ALPHA_SATURATE is source-only
  b.dst_alpha = pick<BlendFactor>(rng, 14);
  b.equation_rgb = pick<BlendEquation>(rng, 5);
  b.equation_alpha = chance(rng, 70) ? b.equation_rgb : pick<BlendEquation>(rng, 5);
  b.color = colour(rng);
  return b;
}

// The per-fragment operations after texturing, each on with some probability.
void random_fragment_ops(FragmentState& st, Rng& rng) {
  st.color_sum = chance(rng, 30);
  st.fog = chance(rng, 30);
  st.fog_color = colour(rng);
  st.alpha_test.enabled = chance(rng, 25);
  st.alpha_test.func = pick<CompareFunc>(rng, 8);
  st.alpha_test.ref = byte(rng);
  if (chance(rng, 60)) st.blend = random_blend(rng);
  if (chance(rng, 20))
    for (bool& m : st.color_mask) m = chance(rng, 50);
}

// 1-4 enabled units at random indices; disabled units keep random environments too (ignored).
// A crossbar source naming a unit is biased towards the enabled ones and the disabled ones
// both, as a random Texture0..7 would be.
FragmentState random_state(Rng& rng) {
  FragmentState st;
  for (TextureUnit& u : st.units) {
    u.env = random_env(rng);
    u.format = pick<BaseFormat>(rng, 6);
  }
  const int enabled = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < enabled;) {
    TextureUnit& u = st.units[rng() % kMaxTextureUnits];
    if (!u.enabled) u.enabled = true, ++k;
  }
  random_fragment_ops(st, rng);
  return st;
}

void random_inputs(Inputs& in, Rng& rng, bool live_mask) {
  for (std::size_t i = 0; i < in.size(); ++i) {
    in.primary[i] = colour(rng);
    in.secondary[i] = colour(rng);
    in.fog[i] = byte(rng);
    for (auto& t : in.texel) t[i] = colour(rng);
    in.dst[i] = colour(rng);
    in.live[i] = live_mask ? (chance(rng, 80) ? static_cast<std::uint8_t>(1 + rng() % 255) : 0) : 1;
  }
}

// Whether any enabled COMBINE unit reads a crossbar source naming a disabled (or an enabled
// other) unit through an argument its function uses.
struct CrossbarUse {
  bool disabled = false, enabled = false;
};
CrossbarUse crossbar_use(const FragmentState& st) {
  CrossbarUse use;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnit& unit = st.units[u];
    if (!unit.enabled || unit.env.mode != TexEnvMode::Combine) continue;
    for (int i = 0; i < 2; ++i) {
      for (Source s : {unit.env.source_rgb[i], unit.env.source_alpha[i]}) {
        if (!is_crossbar(s) || crossbar_unit(s) == u) continue;
        (st.units[crossbar_unit(s)].enabled ? use.enabled : use.disabled) = true;
      }
    }
  }
  return use;
}

TEST(CombinersPipeline, TenThousandRandomChainsThousandFragmentsEach) {
  constexpr int kStates = 10'000, kFragments = 1'000;
  Mismatches mm;
  std::atomic<long> checked{0}, to_disabled{0}, to_enabled{0}, blended{0}, masked{0}, tested{0};
  std::array<std::atomic<int>, 5> units_seen{};
  parallel_for(kStates, [&](std::size_t k) {
    if (mm.full()) return;
    Rng rng(0x9a11'0000'0000ull + k);
    const FragmentState st = random_state(rng);
    ASSERT_EQ(validate(st), "") << to_string(st);
    thread_local Inputs in(kFragments);
    const bool live_mask = chance(rng, 30);
    random_inputs(in, rng, live_mask);
    checked += check_against_reference(st, in, mm);
    const CrossbarUse use = crossbar_use(st);
    to_disabled += use.disabled;
    to_enabled += use.enabled;
    blended += st.blend.enabled;
    masked += live_mask;
    tested += st.alpha_test.enabled;
    ++units_seen[std::count_if(st.units.begin(), st.units.end(), [](const TextureUnit& u) { return u.enabled; })];
  });
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_EQ(checked.load(), long{kStates} * kFragments);
  // The random states really cover what they claim to.
  EXPECT_GT(to_disabled.load(), kStates / 10);
  EXPECT_GT(to_enabled.load(), kStates / 10);
  for (int n = 1; n <= 4; ++n) EXPECT_GT(units_seen[n].load(), kStates / 5) << n << " units";
  std::printf("%d states: %ld read a disabled unit through the crossbar, %ld an enabled one; %ld blend, %ld alpha-test, %ld with a live mask\n",
              kStates, to_disabled.load(), to_enabled.load(), blended.load(), tested.load(), masked.load());
}

// Spans shorter than, equal to and just past the pipeline's chunk, and empty ones.
TEST(CombinersPipeline, SpanLengthsAroundTheChunkSize) {
  Mismatches mm;
  long checked = 0;
  for (std::size_t n : {0, 1, 2, 63, 64, 65, 127, 128, 129, 200}) {
    for (int k = 0; k < 50 && !mm.full(); ++k) {
      Rng rng(0x1e9'0000ull + n * 100 + k);
      const FragmentState st = random_state(rng);
      Inputs in(n);
      random_inputs(in, rng, chance(rng, 50));
      checked += check_against_reference(st, in, mm);
    }
  }
  EXPECT_NO_MISMATCH(mm, checked);
}

// ---- specialised kernels --------------------------------------------------------------------

// 1,000 states × 1,000 fragments, each state drawn by `make`; compile() must choose the
// expected kernel for every one of them.
template <class Make>
void kernel_sweep(const char* what, std::uint64_t seed, Make make, PipelineKernel want_kernel, int want_blend_kernel = -1) {
  constexpr int kStates = 1000, kFragments = 1000;
  Mismatches mm;
  std::atomic<long> checked{0}, wrong_kernel{0};
  parallel_for(kStates, [&](std::size_t k) {
    if (mm.full()) return;
    Rng rng(seed + k);
    const FragmentState st = make(rng);
    const FragmentPipeline p = FragmentPipeline::compile(st);
    if (p.kernel() != want_kernel || (want_blend_kernel >= 0 && p.blend_kernel() != static_cast<BlendKernel>(want_blend_kernel))) {
      mm.add(std::string(what) + ": compile() picked " + name(p.kernel()) + "/" + name(p.blend_kernel()) + " for " + to_string(st));
      ++wrong_kernel;
      return;
    }
    thread_local Inputs in(kFragments);
    random_inputs(in, rng, chance(rng, 20));
    checked += check_against_reference(st, in, mm);
  });
  EXPECT_EQ(wrong_kernel.load(), 0) << what;
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_EQ(checked.load(), long{kStates} * kFragments) << what;
}

// A state with no enabled unit but random environments everywhere and random later stages.
FragmentState untextured(Rng& rng) {
  FragmentState st = random_state(rng);
  for (TextureUnit& u : st.units) u.enabled = false;
  return st;
}

// One enabled unit at a random index whose environment is MODULATE(TEXTURE, PREVIOUS) for RGB
// and alpha at scale 1: legacy MODULATE on a format with colour and alpha, or COMBINE in any
// format (the unused third arguments stay random). For REPLACE: legacy REPLACE on any format,
// or COMBINE REPLACE with each half from TEXTURE, PREVIOUS or PRIMARY_COLOR.
FragmentState single_unit(Rng& rng, CombineFunc func) {
  FragmentState st = untextured(rng);
  TextureUnit& u = st.units[rng() % kMaxTextureUnits];
  u.enabled = true;
  const bool legacy = chance(rng, 40);
  if (legacy) {
    u.env.mode = func == CombineFunc::Modulate ? TexEnvMode::Modulate : TexEnvMode::Replace;
    // Formats with a colour; REPLACE on LUMINANCE and RGB keeps Af, so it is not REPLACE(TEXTURE).
    if (func == CombineFunc::Modulate)
      u.format = std::array{BaseFormat::Luminance, BaseFormat::LuminanceAlpha, BaseFormat::Intensity, BaseFormat::Rgb, BaseFormat::Rgba}[rng() % 5];
    else  // REPLACE on every format: LUMINANCE and RGB keep Af, ALPHA keeps Cf
      u.format = std::array{BaseFormat::Alpha,     BaseFormat::Luminance, BaseFormat::LuminanceAlpha,
                            BaseFormat::Intensity, BaseFormat::Rgb,       BaseFormat::Rgba}[rng() % 6];
  } else {
    u.env.mode = TexEnvMode::Combine;
    u.env.combine_rgb = u.env.combine_alpha = func;
    u.env.rgb_scale = u.env.alpha_scale = 1;
    for (auto* src : {&u.env.source_rgb, &u.env.source_alpha}) (*src)[0] = Source::Texture, (*src)[1] = Source::Previous;
    if (func == CombineFunc::Replace) {  // each half from the texture, PREVIOUS or PRIMARY_COLOR
      constexpr Source kFrom[] = {Source::Texture, Source::Texture, Source::Previous, Source::PrimaryColor};
      u.env.source_rgb[0] = kFrom[rng() % 4];
      u.env.source_alpha[0] = kFrom[rng() % 4];
    }
    if (chance(rng, 30)) u.env.source_rgb[0] = texture_unit_source(static_cast<int>(&u - st.units.data()));  // TEXTUREn naming itself
    u.env.operand_rgb[0] = u.env.operand_rgb[1] = Operand::SrcColor;
    u.env.operand_alpha[0] = u.env.operand_alpha[1] = Operand::SrcAlpha;
  }
  return st;
}

// Unit i: DOT3_RGB(TEXTURE, PRIMARY_COLOR) x1 (either order), alpha MODULATE(TEXTURE,
// PREVIOUS) x1; unit j > i: MODULATE(TEXTURE, PREVIOUS) as in single_unit().
FragmentState dot3_modulate(Rng& rng) {
  FragmentState st = single_unit(rng, CombineFunc::Modulate);
  int j = 0;
  while (!st.units[j].enabled) ++j;
  if (j == 0) {  // move the MODULATE unit up to make room
    j = 1 + static_cast<int>(rng() % (kMaxTextureUnits - 1));
    st.units[j] = st.units[0];
    st.units[j].env.source_rgb[0] = Source::Texture;
    st.units[0].enabled = false;
  }
  TextureUnit& u = st.units[rng() % static_cast<std::uint64_t>(j)];
  u.enabled = true;
  u.env.mode = TexEnvMode::Combine;
  u.env.combine_rgb = CombineFunc::Dot3Rgb;
  u.env.combine_alpha = CombineFunc::Modulate;
  u.env.rgb_scale = u.env.alpha_scale = 1;
  u.env.source_rgb[0] = Source::Texture, u.env.source_rgb[1] = Source::PrimaryColor;
  if (chance(rng, 50)) std::swap(u.env.source_rgb[0], u.env.source_rgb[1]);
  u.env.source_alpha[0] = Source::Texture, u.env.source_alpha[1] = Source::Previous;
  u.env.operand_rgb[0] = u.env.operand_rgb[1] = Operand::SrcColor;
  u.env.operand_alpha[0] = u.env.operand_alpha[1] = Operand::SrcAlpha;
  return st;
}

TEST(CombinersKernels, Passthrough) { kernel_sweep("passthrough", 0x4b00'0000ull, untextured, PipelineKernel::Passthrough); }
TEST(CombinersKernels, Modulate) {
  kernel_sweep("modulate", 0x4b01'0000ull, [](Rng& rng) { return single_unit(rng, CombineFunc::Modulate); }, PipelineKernel::Modulate);
}
TEST(CombinersKernels, Replace) {
  kernel_sweep("replace", 0x4b02'0000ull, [](Rng& rng) { return single_unit(rng, CombineFunc::Replace); }, PipelineKernel::Replace);
}
TEST(CombinersKernels, Dot3Modulate) { kernel_sweep("dot3_modulate", 0x4b03'0000ull, dot3_modulate, PipelineKernel::Dot3Modulate); }

// The blend kernels under random texturing (any pipeline kernel, mostly the generic one) and
// random colour sum, fog, alpha test, colour mask.
struct BlendCase {
  BlendKernel kernel;
  BlendFactor src, dst;
};
class CombinersBlendKernels : public ::testing::TestWithParam<BlendCase> {};

TEST_P(CombinersBlendKernels, MillionFragments) {
  const BlendCase c = GetParam();
  auto make = [c](Rng& rng) {
    FragmentState st = random_state(rng);
    st.blend = random_blend(rng);
    st.blend.enabled = c.kernel != BlendKernel::Off;
    st.blend.src_rgb = st.blend.src_alpha = c.src;
    st.blend.dst_rgb = st.blend.dst_alpha = c.dst;
    st.blend.equation_rgb = st.blend.equation_alpha = BlendEquation::FuncAdd;
    return st;
  };
  constexpr int kStates = 1000, kFragments = 1000;
  Mismatches mm;
  std::atomic<long> checked{0}, wrong_kernel{0};
  parallel_for(kStates, [&](std::size_t k) {
    if (mm.full()) return;
    Rng rng(0xb100'0000ull * (1 + static_cast<std::uint64_t>(c.kernel)) + k);
    const FragmentState st = make(rng);
    const FragmentPipeline p = FragmentPipeline::compile(st);
    if (p.blend_kernel() != c.kernel) {
      mm.add(std::string("compile() picked ") + name(p.blend_kernel()) + " for " + to_string(st));
      ++wrong_kernel;
      return;
    }
    thread_local Inputs in(kFragments);
    random_inputs(in, rng, chance(rng, 20));
    checked += check_against_reference(st, in, mm);
  });
  EXPECT_EQ(wrong_kernel.load(), 0);
  EXPECT_NO_MISMATCH(mm, checked.load());
  EXPECT_EQ(checked.load(), long{kStates} * kFragments);
}

INSTANTIATE_TEST_SUITE_P(Combiners, CombinersBlendKernels,
                         ::testing::Values(BlendCase{BlendKernel::Off, BlendFactor::One, BlendFactor::Zero},
                                           BlendCase{BlendKernel::OneOne, BlendFactor::One, BlendFactor::One},
                                           BlendCase{BlendKernel::DstColorSrcColor, BlendFactor::DstColor, BlendFactor::SrcColor},
                                           BlendCase{BlendKernel::DstColorZero, BlendFactor::DstColor, BlendFactor::Zero},
                                           BlendCase{BlendKernel::SrcAlphaOneMinusSrcAlpha, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha}),
                         [](const ::testing::TestParamInfo<BlendCase>& info) {
                           std::string n = name(info.param.kernel);
                           n.erase(std::remove(n.begin(), n.end(), '_'), n.end());
                           return n;
                         });

// The specialised kernels together: the emboss and DOT3 chains of the target scenes with
// their blend kernels, so a kernel pair's interplay (chunk buffers, masks) is covered too.
TEST(CombinersKernels, TextureAndBlendKernelsCombined) {
  kernel_sweep("dot3_modulate + dst_color_zero", 0x4b10'0000ull,
               [](Rng& rng) {
                 FragmentState st = dot3_modulate(rng);
                 st.blend = {true, BlendFactor::DstColor, BlendFactor::Zero, BlendFactor::DstColor, BlendFactor::Zero};
                 return st;
               },
               PipelineKernel::Dot3Modulate, static_cast<int>(BlendKernel::DstColorZero));
  kernel_sweep("modulate + dst_color_src_color", 0x4b11'0000ull,
               [](Rng& rng) {
                 FragmentState st = single_unit(rng, CombineFunc::Modulate);
                 st.blend = {true, BlendFactor::DstColor, BlendFactor::SrcColor, BlendFactor::DstColor, BlendFactor::SrcColor};
                 return st;
               },
               PipelineKernel::Modulate, static_cast<int>(BlendKernel::DstColorSrcColor));
}

}  // namespace
