// gl/api_texture.cpp — texture objects, images, parameters and environments, pixel-store state,
// texture units (GL 1.5 §3.6.1, §3.8, §3.8.13; ARB_texture_env_combine/_crossbar/_dot3,
// EXT_texture_env_dot3). Images are unpacked by raster/pixels.h and stored per level at 8 bits
// per component, whatever sized internal format was asked for (GL allows it; gl/README.md).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "gl/api.h"
#include "raster/convert.h"
#include "raster/pixels.h"

using namespace ffr;
using namespace ffr::gl;

namespace {

bool pixel_format(GLenum f, pixels::Format& out) {
  switch (f) {
    case GL_RED: out = pixels::Format::Red; return true;
    case GL_GREEN: out = pixels::Format::Green; return true;
    case GL_BLUE: out = pixels::Format::Blue; return true;
    case GL_ALPHA: out = pixels::Format::Alpha; return true;
    case GL_RGB: out = pixels::Format::Rgb; return true;
    case GL_RGBA: out = pixels::Format::Rgba; return true;
    case GL_BGR: out = pixels::Format::Bgr; return true;
    case GL_BGRA: out = pixels::Format::Bgra; return true;
    case GL_LUMINANCE: out = pixels::Format::Luminance; return true;
    case GL_LUMINANCE_ALPHA: out = pixels::Format::LuminanceAlpha; return true;
    case GL_ABGR_EXT: out = pixels::Format::Abgr; return true;
    default: return false;
  }
}

}  // namespace

namespace ffr::gl {

bool pixel_type(GLenum t, pixels::Type& out) {
  using T = pixels::Type;
  switch (t) {
    case GL_UNSIGNED_BYTE: out = T::UnsignedByte; return true;
    case GL_BYTE: out = T::Byte; return true;
    case GL_UNSIGNED_SHORT: out = T::UnsignedShort; return true;
    case GL_SHORT: out = T::Short; return true;
    case GL_UNSIGNED_INT: out = T::UnsignedInt; return true;
    case GL_INT: out = T::Int; return true;
    case GL_FLOAT: out = T::Float; return true;
    case GL_UNSIGNED_BYTE_3_3_2: out = T::UnsignedByte332; return true;
    case GL_UNSIGNED_BYTE_2_3_3_REV: out = T::UnsignedByte233Rev; return true;
    case GL_UNSIGNED_SHORT_5_6_5: out = T::UnsignedShort565; return true;
    case GL_UNSIGNED_SHORT_5_6_5_REV: out = T::UnsignedShort565Rev; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4: out = T::UnsignedShort4444; return true;
    case GL_UNSIGNED_SHORT_4_4_4_4_REV: out = T::UnsignedShort4444Rev; return true;
    case GL_UNSIGNED_SHORT_5_5_5_1: out = T::UnsignedShort5551; return true;
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: out = T::UnsignedShort1555Rev; return true;
    case GL_UNSIGNED_INT_8_8_8_8: out = T::UnsignedInt8888; return true;
    case GL_UNSIGNED_INT_8_8_8_8_REV: out = T::UnsignedInt8888Rev; return true;
    case GL_UNSIGNED_INT_10_10_10_2: out = T::UnsignedInt1010102; return true;
    case GL_UNSIGNED_INT_2_10_10_10_REV: out = T::UnsignedInt2101010Rev; return true;
    default: return false;
  }
}

pixels::Store store_of(const PixelStore& p) {
  return {p.swap_bytes, p.row_length, p.skip_rows, p.skip_pixels, p.alignment, p.image_height, p.skip_images};
}

// Validates (format, type) for a colour transfer; records the error and returns false.
bool color_image_ok(Context* ctx, GLenum format, GLenum type) {
  if (format == GL_COLOR_INDEX) {
    pixels::Type t;
    if (type == GL_BITMAP) return true;
    if (!pixel_type(type, t)) {
      ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a pixel type");
      return false;
    }
    if (pixels::is_packed(t)) {
      ctx->set_error(GL_INVALID_OPERATION, "a packed pixel type with COLOR_INDEX");
      return false;
    }
    return true;
  }
  pixels::Format f;
  pixels::Type t;
  return color_transfer(ctx, format, type, f, t);
}

void unpack_colors(Context* ctx, GLenum format, GLenum type, GLsizei w, GLsizei h, const void* data, Rgba8* out) {
  const PixelStore& u = ctx->c.unpack;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (format == GL_COLOR_INDEX) {
    std::vector<long long> idx(n);
    if (type == GL_BITMAP) {
      std::vector<std::uint8_t> bits(n);
      pixels::unpack_bitmap(w, h, data, {u.lsb_first, u.row_length, u.skip_rows, u.skip_pixels, u.alignment}, bits.data());
      std::copy(bits.begin(), bits.end(), idx.begin());
    } else {
      pixels::Type t;
      pixel_type(type, t);
      pixels::unpack_indices(t, w, h, data, store_of(u), idx.data());
    }
    pixels::indices_to_colors(ctx->s.transfer, idx, out);
    return;
  }
  pixels::Format f{};
  pixels::Type t{};
  pixel_format(format, f);
  pixel_type(type, t);
  pixels::unpack(f, t, w, h, data, store_of(u), out);
  pixels::transfer_colors(ctx->s.transfer, std::span<Rgba8>(out, n));
}

bool color_transfer(Context* ctx, GLenum format, GLenum type, pixels::Format& f, pixels::Type& t) {
  if (!pixel_format(format, f)) {
    ctx->set_error(GL_INVALID_ENUM, token_name(format) + " is not a colour pixel format");
    return false;
  }
  if (!pixel_type(type, t)) {
    ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a pixel type");
    return false;
  }
  if (!pixels::compatible(f, t)) {
    ctx->set_error(GL_INVALID_OPERATION, "a packed pixel type with a format of another component count");
    return false;
  }
  return true;
}

// The image's texels at their GL places for a base internal format (as raster/texenv expects:
// L and I replicated into R, G, B, I into A as well, A alone in A).
void to_base_format(BaseFormat b, std::vector<Rgba8>& texels) {
  for (Rgba8& p : texels) {
    switch (b) {
      case BaseFormat::Alpha: p = {0, 0, 0, p.a}; break;
      case BaseFormat::Luminance: p = {p.r, p.r, p.r, 255}; break;
      case BaseFormat::LuminanceAlpha: p = {p.r, p.r, p.r, p.a}; break;
      case BaseFormat::Intensity: p = {p.r, p.r, p.r, p.r}; break;
      case BaseFormat::Rgb: p.a = 255; break;
      case BaseFormat::Rgba: break;
    }
  }
}

// A compiled image call (gl/lists.h): the bytes the call reads now, under the pixel store of
// now, given again with that store. Calls whose arguments fail keep no bytes (they fail again
// on execution, before reading); proxy targets are not compiled (§5.4).
namespace {
ListCommand replay_with_unpack(const PixelStore& store, std::function<void()> call) {
  return [store, call = std::move(call)]() {
    Context* c = current();
    if (!c) return;
    const PixelStore saved = c->c.unpack;
    c->c.unpack = store;
    call();
    c->c.unpack = saved;
  };
}
bool is_bitmap(GLenum format, GLenum type) { return (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX) && type == GL_BITMAP; }
pixels::BitmapStore bitmap_store(const PixelStore& u) { return {u.lsb_first, u.row_length, u.skip_rows, u.skip_pixels, u.alignment}; }
// The pixels:: format and type whose layout an image of (format, type) has in client memory:
// COLOR_INDEX, STENCIL_INDEX and DEPTH_COMPONENT are one component of an unpacked type. nullopt
// for GL_BITMAP (a layout of its own) and for pairs no image has.
std::optional<std::pair<pixels::Format, pixels::Type>> layout_of(GLenum format, GLenum type) {
  pixels::Format f;
  pixels::Type t;
  if (is_bitmap(format, type) || !pixel_type(type, t)) return std::nullopt;
  if (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX || format == GL_DEPTH_COMPONENT) {
    if (pixels::is_packed(t)) return std::nullopt;
    return std::pair{format == GL_DEPTH_COMPONENT ? pixels::Format::Depth : pixels::Format::Stencil, t};
  }
  if (pixel_format(format, f) && pixels::compatible(f, t)) return std::pair{f, t};
  return std::nullopt;
}
std::vector<std::uint8_t> copy_bytes(const void* data, std::optional<std::size_t> n) {
  if (!data || !n) return {};
  const auto* p = static_cast<const std::uint8_t*>(data);
  return std::vector<std::uint8_t>(p, p + *n);
}
std::vector<std::uint8_t> image_bytes(const PixelStore& unpack, GLenum format, GLenum type, GLsizei w, GLsizei h, const void* data) {
  if (!data || w <= 0 || h <= 0) return {};
  if (is_bitmap(format, type)) return copy_bytes(data, pixels::bitmap_extent(w, h, bitmap_store(unpack)));
  const auto l = layout_of(format, type);
  return copy_bytes(data, l ? pixels::extent(l->first, l->second, w, h, store_of(unpack)) : std::nullopt);
}

// Where the images of a 3D image of (format, type) lie in client memory under a pixel store
// (GL 1.5 §3.8.1): image k from (skip_images + k)·stride, `end` the bytes up to the end of the
// last one; nullopt for an invalid format/type pair or a layout that overflows.
struct VolumeLayout {
  std::size_t stride = 0, end = 0;
};
std::optional<VolumeLayout> volume_layout(const PixelStore& store, GLenum format, GLenum type, GLsizei w, GLsizei h, GLsizei d) {
  if (w <= 0 || h <= 0 || d <= 0) return VolumeLayout{};
  if (is_bitmap(format, type)) {
    // Sizes and skips are below 2^31: these products stay far below 2^64.
    const pixels::BitmapStore bs = bitmap_store(store);
    const std::size_t rows = static_cast<std::size_t>(store.image_height > 0 ? store.image_height : h);
    const std::size_t stride = pixels::bitmap_stride(w, bs) * rows;
    return VolumeLayout{stride, (static_cast<std::size_t>(store.skip_images) + static_cast<std::size_t>(d) - 1) * stride + pixels::bitmap_extent(w, h, bs)};
  }
  const auto l = layout_of(format, type);
  if (!l) return std::nullopt;
  const pixels::Store st = store_of(store);
  const auto stride = pixels::image_stride(l->first, l->second, w, h, st);
  const auto end = pixels::extent_3d(l->first, l->second, w, h, d, st);
  if (!stride || !end) return std::nullopt;
  return VolumeLayout{*stride, *end};
}

// Whether a w × h × d level can be made at all (sizes in 1..MAX_3D_TEXTURE_SIZE, at most
// kMax3DTexels texels): a compiled call that will fail keeps no bytes, so that a huge size never
// makes a list read client memory it does not need.
bool volume_fits(GLsizei w, GLsizei h, GLsizei d) {
  if (w <= 0 || h <= 0 || d <= 0 || w > kMax3DTextureSize || h > kMax3DTextureSize || d > kMax3DTextureSize) return false;
  return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(d) <= kMax3DTexels;
}

// The bytes a 3D image call reads now, or none when it cannot succeed.
std::vector<std::uint8_t> volume_bytes(const PixelStore& unpack, GLenum format, GLenum type, GLsizei w, GLsizei h, GLsizei d, const void* data) {
  if (!volume_fits(w, h, d)) return {};
  const auto l = volume_layout(unpack, format, type, w, h, d);
  return l ? copy_bytes(data, l->end) : std::vector<std::uint8_t>{};
}
}  // namespace

// A compiled glDrawPixels (gl/lists.h): its bytes under the pixel store of now, as an image's.
std::optional<ListCommand> record_draw_pixels(Context* ctx, GLsizei w, GLsizei h, GLenum format, GLenum type, const void* data) {
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(image_bytes(ctx->c.unpack, format, type, w, h, data));
  const bool null = bytes->empty();
  return replay_with_unpack(ctx->c.unpack, [=] { glDrawPixels(w, h, format, type, null ? nullptr : bytes->data()); });
}

std::optional<ListCommand> record_tex_image(Context* ctx, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h,
                                            GLint border, GLenum format, GLenum type, const void* data) {
  if (target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_CUBE_MAP) return std::nullopt;
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(image_bytes(ctx->c.unpack, format, type, w, h, data));
  const bool null = bytes->empty();
  return replay_with_unpack(ctx->c.unpack, [=] {
    glTexImage2D(target, level, internal_format, w, h, border, format, type, null ? nullptr : bytes->data());
  });
}

std::optional<ListCommand> record_tex_image_1d(Context* ctx, GLenum target, GLint level, GLint internal_format, GLsizei w, GLint border,
                                               GLenum format, GLenum type, const void* data) {
  if (target == GL_PROXY_TEXTURE_1D) return std::nullopt;
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(image_bytes(ctx->c.unpack, format, type, w, 1, data));
  const bool null = bytes->empty();
  return replay_with_unpack(ctx->c.unpack, [=] {
    glTexImage1D(target, level, internal_format, w, border, format, type, null ? nullptr : bytes->data());
  });
}

std::optional<ListCommand> record_tex_sub_image_1d(Context* ctx, GLenum target, GLint level, GLint xo, GLsizei w, GLenum format,
                                                   GLenum type, const void* data) {
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(image_bytes(ctx->c.unpack, format, type, w, 1, data));
  const bool null = bytes->empty();
  return replay_with_unpack(ctx->c.unpack, [=] { glTexSubImage1D(target, level, xo, w, format, type, null ? nullptr : bytes->data()); });
}

std::optional<ListCommand> record_tex_image_3d(Context* ctx, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h,
                                               GLsizei d, GLint border, GLenum format, GLenum type, const void* data) {
  if (target == GL_PROXY_TEXTURE_3D) return std::nullopt;
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(volume_bytes(ctx->c.unpack, format, type, w, h, d, data));
  const bool null = bytes->empty();
  return replay_with_unpack(ctx->c.unpack, [=] {
    glTexImage3D(target, level, internal_format, w, h, d, border, format, type, null ? nullptr : bytes->data());
  });
}

std::optional<ListCommand> record_tex_sub_image_3d(Context* ctx, GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLsizei w,
                                                   GLsizei h, GLsizei d, GLenum format, GLenum type, const void* data) {
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(volume_bytes(ctx->c.unpack, format, type, w, h, d, data));
  const bool null = bytes->empty();
  return replay_with_unpack(ctx->c.unpack, [=] {
    glTexSubImage3D(target, level, xo, yo, zo, w, h, d, format, type, null ? nullptr : bytes->data());
  });
}

std::optional<ListCommand> record_tex_sub_image(Context* ctx, GLenum target, GLint level, GLint xo, GLint yo, GLsizei w, GLsizei h,
                                                GLenum format, GLenum type, const void* data) {
  auto bytes = std::make_shared<const std::vector<std::uint8_t>>(image_bytes(ctx->c.unpack, format, type, w, h, data));
  const bool null = bytes->empty();
  return replay_with_unpack(ctx->c.unpack, [=] {
    glTexSubImage2D(target, level, xo, yo, w, h, format, type, null ? nullptr : bytes->data());
  });
}

}  // namespace ffr::gl

