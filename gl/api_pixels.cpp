// gl/api_pixels.cpp — the pixel rectangles drawn at the raster position (GL 1.5 §3.6–§3.7,
// §4.3.3): glDrawPixels, glCopyPixels, glBitmap, glPixelZoom. Which fragments and their values
// are raster's (raster/pixel_rect.h); this file unpacks the client's image, takes the raster
// position's values and the current fragment state, and moves the raster position for glBitmap.
// A rectangle executes what is recorded first, then draws into the framebuffer at once.
// In: the calls. Out: the framebuffer; the raster position (glBitmap's move).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>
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
  if (ctx->render_mode == GL_SELECT) return ctx->record_hit(r.depth, r.depth);  // nothing is drawn in selection mode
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
  if (ctx->render_mode == GL_FEEDBACK) {
    ctx->feedback_raster_position(GL_BITMAP_TOKEN);  // and the raster position moves as ever (§5.3)
  } else if (bitmap && w > 0 && h > 0 && ctx->buffer) {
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
  const bool depth = format == GL_DEPTH_COMPONENT, stencil = format == GL_STENCIL_INDEX;
  const bool bitmap_stencil = stencil && type == GL_BITMAP;  // §3.6.4: STENCIL_INDEX may be a bitmap
  pixels::Type pt = pixels::Type::UnsignedByte;
  if (depth || stencil) {
    if (!bitmap_stencil && !pixel_type(type, pt)) return ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a pixel type");
    if (!bitmap_stencil && pixels::is_packed(pt))
      return ctx->set_error(GL_INVALID_OPERATION, "a packed pixel type with " + token_name(format));  // §3.6.4
    if (depth && ctx->depth_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no depth buffer");
    if (stencil && ctx->stencil_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no stencil buffer");
  } else if (!color_image_ok(ctx, format, type)) {
    return;
  }
  if (ctx->render_mode == GL_FEEDBACK) return ctx->feedback_raster_position(GL_DRAW_PIXEL_TOKEN);
  if (!ctx->raster_pos.valid || w == 0 || h == 0 || !ctx->buffer) return;
  if (!data) return ctx->set_error(GL_INVALID_VALUE, "pixels is NULL");
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<Rgba8> img;
  std::vector<std::uint32_t> depths;
  std::vector<std::uint8_t> indices;
  PixelRectangle r = at_raster_position(ctx);
  r.width = w;
  r.height = h;
  const pixels::PixelTransfer& tr = ctx->s.transfer;
  try {
    if (stencil) {
      // Stencil indices, shifted, offset and mapped, go to the stencil buffer through its write
      // mask (§4.3.1), nothing else.
      std::vector<long long> k(n);
      if (bitmap_stencil) {
        std::vector<std::uint8_t> bits(n);
        pixels::unpack_bitmap(w, h, data, bitmap_store(ctx->c.unpack), bits.data());
        std::copy(bits.begin(), bits.end(), k.begin());
      } else {
        pixels::unpack_indices(pt, w, h, data, store_of(ctx->c.unpack), k.data());
      }
      indices.resize(n);
      pixels::transfer_stencil(tr, k, indices.data());
    } else if (depth) {
      // Depth images' fragments take the raster position's colour (§3.6.5).
      depths.resize(n);
      pixels::unpack_depth(pt, w, h, data, store_of(ctx->c.unpack), depths.data());
      pixels::transfer_depths(tr, depths);
    } else {
      img.resize(n);
      unpack_colors(ctx, format, type, w, h, data, img.data());
    }
  } catch (const std::exception&) {  // bad_alloc, or length_error beyond the address space
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for the image");
  }
  if (stencil) return draw_rectangle(ctx, r, "glDrawPixels", indices);
  if (depth) r.depths = depths;
  else r.colors = img;
  draw_rectangle(ctx, r, "glDrawPixels");
}

void glCopyPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum type) {
  FFR_ENTER_OUTSIDE(glCopyPixels, x, y, w, h, type);
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative width or height");
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL)
    return ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not COLOR, DEPTH or STENCIL");
  if (type == GL_DEPTH && ctx->depth_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no depth buffer");
  if (type == GL_STENCIL && ctx->stencil_bits == 0) return ctx->set_error(GL_INVALID_OPERATION, "the context has no stencil buffer");
  if (ctx->render_mode == GL_FEEDBACK) return ctx->feedback_raster_position(GL_COPY_PIXEL_TOKEN);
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
  // The copy goes through pixel transfer as a read and a draw would (§4.3.3).
  const pixels::PixelTransfer& tr = ctx->s.transfer;
  try {
    if (type == GL_COLOR) pixels::transfer_colors(tr, img);
    else if (type == GL_DEPTH) pixels::transfer_depths(tr, depths);
    else {
      const std::vector<long long> k(indices.begin(), indices.end());
      pixels::transfer_stencil(tr, k, indices.data());
    }
  } catch (const std::bad_alloc&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "out of memory for the copy");
  }
  if (type == GL_STENCIL) return draw_rectangle(ctx, r, "glCopyPixels", indices);
  if (type == GL_DEPTH) r.depths = depths;
  else r.colors = img;
  draw_rectangle(ctx, r, "glCopyPixels");
}

}  // extern "C"

