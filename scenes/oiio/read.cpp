// scenes/oiio/read.cpp — reading images through OpenImageIO, in libffraster-oiio.so: the reader
// for one extension only, on a file or on bytes in memory, with alpha as stored, pixels as
// UINT8. The policy around it (the pre-decode guards, the size limits, the channel count) is
// scenes/image_io.cpp's, which calls open_reader, checks the header, then read_pixels.
// In: a file name or bytes, the extension. Out: the header; the pixels; or why not.
#include <algorithm>
#include <cstring>
#include <memory>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "scenes/oiio/parts.h"

namespace ffr::oiio {

namespace {

// OIIO messages sometimes end in a newline or repeat the file name; keep them on one line.
std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s.empty() ? std::string("unknown error") : s;
}

// The reader configuration every read uses: alpha as stored (OIIO would otherwise premultiply
// it), and nothing else that changes values.
OIIO::ImageSpec read_config() {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

// Bytes in memory as OIIO's readers read files. OIIO 2.4's own IOMemReader::pread does not
// clamp an offset past the end: the size it copies underflows, and a BMP whose header points
// the pixel data past the end of the data made it memcpy beyond the buffer (a heap overflow
// found by fuzz_texture in .ci/sanitize's smoke run). Reads here stop at the end.
class MemoryReader final : public OIIO::Filesystem::IOProxy {
 public:
  MemoryReader(std::span<const std::uint8_t> bytes, const std::string& name) : IOProxy(name, Read), bytes_(bytes) {}
  const char* proxytype() const override { return "ffraster-memory"; }
  bool seek(int64_t offset) override {
    if (offset < 0) return false;
    m_pos = offset;
    return true;
  }
  size_t read(void* buf, size_t size) override {
    const size_t n = pread(buf, size, m_pos);
    m_pos += static_cast<int64_t>(n);
    return n;
  }
  size_t pread(void* buf, size_t size, int64_t offset) override {
    if (offset < 0 || static_cast<std::uint64_t>(offset) >= bytes_.size()) return 0;
    const size_t n = std::min<size_t>(size, bytes_.size() - static_cast<size_t>(offset));
    std::memcpy(buf, bytes_.data() + offset, n);
    return n;
  }
  size_t size() const override { return bytes_.size(); }

 private:
  std::span<const std::uint8_t> bytes_;
};

}  // namespace

struct Reader {
  std::unique_ptr<MemoryReader> proxy;  // outlives `in`, which reads through it
  std::unique_ptr<OIIO::ImageInput> in;
};

// The reader for `ext`, and only that one: OIIO's own open() would, when it fails, try every
// other reader in turn, so that a damaged .jpg would be handed to LibRaw, the TIFF and the FITS
// readers (slow -- LibRaw's constructor alone clears megabytes -- a far larger attack surface,
// and a vaguer message than the reader's own).
Reader* open_reader(const std::string& name, const std::string& ext, bool from_memory, std::span<const std::uint8_t> bytes,
                    ImageHeader& header, std::string& error) noexcept {
  try {
    auto r = std::make_unique<Reader>();
    if (from_memory) r->proxy = std::make_unique<MemoryReader>(bytes, name);
    const OIIO::ImageSpec config = read_config();
    r->in = OIIO::ImageInput::create(ext, false, &config, r->proxy.get());
    if (!r->in) {
      (void)OIIO::geterror();  // OIIO keeps the message per thread; do not let it leak into the next one
      error = "OpenImageIO has no reader for \"." + ext + "\" images in this build";
      return nullptr;
    }
    if (r->proxy && (!r->in->supports("ioproxy") || !r->in->set_ioproxy(r->proxy.get()))) {
      error = "the " + std::string(r->in->format_name()) + " reader cannot read from memory";
      return nullptr;
    }
    OIIO::ImageSpec spec;
    if (!r->in->open(name, spec, config)) {
      std::string err = r->in->geterror();
      if (err.empty()) err = OIIO::geterror();
      error = "not a readable image (the " + std::string(r->in->format_name()) +
              " reader refuses it: truncated, corrupt or another format): " + one_line(err);
      return nullptr;
    }
    header = {spec.width, spec.height, spec.depth, spec.nchannels};
    return r.release();
  } catch (const std::exception& e) {
    error = std::string("OpenImageIO failed: ") + e.what();
    return nullptr;
  }
}

bool read_pixels(Reader& r, std::uint8_t* pixels, std::string& error) noexcept {
  try {
    OIIO::ImageInput& in = *r.in;
    const OIIO::ImageSpec& spec = in.spec();
    // Scanline images row by row: ImageInput::read_image() (OIIO 2.4) stages rows through a
    // buffer of 16 MiB whatever the image size, which costs a fresh mapping per read. Tiled files
    // (TIFF, EXR) go through read_image().
    bool ok = true;
    if (spec.tile_width == 0) {
      const std::size_t row_bytes = static_cast<std::size_t>(spec.width) * spec.nchannels;
      for (int y = 0; y < spec.height && ok; ++y)
        ok = in.read_scanline(spec.y + y, spec.z, OIIO::TypeDesc::UINT8, pixels + static_cast<std::size_t>(y) * row_bytes);
    } else {
      ok = in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels);
    }
    // A decoder may leave an error behind after a "successful" partial read; treat that as
    // corruption too.
    if (!ok || in.has_error()) {
      error = "cannot decode the image (truncated or corrupt?): " + one_line(in.geterror());
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    error = std::string("cannot decode the image: OpenImageIO failed: ") + e.what();
    return false;
  }
}

void close_reader(Reader* r) noexcept {
  if (r == nullptr) return;
  if (r->in) r->in->close();
  delete r;
}

}  // namespace ffr::oiio
