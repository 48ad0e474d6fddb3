// tests/raster_lines_test.cpp — aliased lines (GL 1.5 §3.4): the diamond-exit test against the
// rule evaluated with a concrete tiny ε in 128-bit integers; Bresenham's fragments for endpoints
// on pixel centres; strips without duplicated fragments; the traversal (line_extent(),
// line_row()) against the per-pixel definition for widths 1..12 and dashes; draw() against the
// definition on snapped window coordinates, the stipple's pattern and counter, colours within
// half a unit (plus the declared float margin) of GL's interpolation along the segment, and
// draw() == draw_reference() byte for byte for random line draws on one and two threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/draw.h"
#include "raster/lines.h"
#include "raster/setup.h"
#include "raster/traverse.h"

namespace {

using namespace ffr;
using i128 = __int128;

i128 abs128(i128 v) { return v < 0 ? -v : v; }

// The diamond-exit rule with ε = 2^-20 of a 1/256 pixel (ε² = 2^-40): every coordinate times
// 2^40, so the moved endpoints are integers. The segment meets the open diamond when its L1
// distance to the centre, convex and piecewise linear along the segment, is below 1/2 at an end
// or where x or y passes the centre.
bool rule_at_small_epsilon(const LineSegment& s, std::int64_t px, std::int64_t py) {
  const i128 S = i128{1} << 40, e1 = i128{1} << 20, e2 = 1;
  const i128 ax = i128{s.xa} * S - e1, ay = i128{s.ya} * S - e2, bx = i128{s.xb} * S - e1, by = i128{s.yb} * S - e2;
  const i128 cx = i128{px * 256 + 128} * S, cy = i128{py * 256 + 128} * S, h = i128{128} * S;
  if (abs128(bx - cx) + abs128(by - cy) < h) return false;
  const i128 dx = bx - ax, dy = by - ay;
  if (dx == 0 && dy == 0) return false;
  const auto below = [&](i128 p, i128 q) {  // at t = p / q, q > 0
    return abs128(ax * q + p * dx - cx * q) + abs128(ay * q + p * dy - cy * q) < h * q;
  };
  if (below(0, 1) || below(1, 1)) return true;
  for (const auto& [num, den] : {std::pair{cx - ax, dx}, std::pair{cy - ay, dy}}) {
    if (den == 0) continue;
    const i128 p = den < 0 ? -num : num, q = den < 0 ? -den : den;
    if (p >= 0 && p <= q && below(p, q)) return true;
  }
  return false;
}

// Coordinates in 1/256 pixel within [0, 32) pixels, often on the grid's special points: pixel
// centres, corners, edge midpoints (diamond vertices and edges), and eighths.
std::int64_t coordinate(std::mt19937& rng) {
  std::uniform_int_distribution<int> px(0, 31), kind(0, 4), any(0, 255);
  const std::int64_t base = std::int64_t{px(rng)} * 256;
  switch (kind(rng)) {
    case 0: return base + 128;
    case 1: return base;
    case 2: return base + 64 * (any(rng) % 4);
    case 3: return base + 32 * (any(rng) % 8);
    default: return base + any(rng);
  }
}

TEST(RasterLines, DiamondExitIsTheRuleWithTheSpecsPerturbation) {
  std::mt19937 rng(1);
  long tested = 0, produced = 0;
  for (int n = 0; n < 6000; ++n) {
    LineSegment s{coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng)};
    if (n % 7 == 0) s.xb = s.xa + (s.yb - s.ya) * (n % 2 ? 1 : -1);  // slope ±1
    if (n % 11 == 0) s.yb = s.ya;                                   // horizontal
    if (n % 13 == 0) s.xb = s.xa;                                   // vertical
    const std::int64_t x0 = std::min(s.xa, s.xb) / 256 - 2, x1 = std::max(s.xa, s.xb) / 256 + 2;
    const std::int64_t y0 = std::min(s.ya, s.yb) / 256 - 2, y1 = std::max(s.ya, s.yb) / 256 + 2;
    for (std::int64_t y = y0; y <= y1; ++y)
      for (std::int64_t x = x0; x <= x1; ++x) {
        const bool got = diamond_exit(s, x, y);
        ASSERT_EQ(got, rule_at_small_epsilon(s, x, y)) << n << ": " << s.xa << "," << s.ya << " -> " << s.xb << "," << s.yb << " pixel " << x << "," << y;
        ++tested;
        produced += got;
      }
  }
  std::printf("%ld pixel tests, %ld fragments\n", tested, produced);
}

