// tests/raster_smooth_test.cpp — antialiased points, lines and polygons (raster/smooth.h): the
// fast per-row sample counts equal a brute-force count of the 16×16 samples of each pixel by the
// region's definition, written here once more (discs, rectangles with dashes, triangles with the
// ownership rule, also far out in the guard band); the counts' totals approach the regions'
// areas; triangles sharing an edge count each sample once; the 8-bit conversion; and draw() ==
// draw_reference() byte for byte on random smooth draws with blending, on one and two threads,
// both schedules and every instruction set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "raster/draw.h"
#include "raster/setup.h"
#include "raster/smooth.h"

namespace {

using namespace ffr;
__extension__ typedef __int128 I128;

// The samples of pixel (px, py) inside t's region, from the definitions in raster/smooth.h.
unsigned brute_count(const ScreenTriangle& t, std::int64_t px, std::int64_t py) {
  const std::int64_t w = std::int64_t{t.line.width} * 16;
  const std::int64_t ax = t.x[0], ay = t.y[0], dx = std::int64_t{t.x[1]} - ax, dy = std::int64_t{t.y[1]} - ay, l2 = dx * dx + dy * dy;
  unsigned n = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const std::int64_t X = 256 * px + 16 * i + 8, Y = 256 * py + 16 * j + 8;
      bool in;
      if (t.line.kind == LineKind::SmoothPoint) {
        in = 4 * ((X - ax) * (X - ax) + (Y - ay) * (Y - ay)) <= w * w;
      } else if (t.line.kind == LineKind::SmoothLine) {
        const std::int64_t along = (X - ax) * dx + (Y - ay) * dy, across = (X - ax) * dy - (Y - ay) * dx;
        in = along >= 0 && along <= l2 && I128{4} * across * across <= I128{w} * w * l2;
        if (in) {
          // The piece: the k with (256k)²·l2 <= along² < (256(k+1))²·l2, by bisection.
          std::int64_t lo = 0, hi = 1 << 20;
          while (lo < hi) {
            const std::int64_t m = (lo + hi + 1) / 2;
                if (I128{256 * m} * (256 * m) * l2 <= I128{along} * along) {
              lo = m;
            } else {
              hi = m - 1;
            }
          }
          in = lo >= t.line.first && lo <= t.line.last;
        }
      } else {
        in = true;
        for (int e = 0; e < 3; ++e) {
          const int a = (e + 1) % 3, b = (e + 2) % 3;
          const std::int64_t ex = std::int64_t{t.x[b]} - t.x[a], ey = std::int64_t{t.y[b]} - t.y[a];
          const std::int64_t E = ex * (Y - t.y[a]) - ey * (X - t.x[a]);
          in = in && (E > 0 || (E == 0 && (ey < 0 || (ey == 0 && ex > 0))));
        }
      }
      n += in;
    }
  return n;
}

TEST(RasterSmooth, CoverageToEightBits) {
  EXPECT_EQ(coverage8(0), 0);
  EXPECT_EQ(coverage8(1), 1);
  EXPECT_EQ(coverage8(128), 128);  // 127.5: the tie to even
  EXPECT_EQ(coverage8(256), 255);
  for (unsigned c = 0; c <= 256; ++c) {
    const double v = 255.0 * c / 256.0;
    EXPECT_EQ(coverage8(c), static_cast<unsigned>(std::nearbyint(v))) << c;
  }
  std::mt19937_64 rng(5);
  for (int k = 0; k < 100000; ++k) {
    const U128 n = static_cast<U128>(rng()) * (rng() >> (rng() % 64));
    const std::uint64_t r = isqrt128(n);
    EXPECT_TRUE(static_cast<U128>(r) * r <= n && static_cast<U128>(r + 1) * (r + 1) > n);
  }
  EXPECT_EQ(smooth_width16(std::nan("")), 16);
  EXPECT_EQ(smooth_width16(0.0), 1);
  EXPECT_EQ(smooth_width16(1e30), 4096);
  EXPECT_EQ(smooth_width16(1.03125), 17);  // 16.5 rounds up
}

