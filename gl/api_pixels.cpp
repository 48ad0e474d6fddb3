// gl/api_pixels.cpp — the pixel rectangles drawn at the raster position (GL 1.5 §3.6–§3.7,
// §4.3.3): glDrawPixels, glCopyPixels, glBitmap, glPixelZoom. Which fragments and their values
// are raster's (raster/pixel_rect.h); this file unpacks the client's image, takes the raster
// position's values and the current fragment state, and moves the raster position for glBitmap.
// A rectangle executes what is recorded first, then draws into the framebuffer at once.
// In: the calls. Out: the framebuffer; the raster position (glBitmap's move).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>

#include "gl/api.h"
#include "gl/capture.h"
#include "raster/pixel_rect.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

// The raster position's values every fragment of a rectangle takes.
PixelRectangle at_raster_position(const Context* ctx) {
  const Context::RasterPos& rp = ctx->raster_pos;
  PixelRectangle r;
  r.x = rp.window.x;
  r.y = rp.window.y;
  r.depth = rp.window.z;
  r.color = rp.color;
  r.secondary = rp.secondary;
  r.fog_coord = static_cast<float>(rp.distance);
  for (int u = 0; u < kUnits; ++u) r.texcoords[u] = rp.texcoord[u];
  r.zoom_x = ctx->s.pixel_zoom[0];
  r.zoom_y = ctx->s.pixel_zoom[1];
  return r;
}

// The rectangle's fragments (or with `stencil` its stencil indices) under the current state,
// after what is recorded; an active occlusion query counts the fragments that pass.
void draw_rectangle(Context* ctx, const PixelRectangle& r, const char* entry, std::span<const std::uint8_t> stencil = {}) {
  ctx->flush_pending();
  ctx->ensure_fb();
  std::vector<std::shared_ptr<const Texture>> used;
  try {
    const DrawState st = ctx->draw_state(used);
    if (!stencil.empty()) {
      draw_stencil_rectangle(ctx->fb, r, stencil, static_cast<std::uint8_t>(ctx->s.stencil_writemask & 0xFF), st);
    } else {
      std::uint64_t samples = 0;
      draw_pixel_rectangle(ctx->fb, r, st, ctx->query_samples ? &samples : nullptr);
      if (ctx->query_samples) ctx->query_samples->fetch_add(samples, std::memory_order_relaxed);
    }
  } catch (const std::bad_alloc&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory while drawing");
  } catch (const std::exception& e) {
    return ctx->set_error(GL_INVALID_OPERATION, std::string("the draw was refused: ") + e.what());
  }
  if (ctx->capture)
    ctx->capture->note(std::string(entry) + (stencil.empty() ? " drew fragments" : " wrote stencil indices") +
                       " from the raster position, which scene files do not hold: the replay lacks them");
}

pixels::BitmapStore bitmap_store(const PixelStore& u) { return {u.lsb_first, u.row_length, u.skip_rows, u.skip_pixels, u.alignment}; }

}  // namespace

std::optional<ListCommand> ffr::gl::record_bitmap(Context* ctx, GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym,
                                                  const GLubyte* bits) {
  const PixelStore store = ctx->c.unpack;
  std::vector<GLubyte> bytes;
  if (bits && w > 0 && h > 0) bytes.assign(bits, bits + pixels::bitmap_extent(w, h, bitmap_store(store)));
  return [=, bytes = std::move(bytes)]() {
    Context* c = current();
    if (!c) return;
    const PixelStore saved = c->c.unpack;
    c->c.unpack = store;
    glBitmap(w, h, xo, yo, xm, ym, bytes.empty() ? nullptr : bytes.data());
    c->c.unpack = saved;
  };
}

extern "C" {

void glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  FFR_ENTER_OUTSIDE(glPixelZoom, xfactor, yfactor);
  ctx->s.pixel_zoom = {xfactor, yfactor};
}

void glBitmap(GLsizei w, GLsizei h, GLfloat xorig, GLfloat yorig, GLfloat xmove, GLfloat ymove, const GLubyte* bitmap) {
  FFR_ENTER_OUTSIDE(glBitmap, w, h, xorig, yorig, xmove, ymove, bitmap);
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative width or height");
  Context::RasterPos& rp = ctx->raster_pos;
  if (!rp.valid) return;  // §3.7: an invalid raster position ignores the whole call
  if (bitmap && w > 0 && h > 0 && ctx->buffer) {
    std::vector<std::uint8_t> bits;
    try {
      bits.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    } catch (const std::exception&) {  // bad_alloc, or length_error beyond the address space
      return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for the bitmap");
    }
    pixels::unpack_bitmap(w, h, bitmap, bitmap_store(ctx->c.unpack), bits.data());
    PixelRectangle r = at_raster_position(ctx);
    r.width = w;
    r.height = h;
    r.bits = bits;
    // §3.7: the lower-left corner at (⌊x − xorig⌋, ⌊y − yorig⌋), bit (i, j) at that plus (i, j).
    r.x = std::floor(r.x - static_cast<double>(xorig));
    r.y = std::floor(r.y - static_cast<double>(yorig));
    r.zoom_x = r.zoom_y = 1;  // bitmaps are not zoomed
    draw_rectangle(ctx, r, "glBitmap");
  }
  rp.window.x += xmove;
  rp.window.y += ymove;
}

