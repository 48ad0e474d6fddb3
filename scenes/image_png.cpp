// scenes/image_png.cpp — PNG with libpng, in the process (scenes/image_io.h): decode_png() for
// read_image's PNG files, encode_png() for every output.
// Decoding gives the bytes OpenImageIO 2.4's PNG reader gave with oiio:UnassociatedAlpha and an
// 8-bit read, by asking libpng for the same and nothing more: png_set_expand (palette to RGB,
// grey of 1, 2 or 4 bits to 8, a tRNS chunk to an alpha channel), no gamma or colour handling,
// alpha as stored; then 16-bit samples rounded to 8 bits as OIIO's conversion through float
// rounds them, v -> round(v / 257) = (v + 128) / 257 (tests/scenes_png_test.cpp compares both
// decoders on every colour type, depth and interlacing, and on all 65 536 16-bit values).
// In: PNG bytes through a ReadFn; an Image. Out: an Image; PNG bytes.
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenes/error.h"
#include "scenes/image_io.h"
#include "scenes/image_io_internal.h"

namespace ffr {

namespace {

// libpng reports an error by calling the error handler, which must not return: it keeps the
// message and longjmps to the setjmp of the step in progress. Every step below (read_header,
// read_rows, write_rows) is a function with only C calls and plain data between its setjmp and
// its return, so a jump skips no destructor; C++ objects live in the callers, outside.
// Warnings are dropped, as OIIO 2.4's handler dropped them; nothing reaches stderr (libpng's
// default handlers print there).
struct Context {
  const image_detail::ReadFn* read = nullptr;  // decoding
  std::vector<std::uint8_t>* out = nullptr;    // encoding
  char message[256] = "unknown libpng error";  // libpng's messages are short; longer ones are cut
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* ctx = static_cast<Context*>(png_get_error_ptr(png));
  std::snprintf(ctx->message, sizeof ctx->message, "%s", message ? message : "unknown libpng error");
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

void on_read(png_structp png, png_bytep data, std::size_t n) {
  auto* ctx = static_cast<Context*>(png_get_io_ptr(png));
  if ((*ctx->read)(data, n) != n) png_error(png, "Read error: the data ends early");
}

bool append(std::vector<std::uint8_t>& out, const std::uint8_t* p, std::size_t n) noexcept {
  try {
    out.insert(out.end(), p, p + n);
    return true;
  } catch (...) {
    return false;
  }
}

void on_write(png_structp png, png_bytep data, std::size_t n) {
  auto* ctx = static_cast<Context*>(png_get_io_ptr(png));
  if (!append(*ctx->out, data, n)) png_error(png, "out of memory");
}

void on_flush(png_structp) {}

// The image as libpng delivers it after the transforms.
struct Header {
  png_uint_32 width = 0, height = 0;
  int channels = 0, bit_depth = 0;
  bool interlaced = false;
  std::size_t row_bytes = 0;
};

bool read_header(png_structp png, png_infop info, Header* h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_set_expand(png);
  h->interlaced = png_get_interlace_type(png, info) != PNG_INTERLACE_NONE;
  if (h->interlaced) png_set_interlace_handling(png);
  png_read_update_info(png, info);
  h->width = png_get_image_width(png, info);
  h->height = png_get_image_height(png, info);
  h->channels = png_get_channels(png, info);
  h->bit_depth = png_get_bit_depth(png, info);
  h->row_bytes = png_get_rowbytes(png, info);
  return true;
}

// An interlaced image is read whole and to its end, a progressive one row by row up to its last
// row, without png_read_end: what OIIO 2.4 read, so that what lies after the image data (which
// the guards have checked) is refused or not as it was.
bool read_rows(png_structp png, png_bytepp rows, png_uint_32 height, bool interlaced) {
  if (setjmp(png_jmpbuf(png))) return false;
  if (interlaced) {
    png_read_image(png, rows);
    png_read_end(png, nullptr);
  } else {
    for (png_uint_32 y = 0; y < height; ++y) png_read_row(png, rows[y], nullptr);
  }
  return true;
}

class ReadStruct {
 public:
  explicit ReadStruct(Context& ctx) {
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, on_error, on_warning);
    if (png_) info_ = png_create_info_struct(png_);
  }
  ReadStruct(const ReadStruct&) = delete;
  ReadStruct& operator=(const ReadStruct&) = delete;
  ~ReadStruct() { png_destroy_read_struct(&png_, info_ ? &info_ : nullptr, nullptr); }
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

// The encoder: zlib level 6 (zlib's default) with the default strategy, and libpng's adaptive
// row filters (each row gets the filter that minimises the sum of its bytes' magnitudes), the
// settings OpenImageIO 2.4 wrote with: the image data is byte for byte what ffraster wrote
// before, only OIIO's oFFs chunk (offset 0, 0) is gone. Lower levels encode faster and larger
// (bench/LOG.md); an output is written once and read many times. Not interlaced; no chunk but
// IHDR, IDAT and IEND (no gamma, colour or text).
constexpr int kZlibLevel = 6;
constexpr int kFilters = PNG_ALL_FILTERS;

bool write_rows(png_structp png, png_infop info, const Image* img, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  static constexpr int kColourType[4] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
  png_set_IHDR(png, info, static_cast<png_uint_32>(img->width), static_cast<png_uint_32>(img->height), 8, kColourType[img->channels - 1],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, kZlibLevel);
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, kFilters);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

class WriteStruct {
 public:
  explicit WriteStruct(Context& ctx) {
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, on_error, on_warning);
    if (png_) info_ = png_create_info_struct(png_);
  }
  WriteStruct(const WriteStruct&) = delete;
  WriteStruct& operator=(const WriteStruct&) = delete;
  ~WriteStruct() { png_destroy_write_struct(&png_, info_ ? &info_ : nullptr); }
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

}  // namespace

namespace image_detail {

Image decode_png(const ReadFn& read, const std::string& name, const ImageLimits& limits) {
  // The messages say what OIIO's said, so that a refusal reads the same.
  const std::string refused = "not a readable image (the png reader refuses it: truncated, corrupt or another format): ";
  std::uint8_t signature[8];
  if (read(signature, 8) != 8 || png_sig_cmp(signature, 0, 8) != 0) throw SceneError(name, "", refused + "Not a PNG file");

  Context ctx;
  ctx.read = &read;
  ReadStruct rs(ctx);
  if (!rs.png() || !rs.info()) throw std::bad_alloc();
  png_set_read_fn(rs.png(), &ctx, on_read);
  png_set_sig_bytes(rs.png(), 8);
  Header h;
  if (!read_header(rs.png(), rs.info(), &h)) throw SceneError(name, "", refused + "PNG read error: " + ctx.message);
  check_image_size(h.width, h.height, limits, name);
  const int bytes_per_sample = h.bit_depth == 16 ? 2 : 1;
  if (h.channels < 1 || h.channels > 4 || (h.bit_depth != 8 && h.bit_depth != 16) ||
      h.row_bytes != static_cast<std::size_t>(h.width) * h.channels * bytes_per_sample)
    throw SceneError(name, "",
                     refused + "libpng delivers " + std::to_string(h.channels) + " channels of " + std::to_string(h.bit_depth) + " bits");

  Image img;
  img.width = static_cast<int>(h.width);
  img.height = static_cast<int>(h.height);
  img.channels = h.channels;
  img.data.resize(static_cast<std::size_t>(img.width) * img.height * img.channels);
  std::vector<std::uint8_t> wide;  // 16-bit samples, big-endian as stored
  if (bytes_per_sample == 2) wide.resize(img.data.size() * 2);
  std::uint8_t* const base = bytes_per_sample == 2 ? wide.data() : img.data.data();
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = base + static_cast<std::size_t>(y) * h.row_bytes;
  if (!read_rows(rs.png(), rows.data(), h.height, h.interlaced))
    throw SceneError(name, "", "cannot decode the image (truncated or corrupt?): PNG read error: " + std::string(ctx.message));
  if (bytes_per_sample == 2)
    for (std::size_t i = 0; i < img.data.size(); ++i) {
      const unsigned v = (unsigned{wide[2 * i]} << 8) | wide[2 * i + 1];
      img.data[i] = static_cast<std::uint8_t>((v + 128) / 257);
    }
  return img;
}

}  // namespace image_detail

std::vector<std::uint8_t> encode_png(const Image& img) {
  if (img.width < 1 || img.height < 1 || img.channels < 1 || img.channels > 4 ||
      img.data.size() != static_cast<std::size_t>(img.width) * img.height * img.channels)
    throw SceneError("", "",
                     "cannot encode an empty or inconsistent image (" + std::to_string(img.width) + "x" + std::to_string(img.height) + "x" +
                         std::to_string(img.channels) + ", " + std::to_string(img.data.size()) + " bytes)");
  std::vector<std::uint8_t> bytes;
  Context ctx;
  ctx.out = &bytes;
  WriteStruct ws(ctx);
  if (!ws.png() || !ws.info()) throw std::bad_alloc();
  png_set_write_fn(ws.png(), &ctx, on_write, on_flush);
  // libpng only reads the rows; its API takes them as non-const.
  std::vector<png_bytep> rows(static_cast<std::size_t>(img.height));
  const std::size_t row_bytes = static_cast<std::size_t>(img.width) * img.channels;
  for (int y = 0; y < img.height; ++y) rows[y] = const_cast<png_bytep>(img.data.data() + y * row_bytes);
  if (!write_rows(ws.png(), ws.info(), &img, rows.data())) throw std::runtime_error(std::string("PNG encoding failed: ") + ctx.message);
  return bytes;
}

}  // namespace ffr
