// raster/geometry.cpp — vertex fetch and transform, Sutherland-Hodgman clipping against the near,
// far and guard-band planes, divide, viewport, snap, facing, culling, fan triangulation
// (GL 1.5 §2.11, §2.12, §2.14.1, §2.14.7, §2.14.8). All of it in double: clip coordinates of
// float inputs up to 3.4e38 and any float matrix cannot overflow, and a shared edge clips to
// the same vertex in both triangles (the intersection is always computed from the inside end).
#include "raster/geometry.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <iterator>
#include <vector>

#include "raster/draw.h"
#include "raster/setup.h"
#include "raster/smooth.h"

namespace ffr {
namespace {

// Up to 3 + 12 vertices after the six planes and six user planes.
constexpr int kMaxPolygon = 16;

// Room past the layout's attributes for two-sided lighting's back colours and the eye position
// the user clip planes read.
constexpr int kMaxClipAttributes = kMaxAttributes + 8 + 4;

struct ClipVertex {
  glm::dvec4 pos;
  std::array<double, kMaxClipAttributes> attr;
  bool edge = true;  // the edge from this vertex to the polygon's next is a boundary edge (polygon modes)
};

bool finite(const glm::dvec4& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w); }
double clean(double v) { return std::isfinite(v) ? v : 0.0; }
double colour01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }  // NaN -> 0

double plane_distance(const glm::dvec4& p, const glm::dvec4& v) { return ((p.x * v.x + p.y * v.y) + p.z * v.z) + p.w * v.w; }

// The lit colours of a vertex into attr (its primary and, with a secondary slot, secondary
// colour; with two-sided lighting the back ones too). `colour` is the vertex colour unclamped,
// as colour material reads it; `n` the eye-space normal.
void light_vertex(const GeometryState& g, const glm::dvec4& eye, const glm::dvec3& n, const glm::dvec4& colour, double* attr,
                  const std::array<Material, 2>* materials) {
  const AttributeLayout& L = g.layout;
  const LitColours f = g.lighting.light(eye, n, colour, 0, materials);
  for (int k = 0; k < 4; ++k) attr[L.primary + k] = f.primary[k];
  if (L.secondary >= 0)
    for (int k = 0; k < 4; ++k) attr[L.secondary + k] = f.secondary[k];
  if (g.back_primary < 0) return;
  const LitColours b = g.lighting.light(eye, n, colour, 1, materials);
  for (int k = 0; k < 4; ++k) attr[g.back_primary + k] = b.primary[k];
  if (g.back_secondary >= 0)
    for (int k = 0; k < 4; ++k) attr[g.back_secondary + k] = b.secondary[k];
}

// Fetches vertex `i` and transforms it; false when its clip coordinates are not finite. Its
// eye position into *eye_out when given (the point stage's distance attenuation reads it).
bool fetch(const GeometryState& g, const VertexArrays& v, std::uint32_t i, ClipVertex& out, glm::dvec4* eye_out = nullptr) {
  const glm::vec4 pf = v.positions[i];
  const glm::dvec4 obj(pf);
  const glm::dvec4 eye = g.modelview * obj;
  if (eye_out) *eye_out = eye;
  out.pos = g.projection * eye;
  if (!finite(out.pos) || !finite(eye)) return false;
  const AttributeLayout& L = g.layout;
  const glm::dvec4 c = v.colors.empty() ? g.color : glm::dvec4(v.colors[i]);
  glm::dvec3 n(0.0);
  if (g.needs_normal) n = g.lighting.eye_normal(v.normals.empty() ? g.normal : glm::dvec3(v.normals[i]));
  if (g.lit) {
    light_vertex(g, eye, n, c, out.attr.data(), v.materials.empty() ? nullptr : &v.materials[i]);
  } else {
    for (int k = 0; k < 4; ++k) out.attr[L.primary + k] = colour01(c[k]);
  }
  if (g.eye_slot >= 0)
    for (int k = 0; k < 4; ++k) out.attr[g.eye_slot + k] = eye[k];
  if (L.secondary >= 0 && !g.lit) {
    const glm::dvec4 s = v.secondary_colors.empty() ? g.secondary : glm::dvec4(v.secondary_colors[i]);
    for (int k = 0; k < 4; ++k) out.attr[L.secondary + k] = colour01(s[k]);
  }
  if (L.fog >= 0) {
    double f;
    if (g.fog_from_coord) f = v.fog_coords.empty() ? g.fog_coord : static_cast<double>(v.fog_coords[i]);
    else f = std::abs(eye.z);  // eye-plane distance |z_e| (GL 1.5 §3.10 allows it; Mesa does it per vertex)
    out.attr[L.fog] = clean(f);
  }
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    if (L.texcoord[u] < 0) continue;
    glm::dvec4 t = v.texcoords[u].empty() ? g.texcoord[u] : glm::dvec4(v.texcoords[u][i]);
    if (g.texgen_on[u]) generate_texcoords(g.texgen[u], obj, eye, n, t);
    if (!g.texture_identity[u]) t = g.texture_matrix[u] * t;
    for (int k = 0; k < 4; ++k) out.attr[L.texcoord[u] + k] = clean(t[k]);
  }
  return true;
}

// m·v as glm computes it, or v itself where that gives the same bits: for the identity, component k
// is ((1·v_k + 0·v_j) + 0·v_l) + 0·v_m, and when every component is finite and nonzero the zero
// products are zeros, which added to the nonzero v_k leave it unchanged. A zero component (the
// sign of a sum of zeros depends on the others) or a non-finite one (0·inf is NaN) takes the
// product.
bool regular(double c) { return std::abs(c) > 0.0 && std::abs(c) < HUGE_VAL; }  // NaN: false
glm::dvec4 transform(const glm::dmat4& m, bool identity, const glm::dvec4& v) {
  if (identity && regular(v.x) && regular(v.y) && regular(v.z) && regular(v.w)) return v;
  return m * v;
}
// None of the four floats is zero, subnormal, infinite or NaN, so each widened double is
// regular() (a subnormal float is a regular double too; the test need not be sharp). One mask
// for the four.
bool regular_float4(const glm::vec4& p) {
  std::uint32_t ok = 1;
  for (int k = 0; k < 4; ++k) {
    const std::uint32_t e = std::bit_cast<std::uint32_t>(p[k]) & 0x7F800000u;
    ok &= static_cast<std::uint32_t>(e != 0u) & static_cast<std::uint32_t>(e != 0x7F800000u);
  }
  return ok != 0;
}

// fetch() for draw(), with the per-draw decisions taken once: which arrays are empty, which
// units the layout has, which matrices are the identity (skipped where transform() allows).
// The same values, bit for bit.
struct FastFetch {
  const glm::vec4* colors = nullptr;
  const glm::vec4* secondary = nullptr;
  const float* fog = nullptr;
  const glm::vec3* normals = nullptr;
  const std::array<Material, 2>* materials = nullptr;
  struct Unit {
    int u, slot;
    const glm::vec4* texcoords;  // nullptr: the current texture coordinate
  };
  Unit units[kMaxTextureUnits];
  int n_units = 0;
  bool both_identity = false;