void glDrawPixels(GLsizei w, GLsizei h, GLenum format, GLenum type, const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glDrawPixels, w, h, format, type, data);
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative width or height");
  if (format == GL_COLOR_INDEX) return ctx->set_error(GL_INVALID_OPERATION, "COLOR_INDEX images need pixel maps, which ffraster does not have yet");
  const bool depth = format == GL_DEPTH_COMPONENT, stencil = format == GL_STENCIL_INDEX;
  const bool bitmap_stencil = stencil && type == GL_BITMAP;  // §3.6.4: STENCIL_INDEX may be a bitmap
  pixels::Format pf;
  pixels::Type pt = pixels::Type::UnsignedByte;
  if (depth || stencil) {
    if (!bitmap_stencil && !pixel_type(type, pt)) return ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a pixel type");
    if (!bitmap_stencil && pixels::is_packed(pt))
      return ctx->set_error(GL_INVALID_OPERATION, "a packed pixel type with " + token_name(format));  // §3.6.4
    if (depth && ctx->depth_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no depth buffer");
    if (stencil && ctx->stencil_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no stencil buffer");
  } else if (!color_transfer(ctx, format, type, pf, pt)) {
    return;
  }
  if (!ctx->raster_pos.valid || w == 0 || h == 0 || !ctx->buffer) return;
  if (!data) return ctx->set_error(GL_INVALID_VALUE, "pixels is NULL");
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<Rgba8> img;
  std::vector<std::uint32_t> depths;
  std::vector<std::uint8_t> indices;
  try {
    if (depth) depths.resize(n);
    else if (stencil) indices.resize(n);
    else img.resize(n);
  } catch (const std::exception&) {  // bad_alloc, or length_error beyond the address space
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for the image");
  }
  PixelRectangle r = at_raster_position(ctx);
  r.width = w;
  r.height = h;
  if (stencil) {
    // Stencil indices go to the stencil buffer through its write mask (§4.3.1), nothing else.
    if (bitmap_stencil) pixels::unpack_bitmap(w, h, data, bitmap_store(ctx->c.unpack), indices.data());
    else pixels::unpack_stencil(pt, w, h, data, store_of(ctx->c.unpack), indices.data());
    return draw_rectangle(ctx, r, "glDrawPixels", indices);
  }
  if (depth) {
    // Depth images' fragments take the raster position's colour (§3.6.5).
    pixels::unpack_depth(pt, w, h, data, store_of(ctx->c.unpack), depths.data());
    r.depths = depths;
  } else {
    pixels::unpack(pf, pt, w, h, data, store_of(ctx->c.unpack), img.data());
    r.colors = img;
  }
  draw_rectangle(ctx, r, "glDrawPixels");
}

void glCopyPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum type) {
  FFR_ENTER_OUTSIDE(glCopyPixels, x, y, w, h, type);
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative width or height");
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL)
    return ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not COLOR, DEPTH or STENCIL");
  if (type == GL_DEPTH && ctx->depth_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no depth buffer");
  if (type == GL_STENCIL && ctx->stencil_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no stencil buffer");
  if (!ctx->raster_pos.valid || w == 0 || h == 0 || !ctx->buffer) return;
  // Source pixels outside the window are undefined (§4.3.3): they make no fragments. So only
  // the window's part of the source is read (and allocated), and the image's corner moves by
  // the pixels cut off, at the zoom.
  const long long sx0 = std::max<long long>(x, 0), sy0 = std::max<long long>(y, 0);
  const long long sx1 = std::min<long long>(static_cast<long long>(x) + w, ctx->width), sy1 = std::min<long long>(static_cast<long long>(y) + h, ctx->height);
  if (sx0 >= sx1 || sy0 >= sy1) return;
  const int cw = static_cast<int>(sx1 - sx0), ch = static_cast<int>(sy1 - sy0);
  PixelRectangle r = at_raster_position(ctx);
  r.width = cw;
  r.height = ch;
  r.x += static_cast<double>(r.zoom_x) * static_cast<double>(sx0 - x);
  r.y += static_cast<double>(r.zoom_y) * static_cast<double>(sy0 - y);
  // The source is read whole before anything is drawn: an overlapping destination does not feed
  // back into it.
  std::vector<Rgba8> img;
  std::vector<std::uint32_t> depths;
  std::vector<std::uint8_t> indices;
  try {
    const std::size_t n = static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch);
    if (type == GL_COLOR) img = read_rgba(ctx, static_cast<GLint>(sx0), static_cast<GLint>(sy0), cw, ch);
    else if (type == GL_DEPTH) depths.assign(n, 0);
    else indices.assign(n, 0);
  } catch (const std::bad_alloc&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for the copy");
  }
  ctx->flush_pending();
  ctx->ensure_fb();
  for (int j = 0; type != GL_COLOR && j < ch; ++j)
    for (int i = 0; i < cw; ++i) {
      const int px = static_cast<int>(sx0) + i, py = static_cast<int>(sy0) + j;
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(cw) + static_cast<std::size_t>(i);
      if (type == GL_DEPTH) depths[k] = ctx->fb.depth_row(py)[px];
      else indices[k] = ctx->fb.stencil_row(py)[px];
    }
  if (type == GL_STENCIL) return draw_rectangle(ctx, r, "glCopyPixels", indices);
  if (type == GL_DEPTH) r.depths = depths;
  else r.colors = img;
  draw_rectangle(ctx, r, "glCopyPixels");
}

}  // extern "C"
