// tests/raster_accum_test.cpp — the accumulation buffer (raster/accum.h, GL 1.5 §4.2.4):
//   * accum_round() against the definition of rounding to nearest, ties to even, stated here as
//     integer inequalities on v = m · 2^e: 2·|m·num·2^e − r·den| <= den, equality only for an
//     even r (values with ties, thirds and tenths, random floats from 2^-40 to 2^20, signs,
//     subnormals; numerators and denominators of every operation);
//   * accumulate() == accumulate_reference() for every operation and a spread of values (NaN,
//     infinities, ties, tiny and huge ones): every colour value against entries over the whole
//     range, RETURN over every entry, with colour masks and a scissor rectangle;
//   * a motion-blur sequence and the clears by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "raster/accum.h"

namespace {

using namespace ffr;
__extension__ typedef __int128 i128;

// Whether r is v · num / den rounded to nearest, ties to even (|r| below the saturation).
bool is_rounding(float v, std::int64_t num, std::int64_t den, std::int32_t r) {
  int e2 = 0;
  const double f = std::frexp(static_cast<double>(v), &e2);
  const auto m = static_cast<std::int64_t>(std::ldexp(f, 24));
  const int e = e2 - 24;
  // d = 2 · (m·num·2^e − r·den), bound = den, both times 2^-e when e < 0.
  i128 exact = static_cast<i128>(m) * num, target = static_cast<i128>(r) * den, bound = den;
  if (e >= 0) {
    exact <<= e;
  } else {
    target <<= -e;
    bound <<= -e;
  }
  i128 d = 2 * (exact - target);
  if (d < 0) d = -d;
  return d < bound || (d == bound && r % 2 == 0);
}

TEST(RasterAccum, RoundingIsToNearestTiesToEven) {
  std::mt19937_64 rng(5);
  std::vector<float> values = {0.5f, -0.5f, 0.25f, 1.0f, -1.0f, 2.0f, 1.0f / 3, 0.1f, -0.7f, 1e-6f, 0.125f, 0.0625f,
                               1.5f, 3.0f, 255.0f / 32767, 32767.0f / 255, std::numeric_limits<float>::denorm_min() * 1e30f};
  std::uniform_real_distribution<double> expo(-40, 20);
  for (int i = 0; i < 400; ++i) values.push_back(static_cast<float>((rng() & 1 ? 1 : -1) * std::exp2(expo(rng))));
  long checked = 0;
  for (const float v : values) {
    // ACCUM and LOAD: c · 32767 / 255; ADD: 32767 / 1; MULT: A / 1; RETURN: A · 255 / 32767.
    for (int c = 0; c < 256; ++c) {
      const std::int32_t r = accum_round(v, std::int64_t{c} * kAccumOne, 255);
      if (std::abs(r) < (1 << 20)) {
        ASSERT_TRUE(is_rounding(v, std::int64_t{c} * kAccumOne, 255, r)) << v << " c " << c << " -> " << r;
      }
      ++checked;
    }
    for (int a = -kAccumOne; a <= kAccumOne; a += 7) {
      const std::int32_t m = accum_round(v, a, 1), t = accum_round(v, std::int64_t{a} * 255, kAccumOne);
      if (std::abs(m) < (1 << 20)) {
        ASSERT_TRUE(is_rounding(v, a, 1, m)) << v << " a " << a;
      }
      if (std::abs(t) < (1 << 20)) {
        ASSERT_TRUE(is_rounding(v, std::int64_t{a} * 255, kAccumOne, t)) << v << " a " << a;
      }
      checked += 2;
    }
    const std::int32_t k = accum_round(v, kAccumOne, 1);
    if (std::abs(k) < (1 << 20)) {
      ASSERT_TRUE(is_rounding(v, kAccumOne, 1, k));
    }
  }
  // Ties go to even: 0.5 · 255 · 32767 / 255 = 16383.5 -> 16384; 0.5 · 1 = 0.5 -> 0; 1.5 -> 2.
  EXPECT_EQ(accum_round(0.5f, 255 * kAccumOne, 255), 16384);
  EXPECT_EQ(accum_round(0.5f, 1, 1), 0);
  EXPECT_EQ(accum_round(0.5f, 3, 1), 2);
  EXPECT_EQ(accum_round(-0.5f, 3, 1), -2);
  EXPECT_EQ(accum_round(std::numeric_limits<float>::quiet_NaN(), 5, 1), 0);
  EXPECT_EQ(accum_round(std::numeric_limits<float>::infinity(), 0, 1), 0);
  EXPECT_EQ(accum_round(-std::numeric_limits<float>::infinity(), 3, 1), -(1 << 20));
  EXPECT_EQ(accum_round(1e30f, 1, 1), 1 << 20);
  std::printf("%zu values, %ld roundings checked\n", values.size(), checked);
}

// A 256 x 256 buffer: pixel (x, y) has colour (x, x + y, 7x + y, y) mod 256 and entries that
// cover [-32767, 32767] (entry k of pixel i is ((i · 4 + k) mod 65535) − 32767, shuffled).
void fill(Framebuffer& fb, AccumBuffer& a, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      fb.pixel(x, y) = {static_cast<std::uint8_t>(x), static_cast<std::uint8_t>(x + y), static_cast<std::uint8_t>(7 * x + y),
                        static_cast<std::uint8_t>(y)};
      for (int k = 0; k < 4; ++k) a.at(x, y, k) = static_cast<std::int16_t>(((y * 256 + x) * 4 + k) % 65535 - kAccumOne);
    }
  // Shuffle the entries among pixels (the set of values stays complete).
  for (int i = 256 * 256 * 4 - 1; i > 0; --i) {
    const int j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
    std::swap(a.at(i / 4 % 256, i / 4 / 256, i % 4), a.at(j / 4 % 256, j / 4 / 256, j % 4));
  }
}

