// tests/combiners_invariants_test.cpp — named invariants of the 8-bit datapath, and validate():
// MODULATE(x, 255) = x, INTERPOLATE(x, x, c) = x, DOT3 of the encoded +Z normal (128,128,255)
// with itself = 255, ADD_SIGNED x1 ties to even; states GL rejects are rejected and compile()
// throws. Each invariant is checked on the primitive, through FragmentPipeline::run and
// run_generic, and through the rational reference, on every input it quantifies over.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "combiners/blend.h"
#include "combiners/combine.h"
#include "combiners/pipeline.h"
#include "combiners/reference.h"
#include "combiners_harness.h"

namespace {

using namespace ffr;
using namespace ffr::harness;

FragmentState one_unit(CombineFunc rgb, CombineFunc alpha, std::array<Source, 3> src, std::array<Operand, 3> op_rgb, int scale = 1) {
  FragmentState st;
  TextureUnit& u = st.units[0];
  u.enabled = true;
  u.env.mode = TexEnvMode::Combine;
  u.env.combine_rgb = rgb;
  u.env.combine_alpha = alpha;
  u.env.source_rgb = u.env.source_alpha = src;
  u.env.operand_rgb = op_rgb;
  u.env.rgb_scale = u.env.alpha_scale = scale;
  return st;
}

// Runs `st` on `in` with run and run_generic and checks both against ref::run and against
// `want(i)`, the invariant's value for fragment i.
template <class Want>
void expect_invariant(const char* what, const FragmentState& st, const Inputs& in, Want want) {
  Mismatches mm;
  const long checked = check_against_reference(st, in, mm);
  EXPECT_NO_MISMATCH(mm, checked) << what;
  const FragmentPipeline p = FragmentPipeline::compile(st);
  std::vector<Rgba8> out = in.dst;
  p.run(in.span(out.data(), nullptr));
  long wrong = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (out[i] == want(i)) continue;
    if (++wrong <= 5) ADD_FAILURE() << what << ": " << in.describe(st, i) << " gives " << to_string(out[i]) << ", want " << to_string(want(i));
  }
  EXPECT_EQ(wrong, 0) << what;
}

TEST(CombinersInvariants, ModulateByOneIsIdentity) {
  for (Chan x = 0; x < 256; ++x) ASSERT_EQ(mul8(x, 255), x);
  Inputs in(256);
  for (int x = 0; x < 256; ++x) {
    in.texel[0][x] = spread(x);
    in.primary[x] = {255, 255, 255, 255};
  }
  // COMBINE MODULATE(TEXTURE, PRIMARY_COLOR), and legacy MODULATE with a white primary colour
  // (the NeHe and DOT3 colour passes).
  expect_invariant("MODULATE(x, 255)", one_unit(CombineFunc::Modulate, CombineFunc::Modulate, {Source::Texture, Source::PrimaryColor, Source::Constant}, {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha}), in,
                   [&](std::size_t i) { return in.texel[0][i]; });
  FragmentState legacy;
  legacy.units[0].enabled = true;
  expect_invariant("legacy MODULATE by white", legacy, in, [&](std::size_t i) { return in.texel[0][i]; });
}

TEST(CombinersInvariants, InterpolateOfEqualArgumentsIsThatArgument) {
  for (Chan x = 0; x < 256; ++x)
    for (Chan c = 0; c < 256; ++c) ASSERT_EQ(combine_channel<CombineFunc::Interpolate>(x, x, c, 1), x) << x << "," << c;
  // Arg0 = TEXTURE, Arg1 = PRIMARY_COLOR carry x; Arg2 = TEXTURE SRC_ALPHA (RGB) and
  // PRIMARY_COLOR (alpha, whose Arg0/Arg1 are TEXTURE/PREVIOUS alphas, both x) carry c.
  Inputs in(65536);
  for (int i = 0; i < 65536; ++i) {
    const int x = i >> 8, c = i & 255;
    in.texel[0][i] = {spread(x).r, spread(x).g, spread(x).b, static_cast<std::uint8_t>(c)};
    in.primary[i] = {spread(x).r, spread(x).g, spread(x).b, static_cast<std::uint8_t>(c)};
  }
  FragmentState st = one_unit(CombineFunc::Interpolate, CombineFunc::Interpolate, {Source::Texture, Source::PrimaryColor, Source::Texture},
                              {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha});
  expect_invariant("INTERPOLATE(x, x, c)", st, in, [&](std::size_t i) { return in.texel[0][i]; });
  // Fog is the same rule: fogging a colour towards itself leaves it.
  FragmentState fog;
  fog.fog = true;
  for (int x = 0; x < 256; ++x) {
    fog.fog_color = spread(x);
    Inputs f(256);
    for (int c = 0; c < 256; ++c) f.primary[c] = spread(x), f.fog[c] = static_cast<std::uint8_t>(c);
    expect_invariant("fog(x, x, f)", fog, f, [&](std::size_t) { return spread(x); });
  }
}

