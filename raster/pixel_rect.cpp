// raster/pixel_rect.cpp — pixel rectangles (raster/pixel_rect.h): which window pixels an image
// pixel makes fragments for, the raster position's constant values, the fast row path and the
// per-pixel reference.
#include "raster/pixel_rect.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "raster/fixed.h"
#include "raster/interpolate.h"
#include "raster/plan.h"
#include "raster/reference.h"
#include "raster/stencil.h"
#include "raster/texture.h"

namespace ffr {

namespace {

// The window pixels k with k + 1/2 in [lo, hi): [first, last) (empty when last <= first).
struct Cover {
  long long first = 0, last = 0;
};
Cover covered(double a, double b) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  if (!(lo == lo) || !(hi == hi)) return {};
  auto bound = [](double v) {
    const double c = std::ceil(v - 0.5);
    return static_cast<long long>(std::clamp(c, -1e9, 1e9));
  };
  return {bound(lo), bound(hi)};
}

// Image pixel n's interval along one axis: from p + zoom·n to p + zoom·(n + 1).
double corner(double p, float zoom, int n) { return p + static_cast<double>(zoom) * n; }

// The values every fragment of the rectangle shares.
struct Constants {
  Rgba8 color{}, secondary{};
  std::uint8_t fog = 255;
  std::array<Rgba8, kMaxTextureUnits> texel{};
  std::uint32_t z = 0;
};

Constants constants(const ShadeState& sh, const PixelRectangle& r) {
  Constants c;
  auto rgba = [](const glm::vec4& v) { return Rgba8{to_unorm8_unit(v.r), to_unorm8_unit(v.g), to_unorm8_unit(v.b), to_unorm8_unit(v.a)}; };
  c.color = rgba(r.color);
  c.secondary = rgba(r.secondary);
  if (sh.fragment.fog) c.fog = fog_factor(sh.fog, r.fog_coord);
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (!sh.fragment.units[u].enabled) continue;
    const glm::vec4& tc = r.texcoords[u];
    const double iq = 1.0 / static_cast<double>(tc.q);
    TexCoord t;  // derivatives 0: the rectangle's coordinates do not vary
    t.s = tex_value(tc.s * iq);
    t.t = tex_value(tc.t * iq);
    t.r = tex_value(tc.p * iq);
    c.texel[u] = sample(*sh.textures[u], sh.samplers[u], t);
  }
  c.z = depth_from_unit(std::clamp(r.depth, 0.0, 1.0));
  return c;
}

// The pixels fragments may reach: the framebuffer, within the scissor box.
PixelRect bounds(const Framebuffer& fb, const DrawState& state) {
  PixelRect b{0, 0, fb.width(), fb.height()};
  if (state.scissor.enabled) {
    const ScissorState& s = state.scissor;
    b.x0 = std::max(b.x0, s.x);
    b.y0 = std::max(b.y0, s.y);
    b.x1 = static_cast<int>(std::min<long long>(b.x1, static_cast<long long>(s.x) + s.width));
    b.y1 = static_cast<int>(std::min<long long>(b.y1, static_cast<long long>(s.y) + s.height));
  }
  return b;
}

// Pixel rectangles are neither points, lines nor polygons: the smooth enables give them no
// coverage (§3.12 applies to antialiased primitives).
ShadeState shade_state(const Framebuffer& fb, const DrawState& state) {
  DrawState s = state;
  s.point.smooth = s.line.smooth = s.polygon_smooth = false;
  return prepare(fb, VertexArrays{}, {}, s).shade;
}

bool empty_image(const PixelRectangle& r) {
  if (r.width <= 0 || r.height <= 0) return true;
  const std::size_t n = static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height);
  if (!r.colors.empty() && r.colors.size() < n) throw std::invalid_argument("pixel rectangle: fewer colours than pixels");
  if (!r.bits.empty() && r.bits.size() < n) throw std::invalid_argument("pixel rectangle: fewer bits than pixels");
  if (!r.depths.empty() && r.depths.size() < n) throw std::invalid_argument("pixel rectangle: fewer depths than pixels");
  return false;
}

// The window columns each image column covers within the bounds (-1: none), for a zoom.
std::vector<int> columns_of(const PixelRectangle& r, float zx, const PixelRect& b) {
  std::vector<int> column(static_cast<std::size_t>(b.x1 - b.x0), -1);
  for (int i = 0; i < r.width; ++i) {
    const Cover cv = covered(corner(r.x, zx, i), corner(r.x, zx, i + 1));
    for (long long X = std::max<long long>(cv.first, b.x0); X < std::min<long long>(cv.last, b.x1); ++X)
      column[static_cast<std::size_t>(X - b.x0)] = i;
  }
  return column;
}

// Per-run working storage of the fast path.
struct RunScratch {
  Rgba8 primary[kSpanChunk], secondary[kSpanChunk], probe[kSpanChunk];
  std::uint32_t z[kSpanChunk];
  std::array<std::vector<Rgba8>, kMaxTextureUnits> texel;
  std::uint8_t fog[kSpanChunk], live[kSpanChunk], passed[kSpanChunk], zpass[kSpanChunk], spass[kSpanChunk], apass[kSpanChunk];
};

