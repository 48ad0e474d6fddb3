// raster/convert.h — GL's conversions between external component types and the 8-bit colour and
// 32-bit depth values of the datapath (GL 1.5 table 2.9 for vertex colours, §3.6.4 and table 2.9
// for unpacked pixels, §4.3.2 and table 4.7 for packed pixels, §2.13.9 for clamping).
// In: one component of a given type. Out: k in 0..255 (meaning k/255), a float, or the packed
// integer. Every conversion is exact integer arithmetic or one correctly rounded IEEE operation;
// the rounding rule of each is written beside it and tested in tests/gl_convert_test.cpp.
#pragma once

#include <cmath>
#include <cstdint>

#include "raster/fixed.h"

namespace ffr::convert {

// ---- to 8 bits (texture images, pixel unpack), the value clamped to [0, 1] first --------------
// An unsigned integer u of b bits means u / (2^b − 1); k = round(255·u / (2^b − 1)). 2^b − 1 is
// odd, so 255·u / (2^b − 1) is never a half-integer (no tie): k = ⌊(2·255·u + D) / (2·D)⌋.
constexpr std::uint8_t unorm8_from_unsigned(std::uint64_t u, int bits) {
  const std::uint64_t d = (bits >= 64) ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
  if (bits == 8) return static_cast<std::uint8_t>(u);
  // 255·u < 2^40 for bits <= 32: no overflow in 2·255·u + d.
  return static_cast<std::uint8_t>((2 * 255 * u + d) / (2 * d));
}
// A signed integer c of b bits means (2c + 1) / (2^b − 1) (GL 1.5 table 2.9), clamped to [0, 1]:
// negative values give 0, c >= 0 gives round(255·(2c + 1) / (2^b − 1)), again tie-free.
constexpr std::uint8_t unorm8_from_signed(std::int64_t c, int bits) {
  if (c < 0) return 0;
  const std::uint64_t d = (std::uint64_t{1} << bits) - 1;
  const std::uint64_t n = 2 * static_cast<std::uint64_t>(c) + 1;
  return static_cast<std::uint8_t>((2 * 255 * n + d) / (2 * d));
}
// A float: clamped to [0, 1] (NaN → 0), k = round_even(255·f) (the product is exact in double).
inline std::uint8_t unorm8_from_float(double f) { return to_unorm8_unit(f); }

// ---- from 8 bits (glReadPixels, glGetTexImage) ------------------------------------------------
// Unsigned b bits: round((2^b − 1)·k / 255); 255 is odd, so again tie-free.
constexpr std::uint64_t unsigned_from_unorm8(std::uint8_t k, int bits) {
  const std::uint64_t d = (std::uint64_t{1} << bits) - 1;
  return (2 * d * k + 255) / 510;
}
// Signed b bits (GL 1.5 table 4.7): c = ((2^b − 1)·f − 1) / 2, truncated toward zero, as Mesa
// does: k = 0 gives 0, the largest k the largest positive value.
constexpr std::int64_t signed_from_unorm8(std::uint8_t k, int bits) {
  const std::int64_t n = static_cast<std::int64_t>(unsigned_from_unorm8(k, bits)) - 1;
  return n <= 0 ? 0 : n / 2;
}
// k / 255 as the nearest float (one correctly rounded division).
inline float float_from_unorm8(std::uint8_t k) { return static_cast<float>(k) / 255.0f; }

// ---- depth (32-bit units, k / (2^32 − 1)) ----------------------------------------------------
inline double unit_from_depth(std::uint32_t d) { return static_cast<double>(d) / kDepthMax; }
constexpr std::uint64_t unsigned_from_depth(std::uint32_t d, int bits) {
  if (bits == 32) return d;
  // round(d · (2^b − 1) / (2^32 − 1)) for b in {8, 16}: 2^32 − 1 = (2^b − 1)·m exactly with m odd,
  // so the quotient d / m is never a half-integer.
  const std::uint64_t m = 4294967295ull / ((std::uint64_t{1} << bits) - 1);
  return (2 * std::uint64_t{d} + m) / (2 * m);
}

// Into 32-bit depth units (glDrawPixels of DEPTH_COMPONENT): unsigned b bits, k / (2^b − 1), is
// k · (2^32 − 1)/(2^b − 1) exactly for b in {8, 16, 32} (the quotient is an integer); signed
// (2c + 1)/(2^b − 1) and floats are clamped to [0, 1] and rounded like a fragment's depth.
constexpr std::uint32_t depth_from_unsigned(std::uint64_t k, int bits) {
  return static_cast<std::uint32_t>(k * (4294967295ull / ((std::uint64_t{1} << bits) - 1)));
}
inline double unit_from_signed(std::int64_t c, int bits) {
  return (2.0 * static_cast<double>(c) + 1.0) / static_cast<double>((std::uint64_t{1} << bits) - 1);
}

// ---- vertex colours (glColor*, colour arrays; GL 1.5 table 2.9) --------------------------------
// Unsigned b bits: u / (2^b − 1); signed: (2c + 1) / (2^b − 1); as a float. Bytes are one
// correctly rounded float division (so glColor4ub(k) gives the float k/255 a scene file's k/255
// gives, and raster's 8-bit rounding returns k); wider types divide in double, then round to float.
inline float color_from_unsigned(std::uint64_t u, int bits) {
  if (bits == 8) return static_cast<float>(u) / 255.0f;
  return static_cast<float>(static_cast<double>(u) / static_cast<double>((std::uint64_t{1} << bits) - 1));
}
inline float color_from_signed(std::int64_t c, int bits) {
  return static_cast<float>((2.0 * static_cast<double>(c) + 1.0) / static_cast<double>((std::uint64_t{1} << bits) - 1));
}

}  // namespace ffr::convert