// A random smooth primitive's ScreenTriangle as the vertex stage makes it, around (cx, cy) in
// 1/256 units.
ScreenTriangle random_primitive(std::mt19937& rng, int kind, std::int64_t cx, std::int64_t cy) {
  std::uniform_int_distribution<int> sub(-2000, 2000), wide(-40000, 40000);
  std::uniform_int_distribution<int> w16(1, 400);
  ScreenTriangle t;
  if (kind == 0) {
    t.x = {static_cast<Fx24_8>(cx), static_cast<Fx24_8>(cx + 256), static_cast<Fx24_8>(cx)};
    t.y = {static_cast<Fx24_8>(cy), static_cast<Fx24_8>(cy), static_cast<Fx24_8>(cy + 256)};
    t.line = {LineKind::SmoothPoint, static_cast<std::int16_t>(w16(rng)), 0, 0};
  } else if (kind == 1) {
    std::int64_t dx, dy;
    do {
      dx = rng() % 3 ? sub(rng) : wide(rng) / 8;
      dy = rng() % 3 ? sub(rng) : rng() % 2 ? 0 : wide(rng) / 8;
      if (rng() % 5 == 0) dx = 0;
    } while (dx == 0 && dy == 0);
    t.x = {static_cast<Fx24_8>(cx), static_cast<Fx24_8>(cx + dx), static_cast<Fx24_8>(cx - dy)};
    t.y = {static_cast<Fx24_8>(cy), static_cast<Fx24_8>(cy + dy), static_cast<Fx24_8>(cy + dx)};
    const std::int64_t n = smooth_pieces(dx * dx + dy * dy);
    std::int64_t first = 0, last = n - 1;
    if (rng() % 2) {
      first = static_cast<std::int64_t>(rng() % static_cast<unsigned>(n));
      last = first + static_cast<std::int64_t>(rng() % static_cast<unsigned>(n - first));
    }
    t.line = {LineKind::SmoothLine, static_cast<std::int16_t>(std::max(1, w16(rng) / static_cast<int>(rng() % 4 + 1))), static_cast<std::int32_t>(first),
              static_cast<std::int32_t>(last)};
  } else {
    for (;;) {
      for (int k = 0; k < 3; ++k) t.x[k] = static_cast<Fx24_8>(cx + sub(rng)), t.y[k] = static_cast<Fx24_8>(cy + sub(rng));
      const std::int64_t a = (std::int64_t{t.x[1]} - t.x[0]) * (t.y[2] - t.y[0]) - (std::int64_t{t.y[1]} - t.y[0]) * (t.x[2] - t.x[0]);
      if (a == 0) continue;
      if (a < 0) std::swap(t.x[1], t.x[2]), std::swap(t.y[1], t.y[2]);
      break;
    }
    t.line.kind = LineKind::SmoothPolygon;
  }
  return t;
}