namespace {

// The face index of a 1D, 2D, 3D or cube-face image target, or -1; `cube` tells which object it
// names.
int face_of(GLenum target, bool& cube) {
  cube = false;
  if (target == GL_TEXTURE_2D || target == GL_TEXTURE_1D || target == GL_TEXTURE_3D) return 0;
  if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
    cube = true;
    return static_cast<int>(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X);
  }
  return -1;
}

// The texture object an image target belongs to: GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D
// (also a proxy's) or GL_TEXTURE_CUBE_MAP (a face's).
GLenum object_target(GLenum target) {
  if (target == GL_TEXTURE_1D || target == GL_PROXY_TEXTURE_1D) return GL_TEXTURE_1D;
  if (target == GL_TEXTURE_3D || target == GL_PROXY_TEXTURE_3D) return GL_TEXTURE_3D;
  if (target == GL_PROXY_TEXTURE_CUBE_MAP || (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z))
    return GL_TEXTURE_CUBE_MAP;
  return GL_TEXTURE_2D;
}
bool is_proxy(GLenum target) {
  return target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D || target == GL_PROXY_TEXTURE_CUBE_MAP;
}
TextureObject& proxy_object(Context* ctx, GLenum target) {
  switch (target) {
    case GL_PROXY_TEXTURE_CUBE_MAP: return ctx->proxy_cube;
    case GL_PROXY_TEXTURE_1D: return ctx->proxy_1d;
    case GL_PROXY_TEXTURE_3D: return ctx->proxy_3d;
    default: return ctx->proxy_2d;
  }
}
// The targets glBindTexture, glTexParameter and glGetTexParameter take.
bool is_texture_target(GLenum target) {
  return target == GL_TEXTURE_1D || target == GL_TEXTURE_2D || target == GL_TEXTURE_3D || target == GL_TEXTURE_CUBE_MAP;
}
// The 2D entry points take 2D and cube-face targets only (face_of() also knows 1D and 3D).
bool not_2d_image_target(GLenum target) { return object_target(target) == GL_TEXTURE_1D || object_target(target) == GL_TEXTURE_3D; }
// How many levels a target's images may have (GL 1.5 §3.8.1: level <= log2 of the largest size).
int level_limit(GLenum target) { return object_target(target) == GL_TEXTURE_3D ? kMax3DTextureLevels : kMaxTextureLevels; }

// A level's border width (GL 1.5 §3.8.1: 0 or 1) and the axes that have it: a 1D image has a
// border in s only, a 3D one in s, t and r.
int border_axes_of(GLenum target) {
  const GLenum t = object_target(target);
  return t == GL_TEXTURE_1D ? 1 : t == GL_TEXTURE_3D ? 3 : 2;
}
bool border_ok(GLint border) { return border == 0 || border == 1; }

// glTexImage1D/2D's checks (GL 1.5 §3.8.1) on the sizes GL is given, which include the border
// (w = w_t + 2·border; a 1D image's h is 1); the error to record, or GL_NO_ERROR.
GLenum check_image(GLint level, GLsizei w, GLsizei h, GLint border, bool cube, bool one_d, std::string& why) {
  if (level < 0 || level >= kMaxTextureLevels) return why = "level out of range", GL_INVALID_VALUE;
  if (!border_ok(border)) return why = "border must be 0 or 1", GL_INVALID_VALUE;
  const long long iw = static_cast<long long>(w) - 2 * border, ih = one_d ? h : static_cast<long long>(h) - 2 * border;
  if (iw < 0 || ih < 0 || iw > kMaxTextureSize || ih > kMaxTextureSize) return why = "size out of range", GL_INVALID_VALUE;
  if ((iw >> level) > kMaxTextureSize || (ih >> level) > kMaxTextureSize) return why = "size out of range", GL_INVALID_VALUE;
  if (cube && w != h) return why = "cube-map faces must be square", GL_INVALID_VALUE;
  return GL_NO_ERROR;
}

// The level GL specified as a w × h × d image with its border (`border` 0 or 1 on `axes` axes;
// sizes valid): the interior, and the border texels raster reads beyond it.
TexImage level_image(GLsizei w, GLsizei h, GLsizei d, GLint border, int axes, std::vector<Rgba8> full) {
  if (border == 0) return TexImage{w, h, std::move(full), d};
  return TexImage::from_bordered(w - 2, axes >= 2 ? h - 2 : h, axes == 3 ? d - 2 : d, axes, std::move(full));
}
// A level's border width, and the sizes GL reports for it (border included).
int border_of(const TexImage& img) { return img.border_axes == 0 ? 0 : 1; }
int full_width(const TexImage& img) { return img.width + 2 * border_of(img); }
int full_height(const TexImage& img) { return img.height + (img.border_axes >= 2 ? 2 : 0); }
int full_depth(const TexImage& img) { return img.depth + (img.border_axes == 3 ? 2 : 0); }

void invalidate(TextureObject& t) { t.built_valid = false; }

// The enums of a texture image's (format, type): a colour pair (color_image_ok) or
// DEPTH_COMPONENT with an unpacked type (GL 1.5 §3.6.4: BITMAP is for indices only, the packed
// types for colour formats of their component count).
bool tex_transfer_ok(Context* ctx, GLenum format, GLenum type) {
  if (format != GL_DEPTH_COMPONENT) return color_image_ok(ctx, format, type);
  pixels::Type t;
  if (type == GL_BITMAP || !pixel_type(type, t)) {
    ctx->set_error(GL_INVALID_ENUM, token_name(type) + " is not a pixel type for DEPTH_COMPONENT");
    return false;
  }
  if (pixels::is_packed(t)) {
    ctx->set_error(GL_INVALID_OPERATION, "a packed pixel type with DEPTH_COMPONENT");
    return false;
  }
  return true;
}

// GL 1.5 §3.8.1: DEPTH_COMPONENT data for a depth internal format only, and the other way round.
bool depth_match(Context* ctx, bool depth_level, GLenum format) {
  if (depth_level == (format == GL_DEPTH_COMPONENT)) return true;
  ctx->set_error(GL_INVALID_OPERATION, depth_level ? "a depth texture takes DEPTH_COMPONENT data only"
                                                   : "DEPTH_COMPONENT data for a texture of a colour internal format");
  return false;
}

