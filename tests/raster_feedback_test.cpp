// tests/raster_feedback_test.cpp — feedback (raster/feedback.h) against selection
// (raster/select.h), two independent statements of GL's clipping: on random triangles, segments
// and points, many crossing the view volume, the near plane or a user plane, a draw has feedback
// records exactly when it is a hit, and its records' window depths span the hit's depth range.
// Each record's vertices lie in the viewport with a positive clip w, and a clipped vertex's
// colour, interpolated in clip space (§2.12), lies within the range of the corners' colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/feedback.h"
#include "raster/select.h"

namespace ffr {
namespace {

double uniform(std::mt19937_64& g, double lo, double hi) { return lo + (hi - lo) * static_cast<double>(g() >> 11) * 0x1p-53; }

TEST(RasterFeedback, AgreesWithSelectionOnRandomPrimitives) {
  std::mt19937_64 g(20261224);
  constexpr int kW = 64, kH = 48;
  int hits = 0, cases = 0, clipped = 0;
  for (int c = 0; c < 30000; ++c) {
    DrawState s;
    s.viewport = {4, 2, 50, 40};
    s.depth.range_near = uniform(g, 0, 0.5), s.depth.range_far = uniform(g, 0.5, 1);
    s.projection = glm::mat4(glm::perspective(1.0, 1.3, 0.5, 20.0));
    s.modelview = glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -4)));
    const bool plane = g() % 3 == 0;
    if (plane) s.clip_planes[0] = {true, glm::dvec4(uniform(g, -1, 1), uniform(g, -1, 1), uniform(g, -1, 1), uniform(g, -1, 1))};
    const int kind = static_cast<int>(g() % 3);
    s.primitive = kind == 0 ? Primitive::Triangles : kind == 1 ? Primitive::Lines : Primitive::Points;
    const int n = kind == 0 ? 3 : kind == 1 ? 2 : 1;
    VertexArrays v;
    std::vector<std::uint32_t> idx;
    for (int k = 0; k < n; ++k) {
      v.positions.emplace_back(uniform(g, -6, 6), uniform(g, -5, 5), uniform(g, -8, 5), 1.0);
      v.colors.emplace_back(uniform(g, 0, 1), uniform(g, 0, 1), uniform(g, 0, 1), 1.0);
      idx.push_back(static_cast<std::uint32_t>(k));
    }
    const SelectionDepths sel = selection_depths(v, idx, s);
    const FeedbackRecords f = feedback(kW, kH, v, idx, s);
    ++cases;
    ASSERT_EQ(sel.hit, !f.records.empty()) << "case " << c;
    if (!sel.hit) continue;
    ++hits;
    ASSERT_EQ(f.records.size(), 1u);
    const FeedbackRecord& r = f.records[0];
    EXPECT_EQ(r.token, kind == 0 ? FeedbackToken::Polygon : kind == 1 ? FeedbackToken::LineReset : FeedbackToken::Point);
    clipped += kind == 0 && r.count != 3;
    double zmin = 1, zmax = 0;
    for (const FeedbackVertex& x : f.vertices) {
      zmin = std::min(zmin, x.window.z), zmax = std::max(zmax, x.window.z);
      EXPECT_GE(x.window.x, 4 - 1e-9);
      EXPECT_LE(x.window.x, 54 + 1e-9);
      EXPECT_GE(x.window.y, 2 - 1e-9);
      EXPECT_LE(x.window.y, 42 + 1e-9);
      EXPECT_GT(x.window.w, 0.0);
      for (int k = 0; k < 3; ++k) {
        double lo = 1, hi = 0;
        for (const glm::vec4& col : v.colors) lo = std::min(lo, static_cast<double>(col[k])), hi = std::max(hi, static_cast<double>(col[k]));
        EXPECT_GE(x.color[k], lo - 1e-12);
        EXPECT_LE(x.color[k], hi + 1e-12);
      }
    }
    EXPECT_NEAR(zmin, sel.min, 1e-12) << "case " << c;
    EXPECT_NEAR(zmax, sel.max, 1e-12) << "case " << c;
  }
  EXPECT_GT(hits, cases / 5);
  EXPECT_GT(clipped, 1000);
  std::printf("%d cases, %d with records, %d clipped triangles\n", cases, hits, clipped);
}

}  // namespace
}  // namespace ffr
