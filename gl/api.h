// gl/api.h — what every entry point of gl/api_*.cpp starts with: the current context, the call
// count (pixel traces name the call), the call's arguments for FFRASTER_GL_DEBUG, the
// glBegin/glEnd rule, and the error helpers.
// In: the calling thread's current context. Out: nullptr when there is none (GL then has no
// defined behaviour; ffraster ignores the call).
#pragma once

#include <type_traits>

#include "gl/context.h"
#include "gl/enums.h"
#include "gl/lists.h"
#include "raster/pixels.h"

namespace ffr::gl {

// What FFR_ENTER checks at compile time: the arguments given are the entry point's parameters,
// all of them, in order (the same types as its prototype in gl.h or glext.h). So the arguments
// FFRASTER_GL_DEBUG prints are the call's, and gen_entry_points.py's parameter kinds, read from
// the same prototypes, say how to print each.
template <class R, class... P, class... A>
constexpr void check_arguments(R (*)(P...), const A&...) {
  static_assert(sizeof...(P) == sizeof...(A), "FFR_ENTER: pass every parameter of the entry point, in order");
  static_assert((std::is_same_v<P, A> && ...), "FFR_ENTER: the arguments must have the prototype's types, in order");
}

// A GL call begins: it is counted and named (pixel traces and messages name the call), and its
// arguments are kept for FFRASTER_GL_DEBUG's messages, only while that is set: otherwise the
// cost is one predictable branch.
template <class... A>
inline Context* enter(const char* entry, const A&... args) {
  Context* ctx = current();
  if (ctx) {
    ++ctx->call_count;
    ctx->current_entry = entry;
    if (ctx->debug) [[unlikely]]
      ctx->arguments.set(args...);
  }
  return ctx;
}

// The client array an enable names (VERTEX_ARRAY, COLOR_ARRAY, …), or nullptr (gl/api_vertex.cpp).
ClientArray* client_array_of(Context& c, GLenum cap);

// Pixel transfers shared by textures and glReadPixels (gl/api_texture.cpp).
bool pixel_type(GLenum t, pixels::Type& out);
pixels::Store store_of(const PixelStore& p);
bool color_transfer(Context* ctx, GLenum format, GLenum type, pixels::Format& f, pixels::Type& t);
// Colour images as the pixel path delivers them (GL 1.5 §3.6.4–§3.6.5): the format and type
// checked (COLOR_INDEX too, of any unpacked type or GL_BITMAP), then w × h unpacked under the
// unpack store and through pixel transfer (COLOR_INDEX through the index maps). data non-null.
bool color_image_ok(Context* ctx, GLenum format, GLenum type);
void unpack_colors(Context* ctx, GLenum format, GLenum type, GLsizei w, GLsizei h, const void* data, Rgba8* out);
// The colour buffer's RGBA8 pixels of a rectangle, after what is recorded has executed (pixels
// outside the window read as 0), row 0 at the bottom (gl/api_texture.cpp).
std::vector<Rgba8> read_rgba(Context* ctx, GLint x, GLint y, GLsizei w, GLsizei h);

// A parameter given as a number, read as an enum (or an int): values that are not one (negative,
// NaN, too large) become 0, which no enum is, instead of undefined conversions.
inline GLenum as_enum(double v) { return v >= 0.0 && v <= 4294967295.0 ? static_cast<GLenum>(v) : 0; }
inline int as_int_clamped(double v, int lo, int hi) { return v >= hi ? hi : (v >= lo ? static_cast<int>(v) : lo); }

inline float clamp01f(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0
inline double clamp01d(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }

}  // namespace ffr::gl

// The first line of an entry point: FFR_ENTER(glTexEnvf, target, pname, param) with the entry
// point itself and every one of its parameters, in order; then `ctx` is the current context,
// and without one the entry point returns (GL then has no defined behaviour). While a display
// list is being compiled the call is compiled by its gl/lists.h rule, and with GL_COMPILE not
// executed. The _OUTSIDE forms refuse the call between glBegin and glEnd (GL 1.5 §2.6.3:
// GL_INVALID_OPERATION); the _R forms return `ret` from a function that returns a value.
#define FFR_ENTER_IMPL(outside, ret, fn, ...)                                        \
  ::ffr::gl::check_arguments(&fn __VA_OPT__(, ) __VA_ARGS__);                        \
  ::ffr::gl::Context* ctx = ::ffr::gl::enter(#fn __VA_OPT__(, ) __VA_ARGS__);        \
  if (!ctx) return ret;                                                              \
  ::ffr::gl::ListSuspend ffr_list_suspend_;                                          \
  if (ctx->recording) [[unlikely]] {                                                 \
    if (::ffr::gl::compile_call<&fn>(ctx __VA_OPT__(, ) __VA_ARGS__)) return ret;    \
    ffr_list_suspend_.suspend(ctx);                                                  \
  }                                                                                  \
  if (outside && ctx->in_begin) [[unlikely]] {                                       \
    ctx->set_error(GL_INVALID_OPERATION, "not allowed between glBegin and glEnd");   \
    return ret;                                                                      \
  }
#define FFR_ENTER(fn, ...) FFR_ENTER_IMPL(false, , fn __VA_OPT__(, ) __VA_ARGS__)
#define FFR_ENTER_OUTSIDE(fn, ...) FFR_ENTER_IMPL(true, , fn __VA_OPT__(, ) __VA_ARGS__)
#define FFR_ENTER_R(ret, fn, ...) FFR_ENTER_IMPL(false, ret, fn __VA_OPT__(, ) __VA_ARGS__)
#define FFR_ENTER_OUTSIDE_R(ret, fn, ...) FFR_ENTER_IMPL(true, ret, fn __VA_OPT__(, ) __VA_ARGS__)
