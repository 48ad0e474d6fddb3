// raster/accum.cpp — the accumulation buffer's arithmetic (raster/accum.h): exact rational
// rounding, the per-operation tables of the fast path, and the per-pixel reference.
#include "raster/accum.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "raster/fixed.h"

namespace ffr {

namespace {

constexpr std::int32_t kSaturate = 1 << 20;

__extension__ typedef __int128 i128;  // GCC and clang have it: 128-bit products of 64-bit values

// round(n / d) to nearest, ties to even, for d > 0, saturated to ±kSaturate.
std::int32_t round_half_even(i128 n, i128 d) {
  i128 q = n / d, r = n % d;
  if (r < 0) r += d, q -= 1;  // floor division: 0 <= r < d
  if (2 * r > d || (2 * r == d && (q & 1) != 0)) q += 1;
  if (q > kSaturate) return kSaturate;
  if (q < -kSaturate) return -kSaturate;
  return static_cast<std::int32_t>(q);
}

// x rounded to the nearest integer, ties to even, whatever the caller's rounding mode (floor and
// the difference are exact).
double nearest_even(double x) {
  if (!(std::abs(x) < 4503599627370496.0)) return x;  // 2^52: already an integer (or infinite)
  const double f = std::floor(x), d = x - f;
  return d > 0.5 ? f + 1 : d < 0.5 ? f : (std::fmod(f, 2.0) == 0.0 ? f : f + 1);
}

std::int16_t clamp_entry(std::int32_t v) { return static_cast<std::int16_t>(std::clamp(v, -kAccumOne, kAccumOne)); }
std::uint8_t clamp_colour(std::int32_t v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); }

PixelRect clipped(const PixelRect& r, int w, int h) {
  return {std::max(r.x0, 0), std::max(r.y0, 0), std::min(r.x1, w), std::min(r.y1, h)};
}

void check_sizes(const AccumBuffer& a, const Framebuffer& fb) {
  if (a.width() != fb.width() || a.height() != fb.height())
    throw std::invalid_argument("accumulate: the accumulation buffer and the framebuffer differ in size");
}

std::uint8_t component(Rgba8 p, int k) { return k == 0 ? p.r : k == 1 ? p.g : k == 2 ? p.b : p.a; }
void set_component(Rgba8& p, int k, std::uint8_t v) { (k == 0 ? p.r : k == 1 ? p.g : k == 2 ? p.b : p.a) = v; }

}  // namespace

std::int32_t accum_round(float v, std::int64_t num, std::int64_t den) {
  if (std::isnan(v) || num == 0 || v == 0.0f) return 0;
  const bool negative = (v < 0) != (num < 0);
  if (std::isinf(v)) return negative ? -kSaturate : kSaturate;
  // v = m · 2^e exactly, m an integer of at most 24 bits.
  int e2 = 0;
  const double f = std::frexp(static_cast<double>(v), &e2);  // |f| in [0.5, 1)
  const auto m = static_cast<std::int64_t>(std::ldexp(f, 24));
  const int e = e2 - 24;
  const i128 p = static_cast<i128>(m) * num;  // |p| < 2^55
  if (e >= 0) {
    if (e > 60) return negative ? -kSaturate : kSaturate;  // |p| >= 1: beyond 2^60 / 2^24
    return round_half_even(p * (static_cast<i128>(1) << e), den);
  }
  if (-e > 100) return 0;  // |v · num / den| < 2^55 / 2^100: below one half
  return round_half_even(p, static_cast<i128>(den) << -e);
}