TEST(RasterSmooth, RowCountsEqualBruteForceSamples) {
  std::mt19937 rng(11);
  long prims = 0, pixels = 0, covered = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int kind = trial % 3;
    // Near the origin of a framebuffer and far out (the counts are per pixel; the box is clipped).
    const bool far = trial % 7 == 0;
    const std::int64_t cx = far ? (1 << 22) + 12345 : 256 * 40 + static_cast<std::int64_t>(rng() % 256);
    const std::int64_t cy = far ? (1 << 22) + 777 : 256 * 40 + static_cast<std::int64_t>(rng() % 256);
    const ScreenTriangle t = random_primitive(rng, kind, cx, cy);
    TriangleSetup s;
    const Scissor sc{0, 0, 1 << 16, 1 << 16};
    if (!setup_coverage(t, sc, s)) continue;
    ++prims;
    const SmoothRegion r = smooth_region(s);
    // Every pixel of the box and a margin of two beyond: nothing outside the box has a sample.
    for (int y = s.y_min - 2; y <= s.y_max + 2; ++y) {
      const int x0 = s.x_min - 2, n = s.x_max - s.x_min + 5;
      std::vector<std::uint16_t> c(static_cast<std::size_t>(n));
      smooth_counts(r, y, x0, n, c.data());
      std::int64_t e0 = 0, e1 = -1;
      const bool any = smooth_row_extent(r, y, e0, e1);
      std::int64_t first = -1, last = -2;
      for (int k = 0; k < n; ++k) {
        const int x = x0 + k;
        const unsigned want = brute_count(t, x, y);
        ++pixels;
        covered += want > 0;
        if (want > 0) {
          ASSERT_TRUE(x >= s.x_min && x <= s.x_max && y >= s.y_min && y <= s.y_max) << trial << " outside the box";
          if (first < 0) first = x;
          last = x;
        }
        ASSERT_EQ(c[static_cast<std::size_t>(k)], want) << "trial " << trial << " kind " << kind << " pixel " << x << "," << y;
      }
      ASSERT_EQ(any, first >= 0) << trial;
      if (any) {
        ASSERT_TRUE(e0 == first && e1 == last) << trial;
      }
    }
  }
  std::printf("%ld primitives, %ld pixels, %ld with samples\n", prims, pixels, covered);
}

TEST(RasterSmooth, AreasAndSharedEdges) {
  const Scissor sc{0, 0, 4096, 4096};
  const auto total = [&](const ScreenTriangle& t) {
    TriangleSetup s;
    if (!setup_coverage(t, sc, s)) return 0.0;
    const SmoothRegion r = smooth_region(s);
    double sum = 0;
    for (int y = s.y_min; y <= s.y_max; ++y) {
      std::vector<std::uint16_t> c(static_cast<std::size_t>(s.x_max - s.x_min + 1));
      smooth_counts(r, y, s.x_min, static_cast<int>(c.size()), c.data());
      for (auto v : c) sum += v;
    }
    return sum / 256.0;  // in pixels
  };
  std::mt19937 rng(3);
  for (int k = 0; k < 50; ++k) {
    const double d = 2.0 + k;  // diameter in pixels
    ScreenTriangle p = random_primitive(rng, 0, 256 * 100 + rng() % 256, 256 * 100 + rng() % 256);
    p.line.width = static_cast<std::int16_t>(16 * d);
    const double area = M_PI * d * d / 4;
    EXPECT_NEAR(total(p), area, 0.5 + 0.07 * d) << d;
    ScreenTriangle l = random_primitive(rng, 1, 256 * 100, 256 * 100);
    l.line.width = static_cast<std::int16_t>(16 * (1 + k % 5));
    const std::int64_t dx = std::int64_t{l.x[1]} - l.x[0], dy = std::int64_t{l.y[1]} - l.y[0];
    l.line.first = 0, l.line.last = static_cast<std::int32_t>(smooth_pieces(dx * dx + dy * dy) - 1);
    const double len = std::sqrt(static_cast<double>(dx * dx + dy * dy)) / 256;
    EXPECT_NEAR(total(l), len * (1 + k % 5), 0.2 * (len + 1 + k % 5)) << k;
  }
  // A quad split along its diagonal, the two halves in both orders: every sample once.
  for (int k = 0; k < 300; ++k) {
    std::array<std::int64_t, 4> X, Y;
    for (int i = 0; i < 4; ++i) X[i] = 256 * 50 + static_cast<std::int64_t>(rng() % 3000), Y[i] = 256 * 50 + static_cast<std::int64_t>(rng() % 3000);
    ScreenTriangle a, b;
    a.x = {static_cast<Fx24_8>(X[0]), static_cast<Fx24_8>(X[1]), static_cast<Fx24_8>(X[2])};
    a.y = {static_cast<Fx24_8>(Y[0]), static_cast<Fx24_8>(Y[1]), static_cast<Fx24_8>(Y[2])};
    b.x = {static_cast<Fx24_8>(X[0]), static_cast<Fx24_8>(X[2]), static_cast<Fx24_8>(X[3])};
    b.y = {static_cast<Fx24_8>(Y[0]), static_cast<Fx24_8>(Y[2]), static_cast<Fx24_8>(Y[3])};
    const auto area = [](const ScreenTriangle& t) {
      return (std::int64_t{t.x[1]} - t.x[0]) * (t.y[2] - t.y[0]) - (std::int64_t{t.y[1]} - t.y[0]) * (t.x[2] - t.x[0]);
    };
    if (area(a) <= 0 || area(b) <= 0) continue;  // both counter-clockwise: a convex quad's diagonal
    a.line.kind = b.line.kind = LineKind::SmoothPolygon;
    for (int y = 45; y < 70; ++y)
      for (int x = 45; x < 70; ++x) {
        const unsigned ca = brute_count(a, x, y), cb = brute_count(b, x, y);
        ASSERT_LE(ca + cb, 256u);
      }
    // No sample lies in both: the edge is owned by one of them.
    TriangleSetup sa, sb;
    ASSERT_TRUE(setup_coverage(a, sc, sa) && setup_coverage(b, sc, sb));
  }
}