  FastFetch(const GeometryState& g, const VertexArrays& v) {
    if (!v.colors.empty()) colors = v.colors.data();
    if (!v.secondary_colors.empty()) secondary = v.secondary_colors.data();
    if (!v.fog_coords.empty()) fog = v.fog_coords.data();
    if (!v.normals.empty()) normals = v.normals.data();
    if (!v.materials.empty()) materials = v.materials.data();
    for (int u = 0; u < kMaxTextureUnits; ++u)
      if (g.layout.texcoord[u] >= 0) units[n_units++] = {u, g.layout.texcoord[u], v.texcoords[u].empty() ? nullptr : v.texcoords[u].data()};
    both_identity = g.modelview_identity && g.projection_identity;
  }

  // The clip position into `pos` and the attributes into attr[0 .. layout.count). Lit: the
  // draw lights its vertices or generates texture coordinates (GeometryState::needs_normal or a
  // unit's texgen); without, none of that code is in the loop.
  template <bool Lit>
  bool fetch(const GeometryState& g, const VertexArrays& v, std::uint32_t i, glm::dvec4& pos, double* attr) const {
    const glm::vec4 pf = v.positions[i];
    const glm::dvec4 obj(pf);
    glm::dvec4 eye;
    if (both_identity && regular_float4(pf)) {
      eye = obj;  // finite
      pos = obj;
    } else {
      eye = transform(g.modelview, g.modelview_identity, obj);
      pos = transform(g.projection, g.projection_identity, eye);
      if (!finite(pos) || !finite(eye)) return false;
    }
    const AttributeLayout& L = g.layout;
    const glm::dvec4 c = colors ? glm::dvec4(colors[i]) : g.color;
    glm::dvec3 n(0.0);
    if (Lit && g.needs_normal) n = g.lighting.eye_normal(normals ? glm::dvec3(normals[i]) : g.normal);
    if (Lit && g.lit) {
      light_vertex(g, eye, n, c, attr, materials ? materials + i : nullptr);
    } else {
      for (int k = 0; k < 4; ++k) attr[L.primary + k] = colour01(c[k]);
    }
    if (L.secondary >= 0 && !(Lit && g.lit)) {
      const glm::dvec4 s = secondary ? glm::dvec4(secondary[i]) : g.secondary;
      for (int k = 0; k < 4; ++k) attr[L.secondary + k] = colour01(s[k]);
    }
    if (L.fog >= 0) {
      double f;
      if (g.fog_from_coord) f = fog ? static_cast<double>(fog[i]) : g.fog_coord;
      else f = std::abs(eye.z);
      attr[L.fog] = clean(f);
    }
    for (int j = 0; j < n_units; ++j) {
      const Unit& un = units[j];
      glm::dvec4 t = un.texcoords ? glm::dvec4(un.texcoords[i]) : g.texcoord[un.u];
      if (Lit && g.texgen_on[un.u]) generate_texcoords(g.texgen[un.u], obj, eye, n, t);
      if (!g.texture_identity[un.u]) t = g.texture_matrix[un.u] * t;
      double* a = attr + un.slot;
      for (int k = 0; k < 4; ++k) a[k] = clean(t[k]);
    }
    return true;
  }
};

// in + t·(out - in): the intersection of an edge with a plane, from its inside end.
void intersect(const ClipVertex& in, const ClipVertex& out, double t, int n_attr, ClipVertex& r) {
  r.pos = in.pos + t * (out.pos - in.pos);
  for (int k = 0; k < n_attr; ++k) r.attr[k] = in.attr[k] + t * (out.attr[k] - in.attr[k]);
}

// Plane p's distance of a vertex: p < 6 the clip-space planes of set_viewport(), then the user
// planes, whose distance is taken from the eye position carried at g.eye_slot.
double distance(const GeometryState& g, int p, const ClipVertex& v) {
  if (p < 6) return plane_distance(g.planes[static_cast<std::size_t>(p)], v.pos);
  const double* e = v.attr.data() + g.eye_slot;
  return plane_distance(g.user_plane[static_cast<std::size_t>(p - 6)], glm::dvec4(e[0], e[1], e[2], e[3]));
}

// Clips polygon `in` (n vertices) against plane p into `out`; returns the new count.
int clip_plane(const GeometryState& g, int p, const ClipVertex* in, int n, ClipVertex* out, int n_attr) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    const double da = distance(g, p, a), db = distance(g, p, b);
    const bool ia = da >= 0.0, ib = db >= 0.0;
    if (ia) out[m++] = a;
    if (ia != ib && m < kMaxPolygon) {
      // Leaving, the new vertex starts an edge along the plane, which is no boundary; entering,
      // it starts the rest of a -> b.
      if (ia) intersect(a, b, da / (da - db), n_attr, out[m]), out[m++].edge = false;
      else intersect(b, a, db / (db - da), n_attr, out[m]), out[m++].edge = a.edge;
    }
    if (m >= kMaxPolygon) break;
  }
  return m;
}

struct Projected {
  Fx24_8 x, y;
  double z, inv_w;
};

// Viewport, depth range, snap of p divided by w (iw = 1 / w). False for a non-finite result.
[[gnu::always_inline]] inline bool project_with(const GeometryState& g, const glm::dvec4& p, double iw, Projected& out) {
  if (!std::isfinite(iw)) return false;
  const double xw = g.ox + g.sx * (p.x * iw), yw = g.oy + g.sy * (p.y * iw), zw = g.oz + g.sz * (p.z * iw);
  if (!std::isfinite(xw) || !std::isfinite(yw) || !std::isfinite(zw)) return false;
  // Clipping put the vertex inside the guard band up to rounding; the clamp removes the rounding.
  const double G = kGuardBand;
  const double xc = std::clamp(xw, -G, G), yc = std::clamp(yw, -G, G);
  out.x = static_cast<Fx24_8>(round_even(xc * static_cast<double>(kSubpixel)));
  out.y = static_cast<Fx24_8>(round_even(yc * static_cast<double>(kSubpixel)));
  out.z = static_cast<double>(depth_from_unit(zw));
  out.inv_w = iw;
  return true;
}

// Divide, viewport, depth range, snap. False for a vertex that cannot be projected (w <= 0 or
// a non-finite result: only a degenerate polygon through the eye point has one).
[[gnu::always_inline]] inline bool project(const GeometryState& g, const glm::dvec4& p, Projected& out) {
  if (!(p.w > 0.0)) return false;
  return project_with(g, p, 1.0 / p.w, out);
}

// project() for the fast vertex stage: the same values, without the division when w = 1.
[[gnu::always_inline]] inline bool project_fast(const GeometryState& g, const glm::dvec4& p, Projected& out) {
  if (!(p.w > 0.0)) return false;
  return project_with(g, p, p.w == 1.0 ? 1.0 : 1.0 / p.w, out);  // 1 / 1 is 1 exactly
}

std::int64_t cross(const Projected& a, const Projected& b, const Projected& c) {
  return std::int64_t{b.x - a.x} * (c.y - a.y) - std::int64_t{b.y - a.y} * (c.x - a.x);
}

void emit(const GeometryState& g, const Projected* pv, const ClipVertex* cv, int i0, int i1, int i2, std::uint32_t source,
          GeometryChunk& out) {
  const int n_attr = g.layout.count;
  ScreenTriangle t;
  const int idx[3] = {i0, i1, i2};
  double max_iw = 0.0;
  for (int k = 0; k < 3; ++k) max_iw = std::max(max_iw, pv[idx[k]].inv_w);
  for (int k = 0; k < 3; ++k) {
    const Projected& p = pv[idx[k]];
    t.x[k] = p.x;
    t.y[k] = p.y;
    t.z[k] = p.z;
    t.inv_w[k] = std::max(p.inv_w / max_iw, 0x1p-960);
  }
  t.source = source;
  t.attr = static_cast<std::uint32_t>(out.attrs.size());
  double a[3 * kMaxAttributes];
  for (int k = 0; k < 3; ++k) std::copy_n(cv[idx[k]].attr.data(), n_attr, a + k * n_attr);
  out.attrs.insert(out.attrs.end(), a, a + 3 * n_attr);
  out.tris.push_back(t);
}

