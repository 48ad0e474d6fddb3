// scenes/image_guards.cpp — the pre-decode guards of scenes/image_io.h: image sizes against
// ImageLimits, and the structure of PNG, BMP and EXR data checked before a decoder (libpng,
// OpenImageIO's readers) sees it, so that damage and oversized headers are reported in one
// located message (with the byte offset) instead of a decoder's vaguer words, its stderr line or
// an allocation of the full size.
// In: a ReadFn over the file or the bytes. Out: nothing, or SceneError(name, "", why).
#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <vector>

#if FFRASTER_HAVE_ZLIB
#include <zlib.h>
#endif

#include "scenes/error.h"
#include "scenes/image_io.h"
#include "scenes/image_io_internal.h"

namespace ffr {

namespace image_detail {

namespace {

// ---------------------------------------------------------------------------------------------
// PNG structure check. libpng reports a truncated or damaged file in words that name no place
// ("Read error", "IDAT: CRC error"); most real damage (a cut-off download, flipped bits) is
// visible in the chunk layout and CRCs, so it is checked here first and reported with the byte
// offset: the header (size against the limits, colour type and depth), the chunk order, and
// (with zlib, FFRASTER_HAVE_ZLIB) the IDAT stream, inflated and counted against the size IHDR
// implies. What is left for libpng to find (a filter byte out of range) is reported as "cannot
// decode".
constexpr std::uint8_t kPngSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};

std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* p, std::size_t n) {
  // CRC-32 (ISO 3309, reflected polynomial 0xEDB88320) as PNG defines it; crc starts at ~0.
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xffu] ^ (crc >> 8);
  return crc;
}

// IHDR (PNG 1.2 §11.2.2): libpng refuses bad fields too, and would refuse sizes over its own
// user limit (1,000,000) in words that do not name ours; so the size is checked against
// `limits` here, before libpng sees the file.
void check_png_header(const std::uint8_t* d, std::uint32_t len, const std::string& name, const ImageLimits& limits) {
  if (len != 13) throw SceneError(name, "", "corrupt PNG: the IHDR chunk has " + std::to_string(len) + " bytes, not 13");
  auto be32 = [](const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
  };
  const std::uint32_t w = be32(d), h = be32(d + 4);
  if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu)
    throw SceneError(name, "", "corrupt PNG: invalid image size " + std::to_string(w) + "x" + std::to_string(h));
  check_image_size(w, h, limits, name);
  const int depth = d[8], type = d[9];
  bool ok = false;
  switch (type) {
    case 0: ok = depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16; break;  // grey
    case 3: ok = depth == 1 || depth == 2 || depth == 4 || depth == 8; break;                 // palette
    case 2:                                                                                    // RGB
    case 4:                                                                                    // grey + alpha
    case 6: ok = depth == 8 || depth == 16; break;                                             // RGBA
    default: break;
  }
  if (!ok)
    throw SceneError(name, "", "corrupt PNG: invalid colour type " + std::to_string(type) + " with bit depth " + std::to_string(depth));
  if (d[10] != 0 || d[11] != 0 || d[12] > 1)
    throw SceneError(name, "", "corrupt PNG: unknown compression, filter or interlace method in IHDR");
}

// The bytes the zlib stream of the IDAT chunks must inflate to: per row a filter byte and the
// packed pixels, per Adam7 pass when interlaced (PNG 1.2 §4.1.3, §2.6).
std::uint64_t png_image_data_bytes(std::uint32_t w, std::uint32_t h, int depth, int type, bool interlaced) {
  const int channels = type == 2 ? 3 : type == 4 ? 2 : type == 6 ? 4 : 1;
  const std::uint64_t bits = static_cast<std::uint64_t>(depth) * channels;
  auto rows = [&](std::uint64_t pw, std::uint64_t ph) { return pw == 0 || ph == 0 ? 0 : ph * (1 + (pw * bits + 7) / 8); };
  if (!interlaced) return rows(w, h);
  static constexpr int kPass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4}, {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::uint64_t total = 0;
  for (const auto& p : kPass) {
    const std::uint64_t pw = w > static_cast<std::uint32_t>(p[0]) ? (w - p[0] + p[2] - 1) / p[2] : 0;
    const std::uint64_t ph = h > static_cast<std::uint32_t>(p[1]) ? (h - p[1] + p[3] - 1) / p[3] : 0;
    total += rows(pw, ph);
  }
  return total;
}