AccumBuffer::AccumBuffer(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > kMaxFramebufferSize || height > kMaxFramebufferSize)
    throw std::invalid_argument("AccumBuffer: size out of range");
  values_.assign(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

void clear_accum(AccumBuffer& a, std::array<float, 4> color, const PixelRect& rect) {
  std::int16_t v[4];
  for (int k = 0; k < 4; ++k) {
    const float c = std::isnan(color[k]) ? 0.0f : std::clamp(color[k], -1.0f, 1.0f);
    v[k] = clamp_entry(accum_round(c, kAccumOne, 1));
  }
  const PixelRect r = clipped(rect, a.width(), a.height());
  for (int y = r.y0; y < r.y1; ++y) {
    std::int16_t* row = a.row(y);
    for (int x = r.x0; x < r.x1; ++x)
      for (int k = 0; k < 4; ++k) row[4 * x + k] = v[k];
  }
}

void accumulate(AccumBuffer& a, Framebuffer& fb, AccumOp op, float value, const PixelRect& rect, std::array<bool, 4> mask) {
  check_sizes(a, fb);
  const PixelRect r = clipped(rect, a.width(), a.height());
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return;
  const float v = std::isnan(value) ? 0.0f : value;
  switch (op) {
    case AccumOp::Accum:
    case AccumOp::Load: {
      // The increment of each colour value, once.
      std::int32_t inc[256];
      for (int c = 0; c < 256; ++c) inc[c] = accum_round(v, std::int64_t{c} * kAccumOne, 255);
      const bool load = op == AccumOp::Load;
      for (int y = r.y0; y < r.y1; ++y) {
        std::int16_t* row = a.row(y);
        const Rgba8* col = fb.color_row(y);
        for (int x = r.x0; x < r.x1; ++x) {
          const Rgba8 p = col[x];
          std::int16_t* e = row + 4 * x;
          const std::int32_t base[4] = {load ? 0 : e[0], load ? 0 : e[1], load ? 0 : e[2], load ? 0 : e[3]};
          e[0] = clamp_entry(base[0] + inc[p.r]);
          e[1] = clamp_entry(base[1] + inc[p.g]);
          e[2] = clamp_entry(base[2] + inc[p.b]);
          e[3] = clamp_entry(base[3] + inc[p.a]);
        }
      }
      return;
    }
    case AccumOp::Add: {
      const std::int32_t k = accum_round(v, kAccumOne, 1);
      for (int y = r.y0; y < r.y1; ++y) {
        std::int16_t* row = a.row(y);
        for (int i = 4 * r.x0; i < 4 * r.x1; ++i) row[i] = clamp_entry(row[i] + k);
      }
      return;
    }
    case AccumOp::Mult: {
      // A · v is exact in double (15 + 24 significant bits), so rounding it to the nearest
      // integer, ties to even, is rnd() itself.
      const double dv = v;
      for (int y = r.y0; y < r.y1; ++y) {
        std::int16_t* row = a.row(y);
        for (int i = 4 * r.x0; i < 4 * r.x1; ++i) {
          const double x = static_cast<double>(row[i]) * dv;
          const double p = x != x ? 0.0 : nearest_even(x);  // 0 · ∞: the entry 0 stays 0
          row[i] = static_cast<std::int16_t>(p >= kAccumOne ? kAccumOne : p <= -kAccumOne ? -kAccumOne : p);
        }
      }
      return;
    }
    case AccumOp::Return: {
      // The colour of each entry, once (entries are offset by 32767 into the table).
      std::vector<std::uint8_t> out(2 * kAccumOne + 1);
      for (int e = -kAccumOne; e <= kAccumOne; ++e) out[static_cast<std::size_t>(e + kAccumOne)] = clamp_colour(accum_round(v, std::int64_t{e} * 255, kAccumOne));
      for (int y = r.y0; y < r.y1; ++y) {
        const std::int16_t* row = a.row(y);
        Rgba8* col = fb.color_row(y);
        for (int x = r.x0; x < r.x1; ++x) {
          const std::int16_t* e = row + 4 * x;
          Rgba8& p = col[x];
          if (mask[0]) p.r = out[static_cast<std::size_t>(e[0] + kAccumOne)];
          if (mask[1]) p.g = out[static_cast<std::size_t>(e[1] + kAccumOne)];
          if (mask[2]) p.b = out[static_cast<std::size_t>(e[2] + kAccumOne)];
          if (mask[3]) p.a = out[static_cast<std::size_t>(e[3] + kAccumOne)];
        }
      }
      return;
    }
  }
}

void accumulate_reference(AccumBuffer& a, Framebuffer& fb, AccumOp op, float value, const PixelRect& rect, std::array<bool, 4> mask) {
  check_sizes(a, fb);
  const PixelRect r = clipped(rect, a.width(), a.height());
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x)
      for (int k = 0; k < 4; ++k) {
        std::int16_t& e = a.at(x, y, k);
        const std::int64_t c = component(fb.pixel(x, y), k);
        switch (op) {
          case AccumOp::Accum: e = clamp_entry(e + accum_round(value, c * kAccumOne, 255)); break;
          case AccumOp::Load: e = clamp_entry(accum_round(value, c * kAccumOne, 255)); break;
          case AccumOp::Add: e = clamp_entry(e + accum_round(value, kAccumOne, 1)); break;
          case AccumOp::Mult: e = clamp_entry(accum_round(value, e, 1)); break;
          case AccumOp::Return:
            if (mask[static_cast<std::size_t>(k)]) set_component(fb.pixel(x, y), k, clamp_colour(accum_round(value, std::int64_t{e} * 255, kAccumOne)));
            break;
        }
      }
}

}  // namespace ffr