TEST(RasterLines, EndpointsOnPixelCentresGiveBresenhamHalfOpen) {
  std::mt19937 rng(2);
  std::uniform_int_distribution<int> p(0, 40);
  for (int n = 0; n < 3000; ++n) {
    const int ax = p(rng), ay = p(rng), bx = p(rng), by = p(rng);
    const LineSegment s{ax * 256 + 128, ay * 256 + 128, bx * 256 + 128, by * 256 + 128};
    const bool xm = std::abs(bx - ax) >= std::abs(by - ay);
    const int len = std::max(std::abs(bx - ax), std::abs(by - ay));
    std::set<std::pair<int, int>> frags;
    for (int y = -2; y <= 42; ++y)
      for (int x = -2; x <= 42; ++x)
        if (diamond_exit(s, x, y)) frags.insert({x, y});
    ASSERT_EQ(static_cast<int>(frags.size()), len) << n;  // one per column (row), the last one not
    if (len == 0) continue;
    EXPECT_TRUE(frags.count({ax, ay})) << n;
    EXPECT_FALSE(frags.count({bx, by})) << n;
    std::set<int> majors;
    for (const auto& [x, y] : frags) {
      majors.insert(xm ? x : y);
      // Within half a pixel of the line in the minor direction.
      const double t = xm ? static_cast<double>(x - ax) / (bx - ax) : static_cast<double>(y - ay) / (by - ay);
      const double minor = xm ? ay + t * (by - ay) : ax + t * (bx - ax);
      EXPECT_LE(std::fabs(minor - (xm ? y : x)), 0.5 + 1e-12) << n;
    }
    EXPECT_EQ(static_cast<int>(majors.size()), len) << n;
  }
}

TEST(RasterLines, StripsOfOneDirectionShareNoFragment) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> step(1, 2000), rise(-2000, 2000), start(0, 4000);
  long shared = 0, strips = 0;
  for (int n = 0; n < 4000; ++n) {
    // a -> b -> c, both x-major and rightward.
    const std::int64_t ax = start(rng), ay = start(rng) + 4000;
    std::int64_t bx = ax + step(rng), by = ay + rise(rng), cx = bx + step(rng), cy = by + rise(rng);
    if (std::abs(by - ay) > bx - ax) by = ay + (bx - ax) * (by > ay ? 1 : -1);
    if (std::abs(cy - by) > cx - bx) cy = by + (cx - bx) * (cy > by ? 1 : -1);
    if (n % 5 == 0) bx = bx / 128 * 128, by = by / 128 * 128;  // the shared end on diamond points
    const LineSegment s1{ax, ay, bx, by}, s2{bx, by, cx, cy};
    if (bx <= ax || cx <= bx || !s1.x_major() || !s2.x_major()) continue;
    ++strips;
    std::set<std::pair<std::int64_t, std::int64_t>> f1;
    for (std::int64_t x = ax / 256 - 1; x <= bx / 256 + 1; ++x)
      for (std::int64_t y = std::min(ay, by) / 256 - 1; y <= std::max(ay, by) / 256 + 1; ++y)
        if (diamond_exit(s1, x, y)) f1.insert({x, y});
    for (std::int64_t x = bx / 256 - 1; x <= cx / 256 + 1; ++x)
      for (std::int64_t y = std::min(by, cy) / 256 - 1; y <= std::max(by, cy) / 256 + 1; ++y)
        if (diamond_exit(s2, x, y)) shared += f1.count({x, y});
  }
  EXPECT_EQ(shared, 0);
  EXPECT_GT(strips, 2000);
}

