// gl/debug.cpp — FFRASTER_GL_DEBUG: a call's text from the kept arguments and the generated
// parameter kinds (gl/debug.h).
#include "gl/debug.h"

#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "gl/enums.h"

namespace ffr::gl {
namespace {

struct Bit {
  unsigned bit;
  const char* name;
};

// glClear's buffers in the order GL 1.5 §4.2.3 lists them.
constexpr Bit kBufferBits[] = {
    {GL_COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT"},
    {GL_DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT"},
    {GL_STENCIL_BUFFER_BIT, "GL_STENCIL_BUFFER_BIT"},
    {GL_ACCUM_BUFFER_BIT, "GL_ACCUM_BUFFER_BIT"},
};

// glPushAttrib's groups (GL 1.5 table 6.3), in the order of their bits.
constexpr Bit kAttribBits[] = {
    {GL_CURRENT_BIT, "GL_CURRENT_BIT"},
    {GL_POINT_BIT, "GL_POINT_BIT"},
    {GL_LINE_BIT, "GL_LINE_BIT"},
    {GL_POLYGON_BIT, "GL_POLYGON_BIT"},
    {GL_POLYGON_STIPPLE_BIT, "GL_POLYGON_STIPPLE_BIT"},
    {GL_PIXEL_MODE_BIT, "GL_PIXEL_MODE_BIT"},
    {GL_LIGHTING_BIT, "GL_LIGHTING_BIT"},
    {GL_FOG_BIT, "GL_FOG_BIT"},
    {GL_DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT"},
    {GL_ACCUM_BUFFER_BIT, "GL_ACCUM_BUFFER_BIT"},
    {GL_STENCIL_BUFFER_BIT, "GL_STENCIL_BUFFER_BIT"},
    {GL_VIEWPORT_BIT, "GL_VIEWPORT_BIT"},
    {GL_TRANSFORM_BIT, "GL_TRANSFORM_BIT"},
    {GL_ENABLE_BIT, "GL_ENABLE_BIT"},
    {GL_COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT"},
    {GL_HINT_BIT, "GL_HINT_BIT"},
    {GL_EVAL_BIT, "GL_EVAL_BIT"},
    {GL_LIST_BIT, "GL_LIST_BIT"},
    {GL_TEXTURE_BIT, "GL_TEXTURE_BIT"},
    {GL_SCISSOR_BIT, "GL_SCISSOR_BIT"},
    {GL_MULTISAMPLE_BIT, "GL_MULTISAMPLE_BIT"},
};

constexpr Bit kClientBits[] = {
    {GL_CLIENT_PIXEL_STORE_BIT, "GL_CLIENT_PIXEL_STORE_BIT"},
    {GL_CLIENT_VERTEX_ARRAY_BIT, "GL_CLIENT_VERTEX_ARRAY_BIT"},
};

template <std::size_t N>
std::string bits_text(const Bit (&bits)[N], unsigned mask) {
  std::string out;
  for (const Bit& b : bits)
    if (mask & b.bit) {
      if (!out.empty()) out += '|';
      out += b.name;
      mask &= ~b.bit;
    }
  if (mask != 0) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%X", mask);
    if (!out.empty()) out += '|';
    out += buf;
  }
  return out;
}

// The parameter kinds gen_entry_points.py wrote for an entry point, or nullptr for a name that
// is not one ("glBegin/glEnd" labels a draw, not a call).
const char* kinds_of(const char* entry) {
  for (int i = 0; i < ffr_gl_entry_count; ++i)
    if (std::strcmp(ffr_gl_entries[i].name, entry) == 0) return ffr_gl_entries[i].params;
  return nullptr;
}

// What api.h enter() keeps for a parameter of this kind (CallArguments::add()).
char stored_kind(char kind) {
  switch (kind) {
    case 'i': return 'i';
    case 'f': return 'f';
    case 'd': return 'd';
    case 'p': return 'p';
    default: return 'u';  // e, b, u and the masks
  }
}

std::string argument_text(char kind, const ffr_gl_arg& a) {
  char buf[64];
  switch (a.kind) {
    case 'i': std::snprintf(buf, sizeof buf, "%lld", a.v.i); return buf;
    case 'f': std::snprintf(buf, sizeof buf, "%.9g", a.v.d); return buf;
    case 'd': std::snprintf(buf, sizeof buf, "%.17g", a.v.d); return buf;
    case 'p':
      if (!a.v.p) return "NULL";
      std::snprintf(buf, sizeof buf, "%p", a.v.p);
      return buf;
    default: break;
  }
  const unsigned long long u = a.v.u;
  switch (kind) {
    case 'e': return token_name(static_cast<GLenum>(u));
    case 'b': return u == GL_TRUE ? "GL_TRUE" : u == GL_FALSE ? "GL_FALSE" : std::to_string(u);
    case 'C': case 'A': case 'K': case 'x': return mask_text(kind, static_cast<unsigned>(u));
    default: return std::to_string(u);
  }
}

}  // namespace

std::string mask_text(char kind, unsigned mask) {
  if (mask == 0) return "0";
  switch (kind) {
    case 'C': return bits_text(kBufferBits, mask);
    case 'A': return mask == GL_ALL_ATTRIB_BITS ? "GL_ALL_ATTRIB_BITS" : bits_text(kAttribBits, mask);
    case 'K': return mask == GL_CLIENT_ALL_ATTRIB_BITS ? "GL_CLIENT_ALL_ATTRIB_BITS" : bits_text(kClientBits, mask);
    default: {
      char buf[16];
      std::snprintf(buf, sizeof buf, "0x%X", mask);
      return buf;
    }
  }
}

std::string call_text(const char* entry, const CallArguments& args) {
  const char* kinds = kinds_of(entry);
  // The kinds and the kept arguments agree by construction (FFR_ENTER checks the arguments
  // against the prototype the kinds come from); where they could not (no kinds, or another
  // count), each argument is printed by what was kept.
  const bool typed = kinds && std::strlen(kinds) == static_cast<std::size_t>(args.count);
  std::string out = entry;
  if (!kinds && args.count == 0) return out;  // a label, not a call
  out += '(';
  for (int i = 0; i < args.count; ++i) {
    const ffr_gl_arg& a = args.values[static_cast<std::size_t>(i)];
    const char kind = typed && stored_kind(kinds[i]) == a.kind ? kinds[i] : a.kind;
    if (i) out += ", ";
    out += argument_text(kind, a);
  }
  out += ')';
  return out;
}

}  // namespace ffr::gl
