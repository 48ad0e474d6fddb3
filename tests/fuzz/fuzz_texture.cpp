// tests/fuzz/fuzz_texture.cpp — libFuzzer target for texture decoding through the loader's path:
// bytes -> read_image_memory() under a file name whose extension picks the decoder (the first
// byte chooses PNG, TGA, BMP, JPEG, TIFF, PNM, HDR, EXR or a name without an extension) -> to_teximage() for every base format the channels fit (channel_fit_error() decides,
// as the loader does) -> Texture::make_2d() and its mipmap chain.
// The contract: SceneError is fine; crashes, undefined behaviour, leaks, hangs and any other
// exception are not. Images are capped at 256 x 256 through ImageLimits so each run stays fast.
// A decoded image also round-trips: encode_png() and reading it back give the same bytes.
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>

#include <OpenImageIO/imageio.h>

#include "raster/texture.h"
#include "scenes/error.h"
#include "scenes/image_io.h"

namespace {

// The selector byte's meaning (kept by tests/scenes_robust_test.cpp's regression loader).
const char* const kNames[] = {"fuzz.png", "fuzz.tga", "fuzz.bmp", "fuzz.jpg", "fuzz.tif", "fuzz.ppm", "fuzz.hdr", "fuzz", "fuzz.exr"};
constexpr ffr::BaseFormat kFormats[] = {ffr::BaseFormat::Alpha,     ffr::BaseFormat::Luminance, ffr::BaseFormat::LuminanceAlpha,
                                        ffr::BaseFormat::Intensity, ffr::BaseFormat::Rgb,       ffr::BaseFormat::Rgba};

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_texture: %s\n", what);
  std::abort();
}

}  // namespace

// One thread in OIIO and none in OpenEXR: each read is small, and OpenEXR's pool hands every
// scanline to a worker, whose hand-off costs far more than decoding a small input.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  OIIO::attribute("threads", 1);
  OIIO::attribute("exr_threads", -1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ffr;
  if (size < 1) return 0;
  const std::string name = kNames[data[0] % std::size(kNames)];
  const std::span<const std::uint8_t> bytes(data + 1, size - 1);
  ImageLimits limits;
  limits.max_width = limits.max_height = 256;

  Image img;
  try {
    img = read_image_memory(bytes, name, limits);
  } catch (const SceneError& e) {
    if (e.message.empty()) fail("a SceneError without a message");
    return 0;
  }
  if (img.width < 1 || img.height < 1 || img.width > 256 || img.height > 256 || img.channels < 1 || img.channels > 4 ||
      img.data.size() != static_cast<std::size_t>(img.width) * img.height * img.channels)
    fail("read_image_memory returned an inconsistent image");

  for (BaseFormat f : kFormats) {
    const std::string why = channel_fit_error(img.channels, f);
    try {
      TexImage t = to_teximage(img, f);
      if (!why.empty()) fail("to_teximage accepted channels that channel_fit_error refuses");
      Texture tex = Texture::make_2d(f, {std::move(t)});
      tex.generate_mipmaps();
    } catch (const std::invalid_argument&) {
      if (why.empty()) fail("to_teximage or Texture refused channels that channel_fit_error accepts");
    }
  }

  // Round trip: the bytes as they are, through the PNG writer and reader.
  const std::vector<std::uint8_t> png = encode_png(img);
  try {
    if (read_image_memory(png, "roundtrip.png", limits) != img) fail("PNG round trip changed the image");
  } catch (const SceneError&) {
    fail("cannot read back the PNG encode_png wrote");
  }
  return 0;
}
