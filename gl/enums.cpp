// gl/enums.cpp — internal formats to base formats, token names for error messages.
#include "gl/enums.h"

#include <cstdio>

namespace ffr::gl {

bool base_format_of(GLint f, BaseFormat& out) {
  switch (f) {
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16: case GL_COMPRESSED_ALPHA:
      out = BaseFormat::Alpha; return true;
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
    case GL_COMPRESSED_LUMINANCE:
      out = BaseFormat::Luminance; return true;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16: case GL_COMPRESSED_LUMINANCE_ALPHA:
      out = BaseFormat::LuminanceAlpha; return true;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
    case GL_COMPRESSED_INTENSITY:
      out = BaseFormat::Intensity; return true;
    case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
    case GL_RGB16: case GL_COMPRESSED_RGB:
      out = BaseFormat::Rgb; return true;
    case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2: case GL_RGBA12:
    case GL_RGBA16: case GL_COMPRESSED_RGBA:
      out = BaseFormat::Rgba; return true;
    default: return false;
  }
}

std::string token_name(GLenum e) {
  struct Name { GLenum e; const char* n; };
  static constexpr Name kNames[] = {
      {GL_NO_ERROR, "GL_NO_ERROR"}, {GL_INVALID_ENUM, "GL_INVALID_ENUM"}, {GL_INVALID_VALUE, "GL_INVALID_VALUE"},
      {GL_INVALID_OPERATION, "GL_INVALID_OPERATION"}, {GL_STACK_OVERFLOW, "GL_STACK_OVERFLOW"},
      {GL_STACK_UNDERFLOW, "GL_STACK_UNDERFLOW"}, {GL_OUT_OF_MEMORY, "GL_OUT_OF_MEMORY"},
      {GL_TEXTURE_2D, "GL_TEXTURE_2D"}, {GL_TEXTURE_CUBE_MAP, "GL_TEXTURE_CUBE_MAP"}, {GL_TEXTURE_ENV, "GL_TEXTURE_ENV"},
      {GL_TEXTURE_ENV_MODE, "GL_TEXTURE_ENV_MODE"}, {GL_COMBINE_RGB, "GL_COMBINE_RGB"}, {GL_COMBINE_ALPHA, "GL_COMBINE_ALPHA"},
      {GL_DOT3_RGB, "GL_DOT3_RGB"}, {GL_DOT3_RGBA, "GL_DOT3_RGBA"}, {GL_RGBA, "GL_RGBA"}, {GL_RGB, "GL_RGB"},
      {GL_UNSIGNED_BYTE, "GL_UNSIGNED_BYTE"}, {GL_FLOAT, "GL_FLOAT"}, {GL_TRIANGLES, "GL_TRIANGLES"},
      {GL_QUADS, "GL_QUADS"}, {GL_POINTS, "GL_POINTS"}, {GL_LINES, "GL_LINES"}, {GL_MODELVIEW, "GL_MODELVIEW"},
      {GL_PROJECTION, "GL_PROJECTION"}, {GL_TEXTURE, "GL_TEXTURE"}, {GL_LIGHTING, "GL_LIGHTING"},
  };
  for (const auto& n : kNames)
    if (n.e == e) return n.n;
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", e);
  return buf;
}

}  // namespace ffr::gl