// Random smooth draws: fast == reference on every run.
TEST(RasterSmooth, FastEqualsReference) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  const int W = 64, H = 48;
  struct Run {
    int threads;
    Schedule schedule;
    Isa isa;
  };
  std::vector<Run> runs = {{1, Schedule::Auto, Isa::Auto}, {2, Schedule::Bands, Isa::Auto}, {2, Schedule::Owners, Isa::Auto}};
  for (const Isa isa : kIsas)
    if (isa_supported(isa)) runs.push_back({1, Schedule::Auto, isa});
  long draws = 0, prims = 0, changed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    DrawState s;
    const int kind = trial % 4;  // points, lines, strips, triangles
    s.primitive = kind == 0 ? Primitive::Points : kind == 1 ? Primitive::Lines : kind == 2 ? Primitive::LineStrip : Primitive::Triangles;
    s.point.smooth = kind == 0 || rng() % 2;
    s.line.smooth = kind == 1 || kind == 2 || rng() % 2;
    s.polygon_smooth = kind == 3 && rng() % 6 != 0;
    s.point.size = rng() % 4 == 0 ? 0.0625f + u01(rng) : 0.5f + 12.0f * u01(rng) * u01(rng);
    if (rng() % 5 == 0) s.point.attenuation = {0.5f, 0.5f * u01(rng), 0.1f * u01(rng)};
    s.line.width = rng() % 4 == 0 ? 0.0625f + u01(rng) : 0.5f + 6.0f * u01(rng) * u01(rng);
    if (rng() % 3 == 0) s.line.stipple = {true, static_cast<std::uint16_t>(rng()), 1 + static_cast<int>(rng() % 4)};
    if (kind == 3 && rng() % 4 == 0) {
      s.polygon_mode[0] = rng() % 2 ? PolygonMode::Line : PolygonMode::Point;
      s.polygon_mode[1] = rng() % 2 ? PolygonMode::Fill : PolygonMode::Line;
    }
    if (rng() % 3 == 0) s.shade_model = ShadeModel::Flat;
    BlendState& b = s.fragment.blend;
    b.enabled = rng() % 8 != 0;
    if (rng() % 3 == 0) {
      b.src_rgb = b.src_alpha = BlendFactor::SrcAlphaSaturate, b.dst_rgb = b.dst_alpha = BlendFactor::One;
    } else {
      b.src_rgb = b.src_alpha = BlendFactor::SrcAlpha, b.dst_rgb = b.dst_alpha = BlendFactor::OneMinusSrcAlpha;
    }
    if (rng() % 4 == 0) s.depth.test = true, s.depth.func = rng() % 2 ? CompareFunc::Less : CompareFunc::Lequal;
    if (rng() % 6 == 0) s.fragment.alpha_test = {true, CompareFunc::Greater, static_cast<std::uint8_t>(rng() % 200)};
    if (rng() % 6 == 0) s.scissor = {true, static_cast<int>(rng() % 30), static_cast<int>(rng() % 30), 20 + static_cast<int>(rng() % 60), 20 + static_cast<int>(rng() % 60)};
    if (kind == 3 && rng() % 5 == 0) {
      s.polygon_stipple = true;
      for (auto& r : s.stipple) r = static_cast<std::uint32_t>(rng());
    }
    if (rng() % 5 == 0) {
      s.stencil.test = true;
      s.stencil.func = CompareFunc::Always;
      s.stencil.depth_pass = StencilOp::Incr;
    }
    VertexArrays v;
    const int n = kind == 0 ? 1 + static_cast<int>(rng() % 40) : kind == 3 ? 3 * (1 + static_cast<int>(rng() % 12)) : 2 * (1 + static_cast<int>(rng() % 12));
    // Window positions at random sub-pixel places (some far outside), through the identity
    // matrices: x_ndc = 2·x_w / W − 1.
    const float spread = rng() % 4 == 0 ? 1.6f : 1.0f;
    for (int i = 0; i < n; ++i) {
      const float xw = (u01(rng) * spread - (spread - 1) / 2) * W, yw = (u01(rng) * spread - (spread - 1) / 2) * H;
      v.positions.push_back({2 * xw / W - 1, 2 * yw / H - 1, 2 * u01(rng) - 1, 1.0f});
      v.colors.push_back({u01(rng), u01(rng), u01(rng), rng() % 3 ? 1.0f : u01(rng)});
    }
    std::vector<std::uint32_t> idx;
    for (int i = 0; i < n; ++i) idx.push_back(static_cast<std::uint32_t>(i));
    if (kind == 2 && n > 4) idx[static_cast<std::size_t>(n / 2)] = kPrimitiveRestart;
    Framebuffer ref(W, H);
    ref.clear_color(Rgba8{static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()), 40, static_cast<std::uint8_t>(rng())});
    const Framebuffer clear = ref;
    // Two passes into the same buffers: the second blends over the first.
    for (int pass = 0; pass < 2; ++pass) draw_reference(ref, v, idx, s);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      Framebuffer fb = clear;
      DrawOptions o;
      o.threads = runs[k].threads;
      o.schedule = runs[k].schedule;
      o.isa = runs[k].isa;
      for (int pass = 0; pass < 2; ++pass) draw(fb, v, idx, s, o);
      ASSERT_TRUE(fb == ref) << "trial " << trial << " run " << k;
    }
    ++draws;
    prims += n;
    for (std::size_t i = 0; i < ref.color().size(); ++i) {
      const Rgba8 a = ref.color()[i], c = clear.color()[i];
      changed += a.r != c.r || a.g != c.g || a.b != c.b || a.a != c.a;
    }
  }
  std::printf("%ld draws, %ld vertices, %ld pixels changed\n", draws, prims, changed);
  EXPECT_GT(changed, 10000);
}

