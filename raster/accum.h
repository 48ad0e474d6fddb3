// raster/accum.h — the accumulation buffer (GL 1.5 §4.2.4): 16 bits per component, its five
// operations between it and the colour buffer, and its clear.
// In: an operation, its value, the pixels it touches (the scissor box), the colour mask for
// RETURN. Out: the accumulation buffer, or (RETURN) the colour buffer.
//
// The declared arithmetic (docs/datapath.md, "The accumulation buffer"). An entry is a signed
// integer A in [-32767, 32767] standing for A/32767 in [-1, 1]; a colour component is c in
// [0, 255] standing for c/255. Every operation computes its exact rational result from the
// float value v as given, rounds it once to the nearest integer (ties to even) and clamps it:
//   ACCUM   A' = clamp(A + rnd(v · c · 32767/255))        LOAD   A' = clamp(rnd(v · c · 32767/255))
//   ADD     A' = clamp(A + rnd(v · 32767))                 MULT   A' = clamp(rnd(v · A))
//   RETURN  c' = clamp01(rnd(v · A · 255/32767)), written through the colour mask
// clamp to [-32767, 32767] (the buffer's range, GL's [-1, 1]), clamp01 to [0, 255]. A NaN value
// counts as 0. ACCUM rounds its increment, not the sum, so a pixel's result does not depend on
// whether A is odd or even.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "raster/framebuffer.h"

namespace ffr {

enum class AccumOp : std::uint8_t { Accum, Load, Return, Mult, Add };

inline constexpr int kAccumOne = 32767;  // the entry that stands for 1

// rnd(v · num / den) of the model above, exact, saturated to ±2^20 (beyond every clamp): v a
// float (NaN -> 0, infinities saturate unless num is 0), num and den integers,
// 0 < den < 2^26 (the 128-bit products need it; the operations' are 1, 255 and 32767),
// |num| < 2^31.
std::int32_t accum_round(float v, std::int64_t num, std::int64_t den);

class AccumBuffer {
 public:
  AccumBuffer() = default;
  AccumBuffer(int width, int height);  // every entry 0
  int width() const { return width_; }
  int height() const { return height_; }
  // Entry k (0 red … 3 alpha) of pixel (x, y).
  std::int16_t at(int x, int y, int k) const { return values_[index(x, y) + static_cast<std::size_t>(k)]; }
  std::int16_t& at(int x, int y, int k) { return values_[index(x, y) + static_cast<std::size_t>(k)]; }
  std::int16_t* row(int y) { return values_.data() + index(0, y); }
  const std::int16_t* row(int y) const { return values_.data() + index(0, y); }
  friend bool operator==(const AccumBuffer&, const AccumBuffer&) = default;

 private:
  std::size_t index(int x, int y) const { return 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)); }
  int width_ = 0, height_ = 0;
  std::vector<std::int16_t> values_;
};

// glClear of the accumulation buffer with glClearAccum's colour (each clamped to [-1, 1], then
// rnd(v · 32767)) in the rectangle (clipped to the buffer).
void clear_accum(AccumBuffer& a, std::array<float, 4> color, const PixelRect& r);

// glAccum over the rectangle (clipped to both buffers, which must have the same size): tables
// per colour value and per entry, so each pixel costs lookups and adds.
void accumulate(AccumBuffer& a, Framebuffer& fb, AccumOp op, float value, const PixelRect& r, std::array<bool, 4> color_mask);
// The same, each pixel's result computed on its own from the formulas (accum_round() per entry).
void accumulate_reference(AccumBuffer& a, Framebuffer& fb, AccumOp op, float value, const PixelRect& r,
                          std::array<bool, 4> color_mask);

}  // namespace ffr