// The pixels of a line triangle by the definition: its major range, and within w − 1 pixels
// above (right of) a fragment of the moved width-1 segment.
bool covers(const LineSegment& moved, const LineCoverage& l, std::int64_t x, std::int64_t y) {
  const bool xm = l.kind == LineKind::XMajor;
  const std::int64_t m = xm ? x : y;
  if (m < l.first || m > l.last) return false;
  for (int j = 0; j < l.width; ++j)
    if (xm ? diamond_exit(moved, x, y - j) : diamond_exit(moved, x - j, y)) return true;
  return false;
}

TEST(RasterLines, TraversalGivesTheDefinitionsPixels) {
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> c(0, 64 * 256 - 1), wdist(1, 12), coin(0, 3);
  long pixels = 0;
  for (int n = 0; n < 3000; ++n) {
    const LineSegment s{c(rng), c(rng), c(rng), c(rng)};
    const int w = n % 3 == 0 ? 1 : wdist(rng);
    const LineSegment moved = offset_segment(s, w);
    std::int64_t lo, hi;
    if (!line_extent(moved, lo, hi)) continue;
    ScreenTriangle t;
    const std::int64_t dx = s.xb - s.xa, dy = s.yb - s.ya;
    t.x = {static_cast<Fx24_8>(s.xa), static_cast<Fx24_8>(s.xb), static_cast<Fx24_8>(s.xa - dy)};
    t.y = {static_cast<Fx24_8>(s.ya), static_cast<Fx24_8>(s.yb), static_cast<Fx24_8>(s.ya + dx)};
    t.inv_w = {1, 1, 1};
    std::int64_t first = lo, last = hi;
    if (coin(rng) == 0 && hi > lo) {  // a dash
      std::uniform_int_distribution<std::int64_t> m(lo, hi);
      first = m(rng), last = m(rng);
      if (first > last) std::swap(first, last);
    }
    t.line = {s.x_major() ? LineKind::XMajor : LineKind::YMajor, static_cast<std::int16_t>(w), static_cast<std::int32_t>(first),
              static_cast<std::int32_t>(last)};
    // The full line's range is the definition's: every major coordinate outside it has none.
    for (std::int64_t m = lo - 3; m <= hi + 3; ++m) {
      bool any = false;
      for (std::int64_t k = -16; k <= 80; ++k) any = any || (s.x_major() ? diamond_exit(moved, m, k) : diamond_exit(moved, k, m));
      ASSERT_EQ(any, m >= lo && m <= hi) << n << " major " << m;
    }
    const Scissor sc = n % 4 == 0 ? Scissor{10, 5, 50, 60} : Scissor{-8, -8, 90, 90};
    TriangleSetup setup;
    std::set<std::pair<int, int>> got;
    if (setup_coverage(t, sc, setup)) {
      Span spans[kBandRows];
      for (int y0 = -16; y0 < 96; y0 += kBandRows) {
        const int k = traverse(setup, y0, y0 + kBandRows, spans);
        for (int i = 0; i < k; ++i)
          for (int x = spans[i].x0; x < spans[i].x1; ++x) ASSERT_TRUE(got.insert({x, spans[i].y}).second);
      }
    }
    for (int y = sc.y0; y < sc.y1; ++y)
      for (int x = sc.x0; x < sc.x1; ++x) {
        const bool want = covers(moved, t.line, x, y);
        ASSERT_EQ(got.count({x, y}) == 1, want) << n << " pixel " << x << "," << y << " width " << w;
        pixels += want;
      }
  }
  std::printf("%ld pixels\n", pixels);
}

