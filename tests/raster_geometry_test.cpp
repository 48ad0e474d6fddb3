// tests/raster_geometry_test.cpp — the vertex stage's two statements agree bit for bit:
// process_triangles() (draw(): identity matrices skipped where the product is its input, only
// the layout's units fetched, the clip planes tested without their zero coefficients) and
// process_triangles_reference() (draw_reference(): every product, every slot, six plane
// distances) give the same ScreenTriangles — snapped x, y, depths, 1/w, source — and the same
// attribute doubles, compared as bits (so a zero of the other sign is a difference), on the
// raster corpus's random draws and on inputs built to hit each shortcut's edge: zero and
// negative-zero components, non-finite and enormous values, vertices exactly on the near, far
// and guard-band planes, identity matrices holding negative zeros; and with indices that name
// vertices again (the fast stage's post-transform vertex cache).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "raster/draw.h"
#include "raster/geometry.h"
#include "raster/plan.h"
#include "random_case.h"

namespace {

using namespace ffr;

// Runs both statements over the draw's triangles in chunks of `chunk` (as draw() calls the
// stage) and returns a description of the first difference, or "".
std::string compare(const Framebuffer& fb, const VertexArrays& v, const std::vector<std::uint32_t>& idx, const DrawState& s,
                    std::size_t* triangles = nullptr, std::size_t chunk = 97) {
  const DrawPlan plan = prepare(fb, v, idx, s);
  GeometryChunk fast, ref;
  for (std::size_t first = 0; first < plan.triangles; first += chunk) {
    const std::size_t last = std::min(plan.triangles, first + chunk);
    process_triangles(plan.geometry, v, idx, first, last, fast);
    process_triangles_reference(plan.geometry, v, idx, first, last, ref);
  }
  if (triangles) *triangles += ref.tris.size();
  if (fast.tris.size() != ref.tris.size())
    return "triangles: " + std::to_string(fast.tris.size()) + " vs " + std::to_string(ref.tris.size());
  for (std::size_t i = 0; i < ref.tris.size(); ++i) {
    const ScreenTriangle &a = fast.tris[i], &b = ref.tris[i];
    if (a.x != b.x || a.y != b.y || a.source != b.source || a.attr != b.attr || std::memcmp(a.z.data(), b.z.data(), sizeof a.z) != 0 ||
        std::memcmp(a.inv_w.data(), b.inv_w.data(), sizeof a.inv_w) != 0)
      return "triangle " + std::to_string(i) + " (source " + std::to_string(b.source) + ") differs";
  }
  if (fast.attrs.size() != ref.attrs.size()) return "attribute counts differ";
  for (std::size_t i = 0; i < ref.attrs.size(); ++i)
    if (std::memcmp(&fast.attrs[i], &ref.attrs[i], sizeof(double)) != 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "attribute %zu: %a vs %a", i, fast.attrs[i], ref.attrs[i]);
      return buf;
    }
  return "";
}

TEST(RasterGeometry, FastStageEqualsReferenceOnTheCorpus) {
  std::size_t triangles = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(1, 3000)) {
    const gen::RandomCase c = gen::random_case(seed);
    const Framebuffer fb(c.width, c.height);
    for (const gen::Pass& p : c.passes) {
      DrawState s = p.state;
      for (int identity = 0; identity < 2; ++identity) {
        if (identity) s.modelview = s.projection = glm::mat4(1.0f);
        const std::string d = compare(fb, p.vertices, p.indices, s, &triangles);
        ASSERT_EQ(d, "") << "seed " << seed << (identity ? " with identity matrices" : "") << " (replay it: FFRASTER_SEED=" << seed << ")";
      }
    }
  }
  std::printf("%zu triangles compared\n", triangles);
  EXPECT_GT(triangles, 50000u);
}

// Meshes of more vertices than the vertex cache has entries, their triangles in mesh order and
// shuffled, so that entries are replaced and indices that share their low bits meet.
TEST(RasterGeometry, FastStageEqualsReferenceOnLargeMeshes) {
  std::size_t triangles = 0;
  for (const std::uint64_t seed : gen::corpus_seeds(1, 60)) {
    const gen::RandomCase c = gen::random_case(seed);
    gen::Rng r(seed * 7919 + 1);
    const Framebuffer fb(c.width, c.height);
    for (const gen::Pass& p : c.passes) {
      gen::Pass q;
      q.state = p.state;
      gen::random_mesh(r, q, r.range(17, 70), 0.6, r.f(-0.9, 0.9));
      gen::random_attributes(r, q);
      for (int shuffled = 0; shuffled < 2; ++shuffled) {
        if (shuffled)
          for (std::size_t t = q.indices.size() / 3; t > 1; --t) {
            const std::size_t k = static_cast<std::size_t>(r.below(static_cast<int>(t)));
            std::swap_ranges(q.indices.begin() + 3 * static_cast<std::ptrdiff_t>(t - 1), q.indices.begin() + 3 * static_cast<std::ptrdiff_t>(t),
                             q.indices.begin() + 3 * static_cast<std::ptrdiff_t>(k));
          }
        const std::string d = compare(fb, q.vertices, q.indices, q.state, &triangles, 256);
        ASSERT_EQ(d, "") << "seed " << seed << (shuffled ? ", shuffled" : "") << " (" << q.vertices.positions.size() << " vertices)";
      }
    }
  }
  std::printf("%zu triangles compared\n", triangles);
  EXPECT_GT(triangles, 200000u);
}

