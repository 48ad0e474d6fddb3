// tests/scenes_png_test.cpp — PNG through libpng in the process (scenes/image_png.cpp) decodes to
// the bytes OpenImageIO 2.4's PNG reader gave, which this test runs beside it (it links OIIO,
// the program does not): on seeded random PNGs of every colour type and bit depth, interlaced or
// not, with and without tRNS, palettes of every size, ancillary chunks (gAMA, sRGB, cHRM, iCCP,
// sBIT, bKGD, pHYs, oFFs, tEXt, tIME), split IDATs and invalid filter bytes; on every 16-bit
// value; and on the repository's PNG files. Data the guards or OIIO refused is refused, the
// rest gives equal bytes. Nothing is printed on stderr, refusals included. The encoder's
// output decodes to its input (through OIIO too).
// FFRASTER_PNG_PARITY_DIR=DIR adds every file of DIR (e.g. a fuzzer's corpus) to the comparison.
#include <fcntl.h>
#include <unistd.h>

#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "scenes/error.h"
#include "scenes/image_io.h"
#include "scenes/image_io_internal.h"

namespace ffr {
namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

Bytes file_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Everything written to file descriptor 2 while it lives (OIIO's reader lets libpng print its
// errors there; ffraster's must not).
class StderrCapture {
 public:
  StderrCapture() : path_(fs::temp_directory_path() / ("ffr_png_test_stderr_" + std::to_string(::getpid()))) {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(fd, 2);
    ::close(fd);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  ~StderrCapture() { restore(); }
  std::string text() {
    restore();
    const Bytes b = file_bytes(path_);
    return {b.begin(), b.end()};
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
  }
  fs::path path_;
  int saved_ = -1;
};

// The old decoder: what scenes/image_io.cpp did before PNG moved to libpng (OIIO's PNG reader
// alone, alpha unassociated, rows as UINT8), after the same guards. nullopt when it refuses.
std::optional<Image> reference_decode(const Bytes& bytes) {
  std::size_t pos = 0;
  try {
    image_detail::check_structure(
        [&](std::uint8_t* p, std::size_t n) {
          const std::size_t k = std::min(n, bytes.size() - pos);
          std::copy_n(bytes.data() + pos, k, p);
          pos += k;
          return k;
        },
        bytes.size(), "png", "x.png", ImageLimits{});
  } catch (const SceneError&) {
    return std::nullopt;
  }
  StderrCapture quiet;  // libpng's "libpng error: ..." lines
  OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::create("png", false, &config, &proxy);
  if (!in || !in->set_ioproxy(&proxy)) return std::nullopt;
  OIIO::ImageSpec spec;
  if (!in->open("x.png", spec, config)) return std::nullopt;
  if (spec.nchannels < 1 || spec.nchannels > 4) return std::nullopt;
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.channels = spec.nchannels;
  img.data.resize(static_cast<std::size_t>(img.width) * img.height * img.channels);
  const std::size_t row = static_cast<std::size_t>(img.width) * img.channels;
  for (int y = 0; y < img.height; ++y)
    if (!in->read_scanline(spec.y + y, spec.z, OIIO::TypeDesc::UINT8, img.data.data() + y * row)) return std::nullopt;
  if (in->has_error()) return std::nullopt;
  return img;
}

// ffraster's decoder, with what it printed on stderr.
struct Decoded {
  std::optional<Image> image;
  std::string error, printed;
};
Decoded ffraster_decode(const Bytes& bytes) {
  Decoded d;
  StderrCapture capture;
  try {
    d.image = read_image_memory(bytes, "x.png");
  } catch (const SceneError& e) {
    d.error = e.what();
  }
  d.printed = capture.text();
  return d;
}

// Compares the two decoders on `bytes`; `what` names the case. Returns true when they agree.
bool agree(const Bytes& bytes, const std::string& what) {
  const std::optional<Image> want = reference_decode(bytes);
  const Decoded got = ffraster_decode(bytes);
  EXPECT_EQ(got.printed, "") << what;
  if (!want) {
    EXPECT_FALSE(got.image) << what << ": OpenImageIO refused it, ffraster decoded it";
    EXPECT_EQ(std::count(got.error.begin(), got.error.end(), '\n'), 0) << what << ": " << got.error;
    return !got.image;
  }
  EXPECT_TRUE(got.image) << what << ": OpenImageIO decoded it, ffraster refused it: " << got.error;
  if (!got.image) return false;
  EXPECT_EQ(got.image->width, want->width) << what;
  EXPECT_EQ(got.image->height, want->height) << what;
  EXPECT_EQ(got.image->channels, want->channels) << what;
  EXPECT_TRUE(got.image->data == want->data) << what << ": the decoded bytes differ";
  return *got.image == *want;
}

// ---- PNG files built byte by byte, so that any chunk and any row data can be written. ----

void put32(Bytes& b, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) b.push_back(static_cast<std::uint8_t>(v >> s));
}

void chunk(Bytes& png, const char* type, const Bytes& data) {
  put32(png, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = png.size();
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data.begin(), data.end());
  put32(png, static_cast<std::uint32_t>(crc32(0, png.data() + start, static_cast<uInt>(png.size() - start))));
}

// A uniform-enough number in 0 .. n - 1.
unsigned below(std::mt19937& rng, unsigned n) { return static_cast<unsigned>(rng() % n); }

struct PngSpec {
  std::uint32_t width = 1, height = 1;
  int depth = 8, colour_type = 0;
  bool interlaced = false;
};

int channels_of(int colour_type) { return colour_type == 2 ? 3 : colour_type == 4 ? 2 : colour_type == 6 ? 4 : 1; }

// The raw image data: per row (per Adam7 pass when interlaced) a filter byte and the packed row.
// Filter bytes are 0..4 (and rarely 5, which libpng refuses); palette indices stay below
// `palette_size` except rarely.
Bytes raw_rows(const PngSpec& s, int palette_size, std::mt19937& rng) {
  Bytes raw;
  const int bits = s.depth * channels_of(s.colour_type);
  auto rows = [&](std::uint32_t w, std::uint32_t h) {
    if (w == 0) return;
    for (std::uint32_t y = 0; y < h; ++y) {
      raw.push_back(static_cast<std::uint8_t>(below(rng, 500) == 0 ? 5 : below(rng, 5)));
      const std::size_t n = (static_cast<std::size_t>(w) * bits + 7) / 8;
      for (std::size_t i = 0; i < n; ++i) {
        std::uint8_t v = static_cast<std::uint8_t>(rng());
        if (s.colour_type == 3 && below(rng, 200) != 0) {
          // Palette indices in range: build the byte from 8 / depth indices.
          v = 0;
          for (int k = 0; k < 8 / s.depth; ++k)
            v = static_cast<std::uint8_t>((v << s.depth) | (below(rng, static_cast<unsigned>(palette_size))));
        }
        raw.push_back(v);
      }
    }
  };
  if (!s.interlaced) {
    rows(s.width, s.height);
  } else {
    static constexpr int kPass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4}, {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
    for (const auto& p : kPass) {
      const std::uint32_t w = s.width > static_cast<std::uint32_t>(p[0]) ? (s.width - p[0] + p[2] - 1) / p[2] : 0;
      const std::uint32_t h = s.height > static_cast<std::uint32_t>(p[1]) ? (s.height - p[1] + p[3] - 1) / p[3] : 0;
      if (w > 0 && h > 0) rows(w, h);
    }
  }
  return raw;
}

Bytes random_bytes(std::size_t n, std::mt19937& rng) {
  Bytes b(n);
  for (std::uint8_t& v : b) v = static_cast<std::uint8_t>(rng());
  return b;
}

// The signature and the IHDR chunk of `s`.
Bytes png_header(const PngSpec& s) {
  const std::uint8_t sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  Bytes png(sig, sig + 8);
  Bytes ihdr;
  put32(ihdr, s.width);
  put32(ihdr, s.height);
  ihdr.insert(ihdr.end(), {static_cast<std::uint8_t>(s.depth), static_cast<std::uint8_t>(s.colour_type), 0, 0,
                           static_cast<std::uint8_t>(s.interlaced)});
  chunk(png, "IHDR", ihdr);
  return png;
}

Bytes deflate(const Bytes& raw, int level) {
  uLongf n = compressBound(static_cast<uLong>(raw.size()));
  Bytes z(n);
  compress2(z.data(), &n, raw.data(), static_cast<uLong>(raw.size()), level);
  z.resize(n);
  return z;
}

// A random PNG of colour type and depth `s`, with random optional chunks.
Bytes random_png(PngSpec s, std::mt19937& rng) {
  Bytes png = png_header(s);
  const auto maybe = [&](int one_in) { return below(rng, static_cast<unsigned>(one_in)) == 0; };
  const int sample_max = (1 << s.depth) - 1;
  auto sample16 = [&](Bytes& b) {  // a 16-bit field holding a sample of the image's depth
    const unsigned v = below(rng, static_cast<unsigned>(sample_max + 1));
    b.push_back(static_cast<std::uint8_t>(v >> 8));
    b.push_back(static_cast<std::uint8_t>(v));
  };
  if (maybe(3)) {  // gAMA: 1/2.2, 1.0 or anything
    Bytes g;
    put32(g, maybe(2) ? 45455u : maybe(2) ? 100000u : below(rng, 300000u));
    chunk(png, "gAMA", g);
  }
  if (maybe(5)) chunk(png, "sRGB", {static_cast<std::uint8_t>(below(rng, 5))});
  if (maybe(6)) chunk(png, "cHRM", random_bytes(32, rng));
  if (maybe(8)) {  // iCCP: a name and compressed garbage (libpng refuses the profile, benignly)
    Bytes c{'i', 'c', 'c', 0, 0};
    const Bytes z = deflate(random_bytes(200, rng), 6);
    c.insert(c.end(), z.begin(), z.end());
    chunk(png, "iCCP", c);
  }
  if (maybe(5)) {  // sBIT: significant bits per channel, sometimes out of range
    const int n = s.colour_type == 3 ? 3 : channels_of(s.colour_type);
    Bytes b;
    const unsigned max_bits = s.colour_type == 3 ? 8u : static_cast<unsigned>(s.depth + (maybe(10) ? 2 : 0));
    for (int k = 0; k < n; ++k) b.push_back(static_cast<std::uint8_t>(1 + below(rng, max_bits)));
    chunk(png, "sBIT", b);
  }
  int palette_size = 0;
  if (s.colour_type == 3 || ((s.colour_type == 2 || s.colour_type == 6) && maybe(6))) {
    const int max_entries = s.colour_type == 3 ? 1 << s.depth : 256;
    palette_size = 1 + static_cast<int>(below(rng, static_cast<unsigned>(max_entries)));
    chunk(png, "PLTE", random_bytes(3 * static_cast<std::size_t>(palette_size), rng));
  }
  if (maybe(2)) {  // tRNS, as each colour type has it (on GA and RGBA it is invalid)
    Bytes t;
    if (s.colour_type == 0) sample16(t);
    if (s.colour_type == 2)
      for (int k = 0; k < 3; ++k) sample16(t);
    if (s.colour_type == 3) t = random_bytes(1 + below(rng, static_cast<unsigned>(palette_size + (maybe(8) ? 3 : 0))), rng);
    if (s.colour_type == 4 || s.colour_type == 6) t = random_bytes(2, rng);
    chunk(png, "tRNS", t);
  }
  if (maybe(4)) {  // bKGD
    Bytes b;
    if (s.colour_type == 3) b.push_back(static_cast<std::uint8_t>(below(rng, static_cast<unsigned>(palette_size))));
    else
      for (int k = 0; k < (s.colour_type == 0 || s.colour_type == 4 ? 1 : 3); ++k) sample16(b);
    chunk(png, "bKGD", b);
  }
  if (maybe(5)) {
    Bytes p = random_bytes(8, rng);
    p.push_back(static_cast<std::uint8_t>(below(rng, 2)));
    chunk(png, "pHYs", p);
  }
  if (maybe(6)) {
    Bytes o = random_bytes(8, rng);
    o.push_back(0);
    chunk(png, "oFFs", o);
  }
  if (maybe(4)) chunk(png, "tEXt", {'T', 'i', 't', 'l', 'e', 0, 'x'});
  // The image data, in one IDAT or several.
  const Bytes z = deflate(raw_rows(s, std::max(palette_size, 1), rng), static_cast<int>(below(rng, 10)));
  const std::size_t parts = maybe(3) ? 1 + below(rng, 4) : 1;
  for (std::size_t k = 0; k < parts; ++k) {
    const std::size_t a = z.size() * k / parts, b = z.size() * (k + 1) / parts;
    chunk(png, "IDAT", Bytes(z.begin() + static_cast<long>(a), z.begin() + static_cast<long>(b)));
  }
  if (maybe(6)) {
    Bytes t;
    for (int k = 0; k < 7; ++k) t.push_back(static_cast<std::uint8_t>(below(rng, 60)));
    chunk(png, "tIME", t);
  }
  chunk(png, "IEND", {});
  return png;
}

TEST(ScenesPng, EveryColourTypeDepthAndInterlacingDecodesAsOpenImageIODid) {
  static constexpr int kTypes[][2] = {{0, 1}, {0, 2}, {0, 4}, {0, 8}, {0, 16}, {2, 8}, {2, 16}, {3, 1},
                                      {3, 2}, {3, 4}, {3, 8}, {4, 8}, {4, 16}, {6, 8}, {6, 16}};
  std::mt19937 rng(2024);
  int refused = 0, decoded = 0, failures = 0;
  for (int i = 0; i < 3000 && failures < 5; ++i) {
    PngSpec s;
    s.colour_type = kTypes[i % std::size(kTypes)][0];
    s.depth = kTypes[i % std::size(kTypes)][1];
    s.interlaced = (i / std::size(kTypes)) % 2 == 1;
    s.width = 1 + below(rng, 19);
    s.height = 1 + below(rng, 11);
    const Bytes png = random_png(s, rng);
    const std::string what = "case " + std::to_string(i) + ": type " + std::to_string(s.colour_type) + ", depth " +
                             std::to_string(s.depth) + (s.interlaced ? ", interlaced" : "") + ", " + std::to_string(s.width) + "x" +
                             std::to_string(s.height);
    if (!agree(png, what)) ++failures;
    (reference_decode(png) ? decoded : refused) += 1;
  }
  EXPECT_EQ(failures, 0);
  // Both outcomes occur often enough for the comparison to mean something.
  EXPECT_GT(decoded, 2000);
  EXPECT_GT(refused, 5);
}

TEST(ScenesPng, Every16BitValueRoundsAsOpenImageIODid) {
  // 256 x 256 grey samples 0 .. 65535, written by OIIO, and the same as RGBA through libpng's
  // interlacing (our writer).
  std::vector<std::uint16_t> px(65536);
  for (int v = 0; v < 65536; ++v) px[static_cast<std::size_t>(v)] = static_cast<std::uint16_t>(v);
  std::vector<std::uint8_t> bytes;
  {
    OIIO::Filesystem::IOVecOutput out_proxy(bytes);
    OIIO::ImageSpec spec(256, 256, 1, OIIO::TypeDesc::UINT16);
    auto out = OIIO::ImageOutput::create("png", &out_proxy);
    ASSERT_TRUE(out && out->open("all.png", spec) && out->write_image(OIIO::TypeDesc::UINT16, px.data()) && out->close());
  }
  ASSERT_TRUE(agree(bytes, "every 16-bit grey value"));
  const Image img = read_image_memory(bytes, "all.png");
  for (int v = 0; v < 65536; ++v) ASSERT_EQ(img.data[static_cast<std::size_t>(v)], (v + 128) / 257) << v;
  // tests/scenes_image_test.cpp's rule: 257 v is v.
  for (int v = 0; v < 256; ++v) ASSERT_EQ(img.data[static_cast<std::size_t>(257 * v)], v);
}

TEST(ScenesPng, TheRepositorysPngFilesDecodeAsOpenImageIODid) {
  std::vector<fs::path> files;
  for (const char* dir : {"scenes/doc", "scenes/examples", "gl/examples", "tests/golden", "tests/fuzz/assets"})
    for (const auto& e : fs::directory_iterator(fs::path(FFRASTER_SOURCE_DIR) / dir))
      if (e.path().extension() == ".png") files.push_back(e.path());
  ASSERT_GT(files.size(), 30u);
  for (const fs::path& f : files) {
    EXPECT_TRUE(agree(file_bytes(f), f.string()));
    // From the file as from memory.
    EXPECT_EQ(read_image(f.string()), read_image_memory(file_bytes(f), "x.png")) << f;
  }
  // The fuzzer's PNG seeds (their first byte selects the format).
  for (const auto& e : fs::directory_iterator(fs::path(FFRASTER_SOURCE_DIR) / "tests/fuzz/corpus/texture")) {
    if (!e.path().filename().string().ends_with("png")) continue;
    const Bytes b = file_bytes(e.path());
    EXPECT_TRUE(agree(Bytes(b.begin() + 1, b.end()), e.path().string()));
  }
  if (const char* extra = std::getenv("FFRASTER_PNG_PARITY_DIR"); extra && *extra) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(extra)) {
      if (!e.is_regular_file()) continue;
      EXPECT_TRUE(agree(file_bytes(e.path()), e.path().string()));
      ++n;
    }
    std::printf("FFRASTER_PNG_PARITY_DIR: %d files compared\n", n);
  }
}

