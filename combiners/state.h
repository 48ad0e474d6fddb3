// combiners/state.h — GL fixed-function fragment state as value types.
// Mirrors the texture environment of each unit (GL 1.5 §3.8.13, ARB_texture_env_combine,
// ARB_texture_env_dot3, ARB_texture_env_crossbar, EXT_texture_env_dot3), colour sum (§3.9), fog
// (§3.10), alpha test (§4.1.4), blending (§4.1.8, GL 1.4 factors and equations) and the colour
// mask. Defaults are GL's initial state (docs/gl-rules.md §3). Plain aggregates: compare with ==.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "combiners/unorm8.h"

namespace ffr {

inline constexpr int kMaxTextureUnits = 8;

// The base internal format of the texture bound to a unit (GL 1.5 table 3.21).
enum class BaseFormat : std::uint8_t { Alpha, Luminance, LuminanceAlpha, Intensity, Rgb, Rgba };

enum class TexEnvMode : std::uint8_t { Replace, Modulate, Decal, Blend, Add, Combine };

// COMBINE_RGB / COMBINE_ALPHA. The Dot3 functions are valid for COMBINE_RGB only. The *Ext
// variants are EXT_texture_env_dot3's tokens: the dot is never scaled.
enum class CombineFunc : std::uint8_t {
  Replace,
  Modulate,
  Add,
  AddSigned,
  Interpolate,
  Subtract,
  Dot3Rgb,
  Dot3Rgba,
  Dot3RgbExt,
  Dot3RgbaExt,
};

// SRCn_RGB / SRCn_ALPHA. Texture0..Texture7 are the crossbar sources (GL 1.4 core).
enum class Source : std::uint8_t {
  Texture,
  Constant,
  PrimaryColor,
  Previous,
  Texture0,
  Texture1,
  Texture2,
  Texture3,
  Texture4,
  Texture5,
  Texture6,
  Texture7,
};

constexpr Source texture_unit_source(int unit) { return static_cast<Source>(static_cast<int>(Source::Texture0) + unit); }
constexpr bool is_crossbar(Source s) { return s >= Source::Texture0; }
constexpr int crossbar_unit(Source s) { return static_cast<int>(s) - static_cast<int>(Source::Texture0); }

// OPERANDn_RGB / OPERANDn_ALPHA. Alpha operands are SrcAlpha or OneMinusSrcAlpha only.
enum class Operand : std::uint8_t { SrcColor, OneMinusSrcColor, SrcAlpha, OneMinusSrcAlpha };

struct TexEnv {
  TexEnvMode mode = TexEnvMode::Modulate;
  CombineFunc combine_rgb = CombineFunc::Modulate;
  CombineFunc combine_alpha = CombineFunc::Modulate;
  std::array<Source, 3> source_rgb{Source::Texture, Source::Previous, Source::Constant};
  std::array<Source, 3> source_alpha{Source::Texture, Source::Previous, Source::Constant};
  std::array<Operand, 3> operand_rgb{Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha};
  std::array<Operand, 3> operand_alpha{Operand::SrcAlpha, Operand::SrcAlpha, Operand::SrcAlpha};
  int rgb_scale = 1;    // RGB_SCALE: 1, 2 or 4
  int alpha_scale = 1;  // ALPHA_SCALE: 1, 2 or 4
  Rgba8 env_color{};    // TEXTURE_ENV_COLOR, already converted to 8 bits
  friend bool operator==(const TexEnv&, const TexEnv&) = default;
};

// One texture unit as the fragment pipeline sees it. A unit is enabled when a complete texture
// is bound and its target enabled; a disabled unit passes its input colour through.
struct TextureUnit {
  bool enabled = false;
  BaseFormat format = BaseFormat::Rgba;
  TexEnv env;
  friend bool operator==(const TextureUnit&, const TextureUnit&) = default;
};

enum class CompareFunc : std::uint8_t { Never, Less, Equal, Lequal, Greater, Notequal, Gequal, Always };

// GL's comparison of an incoming value with a reference or stored one: the alpha test
// (GL 1.5 §4.1.4, both as 8-bit values) and the depth test (§4.1.6, both as depth-buffer values).
constexpr bool compare(CompareFunc f, std::uint32_t incoming, std::uint32_t stored) {
  switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return incoming < stored;
    case CompareFunc::Equal: return incoming == stored;
    case CompareFunc::Lequal: return incoming <= stored;
    case CompareFunc::Greater: return incoming > stored;
    case CompareFunc::Notequal: return incoming != stored;
    case CompareFunc::Gequal: return incoming >= stored;
    case CompareFunc::Always: return true;
  }
  return true;
}

struct AlphaTest {
  bool enabled = false;
  CompareFunc func = CompareFunc::Always;
  std::uint8_t ref = 0;  // ALPHA_TEST_REF clamped and converted to 8 bits
  friend bool operator==(const AlphaTest&, const AlphaTest&) = default;
};

