// combiners/unorm8.h — the 8-bit primitives every pipeline stage is built from.
// Inputs and outputs: integers k in 0..255 meaning k/255 (docs/datapath.md §1).
// This file states the datapath's rounding rule once; every op in combine.h, texenv.h and
// blend.h composes these functions and never re-derives rounding.
#pragma once

#include <cstdint>

namespace ffr {

// One RGBA colour with 8 bits per channel, each channel k meaning k/255.
struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  friend constexpr bool operator==(Rgba8, Rgba8) = default;
};

// Widened arithmetic type for one channel. Every intermediate below fits in 32 bits with room
// to spare: the largest numerator is DOT3 at scale 4, 4 * 3 * 255^2 = 780,300 (< 2^20).
using Chan = std::int32_t;

// ---------------------------------------------------------------------------------------------
// The rounding rule (docs/datapath.md §2):
//   a stage computes the exact rational value v of the spec formula on its 8-bit inputs,
//   multiplies by the scale, clamps to [0, 1] and returns round(255 v) with ties to even.
//
// Almost every stage's value is n/255 for an integer n (products of two 8-bit values over 255,
// sums of such, DOT3's S/255). Lemma (docs/datapath.md §2): n/255 is never a half-integer, because
// 2n is even and 255·(odd) is odd; so no tie can occur and
//     round(n / 255) = floor((n + 127) / 255)            for every integer n >= 0.
// The only stages that can tie are ADD_SIGNED at scale 1 (a + b - 127.5, always a tie) and
// those built on it; they use add_signed_x1() below, which rounds the tie to even.
// ---------------------------------------------------------------------------------------------

// round(n / 255) for n >= 0, exact (no ties exist, see the lemma).
constexpr Chan div255_round(Chan n) { return (n + 127) / 255; }

// Clamp to the representable range [0, 255] (i.e. clamp01 of the value k/255).
constexpr Chan sat8(Chan x) { return x < 0 ? 0 : (x > 255 ? 255 : x); }

// round(n / 255) clamped to [0, 255], for any sign of n: n <= 0 gives 0 (clamp happens before
// rounding in the spec, and clamping a negative value to 0 then rounding gives 0).
constexpr Chan div255_round_sat(Chan n) { return n <= 0 ? 0 : (n >= 255 * 255 ? 255 : div255_round(n)); }

// a·b/255 rounded: the 8-bit product. Exact for all a, b in 0..255.
//   value: a·b/255          integer form: floor((a·b + 127) / 255)
constexpr Chan mul8(Chan a, Chan b) { return div255_round(a * b); }

// 255 - x: the exact complement 1 - x/255 (operands ONE_MINUS_*).
constexpr Chan inv8(Chan x) { return 255 - x; }

// k·(a + b - 127.5) clamped to [0, 255], rounded with ties to even. This is ADD_SIGNED.
//   k = 1: the value a + b - 127.5 is always a tie between a+b-128 and a+b-127; the even one
//          is a+b-128 when a+b is even, a+b-127 when a+b is odd.
//   k = 2: 2(a+b) - 255, an integer.          k = 4: 4(a+b) - 510, an integer.
constexpr Chan add_signed(Chan a, Chan b, Chan scale) {
  const Chan s = a + b;
  if (scale == 1) return sat8(s - 128 + (s & 1));
  return sat8(scale * s - scale * 255 / 2);
}

// The DOT3 term (2a - 255)(2b - 255): 255² times 4(a/255 - ½)(b/255 - ½). Always odd.
constexpr Chan dot3_term(Chan a, Chan b) { return (2 * a - 255) * (2 * b - 255); }

// DOT3 of three terms summed into s (s = Σ dot3_term), times scale, clamped and rounded.
//   value in 8-bit units: scale·s/255     integer form: s·k <= 0 -> 0, else min(255, div255_round(s·k))
constexpr Chan dot3_finish(Chan s, Chan scale) { return div255_round_sat(s * scale); }

}  // namespace ffr