// The snapped window coordinate of an identity-transformed x (or y) in a viewport of `size`
// pixels at 0, as the vertex stage computes it.
std::int64_t snapped(float ndc, int size) { return static_cast<std::int64_t>(std::nearbyint((size / 2.0 + size / 2.0 * ndc) * 256.0)); }

TEST(RasterLines, DrawCoversTheDefinitionsPixelsWithStippleAndWidth) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-0.95f, 0.95f);
  const int W = 64, H = 48;
  long pixels = 0;
  for (int n = 0; n < 400; ++n) {
    DrawState s;
    s.primitive = Primitive::Lines;
    s.line.width = n % 4 == 0 ? 1.0f : static_cast<float>(1 + n % 7) + 0.3f;
    const int w = static_cast<int>(std::floor(s.line.width + 0.5f));
    if (n % 3 == 1) s.line.stipple = {true, static_cast<std::uint16_t>(rng()), 1 + static_cast<int>(rng() % 3)};
    VertexArrays v;
    v.positions = {{u(rng), u(rng), 0, 1}, {u(rng), u(rng), 0, 1}};
    const std::vector<std::uint32_t> idx = {0, 1};
    Framebuffer fb(W, H), ref(W, H);
    draw(fb, v, idx, s);
    draw_reference(ref, v, idx, s);
    ASSERT_TRUE(fb == ref) << n;
    const LineSegment seg{snapped(v.positions[0].x, W), snapped(v.positions[0].y, H), snapped(v.positions[1].x, W),
                          snapped(v.positions[1].y, H)};
    const LineSegment moved = offset_segment(seg, w);
    std::int64_t lo, hi;
    const bool any = line_extent(moved, lo, hi);
    const bool xm = seg.x_major(), a_low = xm ? seg.xa < seg.xb : seg.ya < seg.yb;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        bool want = any && covers(moved, {xm ? LineKind::XMajor : LineKind::YMajor, static_cast<std::int16_t>(w), static_cast<std::int32_t>(lo),
                                          static_cast<std::int32_t>(hi)},
                                  x, y);
        if (want && s.line.stipple.enabled) {
          const std::int64_t j = a_low ? (xm ? x : y) - lo : hi - (xm ? x : y);  // fragment number from a
          want = (s.line.stipple.pattern >> ((j / s.line.stipple.factor) % 16)) & 1;
        }
        ASSERT_EQ(fb.pixel(x, y).a != 0, want) << n << " pixel " << x << "," << y;
        pixels += want;
      }
  }
  std::printf("%ld pixels\n", pixels);
}

TEST(RasterLines, StippleCounterRunsThroughAStripAndRestartsPerSegment) {
  // Two horizontal segments, 10 fragments each, pattern 0x00FF (8 on, 8 off) with factor 1.
  VertexArrays v;
  const auto ndc = [](double px) { return static_cast<float>(px / 32.0 - 1.0); };  // 64 pixels wide
  v.positions = {{ndc(2.5), 0.25f, 0, 1}, {ndc(12.5), 0.25f, 0, 1}, {ndc(22.5), 0.25f, 0, 1}};  // row 2's centres
  DrawState s;
  s.line.stipple = {true, 0x00FF, 1};
  const auto row = [&](Primitive p, const std::vector<std::uint32_t>& idx) {
    s.primitive = p;
    Framebuffer fb(64, 4);
    draw(fb, v, idx, s);
    std::string r;
    for (int x = 0; x < 24; ++x) r += fb.pixel(x, 2).a ? '#' : '.';
    return r;
  };
  // A strip: fragments 0..19 from column 2; on 0-7, off 8-15, on 16-19.
  EXPECT_EQ(row(Primitive::LineStrip, {0, 1, 2}), "..########........####..");
  // Independent segments: each restarts at 0.
  EXPECT_EQ(row(Primitive::Lines, {0, 1, 1, 2}), "..########..########....");
  // A restart between two strips restarts the counter too.
  EXPECT_EQ(row(Primitive::LineStrip, {0, 1, kPrimitiveRestart, 1, 2}), "..########..########....");
  // Factor 2: 16 on, then off.
  s.line.stipple.factor = 2;
  EXPECT_EQ(row(Primitive::LineStrip, {0, 1, 2}), "..################......");
  // A segment drawn from right to left counts from its first vertex.
  s.line.stipple = {true, 0x000F, 1};
  EXPECT_EQ(row(Primitive::Lines, {1, 0}), ".........####...........");
}