// Depth values from client memory under the unpack store, with DEPTH_SCALE and DEPTH_BIAS
// (§3.6.5), clamped to [0, 1] in 32-bit depth units.
void unpack_depths(Context* ctx, GLenum type, GLsizei w, GLsizei h, const void* data, std::uint32_t* out) {
  pixels::Type t{};
  pixel_type(type, t);
  pixels::unpack_depth(t, w, h, data, store_of(ctx->c.unpack), out);
  pixels::transfer_depths(ctx->s.transfer, std::span<std::uint32_t>(out, static_cast<std::size_t>(w) * static_cast<std::size_t>(h)));
}

// GENERATE_MIPMAP (GL 1.4): after level base changes, levels base+1..q are rebuilt from it by
// raster's generate_mipmaps (a 2×2 box filter, one rounding per level).
void maybe_generate(TextureObject& t, int face, int level) {
  if (!t.generate_mipmap || level != t.sampler.base_level || !t.faces[face][level]) return;
  const Level& base = *t.faces[face][level];
  if (base.image.width == 0 || base.image.height == 0) return;
  Texture tex = base.depth                     ? (t.target == GL_TEXTURE_1D ? Texture::make_depth_1d({base.image})
                                                                             : Texture::make_depth_2d({base.image}))
                : t.target == GL_TEXTURE_3D ? Texture::make_3d(base.format, {base.image})
                : t.target == GL_TEXTURE_1D ? Texture::make_1d(base.format, {base.image})
                                            : Texture::make_2d(base.format, {base.image});
  tex.generate_mipmaps();
  for (int l = 1; l < tex.level_count() && level + l < level_limit(t.target); ++l)
    t.faces[face][level + l] = Level{tex.level(l), base.format, base.internal_format, base.depth};
}

void tex_image(Context* ctx, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h, GLint border,
               GLenum format, GLenum type, const GLvoid* data) {
  const bool proxy = is_proxy(target);
  bool cube = target == GL_PROXY_TEXTURE_CUBE_MAP;
  const int face = proxy ? 0 : face_of(target, cube);
  if (face < 0) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a 2D or cube-face texture target");
  BaseFormat bf = BaseFormat::Luminance;
  const bool depth = is_depth_format(internal_format);
  if (!depth && !base_format_of(internal_format, bf))
    return ctx->set_error(GL_INVALID_VALUE, "internal format " + token_name(static_cast<GLenum>(internal_format)) + " is not one GL 1.5 lists");
  if (!tex_transfer_ok(ctx, format, type) || !depth_match(ctx, depth, format)) return;
  // GL 1.5 §3.8.1 (ARB_depth_texture): depth images for 1D and 2D targets (and their proxies) only.
  if (depth && cube) return ctx->set_error(GL_INVALID_OPERATION, "a depth internal format for a cube map (GL 1.5: 1D and 2D textures only)");
  const int axes = border_axes_of(target);
  std::string why;
  const GLenum e = check_image(level, w, h, border, cube, axes == 1, why);
  // A level of no texels inside its border is absent, as a zero-size image is.
  const bool empty = w - 2 * border <= 0 || (axes >= 2 ? h - 2 * border : h) <= 0;
  if (proxy) {
    // GL 1.5 §3.8.1: a proxy records the level's size and format when the image could be made
    // and zeroes its level state when it could not (level and border errors stay errors).
    TextureObject& px = proxy_object(ctx, target);
    if (level < 0 || level >= kMaxTextureLevels) return ctx->set_error(GL_INVALID_VALUE, "level out of range");
    if (!border_ok(border)) return ctx->set_error(GL_INVALID_VALUE, "border must be 0 or 1");
    if (e != GL_NO_ERROR || empty) {
      px.faces[0][level].reset();
    } else {
      TexImage img{w - 2 * border, axes >= 2 ? h - 2 * border : h, {}};
      img.border_axes = border ? axes : 0;
      px.faces[0][level] = Level{std::move(img), bf, internal_format, depth};
    }
    return;
  }
  if (e != GL_NO_ERROR) return ctx->set_error(e, why);
  TextureObject* obj = ctx->bound_texture(object_target(target));
  if (!obj) return;
  if (empty) {
    obj->faces[face][level].reset();
    maybe_generate(*obj, face, level);
    return invalidate(*obj);
  }
  Level lv;
  lv.format = bf;
  lv.internal_format = internal_format;
  lv.depth = depth;
  try {
    if (depth) {
      std::vector<std::uint32_t> full(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
      if (data) unpack_depths(ctx, type, w, h, data, full.data());  // NULL data: contents undefined; ffraster's are zero
      if (border) {
        lv.image = TexImage::from_bordered_depth(w - 2, axes >= 2 ? h - 2 : h, axes, std::move(full));
      } else {
        lv.image.width = w;
        lv.image.height = h;
        lv.image.depth_texels = std::move(full);
      }
    } else {
      std::vector<Rgba8> full(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
      if (data) unpack_colors(ctx, format, type, w, h, data, full.data());  // NULL data: contents undefined; ffraster's are zero
      to_base_format(bf, full);
      lv.image = level_image(w, h, 1, border, axes, std::move(full));
    }
  } catch (const std::exception&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "cannot allocate or unpack the texture image");
  }
  obj->faces[face][level] = std::move(lv);
  maybe_generate(*obj, face, level);
  invalidate(*obj);
}

void tex_sub_image(Context* ctx, GLenum target, GLint level, GLint xo, GLint yo, GLsizei w, GLsizei h, GLenum format,
                   GLenum type, const GLvoid* data) {
  bool cube = false;
  const int face = face_of(target, cube);
  if (face < 0) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a 2D or cube-face texture target");
  if (!tex_transfer_ok(ctx, format, type)) return;
  if (level < 0 || level >= kMaxTextureLevels) return ctx->set_error(GL_INVALID_VALUE, "level out of range");
  TextureObject* obj = ctx->bound_texture(object_target(target));
  if (!obj || !obj->faces[face][level]) return ctx->set_error(GL_INVALID_OPERATION, "the level has no image");
  Level& lv = *obj->faces[face][level];
  if (!depth_match(ctx, lv.depth, format)) return;
  // GL 1.5 §3.8.2: the region may cover the border, offsets from −border.
  const int bx = border_of(lv.image), by = lv.image.border_axes >= 2 ? 1 : 0;
  if (w < 0 || h < 0 || xo < -bx || yo < -by || static_cast<long long>(xo) + w > lv.image.width + bx ||
      static_cast<long long>(yo) + h > lv.image.height + by)
    return ctx->set_error(GL_INVALID_VALUE, "the region lies outside the level");
  if (w == 0 || h == 0 || !data) return;
  if (lv.depth) {
    std::vector<std::uint32_t> sub;
    try {
      sub.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
      unpack_depths(ctx, type, w, h, data, sub.data());
    } catch (const std::exception&) {
      return ctx->set_error(GL_OUT_OF_MEMORY, "cannot unpack the texture image");
    }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) lv.image.set_depth(xo + x, yo + y, sub[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]);
    maybe_generate(*obj, face, level);
    return invalidate(*obj);
  }
  std::vector<Rgba8> sub;
  try {
    sub.resize(static_cast<std::size_t>(w) * h);
    unpack_colors(ctx, format, type, w, h, data, sub.data());
  } catch (const std::exception&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "cannot unpack the texture image");
  }
  to_base_format(lv.format, sub);
  if (lv.image.border_axes != 0) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) lv.image.set(xo + x, yo + y, 0, sub[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]);
  } else {
    for (int y = 0; y < h; ++y)
      std::copy_n(sub.begin() + static_cast<std::ptrdiff_t>(y) * w, w,
                  lv.image.texels.begin() + static_cast<std::ptrdiff_t>(yo + y) * lv.image.width + xo);
  }
  maybe_generate(*obj, face, level);
  invalidate(*obj);
}

// ---- 3D images (GL 1.5 §3.8.1, §3.8.2) ----------------------------------------------------------

// A w × h × d image from client memory under the unpack store into out (w·h·d texels): image k
// of the client's from (skip_images + k)·stride (volume_layout), each unpacked as a 2D image
// (row length, skips, alignment, pixel transfer), then put at the base format's places.
void unpack_volume(Context* ctx, GLenum format, GLenum type, GLsizei w, GLsizei h, GLsizei d, const void* data, BaseFormat bf,
                   std::vector<Rgba8>& out) {
  const auto l = volume_layout(ctx->c.unpack, format, type, w, h, d);
  if (!l) throw std::length_error("the image does not fit in an address space under this pixel store");
  const std::size_t slice = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const auto* p = static_cast<const std::uint8_t*>(data);
  for (int k = 0; k < d; ++k)
    unpack_colors(ctx, format, type, w, h, p + (static_cast<std::size_t>(ctx->c.unpack.skip_images) + static_cast<std::size_t>(k)) * l->stride,
                  out.data() + static_cast<std::size_t>(k) * slice);
  to_base_format(bf, out);
}

