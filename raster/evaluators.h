// raster/evaluators.h — GL 1.5 §5.1 evaluators: one- and two-dimensional Bernstein polynomial
// maps of control points, evaluated in double by de Casteljau's construction, with the partial
// derivatives the automatic normal needs, and the map grid's parameter values.
// In: a map (order, domain, k components per point) and a parameter. Out: k values.
#pragma once

#include <array>
#include <vector>

namespace ffr {

inline constexpr int kMaxEvalOrder = 30;  // GL_MAX_EVAL_ORDER (GL: at least 8)

// points[i·k + c]: component c of control point i, i < order.
struct Map1 {
  int order = 1, k = 4;
  double u1 = 0, u2 = 1;
  std::vector<double> points;
};

// points[(i·vorder + j)·k + c]: control point (i, j), i < uorder along u, j < vorder along v.
struct Map2 {
  int uorder = 1, vorder = 1, k = 4;
  double u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  std::vector<double> points;
};

// The map at u: the polynomial of degree order − 1 in t = (u − u1)/(u2 − u1) (GL's
// Σ B_i(t) R_i). out has k entries.
void evaluate(const Map1& m, double u, double* out);
// The map at (u, v); with du and dv set, also its partial derivatives ∂/∂u and ∂/∂v (for the
// automatic normal: ∂/∂t scaled by 1/(u2 − u1)).
void evaluate(const Map2& m, double u, double v, double* out, double* du = nullptr, double* dv = nullptr);

// The automatic normal of a vertex map at a point (GL 1.5 §5.1): (∂p/∂u × ∂p/∂v) normalised,
// with p = (x, y, z), or for four components p = (x, y, z)/w (the quotient rule); a zero cross
// product gives (0, 0, 0).
std::array<double, 3> auto_normal(int k, const double* p, const double* du, const double* dv);

// Grid value i of n between a and b (glMapGrid, glEvalMesh, glEvalPoint): a + i·(b − a)/n, and
// b exactly for i = n (GL 1.5 §5.1's one absolute numeric requirement: patches sharing an edge
// meet there without cracks).
inline double grid_value(double a, double b, long long n, long long i) {
  return i == n ? b : a + static_cast<double>(i) * ((b - a) / static_cast<double>(n));
}

}  // namespace ffr