#if FFRASTER_HAVE_ZLIB
// Inflates the IDAT stream into a small scratch buffer, counting: the data must be a complete
// zlib stream of exactly the size IHDR implies. libpng finds the same faults, without the
// offset, and some only after it has delivered rows.
class PngDataCheck {
 public:
  explicit PngDataCheck(std::uint64_t expected) : expected_(expected) {
    if (inflateInit(&z_) != Z_OK) throw std::runtime_error("zlib inflateInit failed");
  }
  PngDataCheck(const PngDataCheck&) = delete;
  PngDataCheck& operator=(const PngDataCheck&) = delete;
  ~PngDataCheck() { inflateEnd(&z_); }

  // Feeds IDAT bytes; the first fault is kept in error() (reported after the chunk's CRC).
  void feed(const std::uint8_t* p, std::size_t n) {
    if (!error_.empty() || ended_) {
      if (ended_ && n > 0 && error_.empty()) error_ = "corrupt PNG: data after the end of the compressed image data";
      return;
    }
    z_.next_in = const_cast<Bytef*>(p);
    z_.avail_in = static_cast<uInt>(n);
    while (z_.avail_in > 0 && !ended_) {
      z_.next_out = out_;
      z_.avail_out = sizeof out_;
      const int r = inflate(&z_, Z_NO_FLUSH);
      produced_ += sizeof out_ - z_.avail_out;
      if (produced_ > expected_) {
        error_ = "corrupt PNG: the image data inflates to more than the " + std::to_string(expected_) + " bytes IHDR implies";
        return;
      }
      if (r == Z_STREAM_END) {
        ended_ = true;
        if (z_.avail_in > 0) error_ = "corrupt PNG: data after the end of the compressed image data";
      } else if (r != Z_OK && r != Z_BUF_ERROR) {
        error_ = std::string("corrupt PNG: the compressed image data is damaged (zlib: ") + (z_.msg ? z_.msg : "error") + ")";
        return;
      }
    }
  }
  const std::string& error() const { return error_; }
  // After the last IDAT: "" or why the data is incomplete.
  std::string finish() const {
    if (!error_.empty()) return error_;
    if (produced_ < expected_ || !ended_)
      return "truncated PNG: the image data inflates to " + std::to_string(produced_) + " of the " + std::to_string(expected_) +
             " bytes IHDR implies" + (ended_ ? "" : " and the compressed stream does not end");
    return {};
  }

 private:
  z_stream z_{};
  std::uint64_t expected_;
  std::uint64_t produced_ = 0;
  bool ended_ = false;
  std::string error_;
  Bytef out_[1 << 14];
};
#endif