void tex_image_3d(Context* ctx, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h, GLsizei d, GLint border,
                  GLenum format, GLenum type, const GLvoid* data) {
  const bool proxy = target == GL_PROXY_TEXTURE_3D;
  if (target != GL_TEXTURE_3D && !proxy) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a 3D texture target");
  BaseFormat bf;
  const bool depth = is_depth_format(internal_format);
  if (!depth && !base_format_of(internal_format, bf))
    return ctx->set_error(GL_INVALID_VALUE, "internal format " + token_name(static_cast<GLenum>(internal_format)) + " is not one GL 1.5 lists");
  if (!tex_transfer_ok(ctx, format, type)) return;
  // GL 1.5 §3.8.1 (ARB_depth_texture): no depth 3D textures; Mesa refuses them the same way.
  if (depth) return ctx->set_error(GL_INVALID_OPERATION, "a depth internal format for a 3D texture (GL 1.5: 1D and 2D textures only)");
  if (!depth_match(ctx, false, format)) return;
  if (level < 0 || level >= kMax3DTextureLevels) return ctx->set_error(GL_INVALID_VALUE, "level out of range (MAX_3D_TEXTURE_SIZE is 2048)");
  if (!border_ok(border)) return ctx->set_error(GL_INVALID_VALUE, "border must be 0 or 1");
  // The sizes GL is given include the border: the interior is w − 2·border etc.
  const long long iw = static_cast<long long>(w) - 2 * border, ih = static_cast<long long>(h) - 2 * border,
                  id = static_cast<long long>(d) - 2 * border;
  if (iw < 0 || ih < 0 || id < 0) return ctx->set_error(GL_INVALID_VALUE, "negative size");
  const bool sizes_ok = iw <= kMax3DTextureSize && ih <= kMax3DTextureSize && id <= kMax3DTextureSize;
  if (proxy) {
    // GL 1.5 §3.8.1: a proxy records the level when the image could be made, else zeroes it.
    auto& px = ctx->proxy_3d.faces[0][static_cast<std::size_t>(level)];
    if (!sizes_ok || !volume_fits(w, h, d) || iw == 0 || ih == 0 || id == 0) {
      px.reset();
    } else {
      TexImage img{static_cast<int>(iw), static_cast<int>(ih), {}, static_cast<int>(id)};
      img.border_axes = border ? 3 : 0;
      px = Level{std::move(img), bf, internal_format};
    }
    return;
  }
  if (!sizes_ok) return ctx->set_error(GL_INVALID_VALUE, "size out of range (MAX_3D_TEXTURE_SIZE is 2048)");
  TextureObject* obj = ctx->bound_texture(GL_TEXTURE_3D);
  if (!obj) return;
  Level lv;
  if (iw > 0 && ih > 0 && id > 0) {
    if (!volume_fits(w, h, d)) return ctx->set_error(GL_OUT_OF_MEMORY, "a 3D level of more than 2^28 texels");
    lv.format = bf;
    lv.internal_format = internal_format;
    try {
      std::vector<Rgba8> full(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(d));
      if (data) unpack_volume(ctx, format, type, w, h, d, data, bf, full);
      else to_base_format(bf, full);  // NULL data: contents undefined; ffraster's are zero
      lv.image = level_image(w, h, d, border, 3, std::move(full));
    } catch (const std::exception&) {
      return ctx->set_error(GL_OUT_OF_MEMORY, "cannot allocate or unpack the texture image");
    }
    obj->faces[0][static_cast<std::size_t>(level)] = std::move(lv);
  } else {
    obj->faces[0][static_cast<std::size_t>(level)].reset();  // a zero-size image: the level is absent
  }
  maybe_generate(*obj, 0, level);
  invalidate(*obj);
}

// The level of the bound 3D texture a sub-image of this region writes, or nullptr with the error
// recorded (§3.8.2: no image INVALID_OPERATION, a region outside it INVALID_VALUE).
Level* sub_volume_level(Context* ctx, GLint level, GLint xo, GLint yo, GLint zo, GLsizei w, GLsizei h, GLsizei d) {
  if (level < 0 || level >= kMax3DTextureLevels) {
    ctx->set_error(GL_INVALID_VALUE, "level out of range");
    return nullptr;
  }
  TextureObject* obj = ctx->bound_texture(GL_TEXTURE_3D);
  if (!obj || !obj->faces[0][static_cast<std::size_t>(level)]) {
    ctx->set_error(GL_INVALID_OPERATION, "the level has no image");
    return nullptr;
  }
  Level& lv = *obj->faces[0][static_cast<std::size_t>(level)];
  // GL 1.5 §3.8.2: offsets from −border, the region within the image with its border.
  const int b = border_of(lv.image);
  const auto inside = [b](GLint o, GLsizei n, int size) { return o >= -b && n >= 0 && static_cast<long long>(o) + n <= size + b; };
  if (!inside(xo, w, lv.image.width) || !inside(yo, h, lv.image.height) || !inside(zo, d, lv.image.depth)) {
    ctx->set_error(GL_INVALID_VALUE, "the region lies outside the level");
    return nullptr;
  }
  return &lv;
}

void tex_sub_image_3d(Context* ctx, GLint level, GLint xo, GLint yo, GLint zo, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                      const GLvoid* data) {
  if (!tex_transfer_ok(ctx, format, type)) return;
  Level* lv = sub_volume_level(ctx, level, xo, yo, zo, w, h, d);
  if (!lv || !depth_match(ctx, lv->depth, format) || w == 0 || h == 0 || d == 0 || !data) return;
  std::vector<Rgba8> sub;
  try {
    sub.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(d));
    unpack_volume(ctx, format, type, w, h, d, data, lv->format, sub);
  } catch (const std::exception&) {
    return ctx->set_error(GL_OUT_OF_MEMORY, "cannot unpack the texture image");
  }
  TexImage& img = lv->image;
  if (img.border_axes != 0) {
    std::size_t o = 0;
    for (int z = 0; z < d; ++z)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.set(xo + x, yo + y, zo + z, sub[o++]);
  } else {
  for (int z = 0; z < d; ++z)
    for (int y = 0; y < h; ++y) {
      const std::size_t from = (static_cast<std::size_t>(z) * static_cast<std::size_t>(h) + static_cast<std::size_t>(y)) * static_cast<std::size_t>(w);
      const std::size_t to = ((static_cast<std::size_t>(zo + z) * static_cast<std::size_t>(img.height) + static_cast<std::size_t>(yo + y)) *
                              static_cast<std::size_t>(img.width)) + static_cast<std::size_t>(xo);
      std::copy_n(sub.begin() + static_cast<std::ptrdiff_t>(from), w, img.texels.begin() + static_cast<std::ptrdiff_t>(to));
    }
  }
  TextureObject& obj = *ctx->bound_texture(GL_TEXTURE_3D);
  maybe_generate(obj, 0, level);
  invalidate(obj);
}

// The framebuffer's pixels of a rectangle (clipped to the buffer; outside pixels are zero, GL
// leaves them undefined), after executing what is recorded.
std::vector<Rgba8> read_rect(Context* ctx, GLint x, GLint y, GLsizei w, GLsizei h) {
  ctx->flush_pending();
  ctx->ensure_fb();
  std::vector<Rgba8> out(static_cast<std::size_t>(w) * h, Rgba8{0, 0, 0, 0});
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const long long px = static_cast<long long>(x) + i, py = static_cast<long long>(y) + j;
      if (px >= 0 && py >= 0 && px < ctx->width && py < ctx->height)
        out[static_cast<std::size_t>(j) * w + i] = ctx->fb.pixel(static_cast<int>(px), static_cast<int>(py));
    }
  return out;
}

// The depth buffer's values of a rectangle, as read_rect() reads colours (outside pixels 0);
// nullopt with GL_OUT_OF_MEMORY recorded when the rectangle (up to 16384², 1 GiB) cannot be held.
std::optional<std::vector<std::uint32_t>> read_depth_rect(Context* ctx, GLint x, GLint y, GLsizei w, GLsizei h) {
  ctx->flush_pending();
  ctx->ensure_fb();
  std::vector<std::uint32_t> out;
  try {
    out.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0u);
  } catch (const std::bad_alloc&) {
    ctx->set_error(GL_OUT_OF_MEMORY, "cannot hold the depth rectangle");
    return std::nullopt;
  }
  for (int j = 0; j < h; ++j) {
    const long long py = static_cast<long long>(y) + j;
    if (py < 0 || py >= ctx->height) continue;
    const std::uint32_t* row = ctx->fb.depth_row(static_cast<int>(py));
    for (int i = 0; i < w; ++i) {
      const long long px = static_cast<long long>(x) + i;
      if (px >= 0 && px < ctx->width) out[static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)] = row[px];
    }
  }
  return out;
}

// A copy into a depth texture needs a depth buffer (GL 1.5 §3.8.2: INVALID_OPERATION otherwise).
bool depth_source_ok(Context* ctx) {
  if (ctx->depth_bits > 0) return true;
  ctx->set_error(GL_INVALID_OPERATION, "a copy into a depth texture without a depth buffer");
  return false;
}

// The existing depth level a glCopyTexSubImage writes, or nullptr (no such level, or a colour one).
const Level* depth_level(Context* ctx, GLenum target, GLint level) {
  bool cube = false;
  const int face = face_of(target, cube);
  if (face < 0 || level < 0 || level >= level_limit(target)) return nullptr;
  const TextureObject* obj = ctx->bound_texture(object_target(target));
  if (!obj || !obj->faces[face][level] || !obj->faces[face][level]->depth) return nullptr;
  return &*obj->faces[face][level];
}

// A glCopyTexSubImage into a depth level: checked before the depth buffer is read, so that an
// invalid call never allocates for the rectangle.
bool depth_copy_ok(Context* ctx, const Level& lv, GLint xo, GLint yo, GLsizei w, GLsizei h) {
  if (xo < 0 || yo < 0 || static_cast<long long>(xo) + w > lv.image.width || static_cast<long long>(yo) + h > lv.image.height) {
    ctx->set_error(GL_INVALID_VALUE, "the region lies outside the level");
    return false;
  }
  return depth_source_ok(ctx);
}

// The framebuffer's depth values become a depth image: a glTexImage / glTexSubImage of
// DEPTH_COMPONENT, UNSIGNED_INT from a tight buffer (32-bit values in, the same values stored,
// then DEPTH_SCALE and DEPTH_BIAS as GL applies them to every copy).
template <class F>
void with_tight_unpack(Context* ctx, F&& f) {
  const PixelStore saved = ctx->c.unpack;
  ctx->c.unpack = PixelStore{};
  ctx->c.unpack.alignment = 1;
  f();
  ctx->c.unpack = saved;
}

// ---- parameters --------------------------------------------------------------------------------