TEST(CombinersInvariants, Dot3OfPlusZNormalWithItselfIs255) {
  const Rgba8 z{128, 128, 255, 255};
  EXPECT_EQ(dot3_term(128, 128) + dot3_term(128, 128) + dot3_term(255, 255), 65027);  // S = 1 + 1 + 65025
  for (Chan k : {1, 2, 4}) EXPECT_EQ(dot3(z, z, k), 255) << "x" << k;
  // docs/datapath.md §2's second example: (255,128,128)·(128,128,255): S = 511 -> round(2.004) = 2.
  EXPECT_EQ(dot3({255, 128, 128, 0}, z, 1), 2);
  Inputs in(1);
  in.texel[0][0] = in.primary[0] = z;
  for (CombineFunc f : {CombineFunc::Dot3Rgb, CombineFunc::Dot3Rgba, CombineFunc::Dot3RgbExt, CombineFunc::Dot3RgbaExt}) {
    for (int k : {1, 2, 4}) {
      const FragmentState st = one_unit(f, CombineFunc::Modulate, {Source::Texture, Source::PrimaryColor, Source::Constant},
                                        {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha}, k);
      expect_invariant(name(f), st, in, [&](std::size_t) { return Rgba8{255, 255, 255, 255}; });
    }
  }
}

// ADD_SIGNED x1: a + b − 127.5 is always half-way; the result is the even neighbour.
TEST(CombinersInvariants, AddSignedX1TiesToEven) {
  for (Chan a = 0; a < 256; ++a) {
    for (Chan b = 0; b < 256; ++b) {
      const Chan r = add_signed(a, b, 1), s = a + b;
      if (s < 128 || s > 382) continue;  // clamped
      ASSERT_EQ(r % 2, 0) << a << "+" << b;
      ASSERT_TRUE(2 * r == 2 * s - 255 + 1 || 2 * r == 2 * s - 255 - 1) << a << "+" << b << " -> " << r;
    }
  }
  // 0.5 -> 0, 1.5 -> 2, 127.5 -> 128, 128.5 -> 128, 253.5 -> 254, 254.5 -> 254.
  const std::array<std::array<int, 3>, 6> kExamples{{{64, 64, 0}, {64, 65, 2}, {127, 128, 128}, {128, 128, 128}, {190, 191, 254}, {191, 191, 254}}};
  Inputs in(kExamples.size());
  for (std::size_t i = 0; i < kExamples.size(); ++i) {
    const auto a = static_cast<std::uint8_t>(kExamples[i][0]), b = static_cast<std::uint8_t>(kExamples[i][1]);
    in.texel[0][i] = {a, a, a, a};
    in.primary[i] = {b, b, b, b};
  }
  expect_invariant("ADD_SIGNED x1", one_unit(CombineFunc::AddSigned, CombineFunc::AddSigned, {Source::Texture, Source::Previous, Source::Constant}, {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha}), in,
                   [&](std::size_t i) {
                     const auto r = static_cast<std::uint8_t>(kExamples[i][2]);
                     return Rgba8{r, r, r, r};
                   });
}

// A disabled unit passes its input on whatever its environment says; blending ONE/ZERO writes
// the source, ZERO/ONE keeps the destination.
TEST(CombinersInvariants, DisabledUnitsAndTrivialBlendsPassThrough) {
  std::mt19937_64 rng(0x1a55'7412ull);
  Inputs in(4096);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto r = rng();
    in.primary[i] = {static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(r >> 8), static_cast<std::uint8_t>(r >> 16), static_cast<std::uint8_t>(r >> 24)};
    in.dst[i] = {static_cast<std::uint8_t>(r >> 32), static_cast<std::uint8_t>(r >> 40), static_cast<std::uint8_t>(r >> 48), static_cast<std::uint8_t>(r >> 56)};
  }
  FragmentState st;
  for (TextureUnit& u : st.units) {
    u.env.mode = TexEnvMode::Combine;
    u.env.combine_rgb = CombineFunc::Dot3Rgba;
    u.env.rgb_scale = 4;
  }
  st.blend.enabled = true;  // ONE, ZERO by default
  expect_invariant("disabled units, blend ONE/ZERO", st, in, [&](std::size_t i) { return in.primary[i]; });
  st.blend.src_rgb = st.blend.src_alpha = BlendFactor::Zero;
  st.blend.dst_rgb = st.blend.dst_alpha = BlendFactor::One;
  expect_invariant("blend ZERO/ONE", st, in, [&](std::size_t i) { return in.dst[i]; });
}

// ---- validate() and compile() -------------------------------------------------------------------

void expect_rejected(const FragmentState& st, const std::string& why_contains) {
  const std::string why = validate(st);
  EXPECT_NE(why, "") << to_string(st);
  EXPECT_NE(why.find(why_contains), std::string::npos) << "message: " << why;
  EXPECT_THROW(FragmentPipeline::compile(st), std::invalid_argument) << to_string(st);
}

TEST(CombinersValidate, DefaultAndCommonStatesAreValid) {
  FragmentState st;
  EXPECT_EQ(validate(st), "");
  for (TextureUnit& u : st.units) u.enabled = true;
  EXPECT_EQ(validate(st), "");
  EXPECT_NO_THROW(FragmentPipeline::compile(st));
}

