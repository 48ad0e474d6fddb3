// gl/api.h — what every entry point of gl/api_*.cpp starts with: the current context, the call
// count (pixel traces name the call), the glBegin/glEnd rule, and the error helpers.
// In: the calling thread's current context. Out: nullptr when there is none (GL then has no
// defined behaviour; ffraster ignores the call).
#pragma once

#include "gl/context.h"
#include "gl/enums.h"
#include "raster/pixels.h"

namespace ffr::gl {

inline Context* enter(const char* entry) {
  Context* ctx = current();
  if (ctx) {
    ++ctx->call_count;
    ctx->current_entry = entry;
  }
  return ctx;
}

// For calls GL forbids between glBegin and glEnd (GL 1.5 §2.6.3): GL_INVALID_OPERATION.
inline Context* enter_outside(const char* entry) {
  Context* ctx = enter(entry);
  if (ctx && ctx->in_begin) {
    ctx->set_error(GL_INVALID_OPERATION, "not allowed between glBegin and glEnd");
    return nullptr;
  }
  return ctx;
}

// Pixel transfers shared by textures and glReadPixels (gl/api_texture.cpp).
bool pixel_type(GLenum t, pixels::Type& out);
pixels::Store store_of(const PixelStore& p);
bool color_transfer(Context* ctx, GLenum format, GLenum type, pixels::Format& f, pixels::Type& t);

// A parameter given as a number, read as an enum (or an int): values that are not one (negative,
// NaN, too large) become 0, which no enum is, instead of undefined conversions.
inline GLenum as_enum(double v) { return v >= 0.0 && v <= 4294967295.0 ? static_cast<GLenum>(v) : 0; }
inline int as_int_clamped(double v, int lo, int hi) { return v >= hi ? hi : (v >= lo ? static_cast<int>(v) : lo); }

inline float clamp01f(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0
inline double clamp01d(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }

}  // namespace ffr::gl

#define FFR_ENTER(name)              \
  ::ffr::gl::Context* ctx = ::ffr::gl::enter(name); \
  if (!ctx) return
#define FFR_ENTER_OUTSIDE(name)      \
  ::ffr::gl::Context* ctx = ::ffr::gl::enter_outside(name); \
  if (!ctx) return
