// gl/osmesa.cpp — the OSMesa context API of <GL/osmesa.h> (Mesa's off-screen interface), so a
// program written for libOSMesa links against libffraster-gl unchanged. Contexts render into the
// caller's buffer (copied in before the first draw after a synchronisation point and out at
// glFinish, glFlush, glReadPixels, OSMesaMakeCurrent, OSMesaGetColorBuffer and destruction).
#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <new>

#include "gl/api.h"
#include "gl/entry_points.h"
#include "raster/fixed.h"

using namespace ffr;
using namespace ffr::gl;

struct osmesa_context {
  Context gl;
};

namespace {

thread_local OSMesaContext g_current_os = nullptr;  // the OSMesa handle of current()

bool format_ok(GLenum f) { return f == OSMESA_RGBA || f == OSMESA_BGRA || f == OSMESA_ARGB || f == OSMESA_RGB || f == OSMESA_BGR; }

// Mesa rounds the asked depth up to 16, 24 or 32 bits; ffraster's depth buffer is 32 bits for
// any non-zero request (GL_DEPTH_BITS says 32: a context may have more bits than asked for).
OSMesaContext create(GLenum format, GLint depth, GLint stencil, GLint accum) {
  // OSMESA_RGB_565 is refused: the datapath is 8 bits per channel end to end, and a 5-6-5 buffer
  // would round every result a second time. OSMESA_COLOR_INDEX has no fixed-function colour.
  // Accumulation bits asked for give 16 per component (raster/accum.h), whatever the number.
  if (!format_ok(format) || depth < 0 || stencil < 0 || accum < 0) return nullptr;
  try {
    return new osmesa_context{Context(format, depth, stencil > 0 ? 8 : 0, accum > 0 ? 16 : 0)};
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

}  // namespace

extern "C" {

void ffr_gl_unimplemented(const char* name, int n, const ffr_gl_arg* args) {
  Context* ctx = enter(name);
  if (!ctx) return;
  if (ctx->debug) {
    ctx->arguments.count = std::min(n, CallArguments::kMax);
    for (int i = 0; i < ctx->arguments.count; ++i) ctx->arguments.values[static_cast<std::size_t>(i)] = args[i];
  }
  ctx->set_error(GL_INVALID_OPERATION, std::string(name) + " is not implemented by ffraster yet");
}

OSMesaContext OSMesaCreateContext(GLenum format, OSMesaContext) { return create(format, 24, 8, 0); }

OSMesaContext OSMesaCreateContextExt(GLenum format, GLint depth, GLint stencil, GLint accum, OSMesaContext) {
  return create(format, depth, stencil, accum);
}

OSMesaContext OSMesaCreateContextAttribs(const int* attribs, OSMesaContext) {
  GLenum format = OSMESA_RGBA;
  GLint depth = 24, stencil = 8, accum = 0, major = 1;
  int profile = OSMESA_COMPAT_PROFILE;
  for (const int* a = attribs; a && a[0] != 0; a += 2) {
    switch (a[0]) {
      case OSMESA_FORMAT: format = static_cast<GLenum>(a[1]); break;
      case OSMESA_DEPTH_BITS: depth = a[1]; break;
      case OSMESA_STENCIL_BITS: stencil = a[1]; break;
      case OSMESA_ACCUM_BITS: accum = a[1]; break;
      case OSMESA_PROFILE: profile = a[1]; break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = a[1]; break;
      case OSMESA_CONTEXT_MINOR_VERSION: break;
      default: return nullptr;
    }
  }
  // A core profile or a version above 1.x cannot be given: ffraster is a GL 1.x implementation.
  if (profile == OSMESA_CORE_PROFILE || major > 1) return nullptr;
  return create(format, depth, stencil, accum);
}

void OSMesaDestroyContext(OSMesaContext ctx) {
  if (!ctx) return;
  ctx->gl.finish();
  ctx->gl.end_frame();
  if (current() == &ctx->gl) make_current(nullptr), g_current_os = nullptr;
  delete ctx;
}

GLboolean OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height) {
  if (!ctx) {
    if (Context* c = current()) c->finish();
    make_current(nullptr);
    g_current_os = nullptr;
    return GL_TRUE;
  }
  if (!buffer || type != GL_UNSIGNED_BYTE || width < 1 || height < 1 || width > kMaxFramebufferSize || height > kMaxFramebufferSize)
    return GL_FALSE;
  if (Context* c = current()) c->finish();
  Context& c = ctx->gl;
  c.finish();
  if (c.width != width || c.height != height) {
    // Both buffers are made before either replaces the old one: a failure leaves the context as
    // it was. The accumulation buffer is the context's own memory: a new size starts it at zero.
    Framebuffer fb;
    std::optional<AccumBuffer> accum;
    try {
      fb = Framebuffer(width, height);
      if (c.accum_bits > 0) accum = AccumBuffer(width, height);
    } catch (const std::bad_alloc&) {
      return GL_FALSE;
    }
    c.fb = std::move(fb);
    c.accum = std::move(accum);
  }
  c.buffer = buffer;
  c.width = width;
  c.height = height;
  c.fb_valid = false;
  if (!c.ever_current) {
    // GL 1.5 §2.11.1, §4.1.2: the viewport and scissor box start as the window's size.
    c.s.viewport[2] = c.s.scissor[2] = width;
    c.s.viewport[3] = c.s.scissor[3] = height;
    c.ever_current = true;
  }
  make_current(&c);
  g_current_os = ctx;
  return GL_TRUE;
}

OSMesaContext OSMesaGetCurrentContext(void) {
  return current() ? g_current_os : nullptr;
}

void OSMesaPixelStore(GLint pname, GLint value) {
  Context* c = current();
  if (!c) return;
  c->finish();
  if (pname == OSMESA_ROW_LENGTH) {
    if (value >= 0) c->row_length = value;
    else c->set_error(GL_INVALID_VALUE, "OSMesaPixelStore: negative row length");
  } else if (pname == OSMESA_Y_UP) {
    c->y_up = value != 0;
  } else {
    c->set_error(GL_INVALID_ENUM, "OSMesaPixelStore: unknown pname");
  }
}

void OSMesaGetIntegerv(GLint pname, GLint* value) {
  Context* c = current();
  if (!c || !value) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = c->width; return;
    case OSMESA_HEIGHT: *value = c->height; return;
    case OSMESA_FORMAT: *value = static_cast<GLint>(c->format); return;
    case OSMESA_TYPE: *value = GL_UNSIGNED_BYTE; return;
    case OSMESA_ROW_LENGTH: *value = c->row_length; return;
    case OSMESA_Y_UP: *value = c->y_up; return;
    case OSMESA_MAX_WIDTH: case OSMESA_MAX_HEIGHT: *value = kMaxFramebufferSize; return;
    default: c->set_error(GL_INVALID_ENUM, "OSMesaGetIntegerv: unknown pname");
  }
}

GLboolean OSMesaGetDepthBuffer(OSMesaContext ctx, GLint* width, GLint* height, GLint* bytes_per_value, void** buffer) {
  if (!ctx || ctx->gl.depth_bits == 0 || ctx->gl.width == 0) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (bytes_per_value) *bytes_per_value = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  Context& c = ctx->gl;
  c.finish();
  // 32-bit values k / (2^32 - 1), row 0 at the bottom.
  *width = c.width;
  *height = c.height;
  *bytes_per_value = 4;
  *buffer = c.fb.depth().data();
  return GL_TRUE;
}

GLboolean OSMesaGetColorBuffer(OSMesaContext ctx, GLint* width, GLint* height, GLint* format, void** buffer) {
  if (!ctx || !ctx->gl.buffer) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (format) *format = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  Context& c = ctx->gl;
  c.finish();
  c.end_frame();
  *width = c.width;
  *height = c.height;
  *format = static_cast<GLint>(c.format);
  *buffer = c.buffer;
  return GL_TRUE;
}

OSMESAproc OSMesaGetProcAddress(const char* name) {
  if (!name) return nullptr;
  for (int i = 0; i < ffr_gl_entry_count; ++i) {
    const ffr_gl_entry& e = ffr_gl_entries[i];
    if (std::strcmp(e.name, name) != 0) continue;
    int k = i;
    if (e.symbol == e.stub && e.base >= 0) k = e.base;  // a generated alias: implemented iff its core name is
    const ffr_gl_entry& t = ffr_gl_entries[k];
    return t.symbol != t.stub ? e.symbol : nullptr;
  }
  for (const auto& [n, f] : {std::pair<const char*, OSMESAproc>{"OSMesaCreateContext", reinterpret_cast<OSMESAproc>(OSMesaCreateContext)},
                             {"OSMesaCreateContextExt", reinterpret_cast<OSMESAproc>(OSMesaCreateContextExt)},
                             {"OSMesaCreateContextAttribs", reinterpret_cast<OSMESAproc>(OSMesaCreateContextAttribs)},
                             {"OSMesaDestroyContext", reinterpret_cast<OSMESAproc>(OSMesaDestroyContext)},
                             {"OSMesaMakeCurrent", reinterpret_cast<OSMESAproc>(OSMesaMakeCurrent)},
                             {"OSMesaGetCurrentContext", reinterpret_cast<OSMESAproc>(OSMesaGetCurrentContext)},
                             {"OSMesaPixelStore", reinterpret_cast<OSMESAproc>(OSMesaPixelStore)},
                             {"OSMesaGetIntegerv", reinterpret_cast<OSMESAproc>(OSMesaGetIntegerv)},
                             {"OSMesaGetDepthBuffer", reinterpret_cast<OSMESAproc>(OSMesaGetDepthBuffer)},
                             {"OSMesaGetColorBuffer", reinterpret_cast<OSMESAproc>(OSMesaGetColorBuffer)},
                             {"OSMesaGetProcAddress", reinterpret_cast<OSMESAproc>(OSMesaGetProcAddress)},
                             {"OSMesaColorClamp", reinterpret_cast<OSMESAproc>(OSMesaColorClamp)},
                             {"OSMesaPostprocess", reinterpret_cast<OSMESAproc>(OSMesaPostprocess)}})
    if (std::strcmp(n, name) == 0) return f;
  return nullptr;
}

void OSMesaColorClamp(GLboolean enable) {
  // Colours are always clamped: the 8-bit datapath has no unclamped values. Recorded for queries.
  if (Context* c = current()) c->clamp_colors = enable != 0;
}

void OSMesaPostprocess(OSMesaContext, const char*, unsigned) {
  // ffraster has no post-processing filters; as Mesa does for an unknown filter, nothing happens.
}

}  // extern "C"
