// raster/select.cpp — the clipped depth range of a draw's primitives (raster/select.h).
#include "raster/select.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace ffr {

namespace {

struct Vertex {
  glm::dvec4 clip, eye;
};

// Keeps the part of the polygon (or, with closed false, the segment or point) where d(v) >= 0.
void clip(std::vector<Vertex>& poly, bool closed, const auto& d) {
  if (poly.empty()) return;
  if (poly.size() == 1) {
    if (!(d(poly[0]) >= 0.0)) poly.clear();
    return;
  }
  std::vector<Vertex> out;
  const std::size_t n = poly.size(), edges = closed ? n : n - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    const Vertex& a = poly[i];
    const Vertex& b = poly[(i + 1) % n];
    const double da = d(a), db = d(b);
    if (da >= 0.0 && (i == 0 || closed)) out.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) {
      const double t = da / (da - db);
      out.push_back({a.clip + t * (b.clip - a.clip), a.eye + t * (b.eye - a.eye)});
    }
    if (!closed && db >= 0.0) out.push_back(b);
  }
  if (!closed && out.size() > 2) out.erase(out.begin() + 1, out.end() - 1);  // a segment keeps its ends
  poly = std::move(out);
}

}  // namespace

SelectionDepths selection_depths(const VertexArrays& v, std::span<const std::uint32_t> indices, const DrawState& s) {
  const glm::dmat4 mv(s.modelview), proj(s.projection);
  const double n = std::clamp(s.depth.range_near, 0.0, 1.0), f = std::clamp(s.depth.range_far, 0.0, 1.0);
  const double vw = s.viewport.width > 0 ? s.viewport.width : 1, vh = s.viewport.height > 0 ? s.viewport.height : 1;
  SelectionDepths r;
  auto vertex = [&](std::uint32_t i) {
    if (i >= v.positions.size()) throw std::invalid_argument("selection: index " + std::to_string(i) + " beyond the vertices");
    const glm::dvec4 eye = mv * glm::dvec4(v.positions[i]);
    return Vertex{proj * eye, eye};
  };
  auto finite = [](const glm::dvec4& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z) && std::isfinite(a.w); };
  auto primitive = [&](std::vector<Vertex> p, bool polygon) {
    // The draw drops a primitive with a non-finite vertex before clipping, and one whose clipped
    // vertices do not all have w > 0 after it: neither can be a hit.
    for (const Vertex& x : p)
      if (!finite(x.clip) || !finite(x.eye)) return;
    for (int axis = 0; axis < 3; ++axis) {
      clip(p, polygon, [&](const Vertex& x) { return x.clip.w - x.clip[axis]; });
      clip(p, polygon, [&](const Vertex& x) { return x.clip.w + x.clip[axis]; });
    }
    for (const ClipPlaneState& cp : s.clip_planes)
      if (cp.enabled) clip(p, polygon, [&](const Vertex& x) { return glm::dot(glm::dvec4(cp.plane), x.eye); });
    if (p.empty() || (polygon && p.size() < 3)) return;
    for (const Vertex& x : p)
      if (!(x.clip.w > 0.0)) return;
    if (polygon && s.cull.enabled) {
      // The clipped polygon's window area (the viewport's scale keeps its sign).
      double area = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::dvec4& a = p[i].clip;
        const glm::dvec4& b = p[(i + 1) % p.size()].clip;
        area += (a.x / a.w * vw) * (b.y / b.w * vh) - (b.x / b.w * vw) * (a.y / a.w * vh);
      }
      const bool front = (area > 0) == (s.cull.front == FrontFace::Ccw);
      if (s.cull.mode == CullFace::FrontAndBack || (s.cull.mode == CullFace::Front) == front) return;
    }
    for (const Vertex& x : p) {
      const double zw = (x.clip.z / x.clip.w) * (f - n) / 2 + (n + f) / 2;
      if (!(zw == zw)) continue;
      const double z = std::clamp(zw, std::min(n, f), std::max(n, f));
      r.hit = true;
      r.min = std::min(r.min, z);
      r.max = std::max(r.max, z);
    }
  };
  switch (s.primitive) {
    case Primitive::Points:
      for (const std::uint32_t i : indices) primitive({vertex(i)}, false);
      break;
    case Primitive::Lines:
      for (std::size_t k = 0; k + 1 < indices.size(); k += 2) primitive({vertex(indices[k]), vertex(indices[k + 1])}, false);
      break;
    case Primitive::LineStrip:
      for (std::size_t k = 0; k + 1 < indices.size(); ++k)
        if (indices[k] != kPrimitiveRestart && indices[k + 1] != kPrimitiveRestart)
          primitive({vertex(indices[k]), vertex(indices[k + 1])}, false);
      break;
    case Primitive::Triangles:
      for (std::size_t k = 0; k + 2 < indices.size(); k += 3)
        primitive({vertex(indices[k]), vertex(indices[k + 1]), vertex(indices[k + 2])}, true);
      break;
  }
  return r;
}

}  // namespace ffr
