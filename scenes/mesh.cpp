// scenes/mesh.cpp — the built-in shapes and the OBJ loader.
// In: shape parameters, or OBJ text. Out: Mesh (indexed triangles, CCW seen from outside).
// Every parametric shape is a (u, v) grid whose frame (dP/du, dP/dv, N) is right-handed, so a cell
// (i,j) (i+1,j) (i+1,j+1) (i,j+1), counter-clockwise in uv, is counter-clockwise from outside.
#include "scenes/mesh.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include <tiny_obj_loader.h>

#include "scenes/error.h"
#include "scenes/input_file.h"

namespace ffr {

namespace {

// Appends the two triangles of the grid cell whose lower-left vertex is a, with row stride w.
void add_cell(std::vector<std::uint32_t>& idx, std::uint32_t a, std::uint32_t stride) {
  const std::uint32_t b = a + 1, c = a + stride + 1, d = a + stride;
  idx.insert(idx.end(), {a, b, c, a, c, d});
}

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

}  // namespace

Mesh make_quad() {
  Mesh m;
  m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  m.normals.assign(4, {0, 0, 1});
  m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

Mesh make_plane(int segments_x, int segments_y, float width, float height) {
  if (segments_x < 1 || segments_y < 1 || segments_x > kMaxMeshSegments || segments_y > kMaxMeshSegments)
    throw std::invalid_argument("make_plane: segments must be 1..4096");
  Mesh m;
  for (int j = 0; j <= segments_y; ++j) {
    const float v = static_cast<float>(j) / static_cast<float>(segments_y);
    for (int i = 0; i <= segments_x; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(segments_x);
      m.positions.push_back({(u - 0.5f) * width, (v - 0.5f) * height, 0.0f});
      m.normals.push_back({0, 0, 1});
      m.uvs.push_back({u, v});
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments_x + 1);
  for (int j = 0; j < segments_y; ++j)
    for (int i = 0; i < segments_x; ++i) add_cell(m.indices, static_cast<std::uint32_t>(j) * stride + i, stride);
  return m;
}

Mesh make_cube(float size) {
  struct Face {
    glm::vec3 n, t, b;
  };
  // T x B = N for every face (see mesh.h), so uv-CCW corners are CCW from outside.
  static constexpr Face faces[6] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  static constexpr glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const float h = 0.5f * size;
  Mesh m;
  for (const Face& f : faces) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (glm::vec2 uv : corners) {
      m.positions.push_back(h * (f.n + (2.0f * uv.x - 1.0f) * f.t + (2.0f * uv.y - 1.0f) * f.b));
      m.normals.push_back(f.n);
      m.uvs.push_back(uv);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

Mesh make_sphere(float radius, int segments, int rings) {
  if (segments < 3 || rings < 2 || segments > kMaxMeshSegments || rings > kMaxMeshSegments)
    throw std::invalid_argument("make_sphere: needs 3..4096 segments and 2..4096 rings");
  Mesh m;
  // Row j runs from the south pole (j = 0, v = 0) to the north pole (j = rings, v = 1), so that
  // rows, like v, increase upwards and the grid cells are CCW from outside.
  for (int j = 0; j <= rings; ++j) {
    const float v = static_cast<float>(j) / static_cast<float>(rings);
    const float theta = (1.0f - v) * std::numbers::pi_v<float>;
    // Exact poles: sin(pi) in float is not 0.
    const float st = (j == 0 || j == rings) ? 0.0f : std::sin(theta);
    const float ct = j == 0 ? -1.0f : j == rings ? 1.0f : std::cos(theta);
    for (int i = 0; i <= segments; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(segments);
      const float phi = u * kTwoPi;
      // The seam's two copies get the same position bit for bit.
      const float sp = (i == segments) ? 0.0f : std::sin(phi);
      const float cp = (i == segments) ? 1.0f : std::cos(phi);
      const glm::vec3 n{st * sp, ct, st * cp};
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
      m.uvs.push_back({u, v});
    }
  }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < segments; ++i) {
      const std::uint32_t a = static_cast<std::uint32_t>(j) * stride + i, b = a + 1, c = a + stride + 1, d = a + stride;
      // Bottom row: a and b are both the south pole, so only (a, c, d) has an area.
      if (j == 0)
        m.indices.insert(m.indices.end(), {a, c, d});
      else if (j == rings - 1)  // top row: c and d are the north pole
        m.indices.insert(m.indices.end(), {a, b, c});
      else
        m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  }
  return m;
}

Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments) {
  if (!(minor_radius > 0.0f) || !(major_radius > minor_radius) || major_segments < 3 || minor_segments < 3 ||
      major_segments > kMaxMeshSegments || minor_segments > kMaxMeshSegments)
    throw std::invalid_argument("make_torus: needs major > minor > 0 and 3..4096 segments");
  Mesh m;
  for (int j = 0; j <= minor_segments; ++j) {
    const float v = static_cast<float>(j) / static_cast<float>(minor_segments);
    const float psi = v * kTwoPi;
    const float ss = (j == minor_segments) ? 0.0f : std::sin(psi);
    const float cs = (j == minor_segments) ? 1.0f : std::cos(psi);
    for (int i = 0; i <= major_segments; ++i) {
      const float u = static_cast<float>(i) / static_cast<float>(major_segments);
      const float phi = u * kTwoPi;
      const float sp = (i == major_segments) ? 0.0f : std::sin(phi);
      const float cp = (i == major_segments) ? 1.0f : std::cos(phi);
      const float ring = major_radius + minor_radius * cs;
      m.positions.push_back({ring * cp, ring * sp, minor_radius * ss});
      m.normals.push_back({cs * cp, cs * sp, ss});
      m.uvs.push_back({u, v});
    }
  }
  const auto stride = static_cast<std::uint32_t>(major_segments + 1);
  for (int j = 0; j < minor_segments; ++j)
    for (int i = 0; i < major_segments; ++i) add_cell(m.indices, static_cast<std::uint32_t>(j) * stride + i, stride);
  return m;
}

// ---------------------------------------------------------------------------------------------
// OBJ. tinyobjloader parses and triangulates, but it only warns about out-of-range indices
// (and then silently drops or mis-reads faces), accepts "nan", and reports the last line for
// some errors. So a first pass over the text validates every v/vt/vn/f line with its line number
// and counts what will be allocated; only valid text reaches tinyobjloader.
namespace {

struct ObjCounts {
  std::uint64_t v = 0, vt = 0, vn = 0, corners = 0, triangles = 0;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

// A finite decimal number (what strtod accepts, minus nan/inf and hex); tinyobjloader reads
// these same tokens.
bool parse_finite(std::string_view tok, double& out) {
  if (tok.empty() || tok.size() > 64) return false;
  for (char c : tok)
    if (!((c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E')) return false;
  std::string s(tok);
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

// One index of a face corner: positive 1-based, or negative relative to the records so far.
// Returns the 0-based index or -1 with why set.
std::int64_t resolve_index(std::string_view tok, std::uint64_t defined_so_far, std::uint64_t total, const char* what,
                           const char* records, std::string& why) {
  if (tok.empty() || tok.size() > 18) {
    why = std::string("malformed ") + what + " index '" + std::string(tok) + "'";
    return -1;
  }
  std::size_t k = 0;
  bool neg = false;
  if (tok[0] == '-' || tok[0] == '+') neg = tok[0] == '-', k = 1;
  if (k == tok.size()) {
    why = std::string("malformed ") + what + " index '" + std::string(tok) + "'";
    return -1;
  }
  std::int64_t n = 0;
  for (; k < tok.size(); ++k) {
    if (tok[k] < '0' || tok[k] > '9') {
      why = std::string("malformed ") + what + " index '" + std::string(tok) + "'";
      return -1;
    }
    n = n * 10 + (tok[k] - '0');
  }
  if (n == 0) {
    why = std::string(what) + " index 0 is not valid (OBJ indices start at 1)";
    return -1;
  }
  std::int64_t idx = neg ? static_cast<std::int64_t>(defined_so_far) - n : n - 1;
  // tinyobjloader resolves positive indices against the whole file, negative ones against the
  // records read so far; int is its index type.
  if (idx < 0 || static_cast<std::uint64_t>(idx) >= (neg ? defined_so_far : total) || idx > std::numeric_limits<int>::max()) {
    why = std::string(what) + " index " + std::string(tok) + " is out of range (" + std::to_string(neg ? defined_so_far : total) +
          " " + records + (neg ? " defined before this line)" : " in the file)");
    return -1;
  }
  return idx;
}

template <typename Fn>
void for_each_line(const std::string& text, Fn&& fn) {
  std::size_t line_no = 1, pos = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    fn(std::string_view(text).substr(pos, nl - pos), line_no);
    pos = nl + 1;
    ++line_no;
  }
}

ObjCounts validate_obj(const std::string& text, const std::string& name, const MeshLimits& limits) {
  if (text.find('\0') != std::string::npos) throw SceneError(name, "", "contains a NUL byte; not an OBJ text file");
  ObjCounts totals;
  // Pass 1: the record counts (positive indices may refer forward) and the numbers.
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    auto tok = split_tokens(line);
    if (tok.empty() || tok[0][0] == '#') return;
    const std::string where = "line " + std::to_string(line_no);
    std::size_t need = 0, max_n = 0;
    std::uint64_t* count = nullptr;
    if (tok[0] == "v") need = 3, max_n = 7, count = &totals.v;  // x y z [w] or x y z r g b
    else if (tok[0] == "vn") need = 3, max_n = 3, count = &totals.vn;
    else if (tok[0] == "vt") need = 1, max_n = 3, count = &totals.vt;
    else return;
    if (tok.size() - 1 < need || tok.size() - 1 > max_n)
      throw SceneError(name, where, "'" + std::string(tok[0]) + "' needs " + std::to_string(need) + " to " +
                                        std::to_string(max_n) + " numbers, got " + std::to_string(tok.size() - 1));
    for (std::size_t k = 1; k < tok.size(); ++k) {
      double d;
      if (!parse_finite(tok[k], d))
        throw SceneError(name, where, "'" + std::string(tok[k]) + "' is not a finite number");
      if (std::abs(d) > std::numeric_limits<float>::max())
        throw SceneError(name, where, "'" + std::string(tok[k]) + "' does not fit a float");
    }
    if (++*count > limits.max_vertices)
      throw SceneError(name, where, "more than " + std::to_string(limits.max_vertices) + " '" + std::string(tok[0]) + "' records (the limit)");
  });
  // Pass 2: the faces, against the totals and the running counts.
  ObjCounts so_far;
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    auto tok = split_tokens(line);
    if (tok.empty() || tok[0][0] == '#') return;
    const std::string where = "line " + std::to_string(line_no);
    if (tok[0] == "v") ++so_far.v;
    else if (tok[0] == "vt") ++so_far.vt;
    else if (tok[0] == "vn") ++so_far.vn;
    if (tok[0] != "f") return;
    if (tok.size() < 4) throw SceneError(name, where, "a face needs at least 3 vertices, got " + std::to_string(tok.size() - 1));
    int shape = -1;  // which of v, v/vt, v//vn, v/vt/vn all corners use
    for (std::size_t k = 1; k < tok.size(); ++k) {
      std::string_view c = tok[k];
      std::size_t s1 = c.find('/');
      std::string_view pv = c.substr(0, s1), pt, pn;
      if (s1 != std::string_view::npos) {
        std::size_t s2 = c.find('/', s1 + 1);
        pt = c.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos : s2 - s1 - 1);
        if (s2 != std::string_view::npos) {
          pn = c.substr(s2 + 1);
          if (pn.empty() || pn.find('/') != std::string_view::npos)
            throw SceneError(name, where, "malformed face corner '" + std::string(c) + "'");
        }
      }
      std::string why;
      if (resolve_index(pv, so_far.v, totals.v, "vertex", "vertices", why) < 0) throw SceneError(name, where, why);
      if (!pt.empty() && resolve_index(pt, so_far.vt, totals.vt, "texcoord", "texcoords", why) < 0) throw SceneError(name, where, why);
      if (!pn.empty() && resolve_index(pn, so_far.vn, totals.vn, "normal", "normals", why) < 0) throw SceneError(name, where, why);
      const int this_shape = (pt.empty() ? 0 : 1) | (pn.empty() ? 0 : 2);
      if (shape >= 0 && shape != this_shape)
        throw SceneError(name, where, "face corners mix forms (v, v/vt, v//vn, v/vt/vn): '" + std::string(c) + "'");
      shape = this_shape;
    }
    totals.corners += tok.size() - 1;
    totals.triangles += tok.size() - 3;
    if (3 * totals.triangles > limits.max_indices)
      throw SceneError(name, where, "more than " + std::to_string(limits.max_indices / 3) + " triangles (the limit)");
  });
  return totals;
}

struct CornerKey {
  int v, vt, vn;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    std::uint64_t h = static_cast<std::uint32_t>(k.v);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.vt);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.vn);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

Mesh parse_obj(const std::string& text, const std::string& name, const MeshLimits& limits) {
  const ObjCounts counts = validate_obj(text, name, limits);
  if (counts.triangles == 0) throw SceneError(name, "", "has no faces ('f' lines)");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(text, std::string(), config)) {
    std::string err = reader.Error();
    while (!err.empty() && (err.back() == '\n' || err.back() == '.')) err.pop_back();
    throw SceneError(name, "", "cannot parse OBJ: " + err);
  }
  const tinyobj::attrib_t& at = reader.GetAttrib();
  const std::size_t nv = at.vertices.size() / 3, nt = at.texcoords.size() / 2, nn = at.normals.size() / 3;

  Mesh m;
  std::unordered_map<CornerKey, std::uint32_t, CornerHash> lookup;
  std::vector<int> position_of;  // OBJ position index per mesh vertex
  std::vector<bool> needs_normal;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& idx = shape.mesh.indices;
    for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
      std::uint32_t tri[3];
      for (int c = 0; c < 3; ++c) {
        const tinyobj::index_t& i = idx[k + c];
        // validate_obj proved every index in range; this re-check keeps a disagreement between
        // the two parsers from becoming an out-of-bounds read.
        if (i.vertex_index < 0 || static_cast<std::size_t>(i.vertex_index) >= nv ||
            (i.texcoord_index >= 0 && static_cast<std::size_t>(i.texcoord_index) >= nt) ||
            (i.normal_index >= 0 && static_cast<std::size_t>(i.normal_index) >= nn))
          throw SceneError(name, "", "face index out of range after parsing");
        const CornerKey key{i.vertex_index, i.texcoord_index < 0 ? -1 : i.texcoord_index,
                            i.normal_index < 0 ? -1 : i.normal_index};
        auto [it, inserted] = lookup.try_emplace(key, static_cast<std::uint32_t>(m.positions.size()));
        if (inserted) {
          const auto v = static_cast<std::size_t>(key.v);
          m.positions.push_back({at.vertices[3 * v], at.vertices[3 * v + 1], at.vertices[3 * v + 2]});
          if (key.vt >= 0) {
            const auto t = static_cast<std::size_t>(key.vt);
            m.uvs.push_back({at.texcoords[2 * t], at.texcoords[2 * t + 1]});
          } else {
            m.uvs.push_back({0, 0});
          }
          glm::vec3 n{0, 0, 0};
          if (key.vn >= 0) {
            const auto q = static_cast<std::size_t>(key.vn);
            n = {at.normals[3 * q], at.normals[3 * q + 1], at.normals[3 * q + 2]};
            const float len = glm::length(n);
            n = len > 0.0f && std::isfinite(len) ? n / len : glm::vec3{0, 0, 0};
          }
          m.normals.push_back(n);
          // A given normal of length 0 is as good as none.
          needs_normal.push_back(n == glm::vec3{0, 0, 0});
          position_of.push_back(key.v);
        }
        tri[c] = it->second;
      }
      m.indices.insert(m.indices.end(), {tri[0], tri[1], tri[2]});
    }
  }
  if (m.indices.empty()) throw SceneError(name, "", "has no triangles after triangulation");

  // Smooth normals for the vertices without one: around each OBJ position, the unit face normals
  // weighted by the triangle's angle at that corner (Thuermer and Wuethrich 1998), then
  // normalised. Angle weights do not depend on how a polygon was split into triangles.
  bool any = false;
  for (bool b : needs_normal) any = any || b;
  if (any) {
    std::vector<glm::dvec3> acc(nv, glm::dvec3{0});
    for (std::size_t k = 0; k < m.indices.size(); k += 3) {
      const glm::dvec3 p[3] = {glm::dvec3(m.positions[m.indices[k]]), glm::dvec3(m.positions[m.indices[k + 1]]),
                               glm::dvec3(m.positions[m.indices[k + 2]])};
      const glm::dvec3 fn = glm::cross(p[1] - p[0], p[2] - p[0]);
      const double len = glm::length(fn);
      if (!(len > 0.0) || !std::isfinite(len)) continue;  // zero area: no direction
      for (int c = 0; c < 3; ++c) {
        const glm::dvec3 e1 = p[(c + 1) % 3] - p[c], e2 = p[(c + 2) % 3] - p[c];
        const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
        acc[static_cast<std::size_t>(position_of[m.indices[k + c]])] += fn * (angle / len);
      }
    }
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      if (!needs_normal[i]) continue;
      const glm::dvec3 s = acc[static_cast<std::size_t>(position_of[i])];
      const double len = glm::length(s);
      // An isolated or zero-area vertex has no defined normal; +z keeps it unit length.
      m.normals[i] = len > 0.0 && std::isfinite(len) ? glm::vec3(s / len) : glm::vec3{0, 0, 1};
    }
  }
  return m;
}

std::uint64_t check_obj_text(const std::string& text, const std::string& name, const MeshLimits& limits) {
  return validate_obj(text, name, limits).triangles;
}

Mesh load_obj(const std::string& path, const MeshLimits& limits) {
  const std::string text =
      read_input_file(path, "an OBJ file", FileKind::Regular, limits.max_file_bytes, "raise it with --limit obj_bytes=N");
  return parse_obj(text, path, limits);
}

VertexArrays mesh_vertex_arrays(const Mesh& mesh, int uv_units) {
  if (uv_units < 0 || uv_units > kMaxTextureUnits) throw std::invalid_argument("mesh_vertex_arrays: uv_units out of range");
  VertexArrays va;
  va.positions.reserve(mesh.positions.size());
  for (const glm::vec3& p : mesh.positions) va.positions.push_back({p, 1.0f});
  va.normals = mesh.normals;
  for (int u = 0; u < uv_units; ++u) {
    auto& tc = va.texcoords[static_cast<std::size_t>(u)];
    tc.reserve(mesh.uvs.size());
    for (const glm::vec2& t : mesh.uvs) tc.push_back({t, 0.0f, 1.0f});
  }
  return va;
}

}  // namespace ffr
