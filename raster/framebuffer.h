// raster/framebuffer.h — the colour, depth and stencil buffers draw() writes (GL 1.5 §4.1,
// §4.2.3). In: a size, clear values. Out: an RGBA8 colour buffer, a 32-bit unsigned normalized
// depth buffer and an 8-bit stencil buffer, row 0 at window y = 0 (the bottom row, GL order), x
// left to right.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "combiners/unorm8.h"

namespace ffr {

// Pixels x0 <= x < x1, y0 <= y < y1 in window coordinates.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  friend bool operator==(const PixelRect&, const PixelRect&) = default;
};

// The pixels glClear touches in a width x height buffer (GL 1.5 §4.2.3): all of them, or with
// the scissor test on those inside the box {x, y, w, h} (w, h >= 0; sums that overflow int
// are taken in 64 bits).
PixelRect clear_rect(int width, int height, const std::optional<std::array<int, 4>>& scissor);

// Colour buffer RGBA8 and a depth buffer, row 0 at window y = 0 (the bottom, GL order).
class Framebuffer {
 public:
  Framebuffer() = default;
  // Throws std::invalid_argument on non-positive sizes or sizes above kMaxFramebufferSize
  // (raster/fixed.h: the fixed-point budget assumes it). Colour starts (0,0,0,0), depth 1.0.
  Framebuffer(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  // glClear of the colour buffer with the clear colour (GL 1.5 §4.2.3). The second form
  // honours a colour mask (glColorMask), per component.
  void clear_color(Rgba8 c);
  void clear_color(Rgba8 c, std::array<bool, 4> mask);
  // glClear of the depth buffer: d clamped to [0, 1], converted like a fragment's depth
  // (depth_from_unit in raster/fixed.h: round(d · (2^32 - 1)), ties to even).
  void clear_depth(double d = 1.0);
  // The same restricted to the pixels x0 <= x < x1, y0 <= y < y1 (clipped to the buffer): glClear
  // with the scissor test on (GL 1.5 §4.2.3).
  void clear_color(Rgba8 c, std::array<bool, 4> mask, int x0, int y0, int x1, int y1);
  void clear_depth(double d, int x0, int y0, int x1, int y1);
  // glClear of the stencil buffer: the bits of `mask` (glStencilMask) take those of s, in the
  // pixels x0 <= x < x1, y0 <= y < y1 (clipped to the buffer).
  void clear_stencil(std::uint8_t s, std::uint8_t mask, int x0, int y0, int x1, int y1);
  Rgba8& pixel(int x, int y) { return color_[index(x, y)]; }
  Rgba8 pixel(int x, int y) const { return color_[index(x, y)]; }
  std::uint32_t depth_at(int x, int y) const { return depth_[index(x, y)]; }
  std::span<Rgba8> color() { return color_; }
  std::span<const Rgba8> color() const { return color_; }
  std::span<std::uint32_t> depth() { return depth_; }
  std::span<const std::uint32_t> depth() const { return depth_; }
  std::span<std::uint8_t> stencil() { return stencil_; }
  std::span<const std::uint8_t> stencil() const { return stencil_; }
  // Row y of each buffer (width() entries).
  Rgba8* color_row(int y) { return color_.data() + index(0, y); }
  std::uint32_t* depth_row(int y) { return depth_.data() + index(0, y); }
  std::uint8_t* stencil_row(int y) { return stencil_.data() + index(0, y); }
  // The same size and the same bytes in every buffer.
  friend bool operator==(const Framebuffer&, const Framebuffer&) = default;

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x); }
  int width_ = 0, height_ = 0;
  std::vector<Rgba8> color_;
  std::vector<std::uint32_t> depth_;  // 32-bit unsigned normalized, window z in [0,1]
  std::vector<std::uint8_t> stencil_;  // 8-bit stencil indices, 0 at first
};

}  // namespace ffr