void check_png_structure(const ReadFn& read, const std::string& name, const ImageLimits& limits) {
  std::uint8_t sig[8];
  if (read(sig, 8) != 8 || !std::equal(sig, sig + 8, kPngSignature)) return;  // not a PNG: the decoder says so
  std::uint64_t offset = 8;
  bool first = true;
  std::vector<std::uint8_t> buf(1 << 16);
  // Chunk order (PNG 1.2 §5.6): IHDR first, PLTE before the IDATs (required for colour type 3),
  // the IDATs consecutive, no unknown critical chunk. libpng refuses the same, noisily.
  int colour_type = -1;
  bool palette = false, in_idat = false, idat_done = false;
#if FFRASTER_HAVE_ZLIB
  std::optional<PngDataCheck> data;
#endif
  for (;;) {
    std::uint8_t head[8];
    const std::size_t got = read(head, 8);
    if (got < 8)
      throw SceneError(name, "", "truncated PNG: the file ends at byte " + std::to_string(offset + got) + " before the IEND chunk");
    const std::uint32_t len = (std::uint32_t{head[0]} << 24) | (std::uint32_t{head[1]} << 16) | (std::uint32_t{head[2]} << 8) | head[3];
    std::string type(reinterpret_cast<const char*>(head + 4), 4);
    for (char c : type)
      if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')))
        throw SceneError(name, "", "corrupt PNG: invalid chunk type at byte " + std::to_string(offset));
    if (len > 0x7fffffffu) throw SceneError(name, "", "corrupt PNG: chunk '" + type + "' at byte " + std::to_string(offset) + " has an invalid length");
    if (first != (type == "IHDR"))
      throw SceneError(name, "", first ? "corrupt PNG: the first chunk is '" + type + "', not IHDR"
                                       : "corrupt PNG: a second IHDR chunk at byte " + std::to_string(offset));
    first = false;
    const bool idat = type == "IDAT";
    if (idat && idat_done) throw SceneError(name, "", "corrupt PNG: IDAT chunks are not consecutive (byte " + std::to_string(offset) + ")");
    if (in_idat && !idat) idat_done = true;
    in_idat = idat;
    if (type == "PLTE") {
      if (in_idat || idat_done) throw SceneError(name, "", "corrupt PNG: the PLTE chunk comes after the image data");
      palette = true;
    }
    if (idat && colour_type == 3 && !palette) throw SceneError(name, "", "corrupt PNG: a palette image without a PLTE chunk before its data");
    if (type[0] >= 'A' && type[0] <= 'Z' && type != "IHDR" && type != "PLTE" && !idat && type != "IEND")
      throw SceneError(name, "", "corrupt PNG: unknown critical chunk '" + type + "' at byte " + std::to_string(offset));
    if (type == "IEND" && !idat_done) throw SceneError(name, "", "corrupt PNG: no image data (IDAT) before IEND");
    std::uint32_t crc = crc32_update(0xffffffffu, head + 4, 4);
    std::uint64_t left = len;
    while (left > 0) {
      const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(left, buf.size()));
      const std::size_t n = read(buf.data(), want);
      crc = crc32_update(crc, buf.data(), n);
#if FFRASTER_HAVE_ZLIB
      if (idat && data) data->feed(buf.data(), n);
#endif
      if (n < want)
        throw SceneError(name, "", "truncated PNG: chunk '" + type + "' at byte " + std::to_string(offset) + " needs " +
                                       std::to_string(len) + " bytes; the file ends at byte " +
                                       std::to_string(offset + 8 + (len - left) + n));
      left -= n;
    }
    std::uint8_t tail[4];
    if (read(tail, 4) != 4)
      throw SceneError(name, "", "truncated PNG: the file ends inside the CRC of chunk '" + type + "' at byte " + std::to_string(offset));
    const std::uint32_t stored = (std::uint32_t{tail[0]} << 24) | (std::uint32_t{tail[1]} << 16) | (std::uint32_t{tail[2]} << 8) | tail[3];
    if ((crc ^ 0xffffffffu) != stored)
      throw SceneError(name, "", "corrupt PNG: CRC mismatch in chunk '" + type + "' at byte " + std::to_string(offset));
    if (type == "IHDR") {
      check_png_header(buf.data(), len, name, limits);  // 13 bytes, all in buf
      colour_type = buf[9];
#if FFRASTER_HAVE_ZLIB
      const auto be32 = [&](int k) {
        return (std::uint32_t{buf[k]} << 24) | (std::uint32_t{buf[k + 1]} << 16) | (std::uint32_t{buf[k + 2]} << 8) | buf[k + 3];
      };
      data.emplace(png_image_data_bytes(be32(0), be32(4), buf[8], buf[9], buf[12] == 1));
#endif
    }
#if FFRASTER_HAVE_ZLIB
    if (data && !data->error().empty()) throw SceneError(name, "", data->error() + " (chunk at byte " + std::to_string(offset) + ")");
    if (type == "IEND" && data) {
      if (std::string why = data->finish(); !why.empty()) throw SceneError(name, "", why);
    }
#endif
    offset += 12 + static_cast<std::uint64_t>(len);
    if (type == "IEND") return;
  }
}

