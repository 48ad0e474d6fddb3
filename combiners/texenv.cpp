// combiners/texenv.cpp — legacy texture functions as COMBINE states (GL 1.5 tables 3.22-3.23).
// Mesa does the same translation (texstate.c calculate_derived_texenv); with the texel already
// expanded by table 3.21 each row is one COMBINE function on TEXTURE, PREVIOUS and CONSTANT.
#include "combiners/texenv.h"

namespace ffr {
namespace {

struct Half {
  CombineFunc func;
  std::array<Source, 3> src;
  std::array<Operand, 3> op;
};

constexpr Half kPrev{CombineFunc::Replace, {Source::Previous, Source::Previous, Source::Previous}, {Operand::SrcColor, Operand::SrcColor, Operand::SrcColor}};
constexpr Half kTex{CombineFunc::Replace, {Source::Texture, Source::Texture, Source::Texture}, {Operand::SrcColor, Operand::SrcColor, Operand::SrcColor}};
constexpr Half kMul{CombineFunc::Modulate, {Source::Previous, Source::Texture, Source::Texture}, {Operand::SrcColor, Operand::SrcColor, Operand::SrcColor}};
constexpr Half kAdd{CombineFunc::Add, {Source::Previous, Source::Texture, Source::Texture}, {Operand::SrcColor, Operand::SrcColor, Operand::SrcColor}};
// Cf(1 - Cs) + Cc·Cs = INTERPOLATE(Cc, Cf, Cs)
constexpr Half kBlendRgb{CombineFunc::Interpolate, {Source::Constant, Source::Previous, Source::Texture}, {Operand::SrcColor, Operand::SrcColor, Operand::SrcColor}};
// Cf(1 - As) + Cs·As = INTERPOLATE(Cs, Cf, As)
constexpr Half kDecalRgba{CombineFunc::Interpolate, {Source::Texture, Source::Previous, Source::Texture}, {Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha}};

TexEnv make(const TexEnv& env, Half rgb, Half alpha) {
  TexEnv out;
  out.mode = TexEnvMode::Combine;
  out.combine_rgb = rgb.func;
  out.source_rgb = rgb.src;
  out.operand_rgb = rgb.op;
  out.combine_alpha = alpha.func;
  out.source_alpha = alpha.src;
  // Alpha arguments read the alpha of their source whatever the RGB operand was.
  for (int i = 0; i < 3; ++i) out.operand_alpha[i] = Operand::SrcAlpha;
  out.env_color = env.env_color;
  return out;
}

}  // namespace

TexEnv to_combine(const TexEnv& env, BaseFormat f) {
  using F = BaseFormat;
  const bool has_alpha = f == F::Alpha || f == F::LuminanceAlpha || f == F::Intensity || f == F::Rgba;
  const bool has_color = f != F::Alpha;
  switch (env.mode) {
    case TexEnvMode::Combine: return env;
    case TexEnvMode::Replace: return make(env, has_color ? kTex : kPrev, has_alpha ? kTex : kPrev);
    case TexEnvMode::Modulate:
      // Av = Af on LUMINANCE and RGB is Af·As with their As = 1 (table 3.21): mul8(x, 255) = x
      // exactly, so every format's alpha is one MODULATE and the single-unit kernel applies.
      return make(env, has_color ? kMul : kPrev, kMul);
    case TexEnvMode::Decal:
      // Undefined on ALPHA, LUMINANCE, LUMINANCE_ALPHA and INTENSITY: the incoming colour passes
      // through (Mesa; docs/datapath.md §5).
      if (f == F::Rgb) return make(env, kTex, kPrev);
      if (f == F::Rgba) return make(env, kDecalRgba, kPrev);
      return make(env, kPrev, kPrev);
    case TexEnvMode::Blend:
      // INTENSITY blends its alpha too: Af(1 - As) + Ac·As = INTERPOLATE(Ac, Af, As).
      return make(env, has_color ? kBlendRgb : kPrev, f == F::Intensity ? kBlendRgb : (has_alpha ? kMul : kPrev));
    case TexEnvMode::Add:
      // Saturating (ARB_texture_env_add); INTENSITY adds its alpha too.
      return make(env, has_color ? kAdd : kPrev, f == F::Intensity ? kAdd : (has_alpha ? kMul : kPrev));
  }
  return env;
}

}  // namespace ffr
