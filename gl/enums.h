// gl/enums.h — GL tokens <-> raster/combiners enums, both ways, from one table per kind.
// In: a GLenum from an application (ARB/EXT aliases share values with the core tokens, except
// EXT_texture_env_dot3's, which are distinct enums). Out: the value type's enum, or false when
// the token is not one of that kind (the caller records GL_INVALID_ENUM).
#pragma once

#include <cstddef>
#include <span>

#include "gl/context.h"

namespace ffr::gl {

template <class E>
struct Token {
  GLenum gl;
  E value;
};

inline constexpr Token<CompareFunc> kCompareFuncs[] = {
    {GL_NEVER, CompareFunc::Never},   {GL_LESS, CompareFunc::Less},         {GL_EQUAL, CompareFunc::Equal},
    {GL_LEQUAL, CompareFunc::Lequal}, {GL_GREATER, CompareFunc::Greater},   {GL_NOTEQUAL, CompareFunc::Notequal},
    {GL_GEQUAL, CompareFunc::Gequal}, {GL_ALWAYS, CompareFunc::Always},
};

inline constexpr Token<StencilOp> kStencilOps[] = {
    {GL_KEEP, StencilOp::Keep},         {GL_ZERO, StencilOp::Zero},          {GL_REPLACE, StencilOp::Replace},
    {GL_INCR, StencilOp::Incr},         {GL_DECR, StencilOp::Decr},          {GL_INVERT, StencilOp::Invert},
    {GL_INCR_WRAP, StencilOp::IncrWrap}, {GL_DECR_WRAP, StencilOp::DecrWrap},
};

inline constexpr Token<BlendFactor> kBlendFactors[] = {
    {GL_ZERO, BlendFactor::Zero},
    {GL_ONE, BlendFactor::One},
    {GL_SRC_COLOR, BlendFactor::SrcColor},
    {GL_ONE_MINUS_SRC_COLOR, BlendFactor::OneMinusSrcColor},
    {GL_DST_COLOR, BlendFactor::DstColor},
    {GL_ONE_MINUS_DST_COLOR, BlendFactor::OneMinusDstColor},
    {GL_SRC_ALPHA, BlendFactor::SrcAlpha},
    {GL_ONE_MINUS_SRC_ALPHA, BlendFactor::OneMinusSrcAlpha},
    {GL_DST_ALPHA, BlendFactor::DstAlpha},
    {GL_ONE_MINUS_DST_ALPHA, BlendFactor::OneMinusDstAlpha},
    {GL_CONSTANT_COLOR, BlendFactor::ConstantColor},
    {GL_ONE_MINUS_CONSTANT_COLOR, BlendFactor::OneMinusConstantColor},
    {GL_CONSTANT_ALPHA, BlendFactor::ConstantAlpha},
    {GL_ONE_MINUS_CONSTANT_ALPHA, BlendFactor::OneMinusConstantAlpha},
    {GL_SRC_ALPHA_SATURATE, BlendFactor::SrcAlphaSaturate},
};

inline constexpr Token<BlendEquation> kBlendEquations[] = {
    {GL_FUNC_ADD, BlendEquation::FuncAdd},
    {GL_FUNC_SUBTRACT, BlendEquation::FuncSubtract},
    {GL_FUNC_REVERSE_SUBTRACT, BlendEquation::FuncReverseSubtract},
    {GL_MIN, BlendEquation::Min},
    {GL_MAX, BlendEquation::Max},
};

inline constexpr Token<TexEnvMode> kTexEnvModes[] = {
    {GL_REPLACE, TexEnvMode::Replace}, {GL_MODULATE, TexEnvMode::Modulate}, {GL_DECAL, TexEnvMode::Decal},
    {GL_BLEND, TexEnvMode::Blend},     {GL_ADD, TexEnvMode::Add},           {GL_COMBINE, TexEnvMode::Combine},
};

inline constexpr Token<CombineFunc> kCombineFuncs[] = {
    {GL_REPLACE, CombineFunc::Replace},
    {GL_MODULATE, CombineFunc::Modulate},
    {GL_ADD, CombineFunc::Add},
    {GL_ADD_SIGNED, CombineFunc::AddSigned},
    {GL_INTERPOLATE, CombineFunc::Interpolate},
    {GL_SUBTRACT, CombineFunc::Subtract},
    {GL_DOT3_RGB, CombineFunc::Dot3Rgb},
    {GL_DOT3_RGBA, CombineFunc::Dot3Rgba},
    {GL_DOT3_RGB_EXT, CombineFunc::Dot3RgbExt},
    {GL_DOT3_RGBA_EXT, CombineFunc::Dot3RgbaExt},
};

inline constexpr Token<Source> kSources[] = {
    {GL_TEXTURE, Source::Texture},          {GL_CONSTANT, Source::Constant},   {GL_PRIMARY_COLOR, Source::PrimaryColor},
    {GL_PREVIOUS, Source::Previous},        {GL_TEXTURE0, Source::Texture0},   {GL_TEXTURE1, Source::Texture1},
    {GL_TEXTURE2, Source::Texture2},        {GL_TEXTURE3, Source::Texture3},   {GL_TEXTURE4, Source::Texture4},
    {GL_TEXTURE5, Source::Texture5},        {GL_TEXTURE6, Source::Texture6},   {GL_TEXTURE7, Source::Texture7},
};

inline constexpr Token<Operand> kOperands[] = {
    {GL_SRC_COLOR, Operand::SrcColor},
    {GL_ONE_MINUS_SRC_COLOR, Operand::OneMinusSrcColor},
    {GL_SRC_ALPHA, Operand::SrcAlpha},
    {GL_ONE_MINUS_SRC_ALPHA, Operand::OneMinusSrcAlpha},
};

inline constexpr Token<Filter> kFilters[] = {
    {GL_NEAREST, Filter::Nearest},
    {GL_LINEAR, Filter::Linear},
    {GL_NEAREST_MIPMAP_NEAREST, Filter::NearestMipmapNearest},
    {GL_LINEAR_MIPMAP_NEAREST, Filter::LinearMipmapNearest},
    {GL_NEAREST_MIPMAP_LINEAR, Filter::NearestMipmapLinear},
    {GL_LINEAR_MIPMAP_LINEAR, Filter::LinearMipmapLinear},
};

inline constexpr Token<Wrap> kWraps[] = {
    {GL_REPEAT, Wrap::Repeat},
    {GL_CLAMP, Wrap::Clamp},
    {GL_CLAMP_TO_EDGE, Wrap::ClampToEdge},
    {GL_CLAMP_TO_BORDER, Wrap::ClampToBorder},
    {GL_MIRRORED_REPEAT, Wrap::MirroredRepeat},
};

inline constexpr Token<FogMode> kFogModes[] = {
    {GL_LINEAR, FogMode::Linear},
    {GL_EXP, FogMode::Exp},
    {GL_EXP2, FogMode::Exp2},
};

template <class E, std::size_t N>
bool from_gl(const Token<E> (&table)[N], GLenum token, E& out) {
  for (const auto& t : table)
    if (t.gl == token) {
      out = t.value;
      return true;
    }
  return false;
}

template <class E, std::size_t N>
GLenum to_gl(const Token<E> (&table)[N], E value) {
  for (const auto& t : table)
    if (t.value == value) return t.gl;
  return 0;
}

template <class E, std::size_t N>
bool is_token(const Token<E> (&table)[N], GLenum token) {
  E e{};
  return from_gl(table, token, e);
}

// The base internal format an internal format names (GL 1.5 tables 3.15-3.17: 1-4, the base
// names, the sized names, the generic compressed names); false for anything else.
bool base_format_of(GLint internal_format, BaseFormat& out);
// DEPTH_COMPONENT and its sized forms 16, 24, 32 (ARB_depth_texture, GL 1.4).
bool is_depth_format(GLint internal_format);

// The name of a token for messages ("GL_TEXTURE_2D"; a value with several names by its core one,
// 0 and 1 as GL_NONE and GL_ONE; "0x1234" for a value the headers do not name).
std::string token_name(GLenum e);

}  // namespace ffr::gl