// BMP (BITMAPFILEHEADER, then BITMAPCOREHEADER or BITMAPINFOHEADER and its successors): OIIO's
// reader decodes an RLE image inside open(), into a buffer sized from the header -- a header of
// 134217732 x 4 made it clear 2 GiB before any size check could run (found by fuzz_texture). So
// the size is checked here first. And OIIO 2.4 expands an RLE image through its colour table
// without looking at the table's size: RLE with 16, 24 or 32 bits per pixel (no table) read
// table[-1] of an empty vector, a SEGV (found by fuzz_texture), so RLE8 must have 8 bits per
// pixel and RLE4 4, as the format says. Anything else odd is left to the reader.
void check_bmp_header(const ReadFn& read, const std::string& name, const ImageLimits& limits) {
  std::uint8_t h[34] = {};
  const std::size_t got = read(h, sizeof h);
  if (got < 18 || h[0] != 'B' || h[1] != 'M') return;
  auto le16 = [&](int k) { return static_cast<std::int64_t>(h[k] | (h[k + 1] << 8)); };
  auto le32 = [&](int k) {
    return static_cast<std::int32_t>(std::uint32_t{h[k]} | (std::uint32_t{h[k + 1]} << 8) | (std::uint32_t{h[k + 2]} << 16) |
                                     (std::uint32_t{h[k + 3]} << 24));
  };
  const std::int32_t header_size = le32(14);
  std::int64_t w = 0, h_px = 0;
  if (header_size == 12 && got >= 22) {
    w = le16(18);
    h_px = le16(20);
  } else if (header_size >= 40 && got >= 26) {
    w = le32(18);
    h_px = le32(22);  // negative: rows stored top-down
    if (h_px < 0) h_px = -h_px;
  } else {
    return;
  }
  check_image_size(w, h_px, limits, name);
  if (header_size >= 40 && got >= 34) {
    const std::int64_t bpp = le16(28);
    const std::int32_t compression = le32(30);  // BI_RLE8 = 1, BI_RLE4 = 2
    if ((compression == 1 && bpp != 8) || (compression == 2 && bpp != 4))
      throw SceneError(name, "", "corrupt BMP: " + std::string(compression == 1 ? "RLE8" : "RLE4") + " compression needs " +
                                     (compression == 1 ? "8" : "4") + " bits per pixel, the header says " + std::to_string(bpp));
  }
}

// OpenEXR (openexr.com, "OpenEXR File Layout"): magic, version and flags, then one header (one
// per part for multi-part files, the list ended by an empty header) of attributes, each
// "name\0type\0" + int32 size + value, a header ended by an empty name; then the chunk offset
// tables, 8 bytes per chunk. OpenEXR 3.1 allocates while opening what these declare: an opaque
// attribute's size, a preview's width x height, a string vector's lengths, the offset tables
// from the data window, the tile description or chunkCount; and its typed readers consume their
// type's fixed size whatever size is declared, so a wrong size makes it read the next attribute
// from elsewhere (fuzz_texture found attributes claiming up to 2 GiB that way: > 10 s a run under
// ASan). Here every attribute is parsed as OpenEXR would and must fill exactly its declared size
// within the file, each part's data window must fit the limits, and its offset table the file.
// Tiles must fit the image limits too. (Deep images and ID manifests, which textures do not use,
// are refused.)
struct ExrPart {
  std::int64_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // dataWindow
  bool has_window = false;
  int compression = 0;
  bool tiled = false;
  std::uint32_t tile_w = 0, tile_h = 0;
  int level_mode = 0, level_rounding = 0;
  std::optional<std::int64_t> chunk_count;
};

