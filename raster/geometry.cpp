// raster/geometry.cpp — vertex fetch and transform, Sutherland-Hodgman clipping against the near,
// far and guard-band planes, divide, viewport, snap, facing, culling, fan triangulation
// (GL 1.5 §2.11, §2.12, §2.14.1, §2.14.7, §2.14.8). All of it in double: clip coordinates of
// float inputs up to 3.4e38 and any float matrix cannot overflow, and a shared edge clips to
// the same vertex in both triangles (the intersection is always computed from the inside end).
#include "raster/geometry.h"

#include <algorithm>
#include <cmath>

#include "raster/draw.h"

namespace ffr {
namespace {

// Up to 3 + 6 vertices after six planes; room for more.
constexpr int kMaxPolygon = 16;

struct ClipVertex {
  glm::dvec4 pos;
  std::array<double, kMaxAttributes> attr;
};

bool finite(const glm::dvec4& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w); }
double clean(double v) { return std::isfinite(v) ? v : 0.0; }
double colour01(double v) { return v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; }  // NaN -> 0

double plane_distance(const glm::dvec4& p, const glm::dvec4& v) { return ((p.x * v.x + p.y * v.y) + p.z * v.z) + p.w * v.w; }

// Fetches vertex `i` and transforms it; false when its clip coordinates are not finite.
bool fetch(const GeometryState& g, const VertexArrays& v, std::uint32_t i, ClipVertex& out) {
  const glm::vec4 pf = v.positions[i];
  const glm::dvec4 obj(pf);
  const glm::dvec4 eye = g.modelview * obj;
  out.pos = g.projection * eye;
  if (!finite(out.pos) || !finite(eye)) return false;
  const AttributeLayout& L = g.layout;
  const glm::dvec4 c = v.colors.empty() ? g.color : glm::dvec4(v.colors[i]);
  for (int k = 0; k < 4; ++k) out.attr[L.primary + k] = colour01(c[k]);
  if (L.secondary >= 0) {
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
    if (!g.texture_identity[u]) t = g.texture_matrix[u] * t;
    for (int k = 0; k < 4; ++k) out.attr[L.texcoord[u] + k] = clean(t[k]);
  }
  return true;
}

// in + t·(out - in): the intersection of an edge with a plane, from its inside end.
void intersect(const ClipVertex& in, const ClipVertex& out, double t, int n_attr, ClipVertex& r) {
  r.pos = in.pos + t * (out.pos - in.pos);
  for (int k = 0; k < n_attr; ++k) r.attr[k] = in.attr[k] + t * (out.attr[k] - in.attr[k]);
}

// Clips polygon `in` (n vertices) against one plane into `out`; returns the new count.
int clip_plane(const glm::dvec4& plane, const ClipVertex* in, int n, ClipVertex* out, int n_attr) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    const double da = plane_distance(plane, a.pos), db = plane_distance(plane, b.pos);
    const bool ia = da >= 0.0, ib = db >= 0.0;
    if (ia) out[m++] = a;
    if (ia != ib && m < kMaxPolygon) {
      if (ia) intersect(a, b, da / (da - db), n_attr, out[m++]);
      else intersect(b, a, db / (db - da), n_attr, out[m++]);
    }
    if (m >= kMaxPolygon) break;
  }
  return m;
}

struct Projected {
  Fx24_8 x, y;
  double z, inv_w;
};