TEST(RasterLines, ColoursFollowGLsInterpolationAlongTheSegment) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> u(-0.95f, 0.95f), u01(0.0f, 1.0f);
  const int W = 96, H = 64;
  double worst_affine = 0, worst_perspective = 0;
  long checked = 0, fallbacks = 0;
  for (int n = 0; n < 300; ++n) {
    const bool perspective = n % 2 == 1;
    DrawState s;
    s.primitive = Primitive::Lines;
    s.line.width = static_cast<float>(1 + n % 4);
    VertexArrays v;
    v.positions = {{u(rng), u(rng), u(rng) * 0.5f, 1}, {u(rng), u(rng), u(rng) * 0.5f, 1}};
    if (perspective) {
      s.projection = glm::frustum(-0.5f, 0.5f, -0.4f, 0.4f, 1.0f, 10.0f);
      // Inside the frustum, so that no end is clipped (a clipped end is snapped where it is cut).
      for (auto& p : v.positions) {
        const float z = 1.5f + 4.0f * u01(rng);
        p = {p.x * 0.5f * z, p.y * 0.4f * z, -z, 1};
      }
    }
    v.colors = {{u01(rng), u01(rng), u01(rng), 1}, {u01(rng), u01(rng), u01(rng), 1}};
    const std::vector<std::uint32_t> idx = {0, 1};
    Framebuffer fb(W, H);
    draw(fb, v, idx, s);
    // GL 1.5 (3.6): t from the fragment centre's projection on the segment, the colour from
    // (1 − t)·c_a/w_a + t·c_b/w_b over (1 − t)/w_a + t/w_b, in long double from the same window
    // coordinates (snapped as the vertex stage does) and clip w.
    glm::dvec4 clip[2];
    long double xw[2], yw[2];
    for (int k = 0; k < 2; ++k) {
      clip[k] = glm::dmat4(s.projection) * glm::dvec4(v.positions[k]);
      xw[k] = std::nearbyint((W / 2.0 + W / 2.0 * (clip[k].x / clip[k].w)) * 256.0) / 256.0L;
      yw[k] = std::nearbyint((H / 2.0 + H / 2.0 * (clip[k].y / clip[k].w)) * 256.0) / 256.0L;
    }
    const long double dx = xw[1] - xw[0], dy = yw[1] - yw[0], len2 = dx * dx + dy * dy;
    // Segments whose extrapolated 1/w would come near 0 just past their ends interpolate
    // without perspective (geometry.cpp process_lines()): the same criterion.
    const double iwa = 1.0 / clip[0].w, iwb = 1.0 / clip[1].w, m = std::max(iwa, iwb);
    const double reach = (s.line.width / 2.0 + 2.0) / std::sqrt(static_cast<double>(len2)), slope = (iwb - iwa) / m;
    if (!(std::min(iwa / m - reach * slope, iwb / m + reach * slope) >= 0.0625 * std::min(iwa, iwb) / m)) {
      ++fallbacks;
      continue;
    }
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const Rgba8 p = fb.pixel(x, y);
        if (p.a == 0) continue;
        // Width 1: the centre's t; wider, the t of the segment's point in the fragment's column
        // (row), shared by the replicated fragments there.
        const bool xm = std::fabs(dx) >= std::fabs(dy);
        const long double t = s.line.width == 1.0f ? ((x + 0.5L - xw[0]) * dx + (y + 0.5L - yw[0]) * dy) / len2
                              : xm                 ? (x + 0.5L - xw[0]) / dx
                                                   : (y + 0.5L - yw[0]) / dy;
        const long double ia = 1.0L / clip[0].w, ib = 1.0L / clip[1].w;
        for (int c = 0; c < 3; ++c) {
          const long double f = ((1 - t) * v.colors[0][c] * ia + t * v.colors[1][c] * ib) / ((1 - t) * ia + t * ib);
          const long double want = 255.0L * std::min(1.0L, std::max(0.0L, f));
          const int got = c == 0 ? p.r : c == 1 ? p.g : p.b;
          const double err = static_cast<double>(std::fabs(got - want));
          (perspective ? worst_perspective : worst_affine) = std::max(perspective ? worst_perspective : worst_affine, err);
        }
        ++checked;
      }
  }
  std::printf("%ld fragments: worst %.6f (affine), %.6f (perspective); %ld segments without perspective\n", checked, worst_affine,
              worst_perspective, fallbacks);
  EXPECT_LT(fallbacks, 15);
  EXPECT_GT(checked, 5000);
  EXPECT_LE(worst_affine, 0.5 + 1.0 / 64);  // docs/datapath.md 7: the anchored float planes
  EXPECT_LE(worst_perspective, 0.5 + 1e-6);
}

