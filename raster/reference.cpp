// raster/reference.cpp — draw_reference(): the slow, obviously right rasterizer the fast path is
// held to. Per triangle (the snapped ScreenTriangles of process_triangles_reference()), for
// every pixel centre of the bounding box: the three edge functions by direct products, the
// ownership rule written from its definition, the raster/interpolate.h formulas per pixel, the
// combiners' rational reference (ref::run on one fragment) per fragment. No spans, no increments, no setup
// struct, no threads.
#include <algorithm>
#include <cstdint>

#include "combiners/reference.h"
#include "raster/draw.h"
#include "raster/geometry.h"
#include "raster/interpolate.h"
#include "raster/lines.h"
#include "raster/plan.h"
#include "raster/reference.h"
#include "raster/smooth.h"

namespace ffr {

// One fragment at (px, py) with window depth z through the stencil and depth tests, the
// combiners' reference and the buffer writes, in GL's order: alpha test, stencil test, depth
// test (raster/stencil.h). The span contract of the fast path: not live when the stencil or
// depth test fails; `passed` gates the depth write.
void reference_fragment(const ShadeState& sh, Framebuffer& fb, int px, int py, std::uint32_t z, const ref::Fragment& f,
                        std::uint64_t* samples_passed) {
  std::uint32_t& stored = fb.depth()[static_cast<std::size_t>(py) * fb.width() + px];
  Rgba8& pixel = fb.pixel(px, py);
  const bool zpass = !sh.depth_test || compare(sh.depth_func, z, stored);
  std::uint8_t& sv = fb.stencil()[static_cast<std::size_t>(py) * fb.width() + px];
  const StencilState& st = sh.stencil_state;
  const bool spass = !sh.stencil || stencil_passes(st.func, st.clamped_ref(), st.value_mask, sv);
  std::uint8_t live = zpass && spass ? 1 : 0, passed = 0;
  FragmentSpan span;
  span.count = 1;
  span.primary = &f.primary;
  span.secondary = &f.secondary;
  span.fog = &f.fog;
  span.coverage = &f.coverage;
  for (int u = 0; u < kMaxTextureUnits; ++u) span.texel[u] = &f.texel[u];
  // The alpha test's verdict whether or not the fragment is live: the same fragment over a
  // copy of the pixel.
  bool alpha = true;
  if (sh.stencil && sh.fragment.alpha_test.enabled) {
    Rgba8 copy = pixel;
    std::uint8_t all = 1, probe = 0;
    FragmentSpan p = span;
    p.live = &all;
    p.color = &copy;
    p.passed = &probe;
    ref::run(sh.fragment, p);
    alpha = probe != 0;
  }
  span.live = &live;
  span.color = &pixel;
  span.passed = &passed;
  ref::run(sh.fragment, span);
  if (passed && samples_passed) ++*samples_passed;  // live, and through the alpha test
  if (passed && sh.depth_write) stored = z;
  if (sh.stencil && alpha) sv = stencil_apply(!spass ? st.fail : !zpass ? st.depth_fail : st.depth_pass, sv, st.clamped_ref(), st.write_mask);
}

namespace {

__extension__ typedef __int128 I128;

// The samples of pixel (px, py) inside a smooth primitive's region, each by its definition
// (raster/smooth.h) on the triangle's own vertices: 256 direct tests in integers.
unsigned smooth_samples(const ScreenTriangle& t, int px, int py) {
  const std::int64_t S = kSubpixel;
  const LineCoverage& l = t.line;
  const std::int64_t w = std::int64_t{l.width} * (S / kSmoothSamples);  // D or W in 1/256 px
  const std::int64_t xa = t.x[0], ya = t.y[0], dx = std::int64_t{t.x[1]} - xa, dy = std::int64_t{t.y[1]} - ya;
  const std::int64_t l2 = dx * dx + dy * dy;
  // Piece k of the segment holds the points at k·256·|d| <= (P − a)·d < (k + 1)·256·|d|.
  const long double unit = 256.0L * std::sqrt(static_cast<long double>(l2));
  const auto piece = [&](std::int64_t dot) {
    std::int64_t k = static_cast<std::int64_t>(static_cast<long double>(dot) / unit);
    const auto below = [&](std::int64_t j) { return I128{256 * j} * (256 * j) * l2 <= I128{dot} * dot; };
    while (k > 0 && !below(k)) --k;
    while (below(k + 1)) ++k;
    return k;
  };
  unsigned count = 0;
  for (int j = 0; j < kSmoothSamples; ++j) {
    for (int i = 0; i < kSmoothSamples; ++i) {
      const std::int64_t X = px * S + i * (S / kSmoothSamples) + S / (2 * kSmoothSamples);
      const std::int64_t Y = py * S + j * (S / kSmoothSamples) + S / (2 * kSmoothSamples);
      bool in = false;
      if (l.kind == LineKind::SmoothPoint) {
        in = 4 * ((X - xa) * (X - xa) + (Y - ya) * (Y - ya)) <= w * w;
      } else if (l.kind == LineKind::SmoothLine) {
        const std::int64_t dot = (X - xa) * dx + (Y - ya) * dy, cr = (X - xa) * dy - (Y - ya) * dx;
        in = dot >= 0 && dot <= l2 && 4 * I128{cr} * cr <= I128{w * w} * l2;
        if (in) {
          const std::int64_t k = piece(dot);
          in = k >= l.first && k <= l.last;
        }
      } else {
        in = true;
        for (int e = 0; e < 3; ++e) {
          const int a = (e + 1) % 3, b = (e + 2) % 3;
          const std::int64_t ex = std::int64_t{t.x[b]} - t.x[a], ey = std::int64_t{t.y[b]} - t.y[a];
          const std::int64_t E = ex * (Y - t.y[a]) - ey * (X - t.x[a]);
          const bool owns = -ey > 0 || (ey == 0 && ex > 0);
          in = in && (E > 0 || (E == 0 && owns));
        }
      }
      count += in ? 1u : 0u;
    }
  }
  return count;
}

}  // namespace

void draw_reference(Framebuffer& fb, const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& state,
                    std::uint64_t* samples_passed) {
  const DrawPlan plan = prepare(fb, v, indices, state);
  if (plan.empty) return;
  GeometryChunk geo;
  process_triangles_reference(plan.geometry, v, indices, 0, plan.triangles, geo);
  const ShadeState& sh = plan.shade;
  const AttributeLayout& L = plan.geometry.layout;
  const int n = L.count;
  const Scissor& sc = plan.scissor;
  const std::int64_t S = kSubpixel;

  for (const ScreenTriangle& t : geo.tris) {
    const double* attr = geo.attrs.data() + t.attr;
    // Edge i from vertex i+1 to vertex i+2. A centre exactly on an edge belongs to this
    // triangle when the edge is a left edge (the interior lies toward +x, i.e. E grows with x)
    // or a horizontal edge at the bottom (the interior lies toward +y, E grows with y).
    std::int64_t xa[3], ya[3], dx[3], dy[3];
    bool owns[3];
    for (int i = 0; i < 3; ++i) {
      const int a = (i + 1) % 3, b = (i + 2) % 3;
      xa[i] = t.x[a];
      ya[i] = t.y[a];
      dx[i] = std::int64_t{t.x[b]} - t.x[a];
      dy[i] = std::int64_t{t.y[b]} - t.y[a];
      const std::int64_t grows_with_x = -dy[i], grows_with_y = dx[i];
      owns[i] = grows_with_x > 0 || (grows_with_x == 0 && grows_with_y > 0);
    }
    const std::int64_t area2 = (std::int64_t{t.x[1]} - t.x[0]) * (std::int64_t{t.y[2]} - t.y[0]) -
                               (std::int64_t{t.y[1]} - t.y[0]) * (std::int64_t{t.x[2]} - t.x[0]);
    DepthPlane depth = make_depth_plane(t.z, static_cast<double>(area2));
    // Affine: every 1/w equal (normalised to 1). Then colours are anchored float planes.
    const bool affine = t.inv_w[0] == 1.0 && t.inv_w[1] == 1.0 && t.inv_w[2] == 1.0;
    const double inv_area2 = 1.0 / static_cast<double>(area2);
    double step_x[3], step_y[3];  // E_i per pixel in x and in y
    for (int i = 0; i < 3; ++i) {
      step_x[i] = static_cast<double>(-dy[i] * S);
      step_y[i] = static_cast<double>(dx[i] * S);
    }
    depth = offset_depth_plane(depth, t.filled ? plan.geometry.depth_offset : DepthOffset{}, step_x[1], step_x[2], step_y[1], step_y[2]);
    auto edge_at = [&](int i, int px, int py) {
      const std::int64_t X = px * S + S / 2, Y = py * S + S / 2;
      return static_cast<double>(dx[i] * (Y - ya[i]) - dy[i] * (X - xa[i]));
    };
    Plane planes[kMaxAttributes];
    for (int k = 0; k < n; ++k) planes[k] = make_plane(attr[k], attr[n + k], attr[2 * n + k]);
    TexGradient grad[kMaxTextureUnits];
    for (int u = 0; u < kMaxTextureUnits; ++u) {
      if (L.texcoord[u] < 0) continue;
      std::array<double, 3> kx, ky;
      std::array<std::array<double, 4>, 3> tv;
      for (int i = 0; i < 3; ++i) {
        kx[i] = static_cast<double>(-dy[i] * S) * t.inv_w[i];  // E_i per pixel step in x
        ky[i] = static_cast<double>(dx[i] * S) * t.inv_w[i];   // and in y
        for (int k = 0; k < 4; ++k) tv[i][k] = attr[i * n + L.texcoord[u] + k];
      }
      grad[u] = make_gradient(kx, ky, tv);
    }

    // A loose bounding box: the exact test below decides. A line's: the diamonds that meet its
    // rasterized segment have their centres within half a pixel of it, and its columns (rows)
    // reach w − 1 pixels above (right of) them.
    const LineCoverage& line = t.line;
    const LineSegment seg = offset_segment({t.x[0], t.y[0], t.x[1], t.y[1]}, line.width);
    const bool is_line = line.kind == LineKind::XMajor || line.kind == LineKind::YMajor, x_major = line.kind == LineKind::XMajor;
    std::int64_t bx0 = std::min({t.x[0], t.x[1], t.x[2]}) / S - 1, bx1 = std::max({t.x[0], t.x[1], t.x[2]}) / S + 1;
    std::int64_t by0 = std::min({t.y[0], t.y[1], t.y[2]}) / S - 1, by1 = std::max({t.y[0], t.y[1], t.y[2]}) / S + 1;
    const bool smooth = smooth_kind(line.kind);
    if (smooth) {
      smooth_box(t, bx0, bx1, by0, by1);
      bx0 -= 1, bx1 += 1, by0 -= 1, by1 += 1;
    } else if (is_line) {
      bx0 = std::min(seg.xa, seg.xb) / S - 2, bx1 = std::max(seg.xa, seg.xb) / S + 2 + (x_major ? 0 : line.width - 1);
      by0 = std::min(seg.ya, seg.yb) / S - 2, by1 = std::max(seg.ya, seg.yb) / S + 2 + (x_major ? line.width - 1 : 0);
    }
    const int px0 = static_cast<int>(std::max<std::int64_t>(sc.x0, bx0)), px1 = static_cast<int>(std::min<std::int64_t>(sc.x1 - 1, bx1));
    const int py0 = static_cast<int>(std::max<std::int64_t>(sc.y0, by0)), py1 = static_cast<int>(std::min<std::int64_t>(sc.y1 - 1, by1));
    // A line's pixel: in its major range, and above (right of) a fragment of its rasterized
    // width-1 segment by less than its width.
    auto line_covers = [&](int px, int py) {
      const std::int64_t m = x_major ? px : py;
      if (m < line.first || m > line.last) return false;
      for (int j = 0; j < line.width; ++j)
        if (x_major ? diamond_exit(seg, px, py - j) : diamond_exit(seg, px - j, py)) return true;
      return false;
    };
    for (int py = py0; py <= py1; ++py) {
      for (int px = px0; px <= px1; ++px) {
        const std::int64_t X = px * S + S / 2, Y = py * S + S / 2;
        std::int64_t E[3];
        bool inside = true;
        for (int i = 0; i < 3; ++i) {
          E[i] = dx[i] * (Y - ya[i]) - dy[i] * (X - xa[i]);
          inside = inside && (E[i] > 0 || (E[i] == 0 && owns[i]));
        }
        if (is_line) inside = line_covers(px, py);
        std::uint8_t coverage = 255;
        if (smooth) {
          const unsigned c = smooth_samples(t, px, py);
          inside = c > 0;
          coverage = coverage8(c);
        }
        // The polygon stipple: a filled polygon's fragment where its bit is clear is not produced.
        if (sh.stipple && t.filled && ((sh.stipple_rows[static_cast<std::size_t>(py % 32)] >> (px % 32)) & 1u) == 0) inside = false;
        if (!inside) continue;
        const double e0 = static_cast<double>(E[0]), e1 = static_cast<double>(E[1]), e2 = static_cast<double>(E[2]);
        const Weights w = perspective_weights(e0, e1, e2, t.inv_w);
        ref::Fragment f;
        f.coverage = coverage;
        // An affine triangle's colours (and coordinates, for a constant q) within the slope limits
        // are float planes from the anchor of the pixel's block (interpolate.h colour_anchor(),
        // coord_anchor(), colours_anchored(), coords_anchored()).
        const int xb = anchor_col(px), yb = anchor_row(py);
        const double a1 = affine ? edge_at(1, xb, yb) : 0.0, a2 = affine ? edge_at(2, xb, yb) : 0.0;
        auto colour = [&](int first) {
          if (!affine || !colours_anchored(planes + first, step_x[1], step_x[2], step_y[1], step_y[2], inv_area2))
            return eval_colour(planes + first, w);
          std::uint8_t k[4];
          for (int c = 0; c < 4; ++c) {
            const Plane& p = planes[first + c];
            const float dx = colour_slope(p, step_x[1], step_x[2], inv_area2), dy = colour_slope(p, step_y[1], step_y[2], inv_area2);
            k[c] = colour_at(anchored_row(colour_anchor(p, a1, a2, inv_area2), dy, py - yb), dx, px - xb);
          }
          return Rgba8{k[0], k[1], k[2], k[3]};
        };
        f.primary = colour(L.primary);
        if (L.secondary >= 0) f.secondary = colour(L.secondary);
        if (L.fog >= 0) f.fog = fog_factor(sh.fog, eval(planes[L.fog], w));
        for (int u = 0; u < kMaxTextureUnits; ++u) {
          if (L.texcoord[u] < 0) continue;
          const Plane* tp = planes + L.texcoord[u];
          TexCoord tc = eval_texcoord(tp, grad[u], w);
          if (affine && coords_anchored(tp, step_x[1], step_x[2], step_y[1], step_y[2], inv_area2))
            anchored_texcoord(tp, a1, a2, step_x[1], step_x[2], step_y[1], step_y[2], inv_area2, px - xb, py - yb, tc);
          f.texel[u] = sample(*sh.textures[u], sh.samplers[u], tc);
        }

        const std::uint32_t z = eval_depth(depth, e1, e2);
        reference_fragment(sh, fb, px, py, z, f, samples_passed);
      }
    }
  }
}

}  // namespace ffr