enum class BlendFactor : std::uint8_t {
  Zero,
  One,
  SrcColor,
  OneMinusSrcColor,
  DstColor,
  OneMinusDstColor,
  SrcAlpha,
  OneMinusSrcAlpha,
  DstAlpha,
  OneMinusDstAlpha,
  ConstantColor,
  OneMinusConstantColor,
  ConstantAlpha,
  OneMinusConstantAlpha,
  SrcAlphaSaturate,
};

enum class BlendEquation : std::uint8_t { FuncAdd, FuncSubtract, FuncReverseSubtract, Min, Max };

struct BlendState {
  bool enabled = false;
  BlendFactor src_rgb = BlendFactor::One;
  BlendFactor dst_rgb = BlendFactor::Zero;
  BlendFactor src_alpha = BlendFactor::One;
  BlendFactor dst_alpha = BlendFactor::Zero;
  BlendEquation equation_rgb = BlendEquation::FuncAdd;
  BlendEquation equation_alpha = BlendEquation::FuncAdd;
  Rgba8 color{};  // BLEND_COLOR, clamped and converted to 8 bits before use (docs/datapath.md §6)
  friend bool operator==(const BlendState&, const BlendState&) = default;
};

// The colour logic op (GL 1.5 §4.1.10, table 4.5), in GL's token order (CLEAR = 0x1500 …
// SET = 0x150F): a bitwise function of the fragment's value s and the framebuffer's d per
// component; while it is enabled it replaces blending.
enum class LogicOp : std::uint8_t {
  Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or, Nor, Equiv, Invert, OrReverse, CopyInverted, OrInverted, Nand, Set
};
// Per bit: kTruth[op] holds the result for (s, d) = (1, 1) in bit 3, (1, 0) in bit 2, (0, 1) in
// bit 1 and (0, 0) in bit 0 (AND 1000, XOR 0110, ...); the result is the union of the four
// minterms the table selects.
constexpr std::uint8_t logic_op(LogicOp op, std::uint8_t s, std::uint8_t d) {
  constexpr std::uint8_t kTruth[16] = {0x0, 0x8, 0x4, 0xC, 0x2, 0xA, 0x6, 0xE, 0x1, 0x9, 0x5, 0xD, 0x3, 0xB, 0x7, 0xF};
  const unsigned t = kTruth[static_cast<int>(op)];
  const unsigned sd = s & d, sn = s & ~d & 0xFFu, ns = ~s & d & 0xFFu, nn = ~(s | d) & 0xFFu;
  return static_cast<std::uint8_t>(((t & 8) ? sd : 0u) | ((t & 4) ? sn : 0u) | ((t & 2) ? ns : 0u) | ((t & 1) ? nn : 0u));
}

// The per-fragment colour state from texturing to the colour buffer write, in GL order:
// texture units -> colour sum -> fog -> alpha test -> (depth test, in raster/) -> blend -> mask.
struct FragmentState {
  std::array<TextureUnit, kMaxTextureUnits> units{};
  bool color_sum = false;  // add the secondary colour (RGB, saturating) after texturing
  bool fog = false;        // mix with fog_color by the per-fragment 8-bit fog factor
  Rgba8 fog_color{};
  // Antialiasing application (GL 1.5 §3.12): alpha times the per-fragment 8-bit coverage of a
  // smooth point, line or polygon, A = round(A·c/255) (MODULATE's rule), after fog.
  bool coverage = false;
  AlphaTest alpha_test{};
  BlendState blend{};
  bool logic_op_enabled = false;  // GL_COLOR_LOGIC_OP: logic_op replaces blending
  LogicOp logic_op = LogicOp::Copy;
  std::array<bool, 4> color_mask{true, true, true, true};
  friend bool operator==(const FragmentState&, const FragmentState&) = default;
};

// Returns an empty string when the state is one GL accepts, else what is wrong (in GL terms).
// Every other function in combiners/ requires a valid state.
std::string validate(const TexEnv& env);
std::string validate(const FragmentState& state);

// A one-line description of a state in GL token names, for traces and test messages, e.g.
// "unit0[combine rgb=modulate(texture:src_color,previous:src_color)x1 ...] blend[...]".
// Lists enabled units and enabled per-fragment operations only.
std::string to_string(Rgba8 c);
std::string to_string(const TexEnv& env, BaseFormat format);
std::string to_string(const FragmentState& state);

// GL's lower-case token names without the GL_ prefix ("dot3_rgb", "one_minus_src_alpha"),
// listed in enum order; used by scene files, pixel traces and test messages. Blend equations
// are named without FUNC_ ("add", "reverse_subtract").
template <class E>
std::span<const char* const> enum_names();

template <class E>
const char* name(E v) {
  return enum_names<E>()[static_cast<std::size_t>(v)];
}

// Looks a lower-case name up; false when it is not one of enum_names<E>().
template <class E>
bool parse_name(std::string_view text, E& out) {
  const auto names = enum_names<E>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (text == names[i]) {
      out = static_cast<E>(i);
      return true;
    }
  }
  return false;
}

}  // namespace ffr
