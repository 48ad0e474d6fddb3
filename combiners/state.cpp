// combiners/state.cpp — validation of fragment state at the boundary, and GL token names.
#include "combiners/state.h"

#include "combiners/combine.h"

namespace ffr {

namespace {
constexpr const char* kBaseFormat[] = {"alpha", "luminance", "luminance_alpha", "intensity", "rgb", "rgba"};
constexpr const char* kTexEnvMode[] = {"replace", "modulate", "decal", "blend", "add", "combine"};
constexpr const char* kCombineFunc[] = {"replace", "modulate", "add", "add_signed", "interpolate",
                                        "subtract", "dot3_rgb", "dot3_rgba", "dot3_rgb_ext", "dot3_rgba_ext"};
constexpr const char* kSource[] = {"texture", "constant", "primary_color", "previous", "texture0", "texture1",
                                   "texture2", "texture3", "texture4", "texture5", "texture6", "texture7"};
constexpr const char* kOperand[] = {"src_color", "one_minus_src_color", "src_alpha", "one_minus_src_alpha"};
constexpr const char* kCompareFunc[] = {"never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always"};
constexpr const char* kBlendFactor[] = {"zero", "one", "src_color", "one_minus_src_color", "dst_color",
                                        "one_minus_dst_color", "src_alpha", "one_minus_src_alpha", "dst_alpha",
                                        "one_minus_dst_alpha", "constant_color", "one_minus_constant_color",
                                        "constant_alpha", "one_minus_constant_alpha", "src_alpha_saturate"};
constexpr const char* kBlendEquation[] = {"add", "subtract", "reverse_subtract", "min", "max"};

bool valid_scale(int s) { return s == 1 || s == 2 || s == 4; }
}  // namespace

template <>
std::span<const char* const> enum_names<BaseFormat>() { return kBaseFormat; }
template <>
std::span<const char* const> enum_names<TexEnvMode>() { return kTexEnvMode; }
template <>
std::span<const char* const> enum_names<CombineFunc>() { return kCombineFunc; }
template <>
std::span<const char* const> enum_names<Source>() { return kSource; }
template <>
std::span<const char* const> enum_names<Operand>() { return kOperand; }
template <>
std::span<const char* const> enum_names<CompareFunc>() { return kCompareFunc; }
template <>
std::span<const char* const> enum_names<BlendFactor>() { return kBlendFactor; }
template <>
std::span<const char* const> enum_names<BlendEquation>() { return kBlendEquation; }

std::string to_string(Rgba8 c) {
  std::string s = "(";
  for (int v : {c.r, c.g, c.b, c.a}) s.append(std::to_string(v)).append(",");
  s.back() = ')';
  return s;
}

std::string to_string(const TexEnv& env, BaseFormat format) {
  std::string s = std::string(name(format)) + " " + name(env.mode);
  if (env.mode == TexEnvMode::Combine) {
    auto half = [](CombineFunc f, const std::array<Source, 3>& src, const std::array<Operand, 3>& op, int scale) {
      std::string h = std::string(name(f)) + "(";
      const int n = is_dot3(f) ? 2 : combine_arg_count(f);
      for (int i = 0; i < n; ++i) h += std::string(i ? "," : "") + name(src[i]) + ":" + name(op[i]);
      return h + ")x" + std::to_string(scale);
    };
    s += " rgb=" + half(env.combine_rgb, env.source_rgb, env.operand_rgb, env.rgb_scale);
    s += " alpha=" + half(env.combine_alpha, env.source_alpha, env.operand_alpha, env.alpha_scale);
  }
  return s + " env=" + to_string(env.env_color);
}

std::string to_string(const FragmentState& state) {
  std::string s;
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnit& unit = state.units[u];
    if (unit.enabled) s += "unit" + std::to_string(u) + "[" + to_string(unit.env, unit.format) + "] ";
  }
  if (s.empty()) s = "no texture ";
  if (state.color_sum) s += "color_sum ";
  if (state.fog) s += "fog" + to_string(state.fog_color) + " ";
  if (state.coverage) s += "coverage ";
  if (state.alpha_test.enabled) s += std::string("alpha_test[") + name(state.alpha_test.func) + " " + std::to_string(state.alpha_test.ref) + "] ";
  const BlendState& b = state.blend;
  if (b.enabled)
    s += std::string("blend[") + name(b.src_rgb) + "," + name(b.dst_rgb) + "," + name(b.equation_rgb) + " / " + name(b.src_alpha) + "," +
         name(b.dst_alpha) + "," + name(b.equation_alpha) + " color=" + to_string(b.color) + "] ";
  if (state.logic_op_enabled) s += "logic_op[" + std::to_string(static_cast<int>(state.logic_op)) + "] ";
  if (state.color_mask != std::array<bool, 4>{true, true, true, true}) {
    s += "mask=";
    for (bool m : state.color_mask) s += m ? '1' : '0';
  }
  return s;
}

