// combiners/reference.h — the fragment colour pipeline written straight from the GL formulas in
// exact rational arithmetic: slow, obviously right, and the oracle for every exactness test.
// It shares no arithmetic with the fast path: legacy modes are the GL 1.5 tables 3.21-3.23 as
// printed, COMBINE is table 3.24 with tables 3.25-3.26, blending is §4.1.8 table 4.1, and the
// only rounding is to_unorm8() at each stage's output (clamp to [0,1], nearest k/255, ties to
// even: docs/datapath.md §2).
#pragma once

#include <array>
#include <cstdint>

#include "combiners/pipeline.h"
#include "combiners/state.h"

namespace ffr::ref {

// The integer type of the rationals. 64 bits hold every value of the pipeline by a wide
// margin: the largest denominator is DOT3's 4·510² (< 2^20) and numerators stay below 2^30.
// Every operation on Q checks for overflow and aborts instead of wrapping, so a result is
// either exact or loud. (int64 rather than __int128: half the reference's time per pixel.)
using Wide = std::int64_t;

// An exact rational n/d (d > 0).
struct Q {
  Wide n = 0, d = 1;
};

Q q(std::int64_t n, std::int64_t d = 1);
Q operator+(Q a, Q b);
Q operator-(Q a, Q b);
Q operator*(Q a, Q b);
bool operator<(Q a, Q b);
bool operator==(Q a, Q b);
inline Q unorm(int k) { return q(k, 255); }
Q min(Q a, Q b);
Q max(Q a, Q b);
Q clamp01(Q x);
// round(255·clamp01(x)) with ties to even.
std::uint8_t to_unorm8(Q x);

// Everything one fragment brings to the pipeline.
struct Fragment {
  Rgba8 primary{};
  Rgba8 secondary{};
  std::uint8_t fog = 255;
  std::uint8_t coverage = 255;
  std::array<Rgba8, kMaxTextureUnits> texel{};
  Rgba8 dst{};
  bool live = true;
};

struct Result {
  Rgba8 color{};  // the destination pixel afterwards
  bool passed = false;
};

// The colour leaving texture unit `unit` (GL 1.5 §3.8.13), given the colour entering it.
Rgba8 texture_unit(const FragmentState& state, int unit, Rgba8 incoming, const Fragment& f);
// The colour after all texture units.
Rgba8 texturing(const FragmentState& state, const Fragment& f);
// Blending of one fragment colour with the destination (no colour mask).
Rgba8 blend(const BlendState& b, Rgba8 src, Rgba8 dst);
// The whole pipeline for one fragment.
Result shade(const FragmentState& state, const Fragment& f);

// The span contract of FragmentPipeline::run(), one fragment at a time through shade().
void run(const FragmentState& state, const FragmentSpan& span);

}  // namespace ffr::ref