// Divide, viewport, depth range, snap. False for a vertex that cannot be projected (w <= 0 or
// a non-finite result: only a degenerate polygon through the eye point has one).
bool project(const GeometryState& g, const glm::dvec4& p, Projected& out) {
  if (!(p.w > 0.0)) return false;
  const double iw = 1.0 / p.w;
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
  for (int k = 0; k < 3; ++k) out.attrs.insert(out.attrs.end(), cv[idx[k]].attr.begin(), cv[idx[k]].attr.begin() + n_attr);
  out.tris.push_back(t);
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
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    const glm::dvec4 t(s.current_texcoord[u]);
    r.texcoord[u] = s.texture_matrix[u] == glm::mat4(1.0f) ? s.current_texcoord[u] : glm::vec4(glm::dmat4(s.texture_matrix[u]) * t);
  }
  r.valid = finite(clip) && clip.w > 0.0 && std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w && std::abs(clip.z) <= clip.w;
  if (!r.valid) return r;
  int vx = s.viewport.x, vy = s.viewport.y, vw = s.viewport.width, vh = s.viewport.height;
  if (vw == 0 && vh == 0) vx = 0, vy = 0, vw = fb_width, vh = fb_height;
  GeometryState g;
  set_viewport(g, vx, vy, std::max(vw, 1), std::max(vh, 1), std::clamp(s.depth.range_near, 0.0, 1.0), std::clamp(s.depth.range_far, 0.0, 1.0));
  const double iw = 1.0 / clip.w;
  r.window = {g.ox + g.sx * (clip.x * iw), g.oy + g.sy * (clip.y * iw), g.oz + g.sz * (clip.z * iw), clip.w};
  return r;
}

void process_triangles(const GeometryState& g, const VertexArrays& v, std::span<const std::uint32_t> indices, std::size_t first,
                       std::size_t last, GeometryChunk& out) {
  const AttributeLayout& L = g.layout;
  const int n_attr = L.count;
  ClipVertex buf_a[kMaxPolygon], buf_b[kMaxPolygon];
  Projected proj[kMaxPolygon];
  for (std::size_t tri = first; tri < last; ++tri) {
    ClipVertex* poly = buf_a;
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) ok = fetch(g, v, indices[3 * tri + k], poly[k]);
    if (!ok) continue;  // NaN or infinite position: the triangle is dropped
    if (g.flat) {
      // Flat shading: the provoking vertex of independent triangle i is vertex 3i (1-based),
      // its last (GL 1.5 table 2.12); its colours apply to the whole triangle and every piece
      // clipping makes of it.
      for (int k = 0; k < 2; ++k) {
        for (int c = 0; c < 4; ++c) poly[k].attr[L.primary + c] = poly[2].attr[L.primary + c];
        if (L.secondary >= 0)
          for (int c = 0; c < 4; ++c) poly[k].attr[L.secondary + c] = poly[2].attr[L.secondary + c];
      }
    }
    // Trivial accept and reject, then Sutherland-Hodgman over the planes that cut.
    int n = 3;
    bool rejected = false;
    unsigned cut = 0;
    for (int p = 0; p < 6; ++p) {
      int outside = 0;
      for (int k = 0; k < 3; ++k) outside += plane_distance(g.planes[p], poly[k].pos) < 0.0;
      if (outside == 3) rejected = true;
      if (outside > 0) cut |= 1u << p;
    }
    if (rejected) continue;
    ClipVertex* spare = buf_b;
    for (int p = 0; p < 6 && n >= 3; ++p) {
      if (!(cut & (1u << p))) continue;
      n = clip_plane(g.planes[p], poly, n, spare, n_attr);
      std::swap(poly, spare);
    }
    if (n < 3) continue;
    for (int k = 0; k < n && ok; ++k) ok = project(g, poly[k].pos, proj[k]);
    if (!ok) continue;
    // Facing from the signed area of the whole (clipped) polygon in window coordinates
    // (§2.14.1), computed exactly on the snapped vertices; y is up, so > 0 is counter-clockwise.
    std::int64_t area = 0;
    for (int k = 1; k + 1 < n; ++k) area += cross(proj[0], proj[k], proj[k + 1]);
    if (area == 0) continue;
    const bool front = (area > 0) == g.front_ccw;
    if (g.cull == Cull::Both || (g.cull == Cull::Front && front) || (g.cull == Cull::Back && !front)) continue;
    // Fan triangles, each made counter-clockwise. A piece whose snapped orientation disagrees
    // with the polygon's (a sliver that snapping turned over) or has no area is dropped.
    const auto source = static_cast<std::uint32_t>(tri);
    for (int k = 1; k + 1 < n; ++k) {
      const std::int64_t a = cross(proj[0], proj[k], proj[k + 1]);
      if (a == 0 || (a > 0) != (area > 0)) continue;
      if (a > 0) emit(g, proj, poly, 0, k, k + 1, source, out);
      else emit(g, proj, poly, 0, k + 1, k, source, out);
    }
  }
}

}  // namespace ffr