void tex_parameter(Context* ctx, GLenum target, GLenum pname, const double* v, int n_given, bool int_form) {
  if (!is_texture_target(target))
    return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a texture target");
  TextureObject* obj = ctx->bound_texture(target);
  if (!obj) return;
  SamplerState& s = obj->sampler;
  const GLenum e = as_enum(v[0]);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: {
      Filter f;
      if (!from_gl(kFilters, e, f)) return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a minification filter");
      s.min_filter = f;
      break;
    }
    case GL_TEXTURE_MAG_FILTER: {
      if (e != GL_NEAREST && e != GL_LINEAR) return ctx->set_error(GL_INVALID_ENUM, "the magnification filter must be NEAREST or LINEAR");
      s.mag_filter = e == GL_NEAREST ? Filter::Nearest : Filter::Linear;
      break;
    }
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R: {
      Wrap w;
      if (!from_gl(kWraps, e, w)) return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a wrap mode");
      (pname == GL_TEXTURE_WRAP_S ? s.wrap_s : pname == GL_TEXTURE_WRAP_T ? s.wrap_t : s.wrap_r) = w;
      break;
    }
    case GL_TEXTURE_BORDER_COLOR:
      if (n_given < 4) return ctx->set_error(GL_INVALID_ENUM, "GL_TEXTURE_BORDER_COLOR needs the vector form");
      for (int i = 0; i < 4; ++i)
        obj->border_color[i] = int_form ? convert::color_from_signed(static_cast<std::int64_t>(v[i]), 32) : clamp01f(static_cast<float>(v[i]));
      break;
    case GL_TEXTURE_MIN_LOD: s.min_lod = static_cast<float>(v[0]); break;
    case GL_TEXTURE_MAX_LOD: s.max_lod = static_cast<float>(v[0]); break;
    case GL_TEXTURE_BASE_LEVEL:
      if (!(v[0] >= 0)) return ctx->set_error(GL_INVALID_VALUE, "negative base level");
      s.base_level = as_int_clamped(v[0], 0, 1000);
      break;
    case GL_TEXTURE_MAX_LEVEL:
      if (!(v[0] >= 0)) return ctx->set_error(GL_INVALID_VALUE, "negative max level");
      s.max_level = as_int_clamped(v[0], 0, 1000);
      break;
    case GL_TEXTURE_LOD_BIAS: s.lod_bias = static_cast<float>(v[0]); break;
    case GL_GENERATE_MIPMAP: obj->generate_mipmap = v[0] != 0; break;
    case GL_TEXTURE_PRIORITY: obj->priority = clamp01f(static_cast<float>(v[0])); break;
    case GL_DEPTH_TEXTURE_MODE:
      if (e == GL_LUMINANCE) s.depth_mode = DepthMode::Luminance;
      else if (e == GL_INTENSITY) s.depth_mode = DepthMode::Intensity;
      else if (e == GL_ALPHA) s.depth_mode = DepthMode::Alpha;
      else return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a depth texture mode (LUMINANCE, INTENSITY or ALPHA)");
      break;
    case GL_TEXTURE_COMPARE_MODE:
      if (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE)
        return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a texture compare mode (NONE or COMPARE_R_TO_TEXTURE)");
      s.compare = e == GL_COMPARE_R_TO_TEXTURE;
      break;
    case GL_TEXTURE_COMPARE_FUNC: {
      CompareFunc f;
      if (!from_gl(kCompareFuncs, e, f)) return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a texture compare function");
      s.compare_func = f;
      break;
    }
    default: return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a texture parameter");
  }
}

// ---- texture environment -----------------------------------------------------------------------

void tex_env(Context* ctx, GLenum target, GLenum pname, const double* v, int n_given, bool int_form) {
  UnitState& u = ctx->active();
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return ctx->set_error(GL_INVALID_ENUM, "TEXTURE_FILTER_CONTROL takes TEXTURE_LOD_BIAS only");
    u.lod_bias = static_cast<float>(v[0]);
    return;
  }
  if (target != GL_TEXTURE_ENV) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a texture environment target");
  TexEnv& env = u.env;
  const GLenum e = as_enum(v[0]);
  auto source = [&](int i, bool alpha) {
    Source s;
    if (!from_gl(kSources, e, s)) return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a combiner source");
    (alpha ? env.source_alpha : env.source_rgb)[static_cast<std::size_t>(i)] = s;
  };
  auto operand = [&](int i, bool alpha) {
    Operand o;
    if (!from_gl(kOperands, e, o)) return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a combiner operand");
    if (alpha && o != Operand::SrcAlpha && o != Operand::OneMinusSrcAlpha)
      return ctx->set_error(GL_INVALID_ENUM, "an alpha operand must be SRC_ALPHA or ONE_MINUS_SRC_ALPHA");
    (alpha ? env.operand_alpha : env.operand_rgb)[static_cast<std::size_t>(i)] = o;
  };
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: {
      TexEnvMode m;
      if (!from_gl(kTexEnvModes, e, m)) return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a texture environment mode");
      env.mode = m;
      return;
    }
    case GL_COMBINE_RGB: {
      CombineFunc f;
      if (!from_gl(kCombineFuncs, e, f)) return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a COMBINE_RGB function");
      env.combine_rgb = f;
      return;
    }
    case GL_COMBINE_ALPHA: {
      CombineFunc f;
      if (!from_gl(kCombineFuncs, e, f) || f >= CombineFunc::Dot3Rgb)
        return ctx->set_error(GL_INVALID_ENUM, token_name(e) + " is not a COMBINE_ALPHA function (no DOT3 for alpha)");
      env.combine_alpha = f;
      return;
    }
    case GL_SOURCE0_RGB: return source(0, false);
    case GL_SOURCE1_RGB: return source(1, false);
    case GL_SOURCE2_RGB: return source(2, false);
    case GL_SOURCE0_ALPHA: return source(0, true);
    case GL_SOURCE1_ALPHA: return source(1, true);
    case GL_SOURCE2_ALPHA: return source(2, true);
    case GL_OPERAND0_RGB: return operand(0, false);
    case GL_OPERAND1_RGB: return operand(1, false);
    case GL_OPERAND2_RGB: return operand(2, false);
    case GL_OPERAND0_ALPHA: return operand(0, true);
    case GL_OPERAND1_ALPHA: return operand(1, true);
    case GL_OPERAND2_ALPHA: return operand(2, true);
    case GL_RGB_SCALE: case GL_ALPHA_SCALE: {
      const double sc = v[0];
      if (sc != 1.0 && sc != 2.0 && sc != 4.0) return ctx->set_error(GL_INVALID_VALUE, "a scale must be 1.0, 2.0 or 4.0");
      (pname == GL_RGB_SCALE ? env.rgb_scale : env.alpha_scale) = static_cast<int>(sc);
      return;
    }
    case GL_TEXTURE_ENV_COLOR:
      if (n_given < 4) return ctx->set_error(GL_INVALID_ENUM, "GL_TEXTURE_ENV_COLOR needs the vector form");
      for (int i = 0; i < 4; ++i)
        u.env_color[i] = int_form ? convert::color_from_signed(static_cast<std::int64_t>(v[i]), 32) : clamp01f(static_cast<float>(v[i]));
      return;
    default: ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a texture environment parameter");
  }
}

// A queried value in the caller's type: an integer query rounds and saturates (GL 1.5 §6.1.2), so
// a huge float state (a LOD bias of 1e10) is INT_MAX, never an undefined conversion.
template <class T>
T out_value(double v) {
  if constexpr (std::is_same_v<T, GLint>) {
    if (!(v == v)) return 0;
    if (v >= 2147483647.0) return 2147483647;
    if (v <= -2147483648.0) return -2147483647 - 1;
    return static_cast<GLint>(std::llround(v));
  } else {
    return static_cast<T>(v);
  }
}

GLint env_int(const UnitState& u, GLenum pname, bool& ok) {
  const TexEnv& env = u.env;
  ok = true;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: return static_cast<GLint>(to_gl(kTexEnvModes, env.mode));
    case GL_COMBINE_RGB: return static_cast<GLint>(to_gl(kCombineFuncs, env.combine_rgb));
    case GL_COMBINE_ALPHA: return static_cast<GLint>(to_gl(kCombineFuncs, env.combine_alpha));
    case GL_SOURCE0_RGB: return static_cast<GLint>(to_gl(kSources, env.source_rgb[0]));
    case GL_SOURCE1_RGB: return static_cast<GLint>(to_gl(kSources, env.source_rgb[1]));
    case GL_SOURCE2_RGB: return static_cast<GLint>(to_gl(kSources, env.source_rgb[2]));
    case GL_SOURCE0_ALPHA: return static_cast<GLint>(to_gl(kSources, env.source_alpha[0]));
    case GL_SOURCE1_ALPHA: return static_cast<GLint>(to_gl(kSources, env.source_alpha[1]));
    case GL_SOURCE2_ALPHA: return static_cast<GLint>(to_gl(kSources, env.source_alpha[2]));
    case GL_OPERAND0_RGB: return static_cast<GLint>(to_gl(kOperands, env.operand_rgb[0]));
    case GL_OPERAND1_RGB: return static_cast<GLint>(to_gl(kOperands, env.operand_rgb[1]));
    case GL_OPERAND2_RGB: return static_cast<GLint>(to_gl(kOperands, env.operand_rgb[2]));
    case GL_OPERAND0_ALPHA: return static_cast<GLint>(to_gl(kOperands, env.operand_alpha[0]));
    case GL_OPERAND1_ALPHA: return static_cast<GLint>(to_gl(kOperands, env.operand_alpha[1]));
    case GL_OPERAND2_ALPHA: return static_cast<GLint>(to_gl(kOperands, env.operand_alpha[2]));
    case GL_RGB_SCALE: return env.rgb_scale;
    case GL_ALPHA_SCALE: return env.alpha_scale;
    default: ok = false; return 0;
  }
}

template <class T>
void get_tex_env(Context* ctx, GLenum target, GLenum pname, T* out) {
  const UnitState& u = ctx->active();
  if (target == GL_TEXTURE_FILTER_CONTROL && pname == GL_TEXTURE_LOD_BIAS) {
    *out = out_value<T>(u.lod_bias);
    return;
  }
  if (target != GL_TEXTURE_ENV) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a texture environment target");
  if (pname == GL_TEXTURE_ENV_COLOR) {
    for (int i = 0; i < 4; ++i) {
      if constexpr (std::is_same_v<T, GLint>)
        out[i] = static_cast<GLint>(std::llround(static_cast<double>(u.env_color[i]) * 2147483647.0));  // GL 1.5 §6.1.2 table
      else out[i] = u.env_color[i];
    }
    return;
  }
  bool ok = false;
  const GLint v = env_int(u, pname, ok);
  if (!ok) return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a texture environment parameter");
  *out = out_value<T>(v);
}

