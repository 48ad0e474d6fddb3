// tests/raster_evaluators_test.cpp — the evaluators' polynomials (raster/evaluators.h, GL 1.5
// §5.1) against GL's formulas written out here in long double: the Bernstein sum
// Σ C(n, i) t^i (1 − t)^(n−i) R_i for one and two dimensions at orders 1..30 and parameters
// inside and outside the domain, the partial derivatives n Σ (R_{i+1} − R_i) B_i^{n−1}(t) / (u2 − u1),
// the automatic normal of planar and curved patches, the grid's values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "raster/evaluators.h"

namespace {

using namespace ffr;
using LD = long double;

LD binomial(int n, int i) {
  LD r = 1;
  for (int k = 1; k <= i; ++k) r = r * (n - i + k) / k;
  return r;
}
LD bernstein(int n, int i, LD t) { return binomial(n, i) * std::pow(t, static_cast<LD>(i)) * std::pow(1 - t, static_cast<LD>(n - i)); }

// Σ B_i(t) P_i (component c) of the order points at stride k, and its derivative in t.
LD sum(const double* p, int order, int k, int c, LD t) {
  LD r = 0;
  for (int i = 0; i < order; ++i) r += bernstein(order - 1, i, t) * p[i * k + c];
  return r;
}
LD dsum(const double* p, int order, int k, int c, LD t) {
  if (order == 1) return 0;
  LD r = 0;
  for (int i = 0; i + 1 < order; ++i) r += bernstein(order - 2, i, t) * (static_cast<LD>(p[(i + 1) * k + c]) - p[i * k + c]);
  return (order - 1) * r;
}

TEST(RasterEvaluators, OneDimensionIsTheBernsteinSum) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> val(-10, 10), uu(-0.5, 1.5);
  double worst = 0;
  int checked = 0;
  for (int order = 1; order <= kMaxEvalOrder; ++order)
    for (int trial = 0; trial < 40; ++trial) {
      Map1 m;
      m.order = order, m.k = 4, m.u1 = val(rng), m.u2 = m.u1 + (rng() % 2 ? 1 : -1) * (0.5 + std::abs(val(rng)));
      m.points.resize(static_cast<std::size_t>(order * 4));
      for (auto& p : m.points) p = val(rng);
      const double t = uu(rng), u = m.u1 + t * (m.u2 - m.u1);
      double out[4];
      evaluate(m, u, out);
      const LD te = (static_cast<LD>(u) - m.u1) / (static_cast<LD>(m.u2) - m.u1);
      for (int c = 0; c < 4; ++c) {
        const LD want = sum(m.points.data(), order, 4, c, te);
        // de Casteljau's convex combinations: the error stays a few ulps of the control points'
        // magnitude inside the domain; outside it grows like |t|^order.
        const LD scale = 10 * std::pow(std::max<LD>(1, std::abs(te)) + std::abs(1 - te), static_cast<LD>(order));
        const double err = static_cast<double>(std::abs(out[c] - want) / scale);
        worst = std::max(worst, err);
        ASSERT_LT(err, 1e-13) << "order " << order << " t " << t;
        ++checked;
      }
    }
  std::printf("%d values, worst error %.3g of the scale\n", checked, worst);
}

