// scenes/image_io.cpp — reading images and the atomic write (scenes/image_io.h): the reader
// chosen by extension and started only after the pre-decode guards (image_guards.cpp); PNG
// decoded in the process (image_png.cpp), the other formats by OpenImageIO in the module
// (scenes/oiio_module.h), loaded when the first of them is read. The row-order conversions are
// in image_rows.cpp. In: files or bytes; Image. Out: Image, PNG files.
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
#include <string_view>

#include "scenes/error.h"
#include "scenes/image_io_internal.h"
#include "scenes/input_file.h"
#include "scenes/oiio_module.h"

namespace ffr {

namespace {

using image_detail::check_structure;

namespace fs = std::filesystem;

std::string errno_text(int e) { return std::strerror(e); }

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

// A format other than PNG through the module: open (OIIO reads the header), check the header
// against the limits, allocate, read.
Image read_with_module(const std::string& name, const std::string& ext, bool from_memory, std::span<const std::uint8_t> bytes,
                       const ImageLimits& limits) {
  std::string why;
  const oiio::Module* m = oiio::module(&why);
  if (m == nullptr) throw SceneError(name, "", "." + ext + " images are read with OpenImageIO, and " + why);
  oiio::ImageHeader h;
  std::string error;
  const std::unique_ptr<oiio::Reader, void (*)(oiio::Reader*) noexcept> reader(m->open(name, ext, from_memory, bytes, h, error),
                                                                                m->close);
  if (!reader) throw SceneError(name, "", error);
  if (h.depth > 1) throw SceneError(name, "", "is a volume image (depth " + std::to_string(h.depth) + "); only 2D images are supported");
  check_image_size(h.width, h.height, limits, name);
  if (h.channels < 1 || h.channels > 4)
    throw SceneError(name, "", "has " + std::to_string(h.channels) + " channels; 1 to 4 are supported");
  Image img;
  img.width = h.width;
  img.height = h.height;
  img.channels = h.channels;
  img.data.resize(static_cast<std::size_t>(img.width) * img.height * img.channels);
  if (!m->read(*reader, img.data.data(), error)) throw SceneError(name, "", error);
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
  return read_with_module(path, ext, false, {}, limits);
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
  return read_with_module(name_for_errors, ext, true, bytes, limits);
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