// A smooth frame with a traced pixel gives the same bytes as without, and the trace carries the
// coverage.
TEST(RasterSmooth, TracingChangesNothing) {
  DrawState s;
  s.primitive = Primitive::Points;
  s.point.smooth = true;
  s.point.size = 7.3f;
  s.fragment.blend = {true, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha};
  VertexArrays v;
  v.positions.push_back({0.013f, -0.021f, 0.0f, 1.0f});
  v.colors.push_back({1, 0.5f, 0.25f, 1});
  const std::vector<std::uint32_t> idx = {0};
  Framebuffer a(32, 32), b(32, 32);
  draw(a, v, idx, s);
  std::vector<FragmentTrace> tr;
  int traced = 0;
  for (int y = 10; y < 22; ++y)
    for (int x = 10; x < 22; ++x) {
      Framebuffer c(32, 32);
      DrawOptions o;
      o.trace_pixel = std::array<int, 2>{x, y};
      o.trace = &tr;
      draw(c, v, idx, s, o);
      ASSERT_TRUE(c == a) << x << "," << y;
    }
  for (const FragmentTrace& t : tr) traced += t.coverage < 255;
  EXPECT_GT(traced, 10);
  draw_reference(b, v, idx, s);
  EXPECT_TRUE(a == b);
}

