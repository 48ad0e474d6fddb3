// raster/lines.h — aliased line segments (GL 1.5 §3.4.1-§3.4.2): which pixels a segment
// produces, exactly, on the snapped window coordinates the vertex stage gives it.
// In: a segment's endpoints on the 1/256-pixel grid, its width, its stipple. Out: the fragments'
// pixels — a test per pixel (the definition), the fragments' major-axis extent, the dashes of a
// stipple, and the spans of a row — for the vertex stage, the traversal and the reference.
//
// The rule. A width-1 segment from a to b produces the fragment of pixel f (centre c_f) when the
// segment intersects the open diamond R_f = {p : |p.x − c_f.x| + |p.y − c_f.y| < 1/2} and b does
// not lie in it (diamond exit), both with the endpoints moved by (−ε, −ε²) for an infinitesimal
// ε > 0, the specification's perturbation. Every coordinate is an integer multiple of 1/256, so
// each test is a comparison of integers plus terms in ε and ε², decided lexicographically: exact,
// with no ε chosen. x-major segments (|Δx| ≥ |Δy|) produce at most one fragment per column, y-major
// ones one per row, and the columns (rows) produced are consecutive. Width w (rounded, at least
// 1): the segment moved by −(w − 1)/2 in the minor direction is rasterized at width 1 and each of
// its fragments becomes a column (x-major) or row (y-major) of w fragments, the produced one
// lowest (leftmost).
#pragma once

#include <cstdint>

namespace ffr {

// The widest aliased line (GL's ALIASED_LINE_WIDTH_RANGE upper end).
inline constexpr int kMaxLineWidth = 256;

// The Smooth kinds are antialiased primitives (raster/smooth.h), whose coverage replaces the
// triangle's as a line's does: `width` is then the size in 1/16 pixel and, for a line,
// `first`..`last` the unit pieces of its dash.
enum class LineKind : std::uint8_t { None, XMajor, YMajor, SmoothPoint, SmoothLine, SmoothPolygon };

// A line's pixels as its set-up carries them: the segment itself is the edge from the set-up's
// vertex 0 to vertex 1; `first`..`last` (inclusive, first <= last) the major-axis pixel
// coordinates of the fragments it keeps (all of them, or one dash of a stipple).
struct LineCoverage {
  LineKind kind = LineKind::None;
  std::int16_t width = 1;
  std::int32_t first = 0, last = -1;
};

// A segment on the 1/256-pixel grid (window coordinates, y up).
struct LineSegment {
  std::int64_t xa = 0, ya = 0, xb = 0, yb = 0;
  bool x_major() const;
};

// The segment rasterized for width w: moved by −(w − 1)/2 pixels in the minor direction.
LineSegment offset_segment(const LineSegment& s, int w);

// Whether the width-1 segment produces the fragment of pixel (px, py): the definition above, by
// separating axes (the diamond's two edge normals and the segment's normal).
bool diamond_exit(const LineSegment& s, std::int64_t px, std::int64_t py);

// The minor coordinate of the one pixel of major coordinate m whose diamond the (perturbed,
// infinite) line of the width-1 segment crosses: the only candidate for a fragment there.
std::int64_t line_candidate(const LineSegment& s, std::int64_t m);

// The major-axis extent of the width-1 segment's fragments, lo <= hi in increasing pixel
// coordinates; false when it produces none.
bool line_extent(const LineSegment& s, std::int64_t& lo, std::int64_t& hi);

// The pixel range [x0, x1) of row y of a line (the rasterized segment's line through the edge
// a·px + b·py + c of the set-up, as make_edge() forms it from the unmoved segment), within
// [x_lo, x_hi]; x0 >= x1 when the row has none. Exactly the pixels of `l` in that row.
struct LineRow {
  std::int64_t x0 = 0, x1 = 0;
};
LineRow line_row(std::int64_t a, std::int64_t b, std::int64_t c, const LineCoverage& l, std::int64_t y, std::int64_t x_lo, std::int64_t x_hi);

// Line stipple (GL 1.5 §3.4.2): fragment number s of a strip (counted from its first, across
// its segments; from 0 in each independent segment) is kept when bit ⌊s / factor⌋ mod 16 of
// the pattern is set. factor in [1, 256].
struct LineStipple {
  bool enabled = false;
  std::uint16_t pattern = 0xFFFF;
  int factor = 1;
  friend bool operator==(const LineStipple&, const LineStipple&) = default;
  bool keeps(std::int64_t s) const { return !enabled || ((pattern >> ((s / factor) % 16)) & 1) != 0; }
};

}  // namespace ffr