// Chunks in a part's offset table (saturating at 2^40; only a comparison with the file size follows).
std::uint64_t exr_chunk_count(const ExrPart& p) {
  constexpr std::uint64_t kCap = std::uint64_t{1} << 40;
  if (p.chunk_count) return static_cast<std::uint64_t>(*p.chunk_count);
  const std::uint64_t w = static_cast<std::uint64_t>(p.x1 - p.x0 + 1), h = static_cast<std::uint64_t>(p.y1 - p.y0 + 1);
  if (!p.tiled) {
    // Scanlines per chunk by compression: NONE, RLE, ZIPS 1; ZIP, PXR24 16; PIZ, B44, B44A, DWAA 32; DWAB 256.
    static constexpr int kLines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
    const int lines = p.compression >= 0 && p.compression < 10 ? kLines[p.compression] : 1;
    return (h + lines - 1) / lines;
  }
  auto level_size = [&](std::uint64_t full, int l) {
    const std::uint64_t s = p.level_rounding == 1 ? (full + (std::uint64_t{1} << l) - 1) >> l : full >> l;
    return std::max<std::uint64_t>(s, 1);
  };
  auto levels = [&](std::uint64_t full) {
    int n = 1;
    while (level_size(full, n - 1) > 1) ++n;
    return n;
  };
  auto tiles = [&](std::uint64_t lw, std::uint64_t lh) { return ((lw + p.tile_w - 1) / p.tile_w) * ((lh + p.tile_h - 1) / p.tile_h); };
  std::uint64_t total = 0;
  if (p.level_mode == 0) {
    total = tiles(w, h);
  } else if (p.level_mode == 1) {
    const int n = levels(std::max(w, h));
    for (int l = 0; l < n && total < kCap; ++l) total += tiles(level_size(w, l), level_size(h, l));
  } else {
    const int nx = levels(w), ny = levels(h);
    for (int ly = 0; ly < ny && total < kCap; ++ly)
      for (int lx = 0; lx < nx && total < kCap; ++lx) total += tiles(level_size(w, lx), level_size(h, ly));
  }
  return std::min(total, kCap);
}