// emit() of a triangle whose vertices are pv[0..2] in order and whose attributes are already at
// `attr` in the pool.
void emit_in_place(const Projected* pv, std::uint32_t source, std::uint32_t attr, GeometryChunk& out) {
  const double max_iw = std::max(std::max(0.0, pv[0].inv_w), std::max(pv[1].inv_w, pv[2].inv_w));
  // x / 1 is x exactly: an affine triangle (every w = 1) skips three divisions.
  const bool unit = max_iw == 1.0;
  std::array<double, 3> iw;
  for (int k = 0; k < 3; ++k) iw[k] = std::max(unit ? pv[k].inv_w : pv[k].inv_w / max_iw, 0x1p-960);
  out.tris.emplace_back(std::array<Fx24_8, 3>{pv[0].x, pv[1].x, pv[2].x}, std::array<Fx24_8, 3>{pv[0].y, pv[1].y, pv[2].y},
                        std::array<double, 3>{pv[0].z, pv[1].z, pv[2].z}, iw, source, attr);
}

// Two-sided lighting: a polygon facing back takes its vertices' back colours (GL 1.5 §2.14.1).
void face_colours(const GeometryState& g, bool front, ClipVertex* poly, int n) {
  if (front || g.back_primary < 0) return;
  const AttributeLayout& L = g.layout;
  for (int k = 0; k < n; ++k) {
    double* a = poly[k].attr.data();
    std::copy_n(a + g.back_primary, 4, a + L.primary);
    if (g.back_secondary >= 0) std::copy_n(a + g.back_secondary, 4, a + L.secondary);
  }
}

// A line segment between two projected vertices with their attributes, as line triangles (one
// per dash; `counter` the stipple's count so far); a point at a projected vertex of eye position
// `eye` (process_lines(), process_points()).
void emit_segment(const GeometryState& g, const Projected& pa, const Projected& pb, const double* attr_a, const double* attr_b,
                  std::uint32_t source, std::int64_t& counter, GeometryChunk& out);
void emit_point(const GeometryState& g, const Projected& p, const glm::dvec4& eye, const double* attr, std::uint32_t source,
                GeometryChunk& out);

// Polygon modes LINE and POINT (GL 1.5 §3.5.4) of a clipped, projected polygon of n vertices: its
// boundary edges as segments in order (one stipple count through them), or the vertices that
// start one as points; with their mode's polygon offset, the polygon's factor·m + units (m from
// its first fan triangle with an area, as a filled triangle's), added to every vertex's depth.
void polygon_outline(const GeometryState& g, PolygonMode mode, const ClipVertex* poly, const Projected* projected, int n,
                     std::uint32_t source, GeometryChunk& out) {
  Projected proj[kMaxPolygon];
  std::copy_n(projected, n, proj);
  const DepthOffset& o = mode == PolygonMode::Line ? g.offset_line : g.offset_point;
  for (int k = 1; o.enabled && k + 1 < n; ++k) {
    const std::int64_t area = cross(proj[0], proj[k], proj[k + 1]);
    if (area == 0) continue;
    const Projected& b = proj[area > 0 ? k : k + 1];
    const Projected& c = proj[area > 0 ? k + 1 : k];
    ScreenTriangle t;
    t.x = {proj[0].x, b.x, c.x};
    t.y = {proj[0].y, b.y, c.y};
    t.z = {proj[0].z, b.z, c.z};
    const EdgeSetup e0 = make_edge(t, 0), e1 = make_edge(t, 1), e2 = make_edge(t, 2);
    const DepthPlane plane = make_depth_plane(t.z, static_cast<double>(e0.c + e1.c + e2.c));
    const DepthPlane moved = offset_depth_plane(plane, o, static_cast<double>(e1.a), static_cast<double>(e2.a), static_cast<double>(e1.b),
                                                static_cast<double>(e2.b));
    for (int j = 0; j < n; ++j) proj[j].z += moved.z0 - plane.z0;
    break;
  }
  std::int64_t counter = 0;
  for (int k = 0; k < n; ++k) {
    if (!poly[k].edge) continue;
    if (mode == PolygonMode::Line) {
      const int j = (k + 1) % n;
      emit_segment(g, proj[k], proj[j], poly[k].attr.data(), poly[j].attr.data(), source, counter, out);
    } else {
      const double* e = poly[k].attr.data() + g.eye_slot;
      emit_point(g, proj[k], glm::dvec4(e[0], e[1], e[2], e[3]), poly[k].attr.data(), source, out);
    }
  }
}

// Clipping (the planes in `cut`), divide and snap, facing and culling, and the fan triangles of
// one triangle whose vertices are poly[0..2]; `spare` holds kMaxPolygon vertices.
void finish_triangle(const GeometryState& g, ClipVertex* poly, ClipVertex* spare, unsigned cut, std::uint32_t source,
                     GeometryChunk& out) {
  Projected proj[kMaxPolygon];
  if (cut == 0) {
    // The whole triangle is inside every plane: the code below for n = 3, straight through.
    if (!project(g, poly[0].pos, proj[0]) || !project(g, poly[1].pos, proj[1]) || !project(g, poly[2].pos, proj[2])) return;
    const std::int64_t area = cross(proj[0], proj[1], proj[2]);
    if (area == 0) return;
    const bool front = (area > 0) == g.front_ccw;
    if (g.cull == Cull::Both || (g.cull == Cull::Front && front) || (g.cull == Cull::Back && !front)) return;
    face_colours(g, front, poly, 3);
    if (const PolygonMode mode = g.polygon_mode[front ? 0 : 1]; mode != PolygonMode::Fill) return polygon_outline(g, mode, poly, proj, 3, source, out);
    if (area > 0) emit(g, proj, poly, 0, 1, 2, source, out);
    else emit(g, proj, poly, 0, 2, 1, source, out);
    return;
  }
  const int n_attr = g.clip_count;
  int n = 3;
  for (int p = 0; p < 6 + g.user_planes && n >= 3; ++p) {
    if (!(cut & (1u << p))) continue;
    n = clip_plane(g, p, poly, n, spare, n_attr);
    std::swap(poly, spare);
  }
  if (n < 3) return;
  bool ok = true;
  for (int k = 0; k < n && ok; ++k) ok = project(g, poly[k].pos, proj[k]);
  if (!ok) return;
  // Facing from the signed area of the whole (clipped) polygon in window coordinates
  // (§2.14.1), computed exactly on the snapped vertices; y is up, so > 0 is counter-clockwise.
  std::int64_t area = 0;
  for (int k = 1; k + 1 < n; ++k) area += cross(proj[0], proj[k], proj[k + 1]);
  if (area == 0) return;
  const bool front = (area > 0) == g.front_ccw;
  if (g.cull == Cull::Both || (g.cull == Cull::Front && front) || (g.cull == Cull::Back && !front)) return;
  face_colours(g, front, poly, n);
  if (const PolygonMode mode = g.polygon_mode[front ? 0 : 1]; mode != PolygonMode::Fill) return polygon_outline(g, mode, poly, proj, n, source, out);
  // Fan triangles, each made counter-clockwise. A piece whose snapped orientation disagrees
  // with the polygon's (a sliver that snapping turned over) or has no area is dropped.
  for (int k = 1; k + 1 < n; ++k) {
    const std::int64_t a = cross(proj[0], proj[k], proj[k + 1]);
    if (a == 0 || (a > 0) != (area > 0)) continue;
    if (a > 0) emit(g, proj, poly, 0, k, k + 1, source, out);
    else emit(g, proj, poly, 0, k + 1, k, source, out);
  }
}