template <class T>
void get_tex_parameter(Context* ctx, GLenum target, GLenum pname, T* out) {
  if (!is_texture_target(target))
    return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a texture target");
  const TextureObject* obj = ctx->bound_texture(target);
  if (!obj) return;  // a binding whose object is gone (bindings revert to 0 on deletion)
  const SamplerState& s = obj->sampler;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: *out = out_value<T>(to_gl(kFilters, s.min_filter)); return;
    case GL_TEXTURE_MAG_FILTER: *out = out_value<T>(to_gl(kFilters, s.mag_filter)); return;
    case GL_TEXTURE_WRAP_S: *out = out_value<T>(to_gl(kWraps, s.wrap_s)); return;
    case GL_TEXTURE_WRAP_T: *out = out_value<T>(to_gl(kWraps, s.wrap_t)); return;
    case GL_TEXTURE_WRAP_R: *out = out_value<T>(to_gl(kWraps, s.wrap_r)); return;
    case GL_TEXTURE_BORDER_COLOR:
      for (int i = 0; i < 4; ++i) {
        if constexpr (std::is_same_v<T, GLint>) out[i] = static_cast<GLint>(std::llround(static_cast<double>(obj->border_color[i]) * 2147483647.0));
        else out[i] = obj->border_color[i];
      }
      return;
    case GL_TEXTURE_MIN_LOD: *out = out_value<T>(s.min_lod); return;
    case GL_TEXTURE_MAX_LOD: *out = out_value<T>(s.max_lod); return;
    case GL_TEXTURE_BASE_LEVEL: *out = out_value<T>(s.base_level); return;
    case GL_TEXTURE_MAX_LEVEL: *out = out_value<T>(s.max_level); return;
    case GL_TEXTURE_LOD_BIAS: *out = out_value<T>(s.lod_bias); return;
    case GL_GENERATE_MIPMAP: *out = out_value<T>(obj->generate_mipmap); return;
    case GL_TEXTURE_PRIORITY: *out = out_value<T>(obj->priority); return;
    case GL_TEXTURE_RESIDENT: *out = out_value<T>(GL_TRUE); return;
    case GL_DEPTH_TEXTURE_MODE:
      *out = out_value<T>(s.depth_mode == DepthMode::Intensity ? GL_INTENSITY : s.depth_mode == DepthMode::Alpha ? GL_ALPHA : GL_LUMINANCE);
      return;
    case GL_TEXTURE_COMPARE_MODE: *out = out_value<T>(s.compare ? GL_COMPARE_R_TO_TEXTURE : GL_NONE); return;
    case GL_TEXTURE_COMPARE_FUNC: *out = out_value<T>(to_gl(kCompareFuncs, s.compare_func)); return;
    default: ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a texture parameter");
  }
}

template <class T>
void get_tex_level_parameter(Context* ctx, GLenum target, GLint level, GLenum pname, T* out) {
  const bool proxy = is_proxy(target);
  bool cube = target == GL_PROXY_TEXTURE_CUBE_MAP;
  const int face = proxy ? 0 : face_of(target, cube);
  if (face < 0) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a texture image target");
  if (level < 0 || level >= level_limit(target)) return ctx->set_error(GL_INVALID_VALUE, "level out of range");
  const TextureObject* obj = proxy ? &proxy_object(ctx, target) : ctx->bound_texture(object_target(target));
  const Level* lv = obj && obj->faces[face][level] ? &*obj->faces[face][level] : nullptr;
  auto bits = [&](int which) -> int {  // which: 0 R, 1 G, 2 B, 3 A, 4 L, 5 I
    if (!lv || lv->depth) return 0;
    switch (lv->format) {
      case BaseFormat::Alpha: return which == 3 ? 8 : 0;
      case BaseFormat::Luminance: return which == 4 ? 8 : 0;
      case BaseFormat::LuminanceAlpha: return which == 4 || which == 3 ? 8 : 0;
      case BaseFormat::Intensity: return which == 5 ? 8 : 0;
      case BaseFormat::Rgb: return which <= 2 ? 8 : 0;
      case BaseFormat::Rgba: return which <= 3 ? 8 : 0;
    }
    return 0;
  };
  switch (pname) {
    case GL_TEXTURE_WIDTH: *out = out_value<T>(lv ? full_width(lv->image) : 0); return;
    case GL_TEXTURE_HEIGHT: *out = out_value<T>(lv ? full_height(lv->image) : 0); return;
    case GL_TEXTURE_DEPTH: *out = out_value<T>(lv ? full_depth(lv->image) : 0); return;
    case GL_TEXTURE_BORDER: *out = out_value<T>(lv ? border_of(lv->image) : 0); return;
    case GL_TEXTURE_INTERNAL_FORMAT: *out = out_value<T>(lv ? lv->internal_format : 1); return;
    case GL_TEXTURE_RED_SIZE: *out = out_value<T>(bits(0)); return;
    case GL_TEXTURE_GREEN_SIZE: *out = out_value<T>(bits(1)); return;
    case GL_TEXTURE_BLUE_SIZE: *out = out_value<T>(bits(2)); return;
    case GL_TEXTURE_ALPHA_SIZE: *out = out_value<T>(bits(3)); return;
    case GL_TEXTURE_LUMINANCE_SIZE: *out = out_value<T>(bits(4)); return;
    case GL_TEXTURE_INTENSITY_SIZE: *out = out_value<T>(bits(5)); return;
    case GL_TEXTURE_DEPTH_SIZE: *out = out_value<T>(lv && lv->depth ? 32 : 0); return;  // every depth format stores 32 bits
    case GL_TEXTURE_COMPRESSED: *out = 0; return;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE: return ctx->set_error(GL_INVALID_OPERATION, "the image is not compressed");
    default: ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a texture level parameter");
  }
}

void pixel_store(Context* ctx, GLenum pname, double v) {
  PixelStore* p = nullptr;
  GLenum base = pname;
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_PACK_ROW_LENGTH: case GL_PACK_SKIP_ROWS: case GL_PACK_SKIP_PIXELS:
    case GL_PACK_ALIGNMENT: case GL_PACK_IMAGE_HEIGHT: case GL_PACK_SKIP_IMAGES:
      p = &ctx->c.pack;
      break;
    case GL_UNPACK_SWAP_BYTES: case GL_UNPACK_LSB_FIRST: case GL_UNPACK_ROW_LENGTH: case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_PIXELS: case GL_UNPACK_ALIGNMENT: case GL_UNPACK_IMAGE_HEIGHT: case GL_UNPACK_SKIP_IMAGES:
      p = &ctx->c.unpack;
      break;
    default: return ctx->set_error(GL_INVALID_ENUM, token_name(pname) + " is not a pixel-store parameter");
  }
  const bool pack = p == &ctx->c.pack;
  auto is = [&](GLenum packname, GLenum unpackname) { return base == (pack ? packname : unpackname); };
  const long long i = std::isfinite(v) && std::fabs(v) < 1e18 ? std::llround(v) : -1;
  if (is(GL_PACK_SWAP_BYTES, GL_UNPACK_SWAP_BYTES)) p->swap_bytes = v != 0;
  else if (is(GL_PACK_LSB_FIRST, GL_UNPACK_LSB_FIRST)) p->lsb_first = v != 0;
  else if (is(GL_PACK_ALIGNMENT, GL_UNPACK_ALIGNMENT)) {
    if (i != 1 && i != 2 && i != 4 && i != 8) return ctx->set_error(GL_INVALID_VALUE, "alignment must be 1, 2, 4 or 8");
    p->alignment = static_cast<GLint>(i);
  } else {
    if (i < 0 || i > (1 << 30)) return ctx->set_error(GL_INVALID_VALUE, "a negative (or absurd) pixel-store value");
    const auto g = static_cast<GLint>(i);
    if (is(GL_PACK_ROW_LENGTH, GL_UNPACK_ROW_LENGTH)) p->row_length = g;
    else if (is(GL_PACK_SKIP_ROWS, GL_UNPACK_SKIP_ROWS)) p->skip_rows = g;
    else if (is(GL_PACK_SKIP_PIXELS, GL_UNPACK_SKIP_PIXELS)) p->skip_pixels = g;
    else if (is(GL_PACK_IMAGE_HEIGHT, GL_UNPACK_IMAGE_HEIGHT)) p->image_height = g;
    else p->skip_images = g;
  }
}

}  // namespace

std::vector<Rgba8> ffr::gl::read_rgba(Context* ctx, GLint x, GLint y, GLsizei w, GLsizei h) { return read_rect(ctx, x, y, w, h); }

extern "C" {

void glGenTextures(GLsizei n, GLuint* names) {
  FFR_ENTER_OUTSIDE(glGenTextures, n, names);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  for (GLsizei i = 0; i < n; ++i) {
    while (ctx->textures.count(ctx->next_texture_name) || ctx->next_texture_name == 0) ++ctx->next_texture_name;
    names[i] = ctx->next_texture_name;
    ctx->textures[names[i]];  // reserved; its target is fixed at the first bind
  }
}

void glDeleteTextures(GLsizei n, const GLuint* names) {
  FFR_ENTER_OUTSIDE(glDeleteTextures, n, names);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  for (GLsizei i = 0; i < n; ++i) {
    const GLuint t = names[i];
    if (t == 0 || !ctx->textures.erase(t)) continue;
    // A deleted texture that is bound reverts the binding to 0 (§3.8.12); a recorded draw keeps
    // the raster texture it holds.
    for (auto& u : ctx->s.units) {
      if (u.binding_1d == t) u.binding_1d = 0;
      if (u.binding_3d == t) u.binding_3d = 0;
      if (u.binding_2d == t) u.binding_2d = 0;
      if (u.binding_cube == t) u.binding_cube = 0;
    }
  }
}

void glBindTexture(GLenum target, GLuint name) {
  FFR_ENTER_OUTSIDE(glBindTexture, target, name);
  if (!is_texture_target(target)) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a texture target");
  if (name != 0) {
    TextureObject& t = ctx->textures[name];
    if (t.target == 0) {
      t.target = target;
      if (target == GL_TEXTURE_CUBE_MAP) t.sampler = SamplerState{};  // the same defaults
    } else if (t.target != target) {
      return ctx->set_error(GL_INVALID_OPERATION, "the texture was first bound to another target");
    }
  }
  UnitState& u = ctx->active();
  switch (target) {
    case GL_TEXTURE_1D: u.binding_1d = name; break;
    case GL_TEXTURE_2D: u.binding_2d = name; break;
    case GL_TEXTURE_3D: u.binding_3d = name; break;
    default: u.binding_cube = name; break;
  }
}

GLboolean glIsTexture(GLuint name) {
  FFR_ENTER_OUTSIDE_R(GL_FALSE, glIsTexture, name);
  if (name == 0) return GL_FALSE;
  auto it = ctx->textures.find(name);
  return it != ctx->textures.end() && it->second.target != 0 ? GL_TRUE : GL_FALSE;
}

GLboolean glAreTexturesResident(GLsizei n, const GLuint* names, GLboolean* residences) {
  FFR_ENTER_OUTSIDE_R(GL_FALSE, glAreTexturesResident, n, names, residences);
  if (n < 0) {
    ctx->set_error(GL_INVALID_VALUE, "negative count");
    return GL_FALSE;
  }
  for (GLsizei i = 0; i < n; ++i)
    if (names[i] == 0 || !ctx->textures.count(names[i])) {
      ctx->set_error(GL_INVALID_VALUE, "a name is not a texture");
      return GL_FALSE;
    }
  (void)residences;  // every texture is resident: GL then leaves residences unchanged
  return GL_TRUE;
}

void glPrioritizeTextures(GLsizei n, const GLuint* names, const GLclampf* priorities) {
  FFR_ENTER_OUTSIDE(glPrioritizeTextures, n, names, priorities);
  if (n < 0) return ctx->set_error(GL_INVALID_VALUE, "negative count");
  for (GLsizei i = 0; i < n; ++i) {
    auto it = ctx->textures.find(names[i]);
    if (names[i] != 0 && it != ctx->textures.end()) it->second.priority = clamp01f(priorities[i]);
  }
}

void glTexImage2D(GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h, GLint border, GLenum format, GLenum type,
                  const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glTexImage2D, target, level, internal_format, w, h, border, format, type, data);
  if (not_2d_image_target(target)) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a 2D or cube-face texture target");
  tex_image(ctx, target, level, internal_format, w, h, border, format, type, data);
}