TEST(RasterLines, FastEqualsReferenceOnRandomLineDraws) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.3f, 1.3f), u01(0.0f, 1.0f);
  for (int n = 0; n < 300; ++n) {
    DrawState s;
    s.primitive = n % 2 ? Primitive::Lines : Primitive::LineStrip;
    s.line.width = 0.5f + 10.0f * u01(rng);
    if (n % 3 == 0) s.line.stipple = {true, static_cast<std::uint16_t>(rng()), 1 + static_cast<int>(rng() % 4)};
    if (n % 5 == 0) s.shade_model = ShadeModel::Flat, s.line.first_vertex_provokes = n % 10 == 0;
    if (n % 4 == 1) {
      s.projection = glm::frustum(-0.5f, 0.5f, -0.4f, 0.4f, 1.0f, 6.0f);
      s.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -3));
    }
    if (n % 7 == 0) s.clip_planes[0] = {true, glm::dvec4(1, 0.5, 0, 0.2)};
    if (n % 6 == 0) s.scissor = {true, 5, 3, 30, 20};
    s.depth.test = n % 2 == 0;
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    const int count = 2 + static_cast<int>(rng() % 10);
    for (int k = 0; k < count; ++k) {
      v.positions.push_back({u(rng), u(rng), u(rng), 1});
      v.colors.push_back({u01(rng), u01(rng), u01(rng), u01(rng)});
      idx.push_back(static_cast<std::uint32_t>(k));
      if (s.primitive == Primitive::LineStrip && k > 0 && rng() % 5 == 0) idx.push_back(kPrimitiveRestart);
    }
    if (s.primitive == Primitive::Lines && idx.size() % 2) idx.pop_back();
    Framebuffer fb(48, 40), one(48, 40), ref(48, 40);
    DrawOptions two;
    two.threads = 2;
    two.schedule = n % 2 ? Schedule::Bands : Schedule::Owners;
    DrawOptions serial;
    serial.threads = 1;
    draw(fb, v, idx, s, two);
    draw(one, v, idx, s, serial);
    draw_reference(ref, v, idx, s);
    ASSERT_TRUE(fb == ref) << n;
    ASSERT_TRUE(one == ref) << n;
  }
}

}  // namespace