// Flat shading: the provoking vertex of independent triangle i is vertex 3i (1-based), its last
// (GL 1.5 table 2.12); its colours apply to the whole triangle and every piece clipping makes
// of it.
void flat_colours(const GeometryState& g, ClipVertex* poly) {
  const AttributeLayout& L = g.layout;
  for (int k = 0; k < 2; ++k)
    for (const int slot : {L.primary, L.secondary, g.back_primary, g.back_secondary})
      if (slot >= 0) std::copy_n(poly[2].attr.data() + slot, 4, poly[k].attr.data() + slot);
}

// Bit p set when plane p of set_viewport() has clip position c outside, plane_distance() < 0,
// with the planes' zero coefficients left out: near (0, 0, 1, 1), far (0, 0, -1, 1), then
// (±sx, 0, 0, ·) and (0, ±sy, 0, ·). With c finite each left-out product is a zero, and adding
// a zero to a sum changes at most the sign of a zero result, which the comparison does not see:
// the same bits as the six plane_distance() tests.
// outside_mask() == 0: the same six tests as one condition (positions are finite here, so no
// distance is NaN and d >= 0 is !(d < 0)).
[[gnu::always_inline]] inline bool inside_all(const std::array<glm::dvec4, 6>& P, const glm::dvec4& c) {
  return (P[0].z * c.z + P[0].w * c.w >= 0.0) & (P[1].z * c.z + P[1].w * c.w >= 0.0) & (P[2].x * c.x + P[2].w * c.w >= 0.0) &
         (P[3].x * c.x + P[3].w * c.w >= 0.0) & (P[4].y * c.y + P[4].w * c.w >= 0.0) & (P[5].y * c.y + P[5].w * c.w >= 0.0);
}

[[gnu::always_inline]] inline unsigned outside_mask(const std::array<glm::dvec4, 6>& P, const glm::dvec4& c) {
  unsigned m = 0;
  m |= static_cast<unsigned>(P[0].z * c.z + P[0].w * c.w < 0.0) << 0;
  m |= static_cast<unsigned>(P[1].z * c.z + P[1].w * c.w < 0.0) << 1;
  m |= static_cast<unsigned>(P[2].x * c.x + P[2].w * c.w < 0.0) << 2;
  m |= static_cast<unsigned>(P[3].x * c.x + P[3].w * c.w < 0.0) << 3;
  m |= static_cast<unsigned>(P[4].y * c.y + P[4].w * c.w < 0.0) << 4;
  m |= static_cast<unsigned>(P[5].y * c.y + P[5].w * c.w < 0.0) << 5;
  return m;
}

}  // namespace

void set_viewport(GeometryState& g, int vx, int vy, int vw, int vh, double near, double far) {
  g.sx = vw / 2.0;
  g.sy = vh / 2.0;
  g.ox = vx + g.sx;
  g.oy = vy + g.sy;
  g.sz = (far - near) / 2.0;
  g.oz = (near + far) / 2.0;
  const double G = kGuardBand;
  // x_w >= -G  <=>  sx·x + (G + ox)·w >= 0 (for w > 0, which the near and far planes imply).
  g.planes = {glm::dvec4(0, 0, 1, 1),   glm::dvec4(0, 0, -1, 1),  glm::dvec4(g.sx, 0, 0, G + g.ox),
              glm::dvec4(-g.sx, 0, 0, G - g.ox), glm::dvec4(0, g.sy, 0, G + g.oy), glm::dvec4(0, -g.sy, 0, G - g.oy)};
}

RasterPosition raster_position(const DrawState& s, int fb_width, int fb_height, const glm::vec4& object) {
  RasterPosition r;
  const glm::dvec4 eye = glm::dmat4(s.modelview) * glm::dvec4(object);
  const glm::dvec4 clip = glm::dmat4(s.projection) * eye;
  r.distance = std::sqrt((eye.x * eye.x + eye.y * eye.y) + eye.z * eye.z);
  const LightingPlan lights(s.lighting, glm::dmat4(s.modelview));
  const glm::dvec3 n = lights.eye_normal(glm::dvec3(s.current_normal));
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    glm::dvec4 t(s.current_texcoord[u]);
    const bool gen = s.texgen[u].any();
    if (gen) generate_texcoords(s.texgen[u], glm::dvec4(object), eye, n, t);
    const bool identity = s.texture_matrix[u] == glm::mat4(1.0f);
    r.texcoord[u] = identity && !gen ? s.current_texcoord[u] : glm::vec4(identity ? t : glm::dmat4(s.texture_matrix[u]) * t);
  }
  if (s.lighting.enabled) {
    const LitColours c = lights.light(eye, n, glm::dvec4(s.current_color), 0);
    r.lit = true;
    r.color = glm::vec4(c.primary);
    r.secondary = glm::vec4(c.secondary);
  }
  r.valid = finite(clip) && clip.w > 0.0 && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w && std::abs(clip.z) <= clip.w;
  for (const ClipPlaneState& p : s.clip_planes)
    if (p.enabled && plane_distance(p.plane, eye) < 0.0) r.valid = false;
  if (!r.valid) return r;
  int vx = s.viewport.x, vy = s.viewport.y, vw = s.viewport.width, vh = s.viewport.height;
  if (vw == 0 && vh == 0) vx = 0, vy = 0, vw = fb_width, vh = fb_height;
  GeometryState g;
  set_viewport(g, vx, vy, std::max(vw, 1), std::max(vh, 1), std::clamp(s.depth.range_near, 0.0, 1.0), std::clamp(s.depth.range_far, 0.0, 1.0));
  const double iw = 1.0 / clip.w;
  r.window = {g.ox + g.sx * (clip.x * iw), g.oy + g.sy * (clip.y * iw), g.oz + g.sz * (clip.z * iw), clip.w};
  return r;
}

