// tests/raster_clip_test.cpp — clipping (GL 1.5 §2.12): robustness (NaN, infinities, 1e30, 3e38,
// w = 0, everything behind the eye, degenerate matrices never crash, hang or differ between the
// paths) and correctness: coverage of triangles crossing the near plane, reaching behind the
// eye or far outside the guard band equals an analytic homogeneous test of GL's clip volume at
// every pixel centre whose classification is unambiguous (stable under ±0.01 px).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <span>

#include "raster/draw.h"
#include "random_case.h"

namespace {

using namespace ffr;

TEST(RasterClip, NonFiniteAndEnormousCoordinatesNeverBreakAnything) {
  const float special[] = {std::numeric_limits<float>::quiet_NaN(), INFINITY, -INFINITY, 1e30f, -1e30f, 3.4e38f, -3.4e38f,
                           0.0f, -0.0f, 1e-30f, 1e-45f, 1.0f, -1.0f, 0.5f};
  const int n = sizeof special / sizeof special[0];
  // Every special value in every component of one vertex, against two ordinary vertices, with
  // identity matrices and with a perspective projection.
  int draws = 0;
  for (int proj = 0; proj < 2; ++proj)
    for (int comp = 0; comp < 4; ++comp)
      for (int vert = 0; vert < 3; ++vert)
        for (int a = 0; a < n; ++a)
          for (int b = 0; b < n; b += 3) {
            VertexArrays v;
            v.positions = {{-0.5f, -0.5f, 0, 1}, {0.7f, -0.2f, 0.1f, 1}, {0.1f, 0.8f, -0.2f, 1}};
            v.positions[vert][comp] = special[a];
            v.positions[(vert + 1) % 3][(comp + 1) % 4] = special[b];
            v.texcoords[0] = {{0, 0, 0, 1}, {special[a], 1, 0, 1}, {1, special[b], 0, 0}};
            v.colors = {{special[a], 0, 1, 1}, {0, 1, 0, special[b]}, {1, 1, 1, 1}};
            DrawState s;
            if (proj) s.projection = glm::mat4(1.0f), s.projection[2][3] = -1.0f, s.projection[3][3] = 0.0f;
            Framebuffer fast(24, 20), ref(24, 20);
            draw(fast, v, std::vector<std::uint32_t>{0, 1, 2}, s);
            draw_reference(ref, v, std::vector<std::uint32_t>{0, 1, 2}, s);
            ASSERT_TRUE(fast == ref) << proj << " " << comp << " " << vert << " " << a << " " << b;
            ++draws;
          }
  EXPECT_GT(draws, 1000);
  // Degenerate and enormous matrices.
  for (float m : {std::numeric_limits<float>::quiet_NaN(), INFINITY, 1e30f, 3e38f, 0.0f, 1e-30f}) {
    VertexArrays v;
    v.positions = {{-0.5f, -0.5f, 0, 1}, {0.7f, -0.2f, 0.1f, 1}, {0.1f, 0.8f, -0.2f, 1}};
    DrawState s;
    for (int c = 0; c < 4; ++c) {
      s.projection = glm::mat4(1.0f);
      s.projection[c][(c + 1) % 4] = m;
      s.modelview = glm::mat4(1.0f);
      s.modelview[c][c] = m;
      Framebuffer fast(24, 20), ref(24, 20);
      draw(fast, v, std::vector<std::uint32_t>{0, 1, 2}, s);
      draw_reference(ref, v, std::vector<std::uint32_t>{0, 1, 2}, s);
      ASSERT_TRUE(fast == ref) << m << " " << c;
    }
  }
}

TEST(RasterClip, EverythingBehindTheEyeDrawsNothing) {
  gen::Rng r(1);
  VertexArrays v;
  std::vector<std::uint32_t> idx;
  for (int i = 0; i < 3000; ++i) {
    const float w = r.f(-100, -1e-3);
    v.positions.push_back({r.f(-2, 2) * w, r.f(-2, 2) * w, r.f(-1, 1) * w, w});
    idx.push_back(static_cast<std::uint32_t>(i));
  }
  Framebuffer fb(32, 32);
  draw(fb, v, idx, DrawState{});
  for (Rgba8 p : fb.color()) ASSERT_EQ(p, Rgba8{});
}

// Analytic GL coverage of pixel centre (X, Y) (window coordinates of a W x H full viewport,
// identity matrices) by the triangle with clip coordinates c[0..2]: the clip-space points of
// the triangle that project to (X, Y) satisfy Σβ_i (x_i - xn·w_i) = 0 and Σβ_i (y_i - yn·w_i) = 0,
// so β is proportional to the cross product of those two 3-vectors; the centre is covered when
// β can be normalised to a convex combination (all one sign) whose point has w > 0 and
// |z| <= w (the near and far planes; x and y are inside by construction).
int analytic(const std::array<glm::dvec4, 3>& c, long double X, long double Y, int W, int H, std::span<const glm::dvec4> planes = {}) {
  const long double xn = 2 * X / W - 1, yn = 2 * Y / H - 1;
  long double u[3], v[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = c[i].x - xn * c[i].w;
    v[i] = c[i].y - yn * c[i].w;
  }
  long double b[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const long double sum = b[0] + b[1] + b[2];
  if (sum == 0) return 0;
  for (auto& x : b) x /= sum;
  if (b[0] < 0 || b[1] < 0 || b[2] < 0) return 0;
  long double w = 0, z = 0;
  for (int i = 0; i < 3; ++i) w += b[i] * c[i].w, z += b[i] * c[i].z;
  // User clip planes, in eye coordinates, which the callers make the clip coordinates (identity
  // matrices): the homogeneous point Σ b_i c_i on the inside of each.
  for (const glm::dvec4& p : planes) {
    long double d = 0;
    for (int i = 0; i < 3; ++i) d += b[i] * (p.x * c[i].x + p.y * c[i].y + p.z * c[i].z + p.w * c[i].w);
    if (d < 0) return 0;
  }
  return w > 0 && z >= -w && z <= w ? 1 : 0;
}

// analytic() at pixel (x, y)'s centre, or -1 when the classification is not stable under ±0.01 px
// (the pixel is then skipped: snapping may legitimately move the edge that far).
int unambiguous(const std::array<glm::dvec4, 3>& c, int x, int y, int W, int H, std::span<const glm::dvec4> planes = {}) {
  const long double X = x + 0.5L, Y = y + 0.5L, d = 0.01L;
  const int a = analytic(c, X, Y, W, H, planes);
  if (a != analytic(c, X + d, Y, W, H, planes) || a != analytic(c, X - d, Y, W, H, planes) || a != analytic(c, X, Y + d, W, H, planes) ||
      a != analytic(c, X, Y - d, W, H, planes))
    return -1;
  return a;
}

TEST(RasterClip, ClippedCoverageMatchesTheClipVolume) {
  gen::Rng r(5);
  const int W = 48, H = 40;
  long checked = 0, covered = 0, ambiguous = 0;
  for (int n = 0; n < 1500; ++n) {
    std::array<glm::dvec4, 3> c;
    const int kind = n % 3;
    for (auto& p : c) {
      if (kind == 0) {  // crossing the near and far planes, some w < 0
        const double w = r.uniform(-1, 2);
        p = {r.uniform(-1.5, 1.5), r.uniform(-1.5, 1.5), r.uniform(-2.5, 2.5), w};
      } else if (kind == 1) {  // huge: far beyond the guard band
        p = {r.uniform(-1e6, 1e6), r.uniform(-1e6, 1e6), r.uniform(-0.5, 0.5), 1};
      } else {  // perspective, partly behind the eye
        const double w = r.uniform(-0.5, 3);
        p = {r.uniform(-2, 2) * std::abs(w), r.uniform(-2, 2) * std::abs(w), r.uniform(-1, 1) * std::abs(w), w};
      }
    }
    VertexArrays v;
    for (const auto& p : c) v.positions.push_back(glm::vec4(p));
    for (auto& p : c) p = glm::dvec4(glm::vec4(p));  // what draw() sees
    DrawState s;
    s.fragment.blend.enabled = true;
    s.fragment.blend.src_rgb = s.fragment.blend.dst_rgb = s.fragment.blend.src_alpha = s.fragment.blend.dst_alpha = BlendFactor::One;
    s.current_color = {1.0f / 255, 0, 0, 0};
    Framebuffer fb(W, H);
    draw(fb, v, std::vector<std::uint32_t>{0, 1, 2}, s);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const int a = unambiguous(c, x, y, W, H);
        if (a < 0) {
          ++ambiguous;
          continue;
        }
        ++checked;
        covered += a;
        ASSERT_EQ(fb.pixel(x, y).r, a) << "triangle " << n << " pixel " << x << "," << y << ": (" << c[0].x << "," << c[0].y << "," << c[0].z
                                       << "," << c[0].w << ") (" << c[1].x << "," << c[1].y << "," << c[1].z << "," << c[1].w << ") ("
                                       << c[2].x << "," << c[2].y << "," << c[2].z << "," << c[2].w << ")";
      }
  }
  std::printf("%ld pixels checked (%ld covered), %ld ambiguous skipped\n", checked, covered, ambiguous);
  EXPECT_GT(covered, 100000);
}

// User clip planes (GL 1.5 §2.12): with identity matrices eye coordinates are clip coordinates,
// and coverage equals the analytic test of the clip volume and every enabled plane, also for
// triangles crossing the near plane and reaching behind the eye.
TEST(RasterClip, UserClipPlanesCutExactlyWhereTheirEquationSays) {
  gen::Rng r(17);
  const int W = 48, H = 40;
  long checked = 0, covered = 0, cut = 0;
  for (int n = 0; n < 1200; ++n) {
    std::array<glm::dvec4, 3> c;
    for (auto& p : c) {
      const double w = n % 2 ? r.uniform(-0.5, 3) : 1.0;
      p = {r.uniform(-2, 2) * std::abs(w), r.uniform(-2, 2) * std::abs(w), r.uniform(-1, 1) * std::abs(w), w};
    }
    VertexArrays v;
    for (const auto& p : c) v.positions.push_back(glm::vec4(p));
    for (auto& p : c) p = glm::dvec4(glm::vec4(p));
    DrawState s;
    s.fragment.blend.enabled = true;
    s.fragment.blend.src_rgb = s.fragment.blend.dst_rgb = s.fragment.blend.src_alpha = s.fragment.blend.dst_alpha = BlendFactor::One;
    s.current_color = {1.0f / 255, 0, 0, 0};
    std::vector<glm::dvec4> planes;
    for (ClipPlaneState& p : s.clip_planes)
      if (r.chance(30)) {
        p = {true, glm::dvec4(r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-0.5, 0.5))};
        planes.push_back(p.plane);
      }
    Framebuffer fb(W, H), ref(W, H);
    draw(fb, v, std::vector<std::uint32_t>{0, 1, 2}, s);
    draw_reference(ref, v, std::vector<std::uint32_t>{0, 1, 2}, s);
    ASSERT_TRUE(fb == ref) << "triangle " << n;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const int a = unambiguous(c, x, y, W, H, planes);
        if (a < 0) continue;
        ++checked;
        covered += a;
        cut += a == 0 && analytic(c, x + 0.5L, y + 0.5L, W, H) == 1;
        ASSERT_EQ(fb.pixel(x, y).r, a) << "triangle " << n << " pixel " << x << "," << y;
      }
  }
  std::printf("%ld pixels checked, %ld covered, %ld removed by user planes\n", checked, covered, cut);
  EXPECT_GT(covered, 50000);
  EXPECT_GT(cut, 50000);
}

}  // namespace