std::string validate(const TexEnv& env) {
  if (static_cast<int>(env.mode) > static_cast<int>(TexEnvMode::Combine)) return "unknown texture_env_mode";
  if (static_cast<int>(env.combine_rgb) > static_cast<int>(CombineFunc::Dot3RgbaExt)) return "unknown combine_rgb";
  if (static_cast<int>(env.combine_alpha) > static_cast<int>(CombineFunc::Dot3RgbaExt)) return "unknown combine_alpha";
  if (is_dot3(env.combine_alpha)) return std::string("combine_alpha cannot be ") + name(env.combine_alpha) + " (DOT3 is for COMBINE_RGB only)";
  if (!valid_scale(env.rgb_scale)) return "rgb_scale must be 1, 2 or 4, not " + std::to_string(env.rgb_scale);
  if (!valid_scale(env.alpha_scale)) return "alpha_scale must be 1, 2 or 4, not " + std::to_string(env.alpha_scale);
  for (int i = 0; i < 3; ++i) {
    if (static_cast<int>(env.source_rgb[i]) > static_cast<int>(Source::Texture7) ||
        static_cast<int>(env.source_alpha[i]) > static_cast<int>(Source::Texture7))
      return "unknown source" + std::to_string(i);
    if (static_cast<int>(env.operand_rgb[i]) > static_cast<int>(Operand::OneMinusSrcAlpha)) return "unknown operand" + std::to_string(i) + "_rgb";
    if (env.operand_alpha[i] != Operand::SrcAlpha && env.operand_alpha[i] != Operand::OneMinusSrcAlpha)
      return "operand" + std::to_string(i) + "_alpha must be src_alpha or one_minus_src_alpha";
  }
  return {};
}

std::string validate(const FragmentState& state) {
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const TextureUnit& unit = state.units[u];
    if (static_cast<int>(unit.format) > static_cast<int>(BaseFormat::Rgba)) return "unit " + std::to_string(u) + ": unknown base format";
    if (std::string why = validate(unit.env); !why.empty()) return "unit " + std::to_string(u) + ": " + why;
  }
  if (static_cast<int>(state.alpha_test.func) > static_cast<int>(CompareFunc::Always)) return "unknown alpha test function";
  const BlendState& b = state.blend;
  for (BlendFactor f : {b.src_rgb, b.dst_rgb, b.src_alpha, b.dst_alpha})
    if (static_cast<int>(f) > static_cast<int>(BlendFactor::SrcAlphaSaturate)) return "unknown blend factor";
  if (b.dst_rgb == BlendFactor::SrcAlphaSaturate || b.dst_alpha == BlendFactor::SrcAlphaSaturate)
    return "src_alpha_saturate is a source factor only";
  for (BlendEquation e : {b.equation_rgb, b.equation_alpha})
    if (static_cast<int>(e) > static_cast<int>(BlendEquation::Max)) return "unknown blend equation";
  if (static_cast<int>(state.logic_op) > static_cast<int>(LogicOp::Set)) return "unknown logic op";
  return {};
}

}  // namespace ffr