void check_exr_header(const ReadFn& read, std::uint64_t total_bytes, const std::string& name, const ImageLimits& limits) {
  std::uint8_t head[8];
  if (read(head, 8) != 8 || head[0] != 0x76 || head[1] != 0x2f || head[2] != 0x31 || head[3] != 0x01) return;  // the reader decides
  const bool tiled_file = (head[5] & 0x02) != 0;   // flag bit 9: a single-part tiled file
  const bool long_names = (head[5] & 0x04) != 0;   // bit 10
  const bool deep = (head[5] & 0x08) != 0;         // bit 11
  const bool multipart = (head[5] & 0x10) != 0;    // bit 12
  std::uint64_t pos = 8;
  auto fail = [&](const std::string& why) { throw SceneError(name, "", "corrupt EXR: " + why + " (byte " + std::to_string(pos) + ")"); };
  if (deep) throw SceneError(name, "", "is a deep EXR image; only flat images can be textures");
  auto byte = [&]() {
    std::uint8_t b;
    if (read(&b, 1) != 1) throw SceneError(name, "", "truncated EXR: the file ends inside the header (byte " + std::to_string(pos) + ")");
    ++pos;
    return b;
  };
  const std::size_t max_name = long_names ? 255 : 31;
  auto text = [&](const char* what) {
    std::string t;
    for (std::uint8_t b; (b = byte()) != 0;) {
      if (t.size() == max_name) fail(std::string(what) + " longer than " + std::to_string(max_name) + " bytes");
      t += static_cast<char>(b);
    }
    return t;
  };
  auto le32 = [](const std::uint8_t* v) {
    return static_cast<std::int32_t>(std::uint32_t{v[0]} | (std::uint32_t{v[1]} << 8) | (std::uint32_t{v[2]} << 16) | (std::uint32_t{v[3]} << 24));
  };
  static constexpr std::pair<std::string_view, int> kFixed[] = {
      {"box2i", 16}, {"box2f", 16}, {"v2i", 8},       {"v2f", 8},      {"v2d", 16},       {"v3i", 12},         {"v3f", 12},
      {"v3d", 24},   {"m33f", 36},  {"m33d", 72},     {"m44f", 64},    {"m44d", 128},     {"int", 4},          {"float", 4},
      {"double", 8}, {"rational", 8}, {"timecode", 8}, {"keycode", 28}, {"envmap", 1},    {"lineOrder", 1},    {"compression", 1},
      {"tiledesc", 9}, {"chromaticities", 32}, {"deepImageState", 1}};
  std::vector<ExrPart> parts;
  std::vector<std::uint8_t> v;
  for (;;) {
    ExrPart part;
    bool empty = true;
    for (;;) {
      const std::string attr = text("an attribute name");
      if (attr.empty()) break;
      empty = false;
      const std::string type = text("an attribute type");
      std::uint8_t sz[4];
      for (std::uint8_t& b : sz) b = byte();
      const std::int64_t size = le32(sz);
      if (size < 0 || static_cast<std::uint64_t>(size) > total_bytes - pos)
        fail("attribute '" + attr + "' declares " + std::to_string(size) + " bytes; the file has " + std::to_string(total_bytes - pos) + " left");
      v.resize(static_cast<std::size_t>(size));
      if (read(v.data(), v.size()) != v.size()) fail("the file ends inside attribute '" + attr + "'");
      pos += static_cast<std::uint64_t>(size);
      auto wrong = [&](const std::string& why) { fail("attribute '" + attr + "' of type " + type + ": " + why); };
      for (const auto& [t, n] : kFixed)
        if (type == t && size != n) wrong("has " + std::to_string(size) + " bytes, not " + std::to_string(n));
      if (type == "chlist") {
        std::size_t k = 0;
        for (;;) {
          std::size_t e = k;
          while (e < v.size() && v[e] != 0) ++e;
          if (e >= v.size()) wrong("the channel list does not end within its size");
          if (e == k) break;
          if (e - k > 255 || e + 1 + 16 > v.size()) wrong("a malformed channel entry");
          // pixel type UINT, HALF or FLOAT; pLinear 0 or 1; x and y sampling (OIIO reads only
          // unsampled channels). OIIO 2.4 calls abort() on another pixel type (found by
          // fuzz_texture in .ci/sanitize's smoke run).
          const std::string channel(reinterpret_cast<const char*>(v.data() + k), e - k);
          const std::int32_t pixel_type = le32(v.data() + e + 1);
          if (pixel_type < 0 || pixel_type > 2) wrong("channel '" + channel + "' has pixel type " + std::to_string(pixel_type) + " (0, 1 or 2)");
          if (v[e + 5] > 1) wrong("channel '" + channel + "' has an invalid pLinear");
          if (le32(v.data() + e + 9) != 1 || le32(v.data() + e + 13) != 1) wrong("channel '" + channel + "' is subsampled");
          k = e + 1 + 16;
        }
        if (k + 1 != v.size()) wrong("the channel list does not fill its size");
      } else if (type == "preview") {
        if (size < 8) wrong("too short");
        const std::uint64_t w = static_cast<std::uint32_t>(le32(v.data())), h = static_cast<std::uint32_t>(le32(v.data() + 4));
        if (w * h * 4 != static_cast<std::uint64_t>(size) - 8) wrong("a " + std::to_string(w) + "x" + std::to_string(h) + " preview does not fill its size");
      } else if (type == "stringvector") {
        std::size_t k = 0;
        while (k < v.size()) {
          if (k + 4 > v.size()) wrong("a string length past its size");
          const std::int64_t n = le32(v.data() + k);
          k += 4;
          if (n < 0 || static_cast<std::uint64_t>(n) > v.size() - k) wrong("a string of " + std::to_string(n) + " bytes past its size");
          k += static_cast<std::size_t>(n);
        }
      } else if (type == "floatvector") {
        if (size % 4 != 0) wrong("a size that is not a multiple of 4");
      } else if (type == "idmanifest") {
        throw SceneError(name, "", "has an ID manifest attribute ('" + attr + "'), which ffraster does not read");
      }
      if (attr == "dataWindow" && type == "box2i") {
        part.x0 = le32(v.data()), part.y0 = le32(v.data() + 4), part.x1 = le32(v.data() + 8), part.y1 = le32(v.data() + 12);
        part.has_window = true;
        check_image_size(part.x1 - part.x0 + 1, part.y1 - part.y0 + 1, limits, name);
      } else if (attr == "compression" && type == "compression") {
        part.compression = v[0];
      } else if (attr == "tiles" && type == "tiledesc") {
        part.tiled = true;
        part.tile_w = static_cast<std::uint32_t>(le32(v.data()));
        part.tile_h = static_cast<std::uint32_t>(le32(v.data() + 4));
        part.level_mode = v[8] & 0x0f;
        part.level_rounding = v[8] >> 4;
        if (part.tile_w == 0 || part.tile_h == 0 || part.level_mode > 2 || part.level_rounding > 1) wrong("an invalid tile description");
        // OpenEXR allocates a tile buffer (and a compressor's) of the tile's size when opening:
        // a tile larger than an image may be is refused like such an image (found by fuzz_texture:
        // a 1.6 GB allocation in newTileCompressor).
        if (part.tile_w > static_cast<std::uint32_t>(limits.max_width) || part.tile_h > static_cast<std::uint32_t>(limits.max_height) ||
            std::int64_t{part.tile_w} * part.tile_h > limits.max_pixels)
          wrong(std::to_string(part.tile_w) + "x" + std::to_string(part.tile_h) + " tiles exceed the image size limit of " +
                std::to_string(limits.max_width) + "x" + std::to_string(limits.max_height));
      } else if (attr == "chunkCount" && type == "int") {
        part.chunk_count = le32(v.data());
        if (*part.chunk_count < 0) wrong("a negative chunk count");
      }
    }
    if (empty && (multipart && !parts.empty())) break;  // the empty header ending a multi-part list
    if (!part.has_window) fail("a header without a dataWindow");
    if (!multipart && tiled_file && !part.tiled) fail("a tiled file without a tile description");
    parts.push_back(part);
    if (!multipart) break;
  }
  // The offset tables follow the headers, 8 bytes per chunk.
  std::uint64_t chunks = 0;
  for (const ExrPart& p : parts) chunks += exr_chunk_count(p);
  if (chunks > (total_bytes - pos) / 8)
    throw SceneError(name, "", "truncated EXR: the chunk offset tables need " + std::to_string(chunks) + " x 8 bytes; the file has " +
                                   std::to_string(total_bytes - pos) + " after the header");
}

}  // namespace

