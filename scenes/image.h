// scenes/image.h — the 8-bit image value of scenes/: what image files decode to and PNGs are
// written from (scenes/image_io.h), and what the OpenImageIO module fills (scenes/oiio_module.h,
// which is why it stands alone: the module includes nothing of raster/).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ffr {

// An 8-bit image in file order: row 0 is the TOP row; channels interleaved, 1..4 of them.
// channels: 1 = grey, 2 = grey + alpha, 3 = RGB, 4 = RGBA (the alpha channel, if any, is last).
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> data;  // width * height * channels bytes

  std::uint8_t& at(int x, int y, int c) {
    return data[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
  std::uint8_t at(int x, int y, int c) const {
    return data[(static_cast<std::size_t>(y) * width + x) * channels + c];
  }
  friend bool operator==(const Image&, const Image&) = default;
};

}  // namespace ffr