// n <= kSpanChunk fragments at x0.. of row y, their primary colours and depths in m.primary, m.z.
void shade_run(const ShadeState& sh, Framebuffer& fb, int y, int x0, int n, RunScratch& m, std::uint64_t* samples) {
  Rgba8* crow = fb.color_row(y) + x0;
  std::uint32_t* drow = fb.depth_row(y) + x0;
  std::uint8_t* srow = fb.stencil_row(y) + x0;
  const StencilState& st = sh.stencil_state;
  const std::uint8_t ref = st.clamped_ref();
  for (int i = 0; i < n; ++i) {
    m.zpass[i] = !sh.depth_test || compare(sh.depth_func, m.z[i], drow[i]) ? 1 : 0;
    m.spass[i] = !sh.stencil || stencil_passes(st.func, ref, st.value_mask, srow[i]) ? 1 : 0;
    m.live[i] = m.zpass[i] & m.spass[i];
  }
  FragmentSpan span;
  span.count = static_cast<std::size_t>(n);
  span.primary = m.primary;
  span.secondary = m.secondary;
  span.fog = m.fog;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (sh.fragment.units[u].enabled) span.texel[u] = m.texel[u].data();
  span.live = m.live;
  span.color = crow;
  span.passed = m.passed;
  if (sh.stencil && sh.stencil_probe) {
    // The alpha test's verdict for every fragment, live or not: a run over a copy of the colours.
    std::memcpy(m.probe, crow, sizeof(Rgba8) * static_cast<std::size_t>(n));
    FragmentSpan probe = span;
    probe.live = nullptr;
    probe.color = m.probe;
    probe.passed = m.apass;
    sh.pipeline.run(probe);
  }
  sh.pipeline.run(span);
  for (int i = 0; i < n; ++i) {
    if (samples) *samples += m.passed[i];  // live, and through the alpha test
    if (m.passed[i] && sh.depth_write) drow[i] = m.z[i];
    if (!sh.stencil) continue;
    const bool alpha = sh.stencil_probe ? m.apass[i] != 0 : (m.live[i] ? m.passed[i] != 0 : true);
    const StencilOp op = !m.spass[i] ? st.fail : !m.zpass[i] ? st.depth_fail : st.depth_pass;
    if (alpha) srow[i] = stencil_apply(op, srow[i], ref, st.write_mask);
  }
}

}  // namespace

void draw_pixel_rectangle(Framebuffer& fb, const PixelRectangle& r, const DrawState& state, std::uint64_t* samples_passed) {
  const ShadeState sh = shade_state(fb, state);
  if (empty_image(r)) return;
  const PixelRect b = bounds(fb, state);
  if (b.x0 >= b.x1 || b.y0 >= b.y1) return;
  const Constants c = constants(sh, r);
  const bool bitmap = !r.bits.empty(), coloured = !r.colors.empty(), deep = !r.depths.empty();
  const float zx = bitmap ? 1.0f : r.zoom_x, zy = bitmap ? 1.0f : r.zoom_y;
  const std::vector<int> column = columns_of(r, zx, b);
  RunScratch m;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    if (sh.fragment.units[u].enabled) m.texel[u].assign(kSpanChunk, c.texel[u]);
  std::fill_n(m.secondary, kSpanChunk, c.secondary);
  std::fill_n(m.fog, kSpanChunk, c.fog);
  for (int j = 0; j < r.height; ++j) {
    const Cover rows = covered(corner(r.y, zy, j), corner(r.y, zy, j + 1));
    const std::size_t base = static_cast<std::size_t>(j) * static_cast<std::size_t>(r.width);
    for (long long Y = std::max<long long>(rows.first, b.y0); Y < std::min<long long>(rows.last, b.y1); ++Y) {
      const int y = static_cast<int>(Y);
      // Runs of consecutive window columns that get a fragment, in chunks.
      int x = b.x0;
      while (x < b.x1) {
        auto makes = [&](int X) {
          const int i = column[static_cast<std::size_t>(X - b.x0)];
          return i >= 0 && (!bitmap || r.bits[base + static_cast<std::size_t>(i)] != 0);
        };
        if (!makes(x)) {
          ++x;
          continue;
        }
        int n = 0;
        while (x + n < b.x1 && n < kSpanChunk && makes(x + n)) {
          const std::size_t k = base + static_cast<std::size_t>(column[static_cast<std::size_t>(x + n - b.x0)]);
          m.primary[n] = coloured ? r.colors[k] : c.color;
          m.z[n] = deep ? r.depths[k] : c.z;
          ++n;
        }
        shade_run(sh, fb, y, x, n, m, samples_passed);
        x += n;
      }
    }
  }
}