namespace {

// The pixel range [lo, hi] of an aliased point of width w at snapped window coordinate c
// (GL 1.5 §3.3): ⌊c⌋ and ⌊c + 1/2⌋ exactly, by arithmetic shifts of the fixed-point value.
void point_pixels(Fx24_8 c, int w, std::int64_t& lo, std::int64_t& hi) {
  if (w % 2 == 1) {
    const std::int64_t f = std::int64_t{c} >> kSubpixelBits;
    lo = f - (w - 1) / 2, hi = f + (w - 1) / 2;
  } else {
    const std::int64_t m = (std::int64_t{c} + kSubpixel / 2) >> kSubpixelBits;
    lo = m - w / 2, hi = m + w / 2 - 1;
  }
}

// The point stage: each point kept whole when its vertex lies in the clip volume (and inside
// every user plane), else discarded (§2.12); its square as two counter-clockwise triangles
// whose edges lie on pixel boundaries, every corner with the point's attributes, depth and 1/w.
void process_points(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, std::size_t first,
                    std::size_t last, GeometryChunk& out) {
  ClipVertex cv;
  glm::dvec4 eye;
  for (std::size_t i = first; i < last; ++i) {
    if (!fetch(g, v, indices[i], cv, &eye)) continue;
    const glm::dvec4& c = cv.pos;
    if (!(c.w > 0.0) || !(std::abs(c.x) <= c.w) || !(std::abs(c.y) <= c.w) || !(std::abs(c.z) <= c.w)) continue;
    bool inside = true;
    for (int p = 6; p < 6 + g.user_planes; ++p) inside = inside && distance(g, p, cv) >= 0.0;
    if (!inside) continue;
    // Divide, viewport, snap to the sub-pixel grid and depth as for a triangle's vertex.
    Projected pr;
    if (!project(g, c, pr)) continue;
    emit_point(g, pr, eye, cv.attr.data(), static_cast<std::uint32_t>(i), out);
  }
}

void emit_point(const GeometryState& g, const Projected& pr, const glm::dvec4& eye, const double* attr, std::uint32_t source,
                GeometryChunk& out) {
  const int n_attr = g.layout.count;
  const PointState& ps = g.point;
  double size = ps.size;
  if (ps.attenuation != std::array<float, 3>{1.0f, 0.0f, 0.0f}) {
    const double d = std::sqrt((eye.x * eye.x + eye.y * eye.y) + eye.z * eye.z);
    size = size * std::sqrt(1.0 / ((ps.attenuation[0] + ps.attenuation[1] * d) + ps.attenuation[2] * (d * d)));
  }
  // The clamps one after the other (min above max leaves max), then the implementation's
  // range, where a NaN size becomes 1.
  if (size < ps.min_size) size = ps.min_size;
  if (size > ps.max_size) size = ps.max_size;
  if (ps.smooth) {
    // A disc of the size in 1/16 pixel (raster/smooth.h) on the triangle c, c + (1, 0), c + (0, 1)
    // pixel, whose edges carry the centre to the coverage and whose planes are the point's values.
    const std::array<double, 3> zs{pr.z, pr.z, pr.z}, iws{1.0, 1.0, 1.0};
    const auto at = static_cast<std::uint32_t>(out.attrs.size());
    for (int k = 0; k < 3; ++k) out.attrs.insert(out.attrs.end(), attr, attr + n_attr);
    out.tris.emplace_back(std::array<Fx24_8, 3>{pr.x, static_cast<Fx24_8>(pr.x + kSubpixel), pr.x},
                          std::array<Fx24_8, 3>{pr.y, pr.y, static_cast<Fx24_8>(pr.y + kSubpixel)}, zs, iws,
                          source, at);
    out.tris.back().filled = false;
    out.tris.back().line = {LineKind::SmoothPoint, smooth_width16(size), 0, 0};
    return;
  }
  size = size >= 1.0 ? (size <= kMaxPointSize ? size : kMaxPointSize) : 1.0;
  const int w = static_cast<int>(std::floor(size + 0.5));
  std::int64_t x0, x1, y0, y1;
  point_pixels(pr.x, w, x0, x1);
  point_pixels(pr.y, w, y0, y1);
  const Fx24_8 X0 = static_cast<Fx24_8>(x0 * kSubpixel), X1 = static_cast<Fx24_8>((x1 + 1) * kSubpixel);
  const Fx24_8 Y0 = static_cast<Fx24_8>(y0 * kSubpixel), Y1 = static_cast<Fx24_8>((y1 + 1) * kSubpixel);
  const std::array<double, 3> zs{pr.z, pr.z, pr.z}, iws{1.0, 1.0, 1.0};
  const auto at = static_cast<std::uint32_t>(out.attrs.size());
  for (int k = 0; k < 3; ++k) out.attrs.insert(out.attrs.end(), attr, attr + n_attr);
  out.tris.emplace_back(std::array<Fx24_8, 3>{X0, X1, X1}, std::array<Fx24_8, 3>{Y0, Y0, Y1}, zs, iws, source, at);
  out.tris.back().filled = false;
  out.tris.emplace_back(std::array<Fx24_8, 3>{X0, X1, X0}, std::array<Fx24_8, 3>{Y0, Y1, Y1}, zs, iws, source, at);
  out.tris.back().filled = false;
}

// The rounded line width (halves up), clamped to [1, kMaxLineWidth]; NaN gives 1.
int line_width(float width) {
  const double w = std::floor(static_cast<double>(width) + 0.5);
  return w >= 1.0 ? (w <= kMaxLineWidth ? static_cast<int>(w) : kMaxLineWidth) : 1;
}

// Clips segment a-b against the plane whose distance `dist` gives (GL 1.5 §2.12): false when
// both ends are outside; an outside end moves to the crossing, computed from the inside end.
template <class Distance>
bool clip_segment(ClipVertex& a, ClipVertex& b, int n_attr, Distance dist) {
  const double da = dist(a), db = dist(b);
  if (da < 0.0 && db < 0.0) return false;
  ClipVertex r;
  if (da < 0.0) {
    intersect(b, a, db / (db - da), n_attr, r);
    a = r;
  } else if (db < 0.0) {
    intersect(a, b, da / (da - db), n_attr, r);
    b = r;
  }
  return true;
}

// The line stage: each segment clipped to the view volume (near, far, and −w <= x, y <= w: a
// line stops at the viewport's edge as GL clips it), the guard band and the user planes; its
// snapped ends rasterized by raster/lines.h; its fragments' major range split into the stipple's
// dashes, each a line triangle sharing the segment's attributes in the pool.
void process_lines(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, std::size_t first,
                   std::size_t last, GeometryChunk& out) {
  static const glm::dvec4 kViewVolume[4] = {{1, 0, 0, 1}, {-1, 0, 0, 1}, {0, 1, 0, 1}, {0, -1, 0, 1}};
  const AttributeLayout& L = g.layout;
  const bool strip = g.primitive == Primitive::LineStrip;
  std::int64_t counter = 0;  // the stipple's fragment count in the current strip
  ClipVertex a, b;
  for (std::size_t i = first; i < last; ++i) {
    std::uint32_t ia, ib;
    if (strip) {
      if (i > first && indices[i - 1] == kPrimitiveRestart) counter = 0;
      ia = indices[i], ib = indices[i + 1];
      if (ia == kPrimitiveRestart || ib == kPrimitiveRestart) continue;
    } else {
      counter = 0;
      ia = indices[2 * i], ib = indices[2 * i + 1];
    }
    if (!fetch(g, v, ia, a) || !fetch(g, v, ib, b)) continue;
    if (g.flat) {
      const ClipVertex& from = g.line.first_vertex_provokes ? a : b;
      ClipVertex& to = g.line.first_vertex_provokes ? b : a;
      for (const int slot : {L.primary, L.secondary})
        if (slot >= 0) std::copy_n(from.attr.data() + slot, 4, to.attr.data() + slot);
    }
    const int n_attr = g.clip_count;
    bool kept = clip_segment(a, b, n_attr, [&](const ClipVertex& c) { return distance(g, 0, c); }) &&
                clip_segment(a, b, n_attr, [&](const ClipVertex& c) { return distance(g, 1, c); });
    for (const glm::dvec4& p : kViewVolume)
      kept = kept && clip_segment(a, b, n_attr, [&](const ClipVertex& c) { return plane_distance(p, c.pos); });
    for (int p = 2; p < 6 + g.user_planes; ++p)
      kept = kept && clip_segment(a, b, n_attr, [&](const ClipVertex& c) { return distance(g, p, c); });
    Projected pa, pb;
    if (!kept || !project(g, a.pos, pa) || !project(g, b.pos, pb)) continue;
    emit_segment(g, pa, pb, a.attr.data(), b.attr.data(), static_cast<std::uint32_t>(i), counter, out);
  }
}

// An antialiased segment (raster/smooth.h): the line triangle a, b, a + (b − a) turned a quarter,
// whose planes give each fragment GL's t of its centre (GL 1.5 (3.6)) and whose edges 1 and 2
// are the rectangle's along and across functions; one per dash of unit pieces of the stipple,
// counted from a, ⌈length⌉ pieces per segment. A segment without length has no area.
void emit_smooth_segment(const GeometryState& g, const Projected& pa, const Projected& pb, const double* attr_a, const double* attr_b,
                         std::uint32_t source, std::int64_t& counter, GeometryChunk& out) {
  const AttributeLayout& L = g.layout;
  const std::int64_t dx = std::int64_t{pb.x} - pa.x, dy = std::int64_t{pb.y} - pa.y;
  if (dx == 0 && dy == 0) return;
  const std::int16_t w16 = smooth_width16(g.line.width);
  const std::int64_t n = smooth_pieces(dx * dx + dy * dy);
  // 1/w as for an aliased line (emit_segment()), over the rectangle's reach past the ends.
  const double max_iw = std::max(pa.inv_w, pb.inv_w);
  std::array<double, 3> iw{std::max(pa.inv_w / max_iw, 0x1p-960), std::max(pb.inv_w / max_iw, 0x1p-960), 0};
  const double fdx = static_cast<double>(dx), fdy = static_cast<double>(dy);
  const double length = std::sqrt(fdx * fdx + fdy * fdy) / kSubpixel;
  const double reach = (w16 / 32.0 + 2.0) / length, slope = iw[1] - iw[0];
  if (!(std::min(iw[0] - reach * slope, iw[1] + reach * slope) >= 0.0625 * std::min(iw[0], iw[1]))) iw = {1.0, 1.0, 1.0};
  iw[2] = iw[0];
  const auto at = static_cast<std::uint32_t>(out.attrs.size());
  for (const double* c : {attr_a, attr_b, attr_a}) out.attrs.insert(out.attrs.end(), c, c + L.count);
  const std::array<Fx24_8, 3> xs{pa.x, pb.x, static_cast<Fx24_8>(pa.x - dy)}, ys{pa.y, pb.y, static_cast<Fx24_8>(pa.y + dx)};
  const std::array<double, 3> zs{pa.z, pb.z, pa.z};
  const auto dash = [&](std::int64_t k0, std::int64_t k1) {
    out.tris.emplace_back(xs, ys, zs, iw, source, at);
    out.tris.back().filled = false;
    out.tris.back().line = {LineKind::SmoothLine, w16, static_cast<std::int32_t>(k0), static_cast<std::int32_t>(k1)};
  };
  const LineStipple& stipple = g.line.stipple;
  if (!stipple.enabled) {
    dash(0, n - 1);
  } else {
    for (std::int64_t j = 0; j < n;) {
      if (!stipple.keeps(counter + j)) {
        ++j;
        continue;
      }
      std::int64_t k = j;
      while (k + 1 < n && stipple.keeps(counter + k + 1)) ++k;
      dash(j, k);
      j = k + 1;
    }
  }
  counter += n;
}

void emit_segment(const GeometryState& g, const Projected& pa, const Projected& pb, const double* attr_a, const double* attr_b,
                  std::uint32_t source, std::int64_t& counter, GeometryChunk& out) {
  if (g.line.smooth) return emit_smooth_segment(g, pa, pb, attr_a, attr_b, source, counter, out);
  const AttributeLayout& L = g.layout;
  const int width = line_width(g.line.width);
  const LineStipple& stipple = g.line.stipple;
  const LineSegment seg{pa.x, pa.y, pb.x, pb.y};
  std::int64_t lo, hi;
  if (!line_extent(offset_segment(seg, width), lo, hi)) return;
  const bool x_major = seg.x_major();
  const bool a_low = x_major ? pa.x < pb.x : pa.y < pb.y;  // the fragments run from a's end
  const std::int64_t n = hi - lo + 1;

  // The attribute triangle: a, b and a third vertex with a's values, so that its planes are
  // constant along the line a -> c. Width 1: c is a moved by b − a turned a quarter
  // (counter-clockwise), and each fragment takes GL's t of its centre (GL 1.5 (3.6)). Wider, c
  // is a moved along the minor axis: a column (row) of replicated fragments shares one value,
  // (3.6)'s t of the segment's point in that column (row). Its 1/w normalised as a triangle's.
  // Its planes extrapolate to the pixels a little past the ends (within w/2 + 1 pixels along the
  // segment); where 1/w would fall below a sixteenth of its smaller end value there (a short
  // segment of very unequal w, whose extrapolated perspective division would approach 0), it is
  // interpolated without perspective.
  const Fx24_8 dx = pb.x - pa.x, dy = pb.y - pa.y;
  const double max_iw = std::max(pa.inv_w, pb.inv_w);
  std::array<double, 3> iw{std::max(pa.inv_w / max_iw, 0x1p-960), std::max(pb.inv_w / max_iw, 0x1p-960), 0};
  const double length = std::sqrt(static_cast<double>(dx) * dx + static_cast<double>(dy) * dy) / kSubpixel;
  const double reach = (width / 2.0 + 2.0) / length, slope = iw[1] - iw[0];
  if (!(std::min(iw[0] - reach * slope, iw[1] + reach * slope) >= 0.0625 * std::min(iw[0], iw[1]))) iw = {1.0, 1.0, 1.0};
  iw[2] = iw[0];
  const auto at = static_cast<std::uint32_t>(out.attrs.size());
  for (const double* c : {attr_a, attr_b, attr_a}) out.attrs.insert(out.attrs.end(), c, c + L.count);
  const Fx24_8 cx = width == 1 ? pa.x - dy : x_major ? pa.x : pa.x - dy, cy = width == 1 ? pa.y + dx : x_major ? pa.y + dx : pa.y;
  const std::array<Fx24_8, 3> xs{pa.x, pb.x, cx}, ys{pa.y, pb.y, cy};
  const std::array<double, 3> zs{pa.z, pb.z, pa.z};
  const auto dash = [&](std::int64_t m0, std::int64_t m1) {
    out.tris.emplace_back(xs, ys, zs, iw, source, at);
    out.tris.back().filled = false;
    out.tris.back().line = {x_major ? LineKind::XMajor : LineKind::YMajor, static_cast<std::int16_t>(width), static_cast<std::int32_t>(m0),
                            static_cast<std::int32_t>(m1)};
  };
  if (!stipple.enabled) {
    dash(lo, hi);
  } else {
    // Fragment j (from a's end) is number counter + j of the strip.
    for (std::int64_t j = 0; j < n;) {
      if (!stipple.keeps(counter + j)) {
        ++j;
        continue;
      }
      std::int64_t k = j;
      while (k + 1 < n && stipple.keeps(counter + k + 1)) ++k;
      if (a_low) dash(lo + j, lo + k);
      else dash(hi - k, hi - j);
      j = k + 1;
    }
  }
  counter += n;
}

// GL_POLYGON_SMOOTH: the filled triangles appended from `from` on are antialiased (the lines and
// points of polygon modes are smooth by their own state).
void mark_smooth_polygons(const GeometryState& g, GeometryChunk& out, std::size_t from) {
  if (!g.polygon_smooth) return;
  for (std::size_t i = from; i < out.tris.size(); ++i)
    if (out.tris[i].filled && out.tris[i].line.kind == LineKind::None) out.tris[i].line.kind = LineKind::SmoothPolygon;
}

void process_triangles_plain(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, std::size_t first,
                             std::size_t last, GeometryChunk& out) {
  if (g.primitive == Primitive::Points) return process_points(g, v, indices, first, last, out);
  if (g.primitive == Primitive::Lines || g.primitive == Primitive::LineStrip) return process_lines(g, v, indices, first, last, out);
  ClipVertex buf_a[kMaxPolygon], buf_b[kMaxPolygon];
  for (std::size_t tri = first; tri < last; ++tri) {
    ClipVertex* poly = buf_a;
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) ok = fetch(g, v, indices[3 * tri + k], poly[k]);
    if (!ok) continue;  // NaN or infinite position: the triangle is dropped
    for (int k = 0; k < 3; ++k) poly[k].edge = !g.edge_masks || ((g.edge_masks[tri] >> k) & 1) != 0;
    if (g.flat) flat_colours(g, poly);
    // Trivial accept and reject, then Sutherland-Hodgman over the planes that cut.
    bool rejected = false;
    unsigned cut = 0;
    for (int p = 0; p < 6 + g.user_planes; ++p) {
      int outside = 0;
      for (int k = 0; k < 3; ++k) outside += distance(g, p, poly[k]) < 0.0;
      if (outside == 3) rejected = true;
      if (outside > 0) cut |= 1u << p;
    }
    if (rejected) continue;
    finish_triangle(g, poly, buf_b, cut, static_cast<std::uint32_t>(tri), out);
  }
}

}  // namespace