TEST(RasterAccum, FastEqualsReferenceForEveryOperation) {
  const float inf = std::numeric_limits<float>::infinity();
  const float values[] = {0.0f, 1.0f, -1.0f, 0.5f, 0.25f, 1.0f / 3, 0.1f, -0.7f, 2.0f, 1.5f, 1e-6f, 1e6f, 1e30f, inf, -inf,
                          std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min()};
  const AccumOp ops[] = {AccumOp::Accum, AccumOp::Load, AccumOp::Add, AccumOp::Mult, AccumOp::Return};
  const std::array<bool, 4> masks[] = {{true, true, true, true}, {true, false, true, false}};
  const PixelRect rects[] = {{0, 0, 256, 256}, {-5, 17, 100, 300}};
  long entries = 0;
  for (const AccumOp op : ops)
    for (const float v : values)
      for (const auto& mask : masks)
        for (const PixelRect& r : rects) {
          if (op != AccumOp::Return && mask != masks[0]) continue;  // the mask is RETURN's only
          Framebuffer fb(256, 256);
          AccumBuffer a(256, 256);
          fill(fb, a, static_cast<std::uint64_t>(entries) + 1);
          Framebuffer fb2 = fb;
          AccumBuffer a2 = a;
          accumulate(a, fb, op, v, r, mask);
          accumulate_reference(a2, fb2, op, v, r, mask);
          ASSERT_TRUE(a == a2) << "op " << static_cast<int>(op) << " value " << v;
          ASSERT_TRUE(fb == fb2) << "op " << static_cast<int>(op) << " value " << v;
          entries += 4L * 256 * 256;
        }
  std::printf("%ld entries compared\n", entries);
}

TEST(RasterAccum, MotionBlurAndClearsByHand) {
  Framebuffer fb(2, 1);
  AccumBuffer a(2, 1);
  const PixelRect all{0, 0, 2, 1};
  // Four frames averaged: LOAD 1/4 of the first, ACCUM 1/4 of three more, RETURN 1.
  const std::uint8_t frames[4][2] = {{255, 0}, {255, 100}, {255, 200}, {255, 37}};
  for (int f = 0; f < 4; ++f) {
    fb.pixel(0, 0) = {frames[f][0], frames[f][1], 0, 255};
    fb.pixel(1, 0) = {frames[f][1], 0, frames[f][0], 255};
    accumulate(a, fb, f == 0 ? AccumOp::Load : AccumOp::Accum, 0.25f, all, {true, true, true, true});
  }
  // 255/4 of 32767 = 8191.75 -> 8192 each: 32768, clamped to 32767. 100/255/4 · 32767 =
  // 3212.45… -> 3212; 200 -> 6424.90… -> 6425; 37 -> 1188.60… -> 1189: 10826 in all.
  EXPECT_EQ(a.at(0, 0, 0), kAccumOne);
  EXPECT_EQ(a.at(0, 0, 1), 3212 + 6425 + 1189);
  accumulate(a, fb, AccumOp::Return, 1.0f, all, {true, true, true, true});
  EXPECT_EQ(fb.pixel(0, 0).r, 255);
  EXPECT_EQ(fb.pixel(0, 0).g, 84);  // 10826 · 255 / 32767 = 84.25…
  EXPECT_EQ(fb.pixel(0, 0).b, 0);
  // MULT and ADD, then a RETURN with a mask and a factor.
  accumulate(a, fb, AccumOp::Mult, 0.5f, all, {});
  EXPECT_EQ(a.at(0, 0, 0), 16384);  // 16383.5 -> even
  EXPECT_EQ(a.at(0, 0, 1), 5413);
  accumulate(a, fb, AccumOp::Add, -0.25f, all, {});
  EXPECT_EQ(a.at(0, 0, 1), 5413 - 8192);  // -8191.75 -> -8192
  accumulate(a, fb, AccumOp::Return, 2.0f, all, {false, true, false, false});
  EXPECT_EQ(fb.pixel(0, 0).r, 255);  // masked
  EXPECT_EQ(fb.pixel(0, 0).g, 0);    // negative -> 0
  // Clears: each value clamped to [-1, 1], then times 32767 rounded (0.5 -> 16383.5 -> 16384).
  clear_accum(a, {0.5f, -2.0f, 1.0f, std::numeric_limits<float>::quiet_NaN()}, {1, 0, 2, 1});
  EXPECT_EQ(a.at(1, 0, 0), 16384);
  EXPECT_EQ(a.at(1, 0, 1), -kAccumOne);
  EXPECT_EQ(a.at(1, 0, 2), kAccumOne);
  EXPECT_EQ(a.at(1, 0, 3), 0);
  EXPECT_EQ(a.at(0, 0, 0), 16384 - 8192);  // outside the rectangle: kept from the MULT and ADD
}

}  // namespace
