// scenes/image_io.h — images as files: reading textures and writing output PNGs, and the
// conversions between file order and GL order.
// In: image files (PNG, JPEG, TIFF, EXR, ...), raster's Framebuffer/TexImage.
// Out: Image (8 bits per channel, TOP ROW FIRST as in the file), TexImage (row 0 = t = 0, the
// bottom: GL 1.5 §3.8.1 unpacks rows bottom-up), and PNG files written atomically.
// PNG, the format of every output and nearly every texture, is read and written with libpng in
// the process; the other formats are read through OpenImageIO in a module loaded on the first
// such read (scenes/oiio_module.h), so that a program that only renders never loads OIIO.
// Pixel values pass through unchanged: no colour-space conversion, no gamma, alpha unassociated.
// Implemented in four parts, one concern each: image_guards.cpp (sizes against the limits and
// the pre-decode structure checks), image_png.cpp (libpng), image_io.cpp (the reader chosen by
// extension, the module's formats, the atomic write) and image_rows.cpp (the conversions
// between file order and GL order).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "combiners/state.h"
#include "raster/draw.h"
#include "raster/texture.h"
#include "scenes/image.h"

namespace ffr {

// Size limits checked BEFORE anything is allocated. The default, 16384 x 16384 (the largest
// texture of mainstream GL hardware; 1 GiB as RGBA8), can be raised per call.
struct ImageLimits {
  ImageLimits() = default;
  ImageLimits(int max_width_, int max_height_) : max_width(max_width_), max_height(max_height_) {}
  int max_width = 16384;
  int max_height = 16384;
  std::int64_t max_pixels = std::int64_t{16384} * 16384;  // width x height
  std::string raise_hint;  // appended to a size error in parentheses ("raise it with --limit ...")
  friend bool operator==(const ImageLimits&, const ImageLimits&) = default;
};

// Throws SceneError(file, where, ...) unless 1 <= width <= max_width, 1 <= height <= max_height
// and width x height <= max_pixels
// (64-bit arguments so that absurd requests such as 1e8 x 1e8 are reported, not wrapped).
void check_image_size(std::int64_t width, std::int64_t height, const ImageLimits& limits,
                      const std::string& file = {}, const std::string& where = {});

// A zero-filled image; throws SceneError on sizes outside limits or channels outside 1..4.
Image make_image(int width, int height, int channels, const ImageLimits& limits = {});

// Reads the first subimage of a file as 8 bits per channel, channels as stored (1..4; more is an
// error). The file name's extension chooses the reader, and only that reader is tried: a file it
// refuses is an error, not a guess at another format. Formats: png (libpng), and through the
// OpenImageIO module jpg/jpeg, tif/tiff, exr, tga, bmp, ppm/pgm/pbm/pnm, hdr (those whose size is
// known before their reader allocates pixels). PNG decodes as OpenImageIO 2.4 decoded it:
// palette to RGB, grey of 1, 2 or 4 bits to 8, a tRNS chunk to an alpha channel, 16-bit samples
// v to round(v / 257). Integer data of other depths and float data are converted by OIIO
// (clamped to [0,1], scaled by 255 and rounded); nothing else changes. Throws SceneError naming
// the file for a missing, unreadable, truncated or corrupt file, one that is not a regular file
// (a FIFO or a device: a decoder would block or read forever), a volume image, too many
// channels, a size over the limits (checked from the header, before the pixels are allocated),
// or a format other than PNG when the OpenImageIO module cannot be loaded.
Image read_image(const std::string& path, const ImageLimits& limits = {});

// The same from bytes in memory (for fuzzing and tests). The format comes from the extension of
// name_for_errors ("x.png"), which also names the data in errors.
Image read_image_memory(std::span<const std::uint8_t> bytes, const std::string& name_for_errors,
                        const ImageLimits& limits = {});

// Encodes img (1..4 channels, written with that channel count) as an 8-bit PNG in memory with
// libpng, alpha unassociated, no gamma or colour chunk, not interlaced (image_png.cpp says which
// zlib level and filters). Throws SceneError on an empty or inconsistent image.
std::vector<std::uint8_t> encode_png(const Image& img);

// Writes img as an 8-bit PNG ATOMICALLY: the bytes go to a new temporary file in the same folder
// (".<name>.XXXXXX.tmp", created exclusively), are flushed with fsync, and the file is renamed over
// path only when complete. On any failure the temporary file is removed, an existing file at path
// is left untouched, and SceneError(path, "", reason) is thrown. The new file gets mode 0666 & ~umask.
void write_png(const std::string& path, const Image& img);

// The same atomic write for any bytes (write_png's second half; quality.json uses it).
void write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes);

// Framebuffer (row 0 = bottom) -> RGBA Image (row 0 = top): the bytes as they are, rows flipped.
Image image_from_framebuffer(const Framebuffer& fb);

// TexImage (row 0 = t = 0) -> RGBA Image (row 0 = top), texel components as stored.
Image image_from_teximage(const TexImage& tex);

// Which file channels feed a base format (the file's channels in order):
//   rgba            4 channels -> R,G,B,A;  3 channels -> R,G,B and A = 255 (GL's RGB upload)
//   rgb             3 or 4 channels -> the first three
//   luminance       any -> the first channel
//   intensity       any -> the first channel
//   luminance_alpha 2 -> (L, A);  4 -> (first, alpha = last)
//   alpha           1 -> that channel;  2 or 4 -> the last (alpha) channel
// Returns "" when the channel count fits, else a sentence saying why not (for a located
// SceneError, e.g. "format alpha needs an alpha channel or a single channel; the image has 3").
std::string channel_fit_error(int channels, BaseFormat format);

// Image (top row first) -> TexImage (row 0 = bottom, t = 0), rows flipped, each texel filled as
// GL's texture environment sees it (table 3.21, components at their GL places):
// alpha (0,0,0,A); luminance (L,L,L,255); luminance_alpha (L,L,L,A); intensity (I,I,I,I);
// rgb (R,G,B,255); rgba (R,G,B,A). Throws std::invalid_argument with channel_fit_error's text
// when the channels do not fit (the caller knows the file and place for a SceneError).
TexImage to_teximage(const Image& img, BaseFormat format);

}  // namespace ffr