void check_structure(const ReadFn& read, std::uint64_t total_bytes, const std::string& ext, const std::string& name,
                     const ImageLimits& limits) {
  if (ext == "png") check_png_structure(read, name, limits);
  if (ext == "bmp") check_bmp_header(read, name, limits);
  if (ext == "exr") check_exr_header(read, total_bytes, name, limits);
}
}  // namespace image_detail

void check_image_size(std::int64_t width, std::int64_t height, const ImageLimits& limits, const std::string& file,
                      const std::string& where) {
  if (width < 1 || height < 1)
    throw SceneError(file, where, "image size " + std::to_string(width) + "x" + std::to_string(height) + " is not positive");
  const std::string hint = limits.raise_hint.empty() ? std::string() : " (" + limits.raise_hint + ")";
  if (width > limits.max_width || height > limits.max_height)
    throw SceneError(file, where,
                     "image size " + std::to_string(width) + "x" + std::to_string(height) + " exceeds the limit of " +
                         std::to_string(limits.max_width) + "x" + std::to_string(limits.max_height) + hint);
  if (width * height > limits.max_pixels)
    throw SceneError(file, where,
                     "image size " + std::to_string(width) + "x" + std::to_string(height) + " is more than the limit of " +
                         std::to_string(limits.max_pixels) + " pixels" + hint);
}

Image make_image(int width, int height, int channels, const ImageLimits& limits) {
  check_image_size(width, height, limits);
  if (channels < 1 || channels > 4) throw SceneError("", "", "image channel count " + std::to_string(channels) + " is not 1 to 4");
  Image img;
  img.width = width;
  img.height = height;
  img.channels = channels;
  img.data.assign(static_cast<std::size_t>(width) * height * channels, 0);
  return img;
}

}  // namespace ffr