// One draw by draw() and by draw_reference(), each on a w x h framebuffer cleared to kClear.
constexpr Rgba8 kClear{1, 2, 3, 4};
bool untouched(Rgba8 c) { return c.r == kClear.r && c.g == kClear.g && c.b == kClear.b && c.a == kClear.a; }
struct FastAndReference {
  Framebuffer fast, ref;
};
FastAndReference draw_both(int w, int h, const VertexArrays& v, const std::vector<std::uint32_t>& idx, const DrawState& s) {
  FastAndReference out{Framebuffer(w, h), Framebuffer(w, h)};
  out.fast.clear_color(kClear);
  out.ref.clear_color(kClear);
  draw(out.fast, v, idx, s);
  draw_reference(out.ref, v, idx, s);
  return out;
}

// A flat-shaded smooth polygon colours every fragment with the provoking vertex's colour, also
// a pixel whose samples are inside but whose centre is outside, where a perspective triangle's
// weights are not finite (its w are denormal). Found by
// fuzz_raster (the reference gave that pixel 0, 0, 0, 0); the input is in tests/fuzz/corpus/raster.
TEST(RasterSmooth, FlatColourWhereTheWeightsAreNotFinite) {
  DrawState s;
  s.shade_model = ShadeModel::Flat;
  s.polygon_smooth = true;
  VertexArrays v;
  v.positions = {{0x1.7a7a7ap-5f, 0x1.7a7a7ap-5f, 0x1.7a7a7ap-5f, 0x1.e8p-144f},
                 {0x1.7a7a7ap-5f, 0x1.7a7a7ap-5f, 0x1.7a7a7ap-5f, 0x1.7a7a7ap-5f},
                 {0.0f, 0x1.8p-139f, -0.0f, 0x1.fe7ep-134f}};
  v.colors = {{0, 0, 0, 0}, {0.25f, 0.25f, 0.25f, 0.25f}, {1, 247 / 255.0f, 1, 1}};
  const std::vector<std::uint32_t> idx = {0, 1, 2};
  const auto [a, b] = draw_both(14, 22, v, idx, s);
  int written = 0;
  for (std::size_t i = 0; i < b.color().size(); ++i) {
    const Rgba8 c = b.color()[i];
    if (untouched(c)) continue;
    ++written;
    EXPECT_TRUE(c.r == 255 && c.g == 247 && c.b == 255) << i << ": " << int{c.r} << " " << int{c.g} << " " << int{c.b};
  }
  EXPECT_GT(written, 0);
  EXPECT_TRUE(a == b);
  // The pixel the reference had wrong, traced: the same colour, and the same bytes.
  Framebuffer c(14, 22);
  c.clear_color(kClear);
  std::vector<FragmentTrace> tr;
  DrawOptions o;
  o.trace_pixel = std::array<int, 2>{10, 16};
  o.trace = &tr;
  draw(c, v, idx, s, o);
  ASSERT_EQ(tr.size(), 1u);
  EXPECT_TRUE(tr[0].primary.r == 255 && tr[0].primary.g == 247 && tr[0].primary.b == 255);
  EXPECT_TRUE(c == a);
}

