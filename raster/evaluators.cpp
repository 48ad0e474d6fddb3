// raster/evaluators.cpp — de Casteljau evaluation of the evaluator maps (raster/evaluators.h).
#include "raster/evaluators.h"

#include <cmath>

namespace ffr {

namespace {

// The Bernstein polynomial of the n points in w (k components each) at t, into out; with
// deriv set also its derivative in t: (n − 1) times the difference of the last level's two
// points. w is overwritten.
void casteljau(double* w, int n, int k, double t, double* out, double* deriv) {
  if (deriv && n == 1)
    for (int c = 0; c < k; ++c) deriv[c] = 0.0;
  for (int level = n - 1; level >= 1; --level) {
    if (level == 1 && deriv)
      for (int c = 0; c < k; ++c) deriv[c] = static_cast<double>(n - 1) * (w[k + c] - w[c]);
    for (int i = 0; i < level; ++i)
      for (int c = 0; c < k; ++c) w[i * k + c] = (1.0 - t) * w[i * k + c] + t * w[(i + 1) * k + c];
  }
  for (int c = 0; c < k; ++c) out[c] = w[c];
}

}  // namespace

void evaluate(const Map1& m, double u, double* out) {
  std::vector<double> w(m.points);
  casteljau(w.data(), m.order, m.k, (u - m.u1) / (m.u2 - m.u1), out, nullptr);
}

void evaluate(const Map2& m, double u, double v, double* out, double* du, double* dv) {
  const int k = m.k;
  const double s = (u - m.u1) / (m.u2 - m.u1), t = (v - m.v1) / (m.v2 - m.v1);
  // Along v for each row i of control points: Q_i(t) and, for dv, ∂Q_i/∂t.
  std::vector<double> q(static_cast<std::size_t>(m.uorder * k)), dq(static_cast<std::size_t>(m.uorder * k));
  std::vector<double> w(static_cast<std::size_t>(m.vorder * k));
  for (int i = 0; i < m.uorder; ++i) {
    const double* row = m.points.data() + static_cast<std::size_t>(i * m.vorder * k);
    w.assign(row, row + m.vorder * k);
    casteljau(w.data(), m.vorder, k, t, q.data() + i * k, dv ? dq.data() + i * k : nullptr);
  }
  // Then along u: the value and ∂/∂s; ∂/∂t is the same polynomial of the ∂Q_i/∂t.
  std::vector<double> work(q);
  casteljau(work.data(), m.uorder, k, s, out, du);
  if (du)
    for (int c = 0; c < k; ++c) du[c] /= (m.u2 - m.u1);
  if (dv) {
    casteljau(dq.data(), m.uorder, k, s, dv, nullptr);
    for (int c = 0; c < k; ++c) dv[c] /= (m.v2 - m.v1);
  }
}

std::array<double, 3> auto_normal(int k, const double* p, const double* du, const double* dv) {
  double a[3], b[3];
  for (int c = 0; c < 3; ++c) {
    if (k == 4) {
      // ∂(x/w) = (∂x·w − x·∂w)/w²; the common 1/w² does not change the normalised direction.
      a[c] = du[c] * p[3] - p[c] * du[3];
      b[c] = dv[c] * p[3] - p[c] * dv[3];
    } else {
      a[c] = du[c];
      b[c] = dv[c];
    }
  }
  std::array<double, 3> n{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.0)) return {0, 0, 0};
  return {n[0] / len, n[1] / len, n[2] / len};
}

}  // namespace ffr
