// gl/enums.cpp — internal formats to base formats, token names for messages (from the table
// gen_entry_points.py generates from the system headers).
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

bool is_depth_format(GLint f) {
  return f == GL_DEPTH_COMPONENT || f == GL_DEPTH_COMPONENT16 || f == GL_DEPTH_COMPONENT24 || f == GL_DEPTH_COMPONENT32;
}

std::string token_name(GLenum e) {
  // The generated table (gen_entry_points.py: every GLenum value of gl.h and glext.h, sorted).
  int lo = 0, hi = ffr_gl_enum_name_count;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (ffr_gl_enum_names[mid].value < e) lo = mid + 1;
    else hi = mid;
  }
  if (lo < ffr_gl_enum_name_count && ffr_gl_enum_names[lo].value == e) return ffr_gl_enum_names[lo].name;
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", e);
  return buf;
}

}  // namespace ffr::gl