void process_triangles_reference(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices,
                                 std::size_t first, std::size_t last, GeometryChunk& out) {
  const std::size_t from = out.tris.size();
  process_triangles_plain(g, v, indices, first, last, out);
  mark_smooth_polygons(g, out, from);
}

namespace {

// The post-transform vertex cache of the fast stage: an indexed mesh names most vertices several
// times (a vertex inside a closed grid, six), and a vertex's clip position and attributes depend
// on its index only, so fetch_fast() runs once per vertex while it stays cached. Direct-mapped on
// the index's low bits, which keeps the vertices of the last rows of a mesh stored in rows
// (kEntries covers two rows of up to 128 vertices). Its values are the ones fetch_fast()
// computed: the same bits.
struct VertexCache {
  static constexpr std::size_t kEntries = 256;
  std::uint64_t tag[kEntries];  // index + 1; 0 is an empty entry
  bool ok[kEntries];
  glm::dvec4 pos[kEntries];
  std::vector<double> attrs;  // kEntries × the layout's attribute count

  void reset(std::size_t n) {
    std::fill(std::begin(tag), std::end(tag), std::uint64_t{0});
    if (attrs.size() < kEntries * n) attrs.resize(kEntries * n);
  }
};

}  // namespace

namespace {

template <bool Lit>
void process_triangles_fast(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, std::size_t first,
                            std::size_t last, GeometryChunk& out) {
  const FastFetch fetcher(g, v);
  const auto fetch_fast = [&](const GeometryState& gs, const VertexArrays& vs, std::uint32_t i, glm::dvec4& p, double* attr) {
    return fetcher.fetch<Lit>(gs, vs, i, p, attr);
  };
  const AttributeLayout& L = g.layout;
  const std::size_t n = static_cast<std::size_t>(L.count);
  // Only a draw that names some vertex twice has anything to reuse: with a vertex per corner
  // (immediate mode, triangle soups) the cache would cost its stores for nothing.
  const bool cached = indices.size() > v.positions.size();
  thread_local VertexCache cache;
  if (cached) cache.reset(n);
  const auto fetch_cached = [&](std::uint32_t i, glm::dvec4& p, double* attr) {
    if (!cached) return fetch_fast(g, v, i, p, attr);
    const std::size_t e = i & (VertexCache::kEntries - 1);
    double* const c = cache.attrs.data() + e * n;
    if (cache.tag[e] == std::uint64_t{i} + 1) {
      p = cache.pos[e];
      std::copy_n(c, n, attr);
      return cache.ok[e];
    }
    const bool ok = fetch_fast(g, v, i, p, attr);
    cache.tag[e] = std::uint64_t{i} + 1;
    cache.ok[e] = ok;
    cache.pos[e] = p;
    std::copy_n(attr, n, c);
    return ok;
  };
  out.tris.reserve(out.tris.size() + (last - first));
  out.attrs.reserve(out.attrs.size() + 3 * n * (last - first));
  ClipVertex buf_a[kMaxPolygon], buf_b[kMaxPolygon];
  glm::dvec4 pos[3];
  for (std::size_t tri = first; tri < last; ++tri) {
    // The attributes go straight into the pool, where emit() would append them; a triangle
    // that is not emitted as it stands (dropped, or clipped: then from copies) is taken back out.
    const std::size_t at = out.attrs.size();
    out.attrs.resize(at + 3 * n);
    double* a = out.attrs.data() + at;
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) ok = fetch_cached(indices[3 * tri + k], pos[k], a + k * n);
    if (!ok) {
      out.attrs.resize(at);
      continue;
    }
    if (g.flat)
      for (std::size_t k = 0; k < 2; ++k) {
        for (int c = 0; c < 4; ++c) a[k * n + L.primary + c] = a[2 * n + L.primary + c];
        if (L.secondary >= 0)
          for (int c = 0; c < 4; ++c) a[k * n + L.secondary + c] = a[2 * n + L.secondary + c];
      }
    if (!(inside_all(g.planes, pos[0]) & inside_all(g.planes, pos[1]) & inside_all(g.planes, pos[2]))) {
      const unsigned m0 = outside_mask(g.planes, pos[0]), m1 = outside_mask(g.planes, pos[1]), m2 = outside_mask(g.planes, pos[2]);
      const bool rejected = (m0 & m1 & m2) != 0;  // all three outside one plane
      if (!rejected)
        for (int k = 0; k < 3; ++k) {
          buf_a[k].pos = pos[k];
          std::copy_n(a + k * n, n, buf_a[k].attr.data());
        }
      out.attrs.resize(at);
      if (!rejected) finish_triangle(g, buf_a, buf_b, m0 | m1 | m2, static_cast<std::uint32_t>(tri), out);
      continue;
    }
    // Inside every plane: finish_triangle()'s n = 3 case, with the attributes already in place.
    Projected proj[3];
    if (!project_fast(g, pos[0], proj[0]) || !project_fast(g, pos[1], proj[1]) || !project_fast(g, pos[2], proj[2])) {
      out.attrs.resize(at);
      continue;
    }
    const std::int64_t area = cross(proj[0], proj[1], proj[2]);
    const bool front = (area > 0) == g.front_ccw;
    if (area == 0 || g.cull == Cull::Both || (g.cull == Cull::Front && front) || (g.cull == Cull::Back && !front)) {
      out.attrs.resize(at);
      continue;
    }
    if (area < 0) {
      // emit(0, 2, 1): vertex 2's attributes before vertex 1's.
      std::swap(proj[1], proj[2]);
      std::swap_ranges(a + n, a + 2 * n, a + 2 * n);
    }
    emit_in_place(proj, static_cast<std::uint32_t>(tri), static_cast<std::uint32_t>(at), out);
  }
}

}  // namespace