// Every pairing of special values in the components of the three vertices, with identity
// matrices (one holding negative zeros), a perspective projection and flat shading: zeros of
// both signs (the identity shortcut must fall back to the product for them), non-finite values,
// values that put a vertex exactly on a clip plane (z = ±w, x or y on the guard band).
TEST(RasterGeometry, FastStageEqualsReferenceOnSpecialValues) {
  const float G = static_cast<float>(kGuardBand);
  const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.0f, 1e-45f, -1e-45f, 1e30f, -3.4e38f,
                           std::numeric_limits<float>::quiet_NaN(), INFINITY, -INFINITY, G / 32, -G / 32 - 1};
  const int n = sizeof special / sizeof special[0];
  glm::mat4 negative_zero_identity(1.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (c != r) negative_zero_identity[c][r] = -0.0f;
  glm::mat4 perspective(1.0f);
  perspective[2][3] = -1.0f, perspective[3][3] = 0.0f;
  const glm::mat4 matrices[] = {glm::mat4(1.0f), negative_zero_identity, perspective};
  std::size_t triangles = 0, draws = 0;
  gen::Rng r(7);
  for (const glm::mat4& mv : matrices)
    for (const glm::mat4& pr : matrices)
      for (int flat = 0; flat < 2; ++flat)
        for (int a = 0; a < n; ++a)
          for (int b = 0; b < n; ++b) {
            VertexArrays v;
            std::vector<std::uint32_t> idx;
            for (int t = 0; t < 12; ++t) {
              for (int k = 0; k < 3; ++k) {
                glm::vec4 p{r.f(-1, 1), r.f(-1, 1), r.f(-1, 1), 1.0f};
                if (r.chance(60)) p[r.below(4)] = special[a];
                if (r.chance(60)) p[r.below(4)] = special[b];
                if (r.chance(20)) p.z = r.chance(50) ? p.w : -p.w;  // on the near or far plane
                v.positions.push_back(p);
                v.colors.push_back({special[(a + k) % n], 0.25f, -0.0f, 1.0f});
                v.secondary_colors.push_back({0.5f, special[b], 0.0f, 1.0f});
                v.fog_coords.push_back(special[(a + b) % n]);
                v.texcoords[1].push_back({special[b], -0.0f, special[a], 1.0f});
                v.texcoords[3].push_back({0.25f, special[(b + k) % n], 0.0f, k == 1 ? -0.0f : 1.0f});
                idx.push_back(static_cast<std::uint32_t>(idx.size()));
              }
            }
            DrawState s;
            s.modelview = mv;
            s.projection = pr;
            s.shade_model = flat ? ShadeModel::Flat : ShadeModel::Smooth;
            s.fragment.color_sum = true;
            s.fragment.fog = true;
            s.fog.source = (a + b) % 2 ? FogSource::FogCoord : FogSource::FragmentDepth;
            static const Texture tex = [] {
              TexImage img;
              img.width = img.height = 2;
              img.texels.assign(4, Rgba8{1, 2, 3, 4});
              return Texture::make_2d(BaseFormat::Rgba, {img});
            }();
            for (int u : {1, 3}) s.fragment.units[u].enabled = true, s.textures[u] = &tex;
            s.texture_matrix[3] = perspective;
            const Framebuffer fb(40, 30);
            const std::string d = compare(fb, v, idx, s, &triangles, 5);
            ASSERT_EQ(d, "") << "special values " << a << ", " << b << ", flat " << flat;
            // The same vertices named again and again (the fast stage's vertex cache, which
            // also keeps the vertices it could not transform): 36 random indices into 36.
            std::vector<std::uint32_t> reused;
            for (int k = 0; k < 37; ++k) reused.push_back(static_cast<std::uint32_t>(r.below(static_cast<int>(v.positions.size()))));
            const std::string d2 = compare(fb, v, reused, s, &triangles, 5);
            ASSERT_EQ(d2, "") << "special values " << a << ", " << b << ", flat " << flat << ", indices reused";
            draws += 2;
          }
  std::printf("%zu draws, %zu triangles compared\n", draws, triangles);
  EXPECT_GT(triangles, 10000u);
}

}  // namespace
