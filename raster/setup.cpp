// raster/setup.cpp — edge functions, fill rule, bounding box, depth and attribute planes.
// Every quantity is bounded by the budget in raster/fixed.h; the asserts there cover all
// products formed here.
#include "raster/setup.h"

#include <algorithm>

#include "raster/smooth.h"

namespace ffr {

EdgeSetup make_edge(const ScreenTriangle& t, int i) {
  switch (i) {
    case 0: return make_edge_from<0>(t);
    case 1: return make_edge_from<1>(t);
    default: return make_edge_from<2>(t);
  }
}

namespace {

// A line's box: its major range, and the minor range from its two ends' lowest fragments to the
// top (right) of their columns (rows); the candidate is monotonic along the segment.
// A smooth primitive's box: the pixels its region can reach (raster/smooth.h).
bool setup_smooth_coverage(const ScreenTriangle& t, const Scissor& scissor, TriangleSetup& s) {
  std::int64_t x0, x1, y0, y1;
  smooth_box(t, x0, x1, y0, y1);
  s.x_min = static_cast<int>(std::max<std::int64_t>(scissor.x0, x0));
  s.x_max = static_cast<int>(std::min<std::int64_t>(scissor.x1 - 1, x1));
  s.y_min = static_cast<int>(std::max<std::int64_t>(scissor.y0, y0));
  s.y_max = static_cast<int>(std::min<std::int64_t>(scissor.y1 - 1, y1));
  s.line = t.line;
  s.filled = t.filled;
  if (s.x_min > s.x_max || s.y_min > s.y_max) return false;
  s.edge = {make_edge_from<0>(t), make_edge_from<1>(t), make_edge_from<2>(t)};
  return true;
}

[[gnu::noinline]] bool setup_line_coverage(const ScreenTriangle& t, const Scissor& scissor, TriangleSetup& s) {
  const LineCoverage& l = t.line;
  if (smooth_kind(l.kind)) return setup_smooth_coverage(t, scissor, s);
  const LineSegment seg = offset_segment({t.x[0], t.y[0], t.x[1], t.y[1]}, l.width);
  const std::int64_t n0 = line_candidate(seg, l.first), n1 = line_candidate(seg, l.last);
  const std::int64_t lo = std::min(n0, n1), hi = std::max(n0, n1) + l.width - 1;
  const bool xm = l.kind == LineKind::XMajor;
  const std::int64_t x0 = xm ? l.first : lo, x1 = xm ? l.last : hi, y0 = xm ? lo : l.first, y1 = xm ? hi : l.last;
  s.x_min = static_cast<int>(std::max<std::int64_t>(scissor.x0, x0));
  s.x_max = static_cast<int>(std::min<std::int64_t>(scissor.x1 - 1, x1));
  s.y_min = static_cast<int>(std::max<std::int64_t>(scissor.y0, y0));
  s.y_max = static_cast<int>(std::min<std::int64_t>(scissor.y1 - 1, y1));
  s.line = l;
  s.filled = false;
  if (s.x_min > s.x_max || s.y_min > s.y_max) return false;
  s.edge = {make_edge_from<0>(t), make_edge_from<1>(t), make_edge_from<2>(t)};
  return true;
}

}  // namespace

bool setup_coverage(const ScreenTriangle& t, const Scissor& scissor, TriangleSetup& s) {
  if (t.line.kind != LineKind::None) return setup_line_coverage(t, scissor, s);
  s.line.kind = LineKind::None;
  s.filled = t.filled;
  // Pixel rows and columns whose centres 256·p + 128 lie within the vertices' extent. Written
  // without branches (min and max as selects, floor(v / 256) as the arithmetic shift v >> 8,
  // C++20): which vertex is lowest is random, and the branches the compiler made of
  // std::min({...}) and floor_div() mispredicted on every other small triangle.
  const auto lo3 = [](std::int64_t a, std::int64_t b, std::int64_t c) {
    const std::int64_t m = a < b ? a : b;
    return m < c ? m : c;
  };
  const auto hi3 = [](std::int64_t a, std::int64_t b, std::int64_t c) {
    const std::int64_t m = a < b ? b : a;
    return m < c ? c : m;
  };
  const std::int64_t xlo = lo3(t.x[0], t.x[1], t.x[2]), xhi = hi3(t.x[0], t.x[1], t.x[2]);
  const std::int64_t ylo = lo3(t.y[0], t.y[1], t.y[2]), yhi = hi3(t.y[0], t.y[1], t.y[2]);
  const std::int64_t half = kSubpixel / 2;
  s.x_min = static_cast<int>(std::max<std::int64_t>(scissor.x0, -((half - xlo) >> kSubpixelBits)));
  s.x_max = static_cast<int>(std::min<std::int64_t>(scissor.x1 - 1, (xhi - half) >> kSubpixelBits));
  s.y_min = static_cast<int>(std::max<std::int64_t>(scissor.y0, -((half - ylo) >> kSubpixelBits)));
  s.y_max = static_cast<int>(std::min<std::int64_t>(scissor.y1 - 1, (yhi - half) >> kSubpixelBits));
  if (s.x_min > s.x_max || s.y_min > s.y_max) return false;
  s.edge = {make_edge_from<0>(t), make_edge_from<1>(t), make_edge_from<2>(t)};
  return true;
}

void setup_attributes(const ScreenTriangle& t, const double* attrs, const AttributeLayout& layout, TriangleSetup& s, SetupChunk& out,
                      const DepthOffset& offset) {
  // 2·area = E0 + E1 + E2 at any point; at pixel (0, 0) the c terms.
  const double area2 = static_cast<double>(s.edge[0].c + s.edge[1].c + s.edge[2].c);
  s.depth = offset_depth_plane(make_depth_plane(t.z, area2), t.filled ? offset : DepthOffset{}, static_cast<double>(s.edge[1].a), static_cast<double>(s.edge[2].a),
                               static_cast<double>(s.edge[1].b), static_cast<double>(s.edge[2].b));
  s.inv_w = t.inv_w;
  s.affine = t.inv_w[0] == 1.0 && t.inv_w[1] == 1.0 && t.inv_w[2] == 1.0;
  s.inv_area2 = 1.0 / area2;
  s.source = t.source;

  const int n = layout.count;
  const double* v0 = attrs;
  const double* v1 = attrs + n;
  const double* v2 = attrs + 2 * n;
  const std::size_t first_plane = out.planes.size();
  s.planes = static_cast<std::uint32_t>(first_plane);
  out.planes.resize(first_plane + static_cast<std::size_t>(n));
  Plane* planes = out.planes.data() + first_plane;
  for (int k = 0; k < n; ++k) planes[k] = make_plane(v0[k], v1[k], v2[k]);
  auto all_constant = [&](int first) {
    for (int k = first; k < first + 4; ++k)
      if (!planes[k].constant()) return false;
    return true;
  };
  s.primary_constant = all_constant(layout.primary);
  s.secondary_constant = layout.secondary >= 0 && all_constant(layout.secondary);

  s.gradients = static_cast<std::uint32_t>(out.gradients.size());
  if (layout.textured > 0) {
    std::array<double, 3> kx, ky;
    for (int i = 0; i < 3; ++i) {
      kx[i] = static_cast<double>(s.edge[i].a) * t.inv_w[i];
      ky[i] = static_cast<double>(s.edge[i].b) * t.inv_w[i];
    }
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      const int tc = layout.texcoord[u];
      if (tc < 0) continue;
      std::array<std::array<double, 4>, 3> v;
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 4; ++k) v[i][k] = attrs[i * n + tc + k];
      out.gradients.push_back(make_gradient(kx, ky, v));
    }
  }
  out.tris.push_back(s);
}