namespace {

// Polygon modes (GL 1.5 §3.5.4): LINE draws a polygon's boundary edges as segments — a quad split
// in two triangles whose shared diagonal is no boundary gives the bytes of its outline drawn as a
// closed strip; POINT draws the vertices that start a boundary edge; each face takes its own
// mode after culling; an edge made by clipping is no boundary; GL_POLYGON_OFFSET_LINE moves the
// lines by the polygon's offset.
TEST(RasterPolygonMode, LineModeIsTheOutlineAndPointModeTheVertices) {
  const int W = 40, H = 32;
  const auto ndc = [](double w, int size) { return static_cast<float>(2.0 * w / size - 1.0); };
  VertexArrays quad;
  quad.positions = {{ndc(5.3, W), ndc(4.7, H), 0, 1}, {ndc(33.1, W), ndc(6.2, H), 0, 1}, {ndc(30.6, W), ndc(27.4, H), 0, 1}, {ndc(7.9, W), ndc(25.5, H), 0, 1}};
  quad.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  quad.edge_masks = {0b101, 0b011};  // (0, 1, 3): edges 0->1 and 3->0; (1, 2, 3): 1->2 and 2->3
  const std::vector<std::uint32_t> tris = {0, 1, 3, 1, 2, 3};
  DrawState s;
  s.polygon_mode = {PolygonMode::Line, PolygonMode::Line};
  Framebuffer a(W, H), b(W, H), ref(W, H);
  draw(a, quad, tris, s);
  draw_reference(ref, quad, tris, s);
  EXPECT_TRUE(a == ref);
  DrawState strip;
  strip.primitive = Primitive::LineStrip;
  VertexArrays outline = quad;
  outline.edge_masks.clear();
  draw(b, outline, std::vector<std::uint32_t>{0, 1, 2, 3, 0}, strip);
  EXPECT_TRUE(a == b);
  long covered = 0;
  for (const Rgba8& p : a.color()) covered += p.a != 0;
  EXPECT_GT(covered, 90);
  // POINT: the vertices that start a boundary edge (all four here), each a point of size 3.
  s.polygon_mode = {PolygonMode::Point, PolygonMode::Point};
  s.point.size = 3.0f;
  Framebuffer p(W, H), pref(W, H);
  draw(p, quad, tris, s);
  draw_reference(pref, quad, tris, s);
  EXPECT_TRUE(p == pref);
  covered = 0;
  for (const Rgba8& c : p.color()) covered += c.a != 0;
  EXPECT_EQ(covered, 4 * 9);
  // Front filled, back outlined: the quad drawn clockwise is its back.
  s.polygon_mode = {PolygonMode::Fill, PolygonMode::Line};
  Framebuffer f(W, H), back(W, H);
  draw(f, quad, tris, s);
  draw(back, quad, std::vector<std::uint32_t>{0, 3, 1, 1, 3, 2}, s);
  long filled = 0, outlined = 0;
  for (const Rgba8& c : f.color()) filled += c.a != 0;
  for (const Rgba8& c : back.color()) outlined += c.a != 0;
  EXPECT_GT(filled, 400);
  EXPECT_LT(outlined, 150);
  EXPECT_GT(outlined, 60);
}

TEST(RasterPolygonMode, ClippedEdgesAreNoBoundaryAndOffsetMovesTheLines) {
  // A triangle reaching past the right edge: in LINE mode nothing is drawn along the viewport's
  // edge (the clipped edge is no boundary), so column W - 1 holds only the two crossing edges.
  const int W = 32, H = 32;
  VertexArrays t;
  t.positions = {{-0.8f, -0.8f, 0.25f, 1}, {1.8f, -0.1f, 0.25f, 1}, {-0.7f, 0.8f, 0.25f, 1}};
  const std::vector<std::uint32_t> idx = {0, 1, 2};
  DrawState s;
  s.polygon_mode = {PolygonMode::Line, PolygonMode::Line};
  s.depth.test = true;
  s.depth.func = CompareFunc::Always;
  Framebuffer fb(W, H), ref(W, H);
  draw(fb, t, idx, s);
  draw_reference(ref, t, idx, s);
  EXPECT_TRUE(fb == ref);
  int last_column = 0;
  for (int y = 0; y < H; ++y) last_column += fb.pixel(W - 1, y).a != 0;
  EXPECT_LE(last_column, 2);
  EXPECT_GE(last_column, 1);
  // Constant depth: m = 0, so GL_POLYGON_OFFSET_LINE adds `units` steps to every line fragment.
  const std::uint32_t plain = fb.depth()[static_cast<std::size_t>(4 * W + 8)];
  s.polygon_offset_line = true;
  s.polygon_offset_factor = 3.0f;
  s.polygon_offset_units = 1000.0f;
  Framebuffer off(W, H);
  draw(off, t, idx, s);
  int moved = 0;
  for (std::size_t i = 0; i < fb.depth().size(); ++i)
    if (fb.color()[i].a != 0) {
      EXPECT_EQ(off.depth()[i], fb.depth()[i] + 1000u) << i;
      ++moved;
    }
  EXPECT_GT(moved, 40);
  (void)plain;
  // The fill offset does not move lines.
  s.polygon_offset_line = false;
  s.polygon_offset_fill = true;
  Framebuffer fill(W, H);
  draw(fill, t, idx, s);
  EXPECT_TRUE(fill == fb);
}

}  // namespace