void process_triangles(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, std::size_t first,
                       std::size_t last, GeometryChunk& out) {
  // Two-sided lighting and user clip planes carry attributes past the pool's stride: the plain
  // statement does those draws, and points, lines and polygon modes.
  if (g.back_primary >= 0 || g.eye_slot >= 0 || g.primitive != Primitive::Triangles || g.polygon_mode[0] != PolygonMode::Fill ||
      g.polygon_mode[1] != PolygonMode::Fill)
    return process_triangles_reference(g, v, indices, first, last, out);
  const std::size_t from = out.tris.size();
  bool lit = g.needs_normal;
  for (bool t : g.texgen_on) lit = lit || t;
  if (lit) process_triangles_fast<true>(g, v, indices, first, last, out);
  else process_triangles_fast<false>(g, v, indices, first, last, out);
  mark_smooth_polygons(g, out, from);
}


namespace {

// A clipped vertex as feedback reports it: window x, y, z without the snap, clip w.
FeedbackVertex feedback_vertex(const GeometryState& g, const ClipVertex& c) {
  const AttributeLayout& L = g.layout;
  FeedbackVertex f;
  const double iw = 1.0 / c.pos.w;
  f.window = {g.ox + g.sx * (c.pos.x * iw), g.oy + g.sy * (c.pos.y * iw), g.oz + g.sz * (c.pos.z * iw), c.pos.w};
  for (int k = 0; k < 4; ++k) f.color[k] = c.attr[static_cast<std::size_t>(L.primary + k)];
  if (L.texcoord[0] >= 0)
    for (int k = 0; k < 4; ++k) f.texcoord[k] = c.attr[static_cast<std::size_t>(L.texcoord[0] + k)];
  return f;
}

void feedback_record(FeedbackRecords& out, FeedbackToken token, const GeometryState& g, std::initializer_list<const ClipVertex*> vs) {
  out.records.push_back({token, static_cast<std::uint32_t>(vs.size())});
  for (const ClipVertex* c : vs) out.vertices.push_back(feedback_vertex(g, *c));
}

// One triangle (poly[0..2], fetched, flat-shaded, edge flags set): clipped, projected, culled and
// recorded by its face's polygon mode, as finish_triangle() would draw it.
void feedback_triangle(const GeometryState& g, ClipVertex* poly, ClipVertex* spare, FeedbackRecords& out) {
  int n = 3;
  for (int p = 0; p < 6 + g.user_planes && n >= 3; ++p) {
    n = clip_plane(g, p, poly, n, spare, g.clip_count);
    std::swap(poly, spare);
  }
  if (n < 3) return;
  Projected proj[kMaxPolygon];
  for (int k = 0; k < n; ++k)
    if (!project(g, poly[k].pos, proj[k])) return;
  std::int64_t area = 0;
  for (int k = 1; k + 1 < n; ++k) area += cross(proj[0], proj[k], proj[k + 1]);
  // A polygon without area is no fragment's, but GL's feedback reports it (Mesa too): as a front
  // face, unless culling is on, which drops it.
  if (area == 0 && g.cull != Cull::None) return;
  const bool front = area == 0 || (area > 0) == g.front_ccw;
  if (g.cull == Cull::Both || (g.cull == Cull::Front && front) || (g.cull == Cull::Back && !front)) return;
  face_colours(g, front, poly, n);
  const PolygonMode mode = g.polygon_mode[front ? 0 : 1];
  if (mode == PolygonMode::Fill) {
    out.records.push_back({FeedbackToken::Polygon, static_cast<std::uint32_t>(n)});
    for (int k = 0; k < n; ++k) out.vertices.push_back(feedback_vertex(g, poly[k]));
    return;
  }
  bool first = true;  // the outline's stipple count restarts with each polygon
  for (int k = 0; k < n; ++k) {
    if (!poly[k].edge) continue;
    if (mode == PolygonMode::Line) {
      feedback_record(out, first ? FeedbackToken::LineReset : FeedbackToken::Line, g, {&poly[k], &poly[(k + 1) % n]});
    } else {
      feedback_record(out, FeedbackToken::Point, g, {&poly[k]});
    }
    first = false;
  }
}

}  // namespace