void glTexSubImage2D(GLenum target, GLint level, GLint xo, GLint yo, GLsizei w, GLsizei h, GLenum format, GLenum type,
                     const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glTexSubImage2D, target, level, xo, yo, w, h, format, type, data);
  if (not_2d_image_target(target)) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a 2D or cube-face texture target");
  tex_sub_image(ctx, target, level, xo, yo, w, h, format, type, data);
}

void glCopyTexImage2D(GLenum target, GLint level, GLenum internal_format, GLint x, GLint y, GLsizei w, GLsizei h, GLint border) {
  FFR_ENTER_OUTSIDE(glCopyTexImage2D, target, level, internal_format, x, y, w, h, border);
  bool cube = false;
  if (face_of(target, cube) < 0 || not_2d_image_target(target)) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a 2D or cube-face texture target");
  BaseFormat bf;
  const bool depth = is_depth_format(static_cast<GLint>(internal_format));
  if ((!depth && !base_format_of(static_cast<GLint>(internal_format), bf)) || internal_format == 1 || internal_format == 2 || internal_format == 3 ||
      internal_format == 4)
    return ctx->set_error(GL_INVALID_ENUM, "internal format " + token_name(internal_format) + " is not a copy format");
  std::string why;
  if (const GLenum e = check_image(level, w, h, border, cube, false, why); e != GL_NO_ERROR) return ctx->set_error(e, why);
  if (depth && cube) return ctx->set_error(GL_INVALID_OPERATION, "a depth internal format for a cube map (GL 1.5: 1D and 2D textures only)");
  if (depth) {
    if (!depth_source_ok(ctx)) return;
    const auto depths = read_depth_rect(ctx, x, y, w, h);
    if (!depths) return;
    const std::vector<std::uint32_t>& z = *depths;
    return with_tight_unpack(ctx, [&] {
      tex_image(ctx, target, level, static_cast<GLint>(internal_format), w, h, border, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z.empty() ? nullptr : z.data());
    });
  }
  const std::vector<Rgba8> px = read_rect(ctx, x, y, w, h);
  // The copy is a glTexImage2D of the framebuffer's RGBA bytes.
  PixelStore saved = ctx->c.unpack;
  ctx->c.unpack = PixelStore{};
  ctx->c.unpack.alignment = 1;
  tex_image(ctx, target, level, static_cast<GLint>(internal_format), w, h, border, GL_RGBA, GL_UNSIGNED_BYTE,
            px.empty() ? nullptr : px.data());
  ctx->c.unpack = saved;
}

void glCopyTexSubImage2D(GLenum target, GLint level, GLint xo, GLint yo, GLint x, GLint y, GLsizei w, GLsizei h) {
  FFR_ENTER_OUTSIDE(glCopyTexSubImage2D, target, level, xo, yo, x, y, w, h);
  if (not_2d_image_target(target)) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a 2D or cube-face texture target");
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative size");
  if (const Level* lv = depth_level(ctx, target, level)) {
    if (!depth_copy_ok(ctx, *lv, xo, yo, w, h)) return;
    const auto depths = read_depth_rect(ctx, x, y, w, h);
    if (!depths) return;
    const std::vector<std::uint32_t>& z = *depths;
    return with_tight_unpack(ctx, [&] { tex_sub_image(ctx, target, level, xo, yo, w, h, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z.empty() ? nullptr : z.data()); });
  }
  const std::vector<Rgba8> px = read_rect(ctx, x, y, w, h);
  PixelStore saved = ctx->c.unpack;
  ctx->c.unpack = PixelStore{};
  ctx->c.unpack.alignment = 1;
  tex_sub_image(ctx, target, level, xo, yo, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.empty() ? nullptr : px.data());
  ctx->c.unpack = saved;
}

// 1D textures (GL 1.5 §3.8.1): the 2D paths with height 1 (raster samples them at t = 1/2).
void glTexImage1D(GLenum target, GLint level, GLint internal_format, GLsizei w, GLint border, GLenum format, GLenum type,
                  const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glTexImage1D, target, level, internal_format, w, border, format, type, data);
  if (target != GL_TEXTURE_1D && target != GL_PROXY_TEXTURE_1D) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a 1D texture target");
  tex_image(ctx, target, level, internal_format, w, 1, border, format, type, data);
}

void glTexSubImage1D(GLenum target, GLint level, GLint xo, GLsizei w, GLenum format, GLenum type, const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glTexSubImage1D, target, level, xo, w, format, type, data);
  if (target != GL_TEXTURE_1D) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not GL_TEXTURE_1D");
  tex_sub_image(ctx, target, level, xo, 0, w, 1, format, type, data);
}

void glCopyTexImage1D(GLenum target, GLint level, GLenum internal_format, GLint x, GLint y, GLsizei w, GLint border) {
  FFR_ENTER_OUTSIDE(glCopyTexImage1D, target, level, internal_format, x, y, w, border);
  if (target != GL_TEXTURE_1D) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not GL_TEXTURE_1D");
  BaseFormat bf;
  const bool depth = is_depth_format(static_cast<GLint>(internal_format));
  if ((!depth && !base_format_of(static_cast<GLint>(internal_format), bf)) || internal_format == 1 || internal_format == 2 || internal_format == 3 ||
      internal_format == 4)
    return ctx->set_error(GL_INVALID_ENUM, "internal format " + token_name(internal_format) + " is not a copy format");
  std::string why;
  if (const GLenum e = check_image(level, w, 1, border, false, true, why); e != GL_NO_ERROR) return ctx->set_error(e, why);
  if (depth) {
    if (!depth_source_ok(ctx)) return;
    const auto depths = read_depth_rect(ctx, x, y, w, 1);
    if (!depths) return;
    const std::vector<std::uint32_t>& z = *depths;
    return with_tight_unpack(ctx, [&] {
      tex_image(ctx, target, level, static_cast<GLint>(internal_format), w, 1, border, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z.empty() ? nullptr : z.data());
    });
  }
  const std::vector<Rgba8> px = read_rect(ctx, x, y, w, 1);
  PixelStore saved = ctx->c.unpack;
  ctx->c.unpack = PixelStore{};
  ctx->c.unpack.alignment = 1;
  tex_image(ctx, target, level, static_cast<GLint>(internal_format), w, 1, border, GL_RGBA, GL_UNSIGNED_BYTE, px.empty() ? nullptr : px.data());
  ctx->c.unpack = saved;
}

void glCopyTexSubImage1D(GLenum target, GLint level, GLint xo, GLint x, GLint y, GLsizei w) {
  FFR_ENTER_OUTSIDE(glCopyTexSubImage1D, target, level, xo, x, y, w);
  if (target != GL_TEXTURE_1D) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not GL_TEXTURE_1D");
  if (w < 0) return ctx->set_error(GL_INVALID_VALUE, "negative size");
  if (const Level* lv = depth_level(ctx, target, level)) {
    if (!depth_copy_ok(ctx, *lv, xo, 0, w, 1)) return;
    const auto depths = read_depth_rect(ctx, x, y, w, 1);
    if (!depths) return;
    const std::vector<std::uint32_t>& z = *depths;
    return with_tight_unpack(ctx, [&] { tex_sub_image(ctx, target, level, xo, 0, w, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z.empty() ? nullptr : z.data()); });
  }
  const std::vector<Rgba8> px = read_rect(ctx, x, y, w, 1);
  PixelStore saved = ctx->c.unpack;
  ctx->c.unpack = PixelStore{};
  ctx->c.unpack.alignment = 1;
  tex_sub_image(ctx, target, level, xo, 0, w, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.empty() ? nullptr : px.data());
  ctx->c.unpack = saved;
}

// 3D textures (GL 1.5 §3.8.1, §3.8.2): levels of width × height × depth; raster samples them in
// s, t and r.
void glTexImage3D(GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h, GLsizei d, GLint border, GLenum format,
                  GLenum type, const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glTexImage3D, target, level, internal_format, w, h, d, border, format, type, data);
  tex_image_3d(ctx, target, level, internal_format, w, h, d, border, format, type, data);
}

// EXT_texture3D's name for it takes the internal format as a GLenum, so the generated aliases
// (which forward only names with their core function's parameters) do not cover it.
void glTexImage3DEXT(GLenum target, GLint level, GLenum internal_format, GLsizei w, GLsizei h, GLsizei d, GLint border, GLenum format,
                     GLenum type, const GLvoid* data) {
  glTexImage3D(target, level, static_cast<GLint>(internal_format), w, h, d, border, format, type, data);
}

void glTexSubImage3D(GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLsizei w, GLsizei h, GLsizei d, GLenum format, GLenum type,
                     const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glTexSubImage3D, target, level, xo, yo, zo, w, h, d, format, type, data);
  if (target != GL_TEXTURE_3D) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not GL_TEXTURE_3D");
  tex_sub_image_3d(ctx, level, xo, yo, zo, w, h, d, format, type, data);
}

// The framebuffer rectangle becomes the w × h region at (xo, yo) of slice zo.
void glCopyTexSubImage3D(GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLint x, GLint y, GLsizei w, GLsizei h) {
  FFR_ENTER_OUTSIDE(glCopyTexSubImage3D, target, level, xo, yo, zo, x, y, w, h);
  if (target != GL_TEXTURE_3D) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not GL_TEXTURE_3D");
  if (w < 0 || h < 0) return ctx->set_error(GL_INVALID_VALUE, "negative size");
  // Checked before the read, so that an invalid call never reads (or allocates for) the buffer.
  if (!sub_volume_level(ctx, level, xo, yo, zo, w, h, 1)) return;
  const std::vector<Rgba8> px = read_rect(ctx, x, y, w, h);
  PixelStore saved = ctx->c.unpack;
  ctx->c.unpack = PixelStore{};
  ctx->c.unpack.alignment = 1;
  tex_sub_image_3d(ctx, level, xo, yo, zo, w, h, 1, GL_RGBA, GL_UNSIGNED_BYTE, px.empty() ? nullptr : px.data());
  ctx->c.unpack = saved;
}

void glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* out) {
  FFR_ENTER_OUTSIDE(glGetTexImage, target, level, format, type, out);
  bool cube = false;
  const int face = face_of(target, cube);
  if (face < 0) return ctx->set_error(GL_INVALID_ENUM, token_name(target) + " is not a texture image target");
  if (level < 0 || level >= level_limit(target)) return ctx->set_error(GL_INVALID_VALUE, "level out of range");
  pixels::Format pf{};
  pixels::Type pt{};
  if (format == GL_DEPTH_COMPONENT) {
    if (!tex_transfer_ok(ctx, format, type)) return;
    pixel_type(type, pt);
  } else if (!color_transfer(ctx, format, type, pf, pt)) {
    return;
  }
  const TextureObject* obj = ctx->bound_texture(object_target(target));
  if (!obj || !obj->faces[face][level]) return;
  const Level& lv = *obj->faces[face][level];
  // GL 1.5 §6.1.4 (ARB_depth_texture): a depth image is read as DEPTH_COMPONENT only, and only a
  // depth image is.
  if (!depth_match(ctx, lv.depth, format) || !out) return;
  if (lv.depth) {
    const std::vector<std::uint32_t> d = lv.image.depth_with_border();
    return pixels::pack_depth(pt, full_width(lv.image), full_height(lv.image), d.data(), store_of(ctx->c.pack), out);
  }
  // GL 1.5 §6.1.4: the image's components as R, G, B, A with L in R (not R + G + B), the border
  // included.
  std::vector<Rgba8> px = lv.image.with_border();
  for (Rgba8& p : px) {
    switch (lv.format) {
      case BaseFormat::Alpha: p = {0, 0, 0, p.a}; break;
      case BaseFormat::Luminance: p = {p.r, 0, 0, 255}; break;
      case BaseFormat::LuminanceAlpha: p = {p.r, 0, 0, p.a}; break;
      case BaseFormat::Intensity: p = {p.r, 0, 0, p.r}; break;
      default: break;
    }
  }
  if (pf == pixels::Format::Luminance || pf == pixels::Format::LuminanceAlpha)
    for (Rgba8& p : px) p.g = p.b = 0;  // so that the pack's R + G + B is R
  const int fw = full_width(lv.image), fh = full_height(lv.image), fd = full_depth(lv.image);
  const pixels::Store st = store_of(ctx->c.pack);
  if (target != GL_TEXTURE_3D) return pixels::pack(pf, pt, fw, fh, px.data(), st, out);
  // A 3D image packs image after image under PACK_IMAGE_HEIGHT and PACK_SKIP_IMAGES.
  const auto stride = pixels::image_stride(pf, pt, fw, fh, st);
  if (!stride) return ctx->set_error(GL_INVALID_OPERATION, "the image does not fit in an address space under this pixel store");
  const std::size_t slice = static_cast<std::size_t>(fw) * static_cast<std::size_t>(fh);
  for (int k = 0; k < fd; ++k)
    pixels::pack(pf, pt, fw, fh, px.data() + static_cast<std::size_t>(k) * slice, st,
                 static_cast<std::uint8_t*>(out) + (static_cast<std::size_t>(st.skip_images) + static_cast<std::size_t>(k)) * *stride);
}

void glTexParameterf(GLenum t, GLenum p, GLfloat v) {
  FFR_ENTER_OUTSIDE(glTexParameterf, t, p, v);
  const double d[4] = {v, 0, 0, 0};
  tex_parameter(ctx, t, p, d, 1, false);
}
void glTexParameteri(GLenum t, GLenum p, GLint v) {
  FFR_ENTER_OUTSIDE(glTexParameteri, t, p, v);
  const double d[4] = {static_cast<double>(v), 0, 0, 0};
  tex_parameter(ctx, t, p, d, 1, true);
}
void glTexParameterfv(GLenum t, GLenum p, const GLfloat* v) {
  FFR_ENTER_OUTSIDE(glTexParameterfv, t, p, v);
  const int n = p == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
  double d[4] = {};
  for (int i = 0; i < n; ++i) d[i] = v[i];
  tex_parameter(ctx, t, p, d, n, false);
}
void glTexParameteriv(GLenum t, GLenum p, const GLint* v) {
  FFR_ENTER_OUTSIDE(glTexParameteriv, t, p, v);
  const int n = p == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
  double d[4] = {};
  for (int i = 0; i < n; ++i) d[i] = v[i];
  tex_parameter(ctx, t, p, d, n, true);
}
void glGetTexParameterfv(GLenum t, GLenum p, GLfloat* v) {
  FFR_ENTER_OUTSIDE(glGetTexParameterfv, t, p, v);
  get_tex_parameter(ctx, t, p, v);
}
void glGetTexParameteriv(GLenum t, GLenum p, GLint* v) {
  FFR_ENTER_OUTSIDE(glGetTexParameteriv, t, p, v);
  get_tex_parameter(ctx, t, p, v);
}
void glGetTexLevelParameterfv(GLenum t, GLint l, GLenum p, GLfloat* v) {
  FFR_ENTER_OUTSIDE(glGetTexLevelParameterfv, t, l, p, v);
  get_tex_level_parameter(ctx, t, l, p, v);
}
void glGetTexLevelParameteriv(GLenum t, GLint l, GLenum p, GLint* v) {
  FFR_ENTER_OUTSIDE(glGetTexLevelParameteriv, t, l, p, v);
  get_tex_level_parameter(ctx, t, l, p, v);
}

void glTexEnvf(GLenum t, GLenum p, GLfloat v) {
  FFR_ENTER_OUTSIDE(glTexEnvf, t, p, v);
  const double d[4] = {v, 0, 0, 0};
  tex_env(ctx, t, p, d, 1, false);
}
void glTexEnvi(GLenum t, GLenum p, GLint v) {
  FFR_ENTER_OUTSIDE(glTexEnvi, t, p, v);
  const double d[4] = {static_cast<double>(v), 0, 0, 0};
  tex_env(ctx, t, p, d, 1, true);
}
void glTexEnvfv(GLenum t, GLenum p, const GLfloat* v) {
  FFR_ENTER_OUTSIDE(glTexEnvfv, t, p, v);
  const int n = p == GL_TEXTURE_ENV_COLOR ? 4 : 1;
  double d[4] = {};
  for (int i = 0; i < n; ++i) d[i] = v[i];
  tex_env(ctx, t, p, d, n, false);
}
void glTexEnviv(GLenum t, GLenum p, const GLint* v) {
  FFR_ENTER_OUTSIDE(glTexEnviv, t, p, v);
  const int n = p == GL_TEXTURE_ENV_COLOR ? 4 : 1;
  double d[4] = {};
  for (int i = 0; i < n; ++i) d[i] = v[i];
  tex_env(ctx, t, p, d, n, true);
}
void glGetTexEnvfv(GLenum t, GLenum p, GLfloat* v) {
  FFR_ENTER_OUTSIDE(glGetTexEnvfv, t, p, v);
  get_tex_env(ctx, t, p, v);
}
void glGetTexEnviv(GLenum t, GLenum p, GLint* v) {
  FFR_ENTER_OUTSIDE(glGetTexEnviv, t, p, v);
  get_tex_env(ctx, t, p, v);
}

void glActiveTexture(GLenum texture) {
  FFR_ENTER_OUTSIDE(glActiveTexture, texture);
  if (texture < GL_TEXTURE0 || texture >= GL_TEXTURE0 + kUnits)
    return ctx->set_error(GL_INVALID_ENUM, token_name(texture) + " is not GL_TEXTUREi for i < 8");
  ctx->s.active_unit = static_cast<GLint>(texture - GL_TEXTURE0);
}

void glPixelStorei(GLenum p, GLint v) {
  FFR_ENTER_OUTSIDE(glPixelStorei, p, v);
  pixel_store(ctx, p, v);
}
void glPixelStoref(GLenum p, GLfloat v) {
  FFR_ENTER_OUTSIDE(glPixelStoref, p, v);
  pixel_store(ctx, p, v);
}

void glCompressedTexImage2D(GLenum target, GLint level, GLenum internal_format, GLsizei w, GLsizei h, GLint border, GLsizei size,
                            const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glCompressedTexImage2D, target, level, internal_format, w, h, border, size, data);
  ctx->set_error(GL_INVALID_ENUM, token_name(internal_format) + ": ffraster has no specific compressed formats (GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0)");
}
void glCompressedTexImage1D(GLenum target, GLint level, GLenum internal_format, GLsizei w, GLint border, GLsizei size, const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glCompressedTexImage1D, target, level, internal_format, w, border, size, data);
  ctx->set_error(GL_INVALID_ENUM, token_name(internal_format) + ": ffraster has no specific compressed formats");
}
void glCompressedTexImage3D(GLenum target, GLint level, GLenum internal_format, GLsizei w, GLsizei h, GLsizei d, GLint border, GLsizei size,
                            const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glCompressedTexImage3D, target, level, internal_format, w, h, d, border, size, data);
  ctx->set_error(GL_INVALID_ENUM, token_name(internal_format) + ": ffraster has no specific compressed formats");
}
void glCompressedTexSubImage2D(GLenum target, GLint level, GLint xo, GLint yo, GLsizei w, GLsizei h, GLenum format, GLsizei size,
                               const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glCompressedTexSubImage2D, target, level, xo, yo, w, h, format, size, data);
  ctx->set_error(GL_INVALID_ENUM, token_name(format) + ": ffraster has no specific compressed formats");
}
void glCompressedTexSubImage1D(GLenum target, GLint level, GLint xo, GLsizei w, GLenum format, GLsizei size, const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glCompressedTexSubImage1D, target, level, xo, w, format, size, data);
  ctx->set_error(GL_INVALID_ENUM, token_name(format) + ": ffraster has no specific compressed formats");
}
void glCompressedTexSubImage3D(GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLsizei w, GLsizei h, GLsizei d, GLenum format,
                               GLsizei size, const GLvoid* data) {
  FFR_ENTER_OUTSIDE(glCompressedTexSubImage3D, target, level, xo, yo, zo, w, h, d, format, size, data);
  ctx->set_error(GL_INVALID_ENUM, token_name(format) + ": ffraster has no specific compressed formats");
}
void glGetCompressedTexImage(GLenum target, GLint level, GLvoid* data) {
  FFR_ENTER_OUTSIDE(glGetCompressedTexImage, target, level, data);
  ctx->set_error(GL_INVALID_OPERATION, "the texture image is not compressed");
}

}  // extern "C"