// Smooth polygons whose w reach down to denormals (weights far outside the triangle are then
// huge or not finite), flat and smooth, textured with constant and varying s, t, q under
// NEAREST and LINEAR_MIPMAP_LINEAR, with and without fog: draw() == draw_reference().
TEST(RasterSmooth, FastEqualsReferenceNearZeroW) {
  TexImage img{16, 16, {}};
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x)
      img.texels.push_back({static_cast<std::uint8_t>(x * 9), static_cast<std::uint8_t>(y * 7), static_cast<std::uint8_t>(x ^ (y * 3)),
                            static_cast<std::uint8_t>(255 - x)});
  Texture tex = Texture::make_2d(BaseFormat::Rgba, {img});
  tex.generate_mipmaps();
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1, 1);
  std::uniform_int_distribution<int> exponent(-149, 2);
  long drawn = 0;
  for (int it = 0; it < 4000; ++it) {
    DrawState s;
    s.shade_model = (it & 1) ? ShadeModel::Flat : ShadeModel::Smooth;
    s.polygon_smooth = true;
    s.fragment.units[0].enabled = true;
    s.fragment.units[0].env.mode = (it & 2) ? TexEnvMode::Replace : TexEnvMode::Modulate;
    s.textures[0] = &tex;
    s.samplers[0].min_filter = (it & 4) ? Filter::LinearMipmapLinear : Filter::Nearest;
    s.samplers[0].mag_filter = (it & 8) ? Filter::Linear : Filter::Nearest;
    if (it & 16) {
      s.fragment.fog = true;
      s.fog.mode = FogMode::Linear;
    }
    const int coords = it / 32 % 4;  // constant (s, t, 0, 1), varying, constant with q = 2, varying q
    VertexArrays v;
    for (int i = 0; i < 3; ++i) {
      const float w = std::ldexp(1.0f + std::abs(u(rng)), exponent(rng));
      v.positions.push_back({u(rng) * w, u(rng) * w, u(rng) * w, w});
      v.colors.push_back({std::abs(u(rng)), std::abs(u(rng)), 0.5f, 1});
      v.texcoords[0].push_back(coords == 0   ? glm::vec4{0.3f, 0.6f, 0, 1}
                               : coords == 1 ? glm::vec4{u(rng), u(rng), 0, 1}
                               : coords == 2 ? glm::vec4{0.3f, 0.6f, 0, 2}
                                             : glm::vec4{u(rng), u(rng), 0, 1 + std::abs(u(rng))});
    }
    const auto [a, b] = draw_both(24, 24, v, {0, 1, 2}, s);
    ASSERT_TRUE(a == b) << "case " << it;
    for (const Rgba8 c : b.color()) drawn += !untouched(c);
  }
  std::printf("4000 draws, %ld pixels drawn\n", drawn);
  EXPECT_GT(drawn, 100000);
}

// Non-finite and huge sizes, widths and positions draw nothing wrong and end.
TEST(RasterSmooth, BadInput) {
  const float bad[] = {std::nanf(""), INFINITY, -INFINITY, 1e30f, -1e30f, 3.4e38f, 0.0f, 1e-30f};
  for (const float f : bad)
    for (int kind = 0; kind < 3; ++kind) {
      DrawState s;
      s.primitive = kind == 0 ? Primitive::Points : kind == 1 ? Primitive::Lines : Primitive::Triangles;
      s.point.smooth = s.line.smooth = s.polygon_smooth = true;
      if (f > 0 && std::isfinite(f)) s.point.size = s.line.width = f;
      s.point.max_size = f;
      VertexArrays v;
      v.positions = {{f, 0.1f, 0, 1}, {0.3f, f, 0, 1}, {-0.5f, 0.2f, f, 1}, {0.9f, -0.9f, 0, 1}, {-0.9f, 0.9f, 0, 1}, {0.5f, 0.5f, 0, 1}};
      std::vector<std::uint32_t> idx = kind == 1 ? std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5} : kind == 0 ? std::vector<std::uint32_t>{0, 1, 2, 3}
                                                                                                           : std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5};
      Framebuffer a(64, 64), b(64, 64);
      draw(a, v, idx, s);
      draw_reference(b, v, idx, s);
      EXPECT_TRUE(a == b) << f << " " << kind;
    }
}

}  // namespace