// ---- pixel transfer (§3.6.5) ---------------------------------------------------------------------

namespace {

void pixel_transfer(Context* ctx, GLenum pname, double v) {
  pixels::PixelTransfer& t = ctx->s.transfer;
  auto as_int = [](double x) { return x != x ? 0 : static_cast<int>(std::lround(std::clamp(x, -2147483648.0, 2147483647.0))); };
  switch (pname) {
    case GL_MAP_COLOR: t.map_color = v != 0.0; return;
    case GL_MAP_STENCIL: t.map_stencil = v != 0.0; return;
    case GL_INDEX_SHIFT: t.index_shift = as_int(v); return;
    case GL_INDEX_OFFSET: t.index_offset = as_int(v); return;
    case GL_RED_SCALE: case GL_GREEN_SCALE: case GL_BLUE_SCALE: case GL_ALPHA_SCALE:
      t.scale[pname == GL_RED_SCALE ? 0 : pname == GL_GREEN_SCALE ? 1 : pname == GL_BLUE_SCALE ? 2 : 3] = static_cast<float>(v);
      return;
    case GL_RED_BIAS: case GL_GREEN_BIAS: case GL_BLUE_BIAS: case GL_ALPHA_BIAS:
      t.bias[pname == GL_RED_BIAS ? 0 : pname == GL_GREEN_BIAS ? 1 : pname == GL_BLUE_BIAS ? 2 : 3] = static_cast<float>(v);
      return;
    case GL_DEPTH_SCALE: t.depth_scale = static_cast<float>(v); return;
    case GL_DEPTH_BIAS: t.depth_bias = static_cast<float>(v); return;
    default: ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a pixel transfer parameter (the imaging subset has none here)");
  }
}

// The map a GL_PIXEL_MAP_* token names, whether its entries are colours (clamped to [0, 1],
// integers normalised), and whether its size must be a power of two (index maps).
std::vector<float>* pixel_map(Context* ctx, GLenum map, bool& colour, bool& pow2) {
  pixels::PixelTransfer& t = ctx->s.transfer;
  colour = map != GL_PIXEL_MAP_I_TO_I && map != GL_PIXEL_MAP_S_TO_S;
  pow2 = map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_I_TO_A;
  switch (map) {
    case GL_PIXEL_MAP_I_TO_I: return &ctx->index_to_index_map;
    case GL_PIXEL_MAP_S_TO_S: return &t.stencil_map;
    case GL_PIXEL_MAP_I_TO_R: case GL_PIXEL_MAP_I_TO_G: case GL_PIXEL_MAP_I_TO_B: case GL_PIXEL_MAP_I_TO_A:
      return &t.index_maps[map - GL_PIXEL_MAP_I_TO_R];
    case GL_PIXEL_MAP_R_TO_R: case GL_PIXEL_MAP_G_TO_G: case GL_PIXEL_MAP_B_TO_B: case GL_PIXEL_MAP_A_TO_A:
      return &t.rgba_maps[map - GL_PIXEL_MAP_R_TO_R];
    default:
      ctx->set_error(GL_INVALID_ENUM, token_name(map) + " is not a pixel map");
      return nullptr;
  }
}

// glPixelMap of `size` values, each read by get(i) as a colour in [0, 1] (normalised integer
// forms) or as given (index maps).
template <class T>
void set_pixel_map(Context* ctx, GLenum map, GLsizei size, const T* values) {
  bool colour = false, pow2 = false;
  std::vector<float>* m = pixel_map(ctx, map, colour, pow2);
  if (!m) return;
  if (size < 1 || size > pixels::kMaxPixelMapTable) return ctx->set_error(GL_INVALID_VALUE, "size outside [1, GL_MAX_PIXEL_MAP_TABLE]");
  if (pow2 && (size & (size - 1)) != 0) return ctx->set_error(GL_INVALID_VALUE, "an index map's size must be a power of two");
  if (!values) return ctx->set_error(GL_INVALID_VALUE, "values is NULL");
  std::vector<float> v(static_cast<std::size_t>(size));
  for (GLsizei i = 0; i < size; ++i) {
    double x = static_cast<double>(values[i]);
    if constexpr (std::is_same_v<T, GLuint>) x = colour ? x / 4294967295.0 : x;
    if constexpr (std::is_same_v<T, GLushort>) x = colour ? x / 65535.0 : x;
    v[static_cast<std::size_t>(i)] = colour ? static_cast<float>(x > 0.0 ? (x < 1.0 ? x : 1.0) : 0.0) : static_cast<float>(x);
  }
  *m = std::move(v);
}

template <class T>
void get_pixel_map(Context* ctx, GLenum map, T* values) {
  bool colour = false, pow2 = false;
  const std::vector<float>* m = pixel_map(ctx, map, colour, pow2);
  if (!m) return;
  if (!values) return ctx->set_error(GL_INVALID_VALUE, "values is NULL");
  for (std::size_t i = 0; i < m->size(); ++i) {
    const double x = (*m)[i];
    if constexpr (std::is_same_v<T, GLfloat>) values[i] = static_cast<GLfloat>(x);
    else {
      const double top = std::is_same_v<T, GLuint> ? 4294967295.0 : 65535.0;
      const double y = colour ? std::round(x * top) : std::round(x);
      values[i] = static_cast<T>(y > 0.0 ? (y < top ? y : top) : 0.0);
    }
  }
}

}  // namespace