void process_feedback(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, FeedbackRecords& out) {
  const AttributeLayout& L = g.layout;
  const int n_attr = g.clip_count;
  auto inside = [&](const ClipVertex& c) {
    for (int p = 0; p < 6 + g.user_planes; ++p)
      if (!(distance(g, p, c) >= 0.0)) return false;
    return c.pos.w > 0.0;
  };
  switch (g.primitive) {
    case Primitive::Points: {
      ClipVertex c;
      for (const std::uint32_t i : indices)
        if (fetch(g, v, i, c) && inside(c)) feedback_record(out, FeedbackToken::Point, g, {&c});
      return;
    }
    case Primitive::Lines:
    case Primitive::LineStrip: {
      const bool strip = g.primitive == Primitive::LineStrip;
      const std::size_t segments = strip ? (indices.size() >= 2 ? indices.size() - 1 : 0) : indices.size() / 2;
      bool reset = true;  // the stipple counter restarts with each strip and independent segment
      ClipVertex a, b;
      for (std::size_t i = 0; i < segments; ++i) {
        std::uint32_t ia, ib;
        if (strip) {
          if (i > 0 && indices[i - 1] == kPrimitiveRestart) reset = true;
          ia = indices[i], ib = indices[i + 1];
          if (ia == kPrimitiveRestart || ib == kPrimitiveRestart) continue;
        } else {
          reset = true;
          ia = indices[2 * i], ib = indices[2 * i + 1];
        }
        if (!fetch(g, v, ia, a) || !fetch(g, v, ib, b)) continue;
        if (g.flat) {
          const ClipVertex& from = g.line.first_vertex_provokes ? a : b;
          ClipVertex& to = g.line.first_vertex_provokes ? b : a;
          for (const int slot : {L.primary, L.secondary})
            if (slot >= 0) std::copy_n(from.attr.data() + slot, 4, to.attr.data() + slot);
        }
        bool kept = true;
        for (int p = 0; p < 6 + g.user_planes; ++p)
          kept = kept && clip_segment(a, b, n_attr, [&](const ClipVertex& c) { return distance(g, p, c); });
        if (!kept || !(a.pos.w > 0.0) || !(b.pos.w > 0.0)) continue;
        feedback_record(out, reset ? FeedbackToken::LineReset : FeedbackToken::Line, g, {&a, &b});
        reset = false;
      }
      return;
    }
    case Primitive::Triangles: {
      ClipVertex buf_a[kMaxPolygon], buf_b[kMaxPolygon];
      for (std::size_t tri = 0; tri < indices.size() / 3; ++tri) {
        bool ok = true;
        for (int k = 0; k < 3 && ok; ++k) ok = fetch(g, v, indices[3 * tri + k], buf_a[k]);
        if (!ok) continue;
        for (int k = 0; k < 3; ++k) buf_a[k].edge = !g.edge_masks || ((g.edge_masks[tri] >> k) & 1) != 0;
        if (g.flat) flat_colours(g, buf_a);
        feedback_triangle(g, buf_a, buf_b, out);
      }
      return;
    }
  }
}

}  // namespace ffr