namespace {

// The polygon stipple (GL 1.5 §3.5.6): a filled triangle's pixel survives exactly where it is
// covered without the stipple and its bit (x mod 32 of row y mod 32) is set, through every path
// (fast on one and two threads, reference); lines, points and polygon-mode outlines ignore it.
TEST(RasterPolygonStipple, KeepsTheCoveredPixelsWhoseBitIsSet) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), u01(0.0f, 1.0f);
  const int W = 80, H = 70;
  long kept = 0, dropped = 0;
  for (int n = 0; n < 60; ++n) {
    DrawState s;
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int k = 0; k < 3 * 6; ++k) {
      v.positions.push_back({u(rng), u(rng), 0, 1});
      v.colors.push_back({u01(rng), u01(rng), u01(rng), 1});
      idx.push_back(static_cast<std::uint32_t>(k));
    }
    for (auto& r : s.stipple) r = static_cast<std::uint32_t>(rng());
    Framebuffer plain(W, H), fast(W, H), two(W, H), ref(W, H);
    draw(plain, v, idx, s);
    s.polygon_stipple = true;
    if (n % 5 == 4) s.primitive = n % 2 ? Primitive::Points : Primitive::Lines, s.point.size = 3, idx.resize(16);
    if (n % 7 == 6) s.polygon_mode = {PolygonMode::Line, PolygonMode::Line};
    const bool applies = s.primitive == Primitive::Triangles && s.polygon_mode[0] == PolygonMode::Fill;
    DrawOptions serial, parallel;
    serial.threads = 1;
    parallel.threads = 2;
    draw(fast, v, idx, s, serial);
    draw(two, v, idx, s, parallel);
    draw_reference(ref, v, idx, s);
    ASSERT_TRUE(fast == ref) << n;
    ASSERT_TRUE(two == ref) << n;
    if (!applies) {
      Framebuffer again(W, H);
      DrawState t = s;
      t.polygon_stipple = false;
      draw(again, v, idx, t);
      EXPECT_TRUE(again == fast) << n;
      continue;
    }
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const bool bit = (s.stipple[static_cast<std::size_t>(y % 32)] >> (x % 32)) & 1u;
        const Rgba8 want = bit ? plain.pixel(x, y) : Rgba8{0, 0, 0, 0};
        ASSERT_EQ(fast.pixel(x, y), want) << n << " pixel " << x << "," << y;
        if (plain.pixel(x, y).a != 0) (bit ? kept : dropped) += 1;
      }
  }
  std::printf("%ld pixels kept, %ld dropped by the stipple\n", kept, dropped);
  EXPECT_GT(kept, 10000);
  EXPECT_GT(dropped, 10000);
}

}  // namespace
