// raster/fixed.h — the number formats of geometry, setup and traversal, their limits, and the
// overflow budget that ties them together (docs/datapath.md §8, GL 1.5 §3.5.1).
// In: window coordinates as doubles. Out: vertices snapped to 1/256 pixel (ties to even), the
// exact integer edge functions built from them, and the two rounding helpers every later stage
// uses (round_even, to_unorm8_unit). Nothing here allocates or has state.
#pragma once

#include <cstdint>

namespace ffr {

// ---------------------------------------------------------------------------------------------
// Limits.
// ---------------------------------------------------------------------------------------------

// The largest framebuffer width or height (llvmpipe's MAX_VIEWPORT_DIMS / max 2D texture size).
inline constexpr int kMaxFramebufferSize = 16384;

// Sub-pixel precision of snapped vertices: 8 bits, 1/256 pixel (llvmpipe's FIXED_ORDER).
inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixel = std::int64_t{1} << kSubpixelBits;

// The guard band: every primitive is clipped (in clip space, by planes built from the viewport)
// to window x, y in [-kGuardBand, +kGuardBand]. It is twice the largest framebuffer, so no pixel
// of any framebuffer is ever near a guard-band edge; clipping at it never changes which pixel
// centres inside the framebuffer are covered (beyond the rounding of the new vertices).
inline constexpr int kGuardBand = 32768;  // 2^15 pixels

// ---------------------------------------------------------------------------------------------
// Formats, named by what they hold.
// ---------------------------------------------------------------------------------------------

// A snapped window coordinate in 1/256 pixel: x_fx = round_even(256 · x_window). The pixel
// centre of pixel column px is at 256·px + 128.
using Fx24_8 = std::int32_t;

// An edge function value E(p) = (b - a) × (p - a) of two snapped vertices a, b and a point p on
// the 1/256 grid, in units of (1/256 pixel)^2: exact, signed, 64 bits.
using EdgeValue = std::int64_t;

// ---------------------------------------------------------------------------------------------
// Overflow budget.
//   |x_fx|, |y_fx|            <= 2^15 · 2^8            = 2^23      (guard band, after clamping)
//   pixel centre coordinates   in [0, 2^14 · 2^8)       < 2^22      (framebuffer)
//   coordinate differences    <= 2^23 + 2^23           = 2^24      (vertex - vertex, centre - vertex)
//   one edge function          |dx·(py-ay)| + |dy·(px-ax)| <= 2 · 2^24 · 2^24 = 2^49
//   edge x/y steps per pixel   256 · |dy| <= 2^8 · 2^24 = 2^32
//   row-walker numerators      |c| + |b · py| + 1 <= 2^49 + 2^32 · 2^14 + 1 < 2^50
//   sum of three edges (2·area) for a covered pixel <= 3 · 2^49 < 2^51
// So every edge quantity fits an int64 with 13 bits to spare, and — the property interpolation
// relies on — every edge value converts to a double exactly (|E| < 2^53), so the fast path
// (edge values by integer increments) and the reference (by direct products) feed bit-identical
// doubles into the same interpolation formulas.
// ---------------------------------------------------------------------------------------------
inline constexpr std::int64_t kMaxCoordFx = std::int64_t{kGuardBand} * kSubpixel;
inline constexpr std::int64_t kMaxDiffFx = 2 * kMaxCoordFx;
inline constexpr std::int64_t kMaxEdgeValue = 2 * kMaxDiffFx * kMaxDiffFx;
inline constexpr std::int64_t kMaxEdgeStep = kSubpixel * kMaxDiffFx;
inline constexpr std::int64_t kMaxWalkerNumerator = kMaxEdgeValue + kMaxEdgeStep * kMaxFramebufferSize + 1;
static_assert(kMaxCoordFx <= (std::int64_t{1} << 23), "snapped coordinates must fit 24 bits");
static_assert(kMaxCoordFx < INT32_MAX / 2, "Fx24_8 holds a snapped coordinate with room to spare");
static_assert(std::int64_t{kMaxFramebufferSize} * kSubpixel <= kMaxCoordFx / 2,
              "the framebuffer lies well inside the guard band");
static_assert(kMaxEdgeValue <= (std::int64_t{1} << 49), "edge values need at most 50 bits");
static_assert(kMaxWalkerNumerator < (std::int64_t{1} << 50), "row walkers need at most 51 bits");
static_assert(3 * kMaxEdgeValue < (std::int64_t{1} << 53), "edge values and their sums convert to double exactly");

// ---------------------------------------------------------------------------------------------
// Rounding. The datapath rounds to nearest with ties to even everywhere it leaves a double:
// vertex snapping (like lrintf in the default rounding mode), depth, and the 8-bit colour and
// fog conversions. The classic add-and-subtract of 1.5·2^52 does it in two additions on every
// IEEE-754 machine without depending on the rounding mode's library support, and the build's
// -ffp-contract=off (and no -ffast-math) keeps the compiler from folding it.
//   valid for |x| < 2^51; the result is the nearest integer, ties to even.
// ---------------------------------------------------------------------------------------------
inline double round_even(double x) {
  constexpr double kMagic = 6755399441055744.0;  // 1.5 · 2^52
  return (x + kMagic) - kMagic;
}

// The same for a float, valid for |x| < 2^22 (the magic 1.5·2^23).
inline float round_even_f(float x) {
  constexpr float kMagic = 12582912.0f;
  return (x + kMagic) - kMagic;
}

// Floor division of integers, d > 0 (C++ division truncates toward zero).
constexpr std::int64_t floor_div(std::int64_t n, std::int64_t d) {
  const std::int64_t q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}

// A value in [0, 1] (clamped; NaN counts as 0) to k in 0..255 meaning k/255:
// k = round_even(255 · clamp01(v)). A float vertex colour c = k/255 arrives as exactly k: the
// float is within 2^-24 relative of k/255, far inside the half-unit rounding margin.
inline std::uint8_t to_unorm8_unit(double v) {
  const double c = v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0;
  return static_cast<std::uint8_t>(round_even(c * 255.0));
}

// The same function for an interpolated colour: a convex combination of values in [0, 1],
// finite and within [-1, 2] (the weights are >= 0 and sum to 1 up to rounding). There,
// rounding first and clamping the integer gives the same k as to_unorm8_unit (a value below 0
// rounds to <= 0, one above 1 to >= 255), and the integer clamp has no branch, so loops over it
// vectorise.
inline std::uint8_t to_unorm8_interpolated(double v) {
  const int k = static_cast<int>(round_even(v * 255.0));
  return static_cast<std::uint8_t>(k < 0 ? 0 : (k > 255 ? 255 : k));
}

// Depth: 32-bit unsigned normalized, k meaning k / (2^32 - 1) (GL 1.5 §2.11.1, §4.1.6).
inline constexpr double kDepthMax = 4294967295.0;
// A window z in [0, 1] (clamped; NaN counts as 0) to the depth buffer's fixed point, rounded.
inline std::uint32_t depth_from_unit(double z) {
  const double c = z > 0.0 ? (z < 1.0 ? z : 1.0) : 0.0;
  return static_cast<std::uint32_t>(round_even(c * kDepthMax));
}

}  // namespace ffr
