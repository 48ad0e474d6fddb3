// raster/smooth.h — antialiased points, lines and polygons (GL 1.5 §3.3.2, §3.4.2, §3.5.3,
// coverage applied by §3.12): how much of each pixel a smooth primitive's region covers, exactly,
// as a count of sample points, and that count as the 8-bit coverage the combiners multiply alpha by.
// In: a set-up primitive (its edges and LineCoverage, raster/setup.h) or, for the reference, its
// ScreenTriangle. Out: per pixel of a row, the number of its 16×16 samples inside the region.
//
// The model (raster/README.md, "Smooth points, lines and polygons"). Pixel (px, py) has the
// samples ((i + ½)/16, (j + ½)/16), i, j in 0..15, at 1/256-pixel coordinates X = 256·px + 16·i + 8,
// Y = 256·py + 16·j + 8: every sample lies on the grid the vertices are snapped to, so each test
// below is integer arithmetic. Counted samples c in 0..256 become round(255·c/256), ties to even;
// c = 0 makes no fragment.
//  * point: the closed disc of diameter D = 16·width (1/256 units) centred on the snapped
//    position: 4·((X − cx)² + (Y − cy)²) ≤ D².
//  * line: the closed rectangle of width W = 16·width centred on the snapped segment a → b,
//    d = b − a: 0 ≤ (P − a)·d ≤ |d|² and 4·((P − a) × d)² ≤ W²·|d|²; with the stipple, a dash
//    of unit pieces first..last (piece k: k ≤ (P − a)·d / (256·|d|) < k + 1) keeps its part.
//  * polygon: the triangle's own edge functions at the sample, E_i ≥ t_i with the ownership rule
//    of the aliased fill (so triangles sharing an edge count each sample once between them).
#pragma once

#include <cstdint>

#include "raster/lines.h"

namespace ffr {

struct TriangleSetup;
struct ScreenTriangle;

// Samples per pixel side, and the smooth widths' unit: LineCoverage::width of a smooth point or
// line is its size in 1/16 pixel (GL's SMOOTH_*_GRANULARITY), so D and W above are integers
// of the 1/256 grid.
inline constexpr int kSmoothSamples = 16;
inline constexpr double kSmoothGranularity = 1.0 / 16.0;
// The smooth point size and line width range (GL's SMOOTH_POINT_SIZE_RANGE, SMOOTH_LINE_WIDTH_RANGE).
inline constexpr double kMinSmoothWidth = 1.0 / 16.0, kMaxSmoothWidth = 256.0;

inline bool smooth_kind(LineKind k) { return k >= LineKind::SmoothPoint; }

// A width or size clamped to [kMinSmoothWidth, kMaxSmoothWidth] (NaN: 1) in 1/16 pixel,
// rounded to nearest, halves up.
std::int16_t smooth_width16(double w);

// A smooth primitive's region as the traversal and the shader evaluate it, derived from its
// set-up (the edges carry the vertices: see smooth.cpp) once per band or chunk.
struct SmoothRegion {
  LineKind kind = LineKind::None;
  // Up to three linear constraints lo_k <= A_k·X + B_k·Y + C_k <= hi_k at 1/256 coordinates
  // (polygon: the edges; line: along and across), or the disc (cx, cy, D²).
  int n = 0;
  std::int64_t A[3]{}, B[3]{}, C[3]{}, lo[3]{}, hi[3]{};
  std::int64_t cx = 0, cy = 0, d2 = 0;
};
SmoothRegion smooth_region(const TriangleSetup& t);

// The samples of row y inside the region in global sample columns s (X = 16·s + 8), [s0, s1]
// per sample row j (0..15); s0 > s1 when none.
void smooth_sample_rows(const SmoothRegion& r, int y, std::int64_t* s0, std::int64_t* s1);

// Counts (0..256) for pixels x0 .. x0 + n − 1 of row y.
void smooth_counts(const SmoothRegion& r, int y, int x0, int n, std::uint16_t* out);

// The first and last pixel of row y with a sample inside; false when there is none.
bool smooth_row_extent(const SmoothRegion& r, int y, std::int64_t& x0, std::int64_t& x1);

// The pixel box of a smooth primitive's region (inclusive; a superset of the pixels with a sample).
void smooth_box(const ScreenTriangle& t, std::int64_t& x0, std::int64_t& x1, std::int64_t& y0, std::int64_t& y1);

inline std::uint8_t coverage8(unsigned count) {
  const unsigned v = count * 255u, q = v >> 8, rem = v & 255u;
  return static_cast<std::uint8_t>(q + ((rem > 128u) | ((rem == 128u) & (q & 1u))));
}

// Unsigned 128-bit products of 64-bit values (GCC and clang have the type).
__extension__ typedef unsigned __int128 U128;

// floor(sqrt(n)) exactly.
std::uint64_t isqrt128(U128 n);

// The dot-product bounds of pieces first..last of a segment of squared length l2 (1/256 units):
// the samples P with dlo <= (P − a)·d <= dhi are those of the dash.
void smooth_dash_bounds(std::int64_t l2, std::int64_t first, std::int64_t last, std::int64_t& dlo, std::int64_t& dhi);

// The number of unit pieces of a segment of squared length l2: ⌈|d| / 256⌉.
std::int64_t smooth_pieces(std::int64_t l2);

}  // namespace ffr