void setup_triangle(const ScreenTriangle& t, const double* attrs, const AttributeLayout& layout, const Scissor& scissor,
                    SetupChunk& out, const DepthOffset& offset) {
  // Built on the stack and copied in: emplace_back() would value-initialise the element in
  // place with a rep stos, whose start-up costs more than the rest of a small triangle's setup.
  TriangleSetup s;
  if (setup_coverage(t, scissor, s)) setup_attributes(t, attrs, layout, s, out, offset);
}

void bin_triangles(SetupChunk& chunk, int y0, int band_rows) {
  chunk.band_start.clear();
  chunk.band_tris.clear();
  if (chunk.tris.empty()) return;
  auto range = [&](const TriangleSetup& t) {
    return std::pair<int, int>{(t.y_min - y0) / band_rows, (t.y_max - y0) / band_rows};
  };
  int lo = range(chunk.tris[0]).first, hi = range(chunk.tris[0]).second;
  for (const TriangleSetup& t : chunk.tris) {
    const auto [b0, b1] = range(t);
    lo = std::min(lo, b0);
    hi = std::max(hi, b1);
  }
  chunk.band_lo = lo;
  auto& start = chunk.band_start;
  start.assign(static_cast<std::size_t>(hi - lo) + 2, 0);
  for (const TriangleSetup& t : chunk.tris) {
    const auto [b0, b1] = range(t);
    for (int b = b0; b <= b1; ++b) ++start[static_cast<std::size_t>(b - lo) + 1];
  }
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  chunk.band_tris.resize(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < chunk.tris.size(); ++i) {
    const auto [b0, b1] = range(chunk.tris[i]);
    for (int b = b0; b <= b1; ++b) chunk.band_tris[fill[static_cast<std::size_t>(b - lo)]++] = static_cast<std::uint32_t>(i);
  }
}

}  // namespace ffr
