// raster/setup.h — triangle setup: one ScreenTriangle -> one TriangleSetup value, with every
// product, division and rule decision the traversal and the span shader need, done once
// (GL 1.5 §3.5.1; docs/datapath.md §8 for the ownership rule).
// In: a snapped counter-clockwise triangle, its vertex attributes, the draw's attribute layout
// and scissor. Out: exact integer edge functions at pixel centres with the fill-rule threshold,
// the pixel bounding box, the depth plane and the attribute planes and gradients.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "raster/fixed.h"
#include "raster/geometry.h"
#include "raster/interpolate.h"

namespace ffr {

// Edge function of one edge at the centre of pixel (px, py):
//   E(px, py) = a·px + b·py + c,  in (1/256 pixel)^2, exact
// with a = 256·(ya - yb), b = 256·(xb - xa) for the edge a -> b (so E > 0 inside a
// counter-clockwise triangle). The centre is covered when E >= t for all three edges:
// t = 0 for an edge that owns the centres exactly on it, t = 1 for one that does not.
// An edge owns them when it is a left edge (the interior lies toward +x: a > 0) or the lowest
// horizontal edge (a = 0, the interior lies toward +y: b > 0), GL window coordinates, y up.
struct EdgeSetup {
  std::int64_t a = 0, b = 0, c = 0;
  std::int64_t t = 0;
  std::int64_t at(int px, int py) const { return a * px + b * py + c; }
};

struct TriangleSetup {
  std::array<EdgeSetup, 3> edge{};  // edge i runs from vertex i+1 to vertex i+2 (opposite vertex i)
  int x_min = 0, x_max = -1, y_min = 0, y_max = -1;  // inclusive pixel bounds, inside the scissor
  DepthPlane depth{};
  std::array<double, 3> inv_w{};
  std::uint32_t source = 0;
  std::uint32_t planes = 0;     // layout.count Planes in SetupChunk::planes
  std::uint32_t gradients = 0;  // layout.textured TexGradients in SetupChunk::gradients
  bool primary_constant = false, secondary_constant = false;
  bool affine = false;          // inv_w = (1, 1, 1): 1/P = inv_area2 at every pixel
  double inv_area2 = 0;         // 1 / (E0 + E1 + E2)
  LineCoverage line{};          // a line's pixels (ScreenTriangle::line); edge[2] is its segment
  bool filled = true;           // ScreenTriangle::filled: the polygon stipple applies
};

struct SetupChunk {
  std::vector<TriangleSetup> tris;
  std::vector<Plane> planes;
  std::vector<TexGradient> gradients;
  // Bins over the bands this chunk touches, band_lo .. band_lo + band_start.size() - 2: the
  // triangles (indices into tris, in order) touching band b are
  // band_tris[band_start[b - band_lo] .. band_start[b - band_lo + 1]). Filled by bin_triangles().
  int band_lo = 0;
  std::vector<std::uint32_t> band_start, band_tris;
  // The triangles of band b, as a [begin, end) range into band_tris.
  std::pair<std::uint32_t, std::uint32_t> bin(int b) const {
    const int k = b - band_lo;
    if (k < 0 || k + 1 >= static_cast<int>(band_start.size())) return {0, 0};
    return {band_start[static_cast<std::size_t>(k)], band_start[static_cast<std::size_t>(k) + 1]};
  }
};

// Sorts the chunk's triangles into bands of `band_rows` rows counted from row y0, keeping
// submission order within each band.
void bin_triangles(SetupChunk& chunk, int y0, int band_rows);

// Edge i of triangle t (from vertex i+1 to vertex i+2) with its fill-rule threshold.
EdgeSetup make_edge(const ScreenTriangle& t, int i);
template <int I>
EdgeSetup make_edge_from(const ScreenTriangle& t) {
  constexpr int ia = (I + 1) % 3, ib = (I + 2) % 3;
  const std::int64_t xa = t.x[ia], ya = t.y[ia], xb = t.x[ib], yb = t.y[ib];
  // E(X, Y) = A·X + B·Y + C on the 1/256 grid, with X = 256·px + 128, Y = 256·py + 128.
  const std::int64_t A = ya - yb, B = xb - xa, C = -(A * xa) - B * ya;
  EdgeSetup e;
  e.a = A * kSubpixel;
  e.b = B * kSubpixel;
  e.c = (A + B) * (kSubpixel / 2) + C;
  const bool owns = (A > 0) | ((A == 0) & (B > 0));  // no branch: edge directions are random
  e.t = 1 - static_cast<std::int64_t>(owns);
  return e;
}

// Sets up t (its attributes at `attrs`: 3 · layout.count doubles, vertex-major) and appends it
// to out, unless no pixel centre of the scissor can be covered.
void setup_triangle(const ScreenTriangle& t, const double* attrs, const AttributeLayout& layout, const Scissor& scissor,
                    SetupChunk& out, const DepthOffset& offset = {});
// setup_triangle() in two halves, for a caller that traverses before it pays for the planes:
// the box and the edges (what traverse() reads), false when the box holds no pixel centre of
// the scissor; then everything else, s appended to out.
bool setup_coverage(const ScreenTriangle& t, const Scissor& scissor, TriangleSetup& s);
void setup_attributes(const ScreenTriangle& t, const double* attrs, const AttributeLayout& layout, TriangleSetup& s, SetupChunk& out,
                      const DepthOffset& offset = {});

}  // namespace ffr