void draw_pixel_rectangle_reference(Framebuffer& fb, const PixelRectangle& r, const DrawState& state, std::uint64_t* samples_passed) {
  const ShadeState sh = shade_state(fb, state);
  if (empty_image(r)) return;
  const PixelRect b = bounds(fb, state);
  const Constants c = constants(sh, r);
  const bool bitmap = !r.bits.empty(), coloured = !r.colors.empty(), deep = !r.depths.empty();
  const float zx = bitmap ? 1.0f : r.zoom_x, zy = bitmap ? 1.0f : r.zoom_y;
  // Image rows in order, and within a row the image pixels in order: each window pixel gets at
  // most one fragment (the rectangles do not overlap), so the order only has to be GL's.
  for (int j = 0; j < r.height; ++j)
    for (int i = 0; i < r.width; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(r.width) + static_cast<std::size_t>(i);
      if (bitmap && r.bits[k] == 0) continue;
      const double xa = corner(r.x, zx, i), xb = corner(r.x, zx, i + 1), ya = corner(r.y, zy, j), yb = corner(r.y, zy, j + 1);
      const double x_lo = std::min(xa, xb), x_hi = std::max(xa, xb), y_lo = std::min(ya, yb), y_hi = std::max(ya, yb);
      if (!(x_lo < x_hi) || !(y_lo < y_hi)) continue;
      // The pixels from the floor of the lower corner to the upper one (within the bounds) hold
      // every centre the rectangle can contain.
      auto from = [](double v) { return static_cast<int>(std::clamp(std::floor(v), -1.0, 1e9)); };
      for (int py = std::max(b.y0, from(y_lo)); py < b.y1 && py <= y_hi; ++py)
        for (int px = std::max(b.x0, from(x_lo)); px < b.x1 && px <= x_hi; ++px) {
          const double cx = px + 0.5, cy = py + 0.5;
          if (!(cx >= x_lo && cx < x_hi && cy >= y_lo && cy < y_hi)) continue;
          ref::Fragment f;
          f.primary = coloured ? r.colors[k] : c.color;
          f.secondary = c.secondary;
          f.fog = c.fog;
          f.texel = c.texel;
          reference_fragment(sh, fb, px, py, deep ? r.depths[k] : c.z, f, samples_passed);
        }
    }
}

void draw_stencil_rectangle(Framebuffer& fb, const PixelRectangle& r, std::span<const std::uint8_t> values, std::uint8_t write_mask,
                            const DrawState& state) {
  if (r.width <= 0 || r.height <= 0) return;
  if (values.size() < static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height))
    throw std::invalid_argument("stencil rectangle: fewer values than pixels");
  const PixelRect b = bounds(fb, state);
  if (b.x0 >= b.x1 || b.y0 >= b.y1) return;
  const std::vector<int> column = columns_of(r, r.zoom_x, b);
  for (int j = 0; j < r.height; ++j) {
    const Cover rows = covered(corner(r.y, r.zoom_y, j), corner(r.y, r.zoom_y, j + 1));
    const std::uint8_t* src = values.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(r.width);
    for (long long Y = std::max<long long>(rows.first, b.y0); Y < std::min<long long>(rows.last, b.y1); ++Y) {
      std::uint8_t* row = fb.stencil_row(static_cast<int>(Y));
      for (int x = b.x0; x < b.x1; ++x) {
        const int i = column[static_cast<std::size_t>(x - b.x0)];
        if (i >= 0) row[x] = static_cast<std::uint8_t>((row[x] & ~write_mask) | (src[i] & write_mask));
      }
    }
  }
}

void draw_stencil_rectangle_reference(Framebuffer& fb, const PixelRectangle& r, std::span<const std::uint8_t> values,
                                      std::uint8_t write_mask, const DrawState& state) {
  const PixelRect b = bounds(fb, state);
  for (int j = 0; j < r.height; ++j)
    for (int i = 0; i < r.width; ++i) {
      const double xa = corner(r.x, r.zoom_x, i), xb = corner(r.x, r.zoom_x, i + 1);
      const double ya = corner(r.y, r.zoom_y, j), yb = corner(r.y, r.zoom_y, j + 1);
      const double x_lo = std::min(xa, xb), x_hi = std::max(xa, xb), y_lo = std::min(ya, yb), y_hi = std::max(ya, yb);
      const std::uint8_t v = values[static_cast<std::size_t>(j) * static_cast<std::size_t>(r.width) + static_cast<std::size_t>(i)];
      for (int py = b.y0; py < b.y1; ++py)
        for (int px = b.x0; px < b.x1; ++px) {
          const double cx = px + 0.5, cy = py + 0.5;
          if (!(cx >= x_lo && cx < x_hi && cy >= y_lo && cy < y_hi)) continue;
          std::uint8_t& s = fb.stencil()[static_cast<std::size_t>(py) * static_cast<std::size_t>(fb.width()) + static_cast<std::size_t>(px)];
          s = static_cast<std::uint8_t>((s & ~write_mask) | (v & write_mask));
        }
    }
}

}  // namespace ffr