extern "C" {

void glPixelTransferf(GLenum pname, GLfloat param) {
  FFR_ENTER_OUTSIDE(glPixelTransferf, pname, param);
  pixel_transfer(ctx, pname, param);
}
void glPixelTransferi(GLenum pname, GLint param) {
  FFR_ENTER_OUTSIDE(glPixelTransferi, pname, param);
  pixel_transfer(ctx, pname, param);
}
void glPixelMapfv(GLenum map, GLsizei size, const GLfloat* values) {
  FFR_ENTER_OUTSIDE(glPixelMapfv, map, size, values);
  set_pixel_map(ctx, map, size, values);
}
void glPixelMapuiv(GLenum map, GLsizei size, const GLuint* values) {
  FFR_ENTER_OUTSIDE(glPixelMapuiv, map, size, values);
  set_pixel_map(ctx, map, size, values);
}
void glPixelMapusv(GLenum map, GLsizei size, const GLushort* values) {
  FFR_ENTER_OUTSIDE(glPixelMapusv, map, size, values);
  set_pixel_map(ctx, map, size, values);
}
void glGetPixelMapfv(GLenum map, GLfloat* values) {
  FFR_ENTER_OUTSIDE(glGetPixelMapfv, map, values);
  get_pixel_map(ctx, map, values);
}
void glGetPixelMapuiv(GLenum map, GLuint* values) {
  FFR_ENTER_OUTSIDE(glGetPixelMapuiv, map, values);
  get_pixel_map(ctx, map, values);
}
void glGetPixelMapusv(GLenum map, GLushort* values) {
  FFR_ENTER_OUTSIDE(glGetPixelMapusv, map, values);
  get_pixel_map(ctx, map, values);
}

}  // extern "C"