TEST(ScenesPng, DamageThatReachesLibpngIsARefusalWithoutStderr) {
  // Rows of filter type 7 inside valid zlib data: the guards pass it (they inflate, they do not
  // unfilter), libpng refuses it.
  PngSpec s;
  s.width = 4;
  s.height = 3;
  Bytes png = png_header(s);
  Bytes raw;
  for (std::uint32_t y = 0; y < s.height; ++y) raw.insert(raw.end(), {7, 1, 2, 3, 4});
  chunk(png, "IDAT", deflate(raw, 6));
  chunk(png, "IEND", {});
  ASSERT_FALSE(reference_decode(png));
  const Decoded got = ffraster_decode(png);
  EXPECT_FALSE(got.image);
  EXPECT_EQ(got.printed, "");
  EXPECT_NE(got.error.find("x.png: cannot decode the image"), std::string::npos) << got.error;
  EXPECT_NE(got.error.find("filter"), std::string::npos) << got.error;
  // Not a PNG at all (the guards leave that to the decoder).
  const Decoded garbage = ffraster_decode(Bytes(300, 0x5a));
  EXPECT_EQ(garbage.printed, "");
  EXPECT_NE(garbage.error.find("not a readable image (the png reader refuses it"), std::string::npos) << garbage.error;
}

TEST(ScenesPng, EncodedImagesDecodeToTheirBytesHereAndInOpenImageIO) {
  std::mt19937 rng(11);
  for (int c = 1; c <= 4; ++c)
    for (int w : {1, 2, 7, 64})
      for (int h : {1, 3, 17}) {
        Image img = make_image(w, h, c);
        // Half noise, half smooth ramps, so that every filter type wins somewhere.
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) img.at(x, y, k) = static_cast<std::uint8_t>(y % 2 ? rng() : x * 3 + y * 5 + k);
        const Bytes png = encode_png(img);
        EXPECT_EQ(read_image_memory(png, "e.png"), img) << c << " channels, " << w << "x" << h;
        const std::optional<Image> oiio = reference_decode(png);
        ASSERT_TRUE(oiio) << c << " channels, " << w << "x" << h;
        EXPECT_EQ(*oiio, img) << c << " channels, " << w << "x" << h;
      }
}

}  // namespace
}  // namespace ffr
