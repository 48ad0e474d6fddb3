// scenes/image_io.cpp — reading images and the atomic write (scenes/image_io.h): the reader
// chosen by extension and started only after the pre-decode guards (image_guards.cpp); PNG
// decoded in the process (image_png.cpp), the other formats through OpenImageIO, 8 bits per
// channel with alpha as stored; the atomic write (a temporary file, fsync, rename). The
// row-order conversions are in image_rows.cpp. In: files or bytes; Image. Out: Image, PNG files.
#include "scenes/image_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string_view>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "scenes/error.h"
#include "scenes/image_io_internal.h"
#include "scenes/input_file.h"

namespace ffr {

namespace {

using image_detail::check_structure;

namespace fs = std::filesystem;

// OIIO messages sometimes end in a newline or repeat the file name; keep them on one line.
std::string one_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s.empty() ? std::string("unknown error") : s;
}

std::string errno_text(int e) { return std::strerror(e); }

// The reader configuration every read uses: alpha as stored (PNG would otherwise be
// premultiplied on read), and nothing else that changes values.
OIIO::ImageSpec read_config() {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  return config;
}

// The image formats read, by file name extension: PNG, and those whose OIIO reader only reads
// the header in open(), so that the size is checked against the limits before pixels are
// allocated (with BMP's header checked here first: its reader decodes RLE images in open()).
// Left out on purpose: GIF (the canvas is allocated from the header in open), WebP, JPEG 2000,
// PSD, camera RAW and the rest, which decode in open() or are rarely textures.
constexpr std::string_view kImageExtensions[] = {"png", "jpg", "jpeg", "tif", "tiff", "exr", "tga",
                                                 "bmp", "ppm", "pgm", "pbm", "pnm", "hdr"};

// The lower-case extension of `name` without the dot, if it is one of kImageExtensions.
std::string image_extension(const std::string& name) {
  std::string ext = fs::path(name).extension().string();
  if (ext.size() < 2)
    throw SceneError(name, "", "has no file name extension; it chooses the image format (.png, .jpg, .tif, .exr, ...)");
  ext.erase(0, 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (std::find(std::begin(kImageExtensions), std::end(kImageExtensions), ext) == std::end(kImageExtensions)) {
    std::string list;
    for (std::string_view e : kImageExtensions) list += (list.empty() ? "" : ", ") + std::string(e);
    throw SceneError(name, "", "image format \"." + ext + "\" is not supported (the extension chooses the reader: " + list + ")");
  }
  return ext;
}

// The reader for `ext`, opened on `name` (through `proxy` when given). Only that reader: OIIO's
// own open() would, when it fails, try every other reader in turn, so that a damaged .jpg would
// be handed to LibRaw, the TIFF and the FITS readers (slow -- LibRaw's constructor alone clears
// megabytes -- a far larger attack surface, and a vaguer message than the reader's own).
std::unique_ptr<OIIO::ImageInput> open_input(const std::string& name, const std::string& ext, OIIO::Filesystem::IOProxy* proxy) {
  const OIIO::ImageSpec config = read_config();
  auto in = OIIO::ImageInput::create(ext, false, &config, proxy);
  if (!in) {
    (void)OIIO::geterror();  // OIIO keeps the message per thread; do not let it leak into the next one
    throw SceneError(name, "", "OpenImageIO has no reader for \"." + ext + "\" images in this build");
  }
  if (proxy && (!in->supports("ioproxy") || !in->set_ioproxy(proxy)))
    throw SceneError(name, "", "the " + std::string(in->format_name()) + " reader cannot read from memory");
  OIIO::ImageSpec spec;
  if (!in->open(name, spec, config)) {
    std::string err = in->geterror();
    if (err.empty()) err = OIIO::geterror();
    throw SceneError(name, "", "not a readable image (the " + std::string(in->format_name()) +
                                   " reader refuses it: truncated, corrupt or another format): " + one_line(err));
  }
  return in;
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

// Validates the header, then reads the pixels of the first subimage as UINT8.
Image read_opened(OIIO::ImageInput& in, const std::string& name, const ImageLimits& limits) {
  const OIIO::ImageSpec& spec = in.spec();
  if (spec.depth > 1) throw SceneError(name, "", "is a volume image (depth " + std::to_string(spec.depth) + "); only 2D images are supported");
  check_image_size(spec.width, spec.height, limits, name);
  if (spec.nchannels < 1 || spec.nchannels > 4)
    throw SceneError(name, "", "has " + std::to_string(spec.nchannels) + " channels; 1 to 4 are supported");
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  img.data.resize(static_cast<std::size_t>(img.width) * img.height * img.channels);
  // Scanline images row by row: ImageInput::read_image() (OIIO 2.4) stages rows through a
  // buffer of 16 MiB whatever the image size, which costs a fresh mapping per read. Tiled files
  // (TIFF, EXR) go through read_image().
  bool ok = true;
  if (spec.tile_width == 0) {
    const std::size_t row_bytes = static_cast<std::size_t>(img.width) * img.channels;
    for (int y = 0; y < img.height && ok; ++y)
      ok = in.read_scanline(spec.y + y, spec.z, OIIO::TypeDesc::UINT8, img.data.data() + static_cast<std::size_t>(y) * row_bytes);
  } else {
    ok = in.read_image(0, 0, 0, img.channels, OIIO::TypeDesc::UINT8, img.data.data());
  }
  if (!ok) throw SceneError(name, "", "cannot decode the image (truncated or corrupt?): " + one_line(in.geterror()));
  // A decoder may leave an error behind after a "successful" partial read; treat that as
  // corruption too.
  if (in.has_error()) throw SceneError(name, "", "cannot decode the image (truncated or corrupt?): " + one_line(in.geterror()));
  return img;
}

class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  // Closes now and reports close's error (NFS and full disks report late write errors here).
  int close() {
    int r = ::close(fd_);
    fd_ = -1;
    return r;
  }

 private:
  int fd_;
};

// 0666 & ~umask, the mode open(O_CREAT, 0666) would give. umask can only be read by setting it,
// so this is done once; a file created by another thread in that instant would get mode 0666 & ~0.
mode_t new_file_mode() {
  static const mode_t mode = [] {
    mode_t m = ::umask(022);
    ::umask(m);
    return static_cast<mode_t>(0666 & ~m);
  }();
  return mode;
}

void write_all(int fd, const std::uint8_t* p, std::size_t n, const std::string& path) {
  while (n > 0) {
    ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw SceneError(path, "", "cannot write the temporary file: " + errno_text(errno));
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

Image read_image(const std::string& path, const ImageLimits& limits) {
  // Check the file first: the decoders' messages for these cases are vague.
  check_input_file(path, "an image file", FileKind::Regular);
  {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw SceneError(path, "", "cannot open: " + errno_text(errno));
    ::close(fd);
  }
  std::error_code ec;
  if (fs::file_size(path, ec) == 0 && !ec) throw SceneError(path, "", "is empty (0 bytes)");
  const std::string ext = image_extension(path);
  const auto file_reader = [](std::ifstream& f) {
    return [&f](std::uint8_t* p, std::size_t n) {
      f.read(reinterpret_cast<char*>(p), static_cast<std::streamsize>(n));
      return static_cast<std::size_t>(f.gcount());
    };
  };
  {
    const std::uint64_t total = fs::file_size(path, ec);
    std::ifstream f(path, std::ios::binary);
    check_structure(file_reader(f), total, ext, path, limits);
  }
  if (ext == "png") {
    std::ifstream f(path, std::ios::binary);
    return image_detail::decode_png(file_reader(f), path, limits);
  }

  auto in = open_input(path, ext, nullptr);
  Image img = read_opened(*in, path, limits);
  in->close();
  return img;
}

Image read_image_memory(std::span<const std::uint8_t> bytes, const std::string& name_for_errors, const ImageLimits& limits) {
  if (bytes.empty()) throw SceneError(name_for_errors, "", "is empty (0 bytes)");
  const std::string ext = image_extension(name_for_errors);
  const auto memory_reader = [bytes](std::size_t& pos) {
    return [bytes, &pos](std::uint8_t* p, std::size_t n) {
      const std::size_t k = std::min(n, bytes.size() - pos);
      std::copy_n(bytes.data() + pos, k, p);
      pos += k;
      return k;
    };
  };
  std::size_t pos = 0;
  check_structure(memory_reader(pos), bytes.size(), ext, name_for_errors, limits);
  if (ext == "png") {
    pos = 0;
    return image_detail::decode_png(memory_reader(pos), name_for_errors, limits);
  }
  MemoryReader proxy(bytes, name_for_errors);
  auto in = open_input(name_for_errors, ext, &proxy);
  Image img = read_opened(*in, name_for_errors, limits);
  in->close();
  return img;
}

void write_png(const std::string& path, const Image& img) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode_png(img);
  } catch (const SceneError& e) {
    throw SceneError(path, "", e.message);
  }
  write_file_atomic(path, bytes);
}

void write_file_atomic(const std::string& path, std::span<const std::uint8_t> bytes) {
  const fs::path target(path);
  if (target.filename().empty()) throw SceneError(path, "", "is not a file name");
  std::error_code ec;
  if (fs::is_directory(target, ec)) throw SceneError(path, "", "is a directory; cannot write a file over it");
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // Built with append: GCC 12 gives a false -Wrestrict for "." + std::string.
  std::string tmp_name(".");
  tmp_name.append(target.filename().string()).append(".XXXXXX.tmp");
  std::string tmpl = (dir / tmp_name).string();

  int fd = ::mkstemps(tmpl.data(), 4);
  if (fd < 0) throw SceneError(path, "", "cannot create a temporary file in " + dir.string() + ": " + errno_text(errno));
  FileDescriptor file(fd);
  const std::string tmp = tmpl;
  try {
    write_all(file.get(), bytes.data(), bytes.size(), path);
    if (::fchmod(file.get(), new_file_mode()) != 0) throw SceneError(path, "", "cannot set the file mode: " + errno_text(errno));
    if (::fsync(file.get()) != 0) throw SceneError(path, "", "cannot flush the temporary file: " + errno_text(errno));
    if (file.close() != 0) throw SceneError(path, "", "cannot close the temporary file: " + errno_text(errno));
    if (::rename(tmp.c_str(), path.c_str()) != 0) throw SceneError(path, "", "cannot rename the temporary file into place: " + errno_text(errno));
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  // Make the rename itself durable; failing here loses nothing, so it is not an error.
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace ffr