TEST(CombinersValidate, Dot3IsRejectedAsCombineAlpha) {
  for (CombineFunc f : {CombineFunc::Dot3Rgb, CombineFunc::Dot3Rgba, CombineFunc::Dot3RgbExt, CombineFunc::Dot3RgbaExt}) {
    for (int unit : {0, 5}) {
      FragmentState st;
      st.units[unit].env.combine_alpha = f;
      st.units[unit].enabled = unit == 0;  // a disabled unit's state must be valid too (it can be enabled later)
      expect_rejected(st, "combine_alpha");
      st.units[unit].env.combine_alpha = CombineFunc::Modulate;
      st.units[unit].env.combine_rgb = f;
      EXPECT_EQ(validate(st), "");
    }
  }
}

TEST(CombinersValidate, ScalesOtherThanOneTwoFourAreRejected) {
  for (int bad : {0, 3, 5, 8, -1}) {
    FragmentState st;
    st.units[2].env.rgb_scale = bad;
    expect_rejected(st, "rgb_scale");
    st.units[2].env.rgb_scale = 1;
    st.units[2].env.alpha_scale = bad;
    expect_rejected(st, "alpha_scale");
  }
}

TEST(CombinersValidate, ColourOperandsAreRejectedForAlpha) {
  for (Operand bad : {Operand::SrcColor, Operand::OneMinusSrcColor}) {
    for (int i = 0; i < 3; ++i) {
      FragmentState st;
      st.units[1].enabled = true;
      st.units[1].env.operand_alpha[i] = bad;
      expect_rejected(st, "operand" + std::to_string(i) + "_alpha");
    }
  }
}

TEST(CombinersValidate, SrcAlphaSaturateIsRejectedAsDestinationFactor) {
  FragmentState st;
  st.blend.enabled = true;
  st.blend.dst_rgb = BlendFactor::SrcAlphaSaturate;
  expect_rejected(st, "src_alpha_saturate");
  st.blend.dst_rgb = BlendFactor::Zero;
  st.blend.dst_alpha = BlendFactor::SrcAlphaSaturate;
  expect_rejected(st, "src_alpha_saturate");
  st.blend.dst_alpha = BlendFactor::Zero;
  st.blend.src_rgb = st.blend.src_alpha = BlendFactor::SrcAlphaSaturate;  // fine as a source
  EXPECT_EQ(validate(st), "");
}

TEST(CombinersValidate, OutOfRangeEnumsAreRejected) {
  FragmentState st;
  st.units[0].env.mode = static_cast<TexEnvMode>(6);
  expect_rejected(st, "texture_env_mode");
  st = {};
  st.units[0].env.combine_rgb = static_cast<CombineFunc>(10);
  expect_rejected(st, "combine_rgb");
  st = {};
  st.units[0].env.source_rgb[1] = static_cast<Source>(12);
  expect_rejected(st, "source1");
  st = {};
  st.units[0].env.operand_rgb[2] = static_cast<Operand>(4);
  expect_rejected(st, "operand2_rgb");
  st = {};
  st.units[3].format = static_cast<BaseFormat>(6);
  expect_rejected(st, "base format");
  st = {};
  st.alpha_test.func = static_cast<CompareFunc>(8);
  expect_rejected(st, "alpha test");
  st = {};
  st.blend.src_alpha = static_cast<BlendFactor>(15);
  expect_rejected(st, "blend factor");
  st = {};
  st.blend.equation_alpha = static_cast<BlendEquation>(5);
  expect_rejected(st, "blend equation");
}

template <class E>
void expect_names_round_trip(std::size_t count) {
  const auto names = enum_names<E>();
  ASSERT_EQ(names.size(), count);
  for (std::size_t i = 0; i < count; ++i) {
    E parsed{};
    ASSERT_TRUE(parse_name(names[i], parsed)) << names[i];
    EXPECT_EQ(static_cast<std::size_t>(parsed), i) << names[i];
    EXPECT_STREQ(name(static_cast<E>(i)), names[i]);
  }
  E unused{};
  EXPECT_FALSE(parse_name("no_such_token", unused));
}

TEST(CombinersValidate, TokenNamesRoundTrip) {
  expect_names_round_trip<BaseFormat>(6);
  expect_names_round_trip<TexEnvMode>(6);
  expect_names_round_trip<CombineFunc>(10);
  expect_names_round_trip<Source>(12);
  expect_names_round_trip<Operand>(4);
  expect_names_round_trip<CompareFunc>(8);
  expect_names_round_trip<BlendFactor>(15);
  expect_names_round_trip<BlendEquation>(5);
  EXPECT_STREQ(name(CombineFunc::Dot3RgbaExt), "dot3_rgba_ext");
  EXPECT_STREQ(name(BlendFactor::OneMinusConstantAlpha), "one_minus_constant_alpha");
  EXPECT_STREQ(name(BlendEquation::FuncReverseSubtract), "reverse_subtract");
}

}  // namespace
