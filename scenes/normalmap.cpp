// scenes/normalmap.cpp — height map -> tangent-space normal map (docs/article.md §5).
// In: Image, first channel as height H = byte / 255, top row first. Out: RGB Image, top row first.
// The gradient is exact in double (sums of at most 8 bytes over 2 or 8); the normal and its
// packing are double too, so with -ffp-contract=off the bytes are the same everywhere.
#include "scenes/normalmap.h"

#include <cmath>
#include <stdexcept>

namespace ffr {

std::uint8_t pack_signed_unit(double c) {
  // 255 (0.5 + 0.5 c) = 127.5 + 127.5 c, rounded half up: floor(127.5 c + 128).
  const double v = std::floor(127.5 * c + 128.0);
  return static_cast<std::uint8_t>(v < 0.0 ? 0.0 : v > 255.0 ? 255.0 : v);
}

Image height_to_normal_map(const Image& height, const NormalMapOptions& options) {
  if (height.width < 1 || height.height < 1 || height.channels < 1 ||
      height.data.size() != static_cast<std::size_t>(height.width) * height.height * height.channels)
    throw std::invalid_argument("height_to_normal_map: empty or inconsistent height image");
  if (!std::isfinite(options.strength)) throw std::invalid_argument("height_to_normal_map: strength must be finite");

  const int w = height.width, h = height.height;
  const bool wrap = options.edges == HeightEdges::Wrap;
  auto fix = [wrap](int i, int n) { return wrap ? ((i % n) + n) % n : (i < 0 ? 0 : i >= n ? n - 1 : i); };
  // H at column x and image row y (row 0 = top); neighbours outside by the edge rule.
  auto H = [&](int x, int y) { return static_cast<int>(height.at(fix(x, w), fix(y, h), 0)); };

  Image out;
  out.width = w;
  out.height = h;
  out.channels = 3;
  out.data.resize(static_cast<std::size_t>(w) * h * 3);
  const double s = options.strength;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      // Integer differences first (exact), in units of 1/255 height per texel, times the divisor.
      int du_num, dv_num, div;
      if (options.gradient == HeightGradient::Sobel) {
        du_num = (H(x + 1, y - 1) - H(x - 1, y - 1)) + 2 * (H(x + 1, y) - H(x - 1, y)) + (H(x + 1, y + 1) - H(x - 1, y + 1));
        // v grows upwards: the row above (y - 1) is +v.
        dv_num = (H(x - 1, y - 1) - H(x - 1, y + 1)) + 2 * (H(x, y - 1) - H(x, y + 1)) + (H(x + 1, y - 1) - H(x + 1, y + 1));
        div = 8;
      } else {
        du_num = H(x + 1, y) - H(x - 1, y);
        dv_num = H(x, y - 1) - H(x, y + 1);
        div = 2;
      }
      const double dhdu = du_num / (255.0 * div), dhdv = dv_num / (255.0 * div);
      const double nx = -dhdu * s, ny = -dhdv * s;
      const double len = std::sqrt(nx * nx + ny * ny + 1.0);
      std::uint8_t* d = &out.at(x, y, 0);
      d[0] = pack_signed_unit(nx / len);
      d[1] = pack_signed_unit(ny / len);
      d[2] = pack_signed_unit(1.0 / len);
    }
  }
  return out;
}

}  // namespace ffr