TEST(RasterEvaluators, TwoDimensionsAndTheirDerivatives) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> val(-5, 5), uu(0, 1);
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Map2 m;
    m.uorder = 1 + static_cast<int>(rng() % 8), m.vorder = 1 + static_cast<int>(rng() % 8), m.k = 3;
    m.u1 = val(rng), m.u2 = m.u1 + 1 + uu(rng), m.v1 = val(rng), m.v2 = m.v1 - 1 - uu(rng);
    m.points.resize(static_cast<std::size_t>(m.uorder * m.vorder * 3));
    for (auto& p : m.points) p = val(rng);
    const double s = uu(rng), t = uu(rng), u = m.u1 + s * (m.u2 - m.u1), v = m.v1 + t * (m.v2 - m.v1);
    double out[3], du[3], dv[3];
    evaluate(m, u, v, out, du, dv);
    const LD se = (static_cast<LD>(u) - m.u1) / (static_cast<LD>(m.u2) - m.u1), te = (static_cast<LD>(v) - m.v1) / (static_cast<LD>(m.v2) - m.v1);
    for (int c = 0; c < 3; ++c) {
      // Rows along v first: Q_i(t), then along u.
      std::vector<double> q(static_cast<std::size_t>(m.uorder)), dq(static_cast<std::size_t>(m.uorder));
      for (int i = 0; i < m.uorder; ++i) {
        q[static_cast<std::size_t>(i)] = static_cast<double>(sum(m.points.data() + i * m.vorder * 3, m.vorder, 3, c, te));
        dq[static_cast<std::size_t>(i)] = static_cast<double>(dsum(m.points.data() + i * m.vorder * 3, m.vorder, 3, c, te));
      }
      const LD want = sum(q.data(), m.uorder, 1, 0, se);
      const LD want_du = dsum(q.data(), m.uorder, 1, 0, se) / (static_cast<LD>(m.u2) - m.u1);
      const LD want_dv = sum(dq.data(), m.uorder, 1, 0, se) / (static_cast<LD>(m.v2) - m.v1);
      EXPECT_NEAR(out[c], static_cast<double>(want), 1e-11);
      EXPECT_NEAR(du[c], static_cast<double>(want_du), 1e-9);
      EXPECT_NEAR(dv[c], static_cast<double>(want_dv), 1e-9);
      checked += 3;
    }
  }
  std::printf("%d values and derivatives\n", checked);
}

TEST(RasterEvaluators, AutomaticNormalAndGrid) {
  // A bilinear patch in the plane z = 2x + 3y: its normal is (−2, −3, 1)/√14 everywhere, with
  // w = 1 or any constant w.
  Map2 m;
  m.uorder = 2, m.vorder = 2, m.k = 3;
  m.points = {0, 0, 0, 0, 1, 3, 1, 0, 2, 1, 1, 5};  // (i, j) = (0,0), (0,1), (1,0), (1,1)
  double p[3], du[3], dv[3];
  evaluate(m, 0.3, 0.6, p, du, dv);
  auto n = auto_normal(3, p, du, dv);
  const double r = std::sqrt(14.0);
  EXPECT_NEAR(n[0], -2 / r, 1e-15);
  EXPECT_NEAR(n[1], -3 / r, 1e-15);
  EXPECT_NEAR(n[2], 1 / r, 1e-15);
  Map2 w = m;
  w.k = 4;
  w.points.clear();
  for (int i = 0; i < 4; ++i) w.points.insert(w.points.end(), {2 * m.points[i * 3], 2 * m.points[i * 3 + 1], 2 * m.points[i * 3 + 2], 2.0});
  double q[4], qu[4], qv[4];
  evaluate(w, 0.3, 0.6, q, qu, qv);
  n = auto_normal(4, q, qu, qv);
  EXPECT_NEAR(n[2], 1 / r, 1e-15);
  // A degenerate patch (all points equal) has no normal.
  Map2 d = m;
  d.points.assign(12, 1.0);
  evaluate(d, 0.5, 0.5, p, du, dv);
  n = auto_normal(3, p, du, dv);
  EXPECT_EQ(n[0], 0.0);
  EXPECT_EQ(n[2], 0.0);
  // The grid: the ends and the middle of [2, 6] in 4 steps.
  EXPECT_EQ(grid_value(2, 6, 4, 0), 2.0);
  EXPECT_EQ(grid_value(2, 6, 4, 2), 4.0);
  EXPECT_EQ(grid_value(2, 6, 4, 4), 6.0);
  EXPECT_EQ(grid_value(0, 1, 3, 3), 1.0);
  EXPECT_EQ(grid_value(-1, 0.3, 1, 1), 0.3);  // -1 + 1.3 would be 0.30000000000000004
}

}  // namespace
