// raster/framebuffer.cpp — construction and clears of the colour and depth buffers
// (GL 1.5 §4.2.3). The clear depth is converted exactly as fragment depths are.
#include "raster/framebuffer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "raster/fixed.h"
#include "raster/parallel.h"

namespace ffr {

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > kMaxFramebufferSize || height > kMaxFramebufferSize)
    throw std::invalid_argument("Framebuffer: size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is not in 1.." + std::to_string(kMaxFramebufferSize));
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  color_.assign(n, Rgba8{});
  depth_.assign(n, depth_from_unit(1.0));
  stencil_.assign(n, 0);
}

namespace {

// Buffers of at least this many pixels are cleared in blocks of rows on OpenMP's default number
// of threads (OMP_NUM_THREADS); a 1080p clear is 8 MB per buffer, memory-bound on one core.
constexpr std::size_t kParallelClear = std::size_t{1} << 18;

template <class T>
void fill_parallel(std::vector<T>& v, T value) {
  if (v.size() < kParallelClear) {
    std::fill(v.begin(), v.end(), value);
    return;
  }
  constexpr std::size_t kBlock = std::size_t{1} << 16;
  const int blocks = static_cast<int>((v.size() + kBlock - 1) / kBlock);
  parallel_for(blocks, 0, [&](int b) {
    const std::size_t first = static_cast<std::size_t>(b) * kBlock, last = std::min(v.size(), first + kBlock);
    std::fill(v.begin() + static_cast<std::ptrdiff_t>(first), v.begin() + static_cast<std::ptrdiff_t>(last), value);
  });
}

}  // namespace

PixelRect clear_rect(int width, int height, const std::optional<std::array<int, 4>>& scissor) {
  PixelRect r{0, 0, width, height};
  if (!scissor) return r;
  const auto& [x, y, w, h] = *scissor;
  r.x0 = std::max(r.x0, x), r.y0 = std::max(r.y0, y);
  r.x1 = static_cast<int>(std::min<long long>(r.x1, static_cast<long long>(x) + w));
  r.y1 = static_cast<int>(std::min<long long>(r.y1, static_cast<long long>(y) + h));
  return r;
}

void Framebuffer::clear_color(Rgba8 c) { fill_parallel(color_, c); }

void Framebuffer::clear_color(Rgba8 c, std::array<bool, 4> mask) {
  for (Rgba8& p : color_) p = {mask[0] ? c.r : p.r, mask[1] ? c.g : p.g, mask[2] ? c.b : p.b, mask[3] ? c.a : p.a};
}

void Framebuffer::clear_depth(double d) { fill_parallel(depth_, depth_from_unit(d)); }

void Framebuffer::clear_color(Rgba8 c, std::array<bool, 4> mask, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width_), y1 = std::min(y1, height_);
  if (x0 == 0 && y0 == 0 && x1 == width_ && y1 == height_) return clear_color(c, mask);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      Rgba8& p = color_[index(x, y)];
      p = {mask[0] ? c.r : p.r, mask[1] ? c.g : p.g, mask[2] ? c.b : p.b, mask[3] ? c.a : p.a};
    }
}

void Framebuffer::clear_depth(double d, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width_), y1 = std::min(y1, height_);
  if (x0 == 0 && y0 == 0 && x1 == width_ && y1 == height_) return clear_depth(d);
  const std::uint32_t v = depth_from_unit(d);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) depth_[index(x, y)] = v;
}

void Framebuffer::clear_stencil(std::uint8_t s, std::uint8_t mask, int x0, int y0, int x1, int y1) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width_), y1 = std::min(y1, height_);
  const auto keep = static_cast<std::uint8_t>(~mask), set = static_cast<std::uint8_t>(s & mask);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      std::uint8_t& v = stencil_[index(x, y)];
      v = static_cast<std::uint8_t>((v & keep) | set);
    }
}

}  // namespace ffr
