// scenes/tangent.cpp — per-vertex tangent frames: the article's per-axis method (errata fixed,
// docs/article.md §3) and Lengyel's per-triangle solve, handedness, Gram-Schmidt.
// In: Mesh positions, uvs, normals, indices. Out: Mesh tangents (xyz, w = ±1) and bitangents.
// Sums are kept in double so the result does not depend on the order of float additions more
// than necessary; the per-vertex finish is the same code for both methods.
#include "scenes/tangent.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <unordered_map>
#include <stdexcept>
#include <vector>

namespace ffr {

namespace {

using dvec3 = glm::dvec3;

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The article's method for one triangle, axis by axis. For axis a the three points
// (p.a, u, v) span a plane n.x da + n.y du + n.z dv = 0 with
// n = (dA1, du1, dv1) x (dA2, du2, dv2); on it da/du = -n.y / n.x and da/dv = -n.z / n.x, the
// a-components of T and B. n.x = du1 dv2 - dv1 du2 is the same for every axis, so a
// triangle is either degenerate on all three axes or on none.
bool article_triangle(const dvec3 p[3], const glm::dvec2 uv[3], dvec3& t, dvec3& b) {
  for (int a = 0; a < 3; ++a) {
    const dvec3 e1{p[1][a] - p[0][a], uv[1].x - uv[0].x, uv[1].y - uv[0].y};
    const dvec3 e2{p[2][a] - p[0][a], uv[2].x - uv[0].x, uv[2].y - uv[0].y};
    const dvec3 n = glm::cross(e1, e2);
    if (n.x == 0.0 || !std::isfinite(n.x)) return false;
    t[a] = -n.y / n.x;  // the article prints +y/x: erratum, the sign
    b[a] = -n.z / n.x;  // and for its third vertex y/x: erratum, it is z/x
  }
  return finite(t) && finite(b);
}

// Lengyel (2001): [dP1 dP2] = [T B] [[du1 du2] [dv1 dv2]], solved with the 2x2 inverse.
bool lengyel_triangle(const dvec3 p[3], const glm::dvec2 uv[3], dvec3& t, dvec3& b) {
  const dvec3 dp1 = p[1] - p[0], dp2 = p[2] - p[0];
  const glm::dvec2 d1 = uv[1] - uv[0], d2 = uv[2] - uv[0];
  const double det = d1.x * d2.y - d2.x * d1.y;
  if (det == 0.0 || !std::isfinite(det)) return false;
  const double r = 1.0 / det;
  t = (d2.y * dp1 - d1.y * dp2) * r;
  b = (d1.x * dp2 - d2.x * dp1) * r;
  return finite(t) && finite(b);
}

// Some unit vector perpendicular to n, for vertices whose sums say nothing.
dvec3 any_perpendicular(const dvec3& n) {
  const dvec3 a = std::abs(n.x) < 0.9 ? dvec3{1, 0, 0} : dvec3{0, 1, 0};
  return glm::normalize(a - n * glm::dot(n, a));
}

// Below this squared length a sum is treated as zero (it came from cancelling contributions,
// e.g. a vertex shared by a mirrored and an unmirrored triangle).
constexpr double kTinySquared = 1e-24;

std::uint32_t key_bits(float f) {
  if (f == 0.0f) return 0;  // -0 and +0 are the same place
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

using WeldKey = std::array<std::uint32_t, 6>;
struct WeldHash {
  std::size_t operator()(const WeldKey& k) const {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (std::uint32_t v : k) h = (h ^ v) * 0x100000001b3ull;
    return static_cast<std::size_t>(h);
  }
};

// See TangentOptions::weld_seams. The sums of a group are replaced by the group's sum, per
// handedness, when the members' tangent directions agree.
void weld_seams(const Mesh& mesh, std::vector<dvec3>& tsum, std::vector<dvec3>& bsum) {
  std::unordered_map<WeldKey, std::vector<std::uint32_t>, WeldHash> groups;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
    groups[{key_bits(p.x), key_bits(p.y), key_bits(p.z), key_bits(n.x), key_bits(n.y), key_bits(n.z)}].push_back(
        static_cast<std::uint32_t>(i));
  }
  for (auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    // Each member's handedness from its own sums, decided once; members without a usable sum
    // (all their triangles degenerate) take no part.
    std::vector<int> sign(members.size(), 0);
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::uint32_t i = members[k];
      if (glm::dot(tsum[i], tsum[i]) <= kTinySquared) continue;
      sign[k] = glm::dot(glm::cross(dvec3(mesh.normals[i]), tsum[i]), bsum[i]) < 0.0 ? -1 : 1;
    }
    for (int s : {1, -1}) {
      dvec3 t{0}, b{0}, unit_sum{0};
      std::size_t count = 0;
      for (std::size_t k = 0; k < members.size(); ++k) {
        if (sign[k] != s) continue;
        t += tsum[members[k]];
        b += bsum[members[k]];
        unit_sum += glm::normalize(tsum[members[k]]);
        ++count;
      }
      if (count < 2 || glm::length(unit_sum) < 0.9 * static_cast<double>(count)) continue;
      for (std::size_t k = 0; k < members.size(); ++k)
        if (sign[k] == s) tsum[members[k]] = t, bsum[members[k]] = b;
    }
  }
}

}  // namespace

TangentStats compute_tangents(Mesh& mesh, const TangentOptions& options) {
  const std::size_t n = mesh.positions.size();
  if (mesh.uvs.size() != n) throw std::invalid_argument("compute_tangents: the mesh needs one uv per vertex");
  if (mesh.normals.size() != n) throw std::invalid_argument("compute_tangents: the mesh needs one normal per vertex");
  if (mesh.indices.size() % 3 != 0) throw std::invalid_argument("compute_tangents: index count is not a multiple of 3");
  for (std::uint32_t i : mesh.indices)
    if (i >= n) throw std::invalid_argument("compute_tangents: index " + std::to_string(i) + " past the vertex count");

  TangentStats stats;
  std::vector<dvec3> tsum(n, dvec3{0}), bsum(n, dvec3{0});
  for (std::size_t k = 0; k < mesh.indices.size(); k += 3) {
    dvec3 p[3];
    glm::dvec2 uv[3];
    for (int c = 0; c < 3; ++c) {
      p[c] = dvec3(mesh.positions[mesh.indices[k + c]]);
      uv[c] = glm::dvec2(mesh.uvs[mesh.indices[k + c]]);
    }
    dvec3 t{0}, b{0};
    const bool ok = options.method == TangentMethod::Article ? article_triangle(p, uv, t, b) : lengyel_triangle(p, uv, t, b);
    if (!ok) {
      ++stats.degenerate_triangles;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      tsum[mesh.indices[k + c]] += t;
      bsum[mesh.indices[k + c]] += b;
    }
  }

  if (options.weld_seams) weld_seams(mesh, tsum, bsum);

  const bool orthogonalize = options.orthogonalize || options.method == TangentMethod::Lengyel;
  mesh.tangents.assign(n, glm::vec4{1, 0, 0, 1});
  mesh.bitangents.assign(n, glm::vec3{0, 1, 0});
  for (std::size_t i = 0; i < n; ++i) {
    dvec3 nn = dvec3(mesh.normals[i]);
    const double nlen = glm::length(nn);
    nn = nlen > 0.0 && std::isfinite(nlen) ? nn / nlen : dvec3{0, 0, 1};
    const dvec3 ts = tsum[i], bs = bsum[i];
    // Handedness from the sums: w = sign((T x B) . N) = sign((N x T) . B), +1 on a tie.
    const double w = glm::dot(glm::cross(nn, ts), bs) < 0.0 ? -1.0 : 1.0;

    if (!orthogonalize && glm::dot(ts, ts) > kTinySquared && glm::dot(bs, bs) > kTinySquared) {
      // The article: T and B normalised as summed; N stays the mesh's (the erratum: N = T x B
      // loses the handedness), w records it.
      const dvec3 t = glm::normalize(ts), b = glm::normalize(bs);
      mesh.tangents[i] = glm::vec4(glm::vec3(t), static_cast<float>(w));
      mesh.bitangents[i] = glm::vec3(b);
      continue;
    }
    // Gram-Schmidt: T' = normalize(T - N (N . T)), B = w (N x T').
    dvec3 t = ts - nn * glm::dot(nn, ts);
    double ww = w;
    if (glm::dot(t, t) <= kTinySquared * std::max(1.0, glm::dot(ts, ts))) {
      t = any_perpendicular(nn);
      ww = 1.0;
      ++stats.fallback_vertices;
    } else {
      t = glm::normalize(t);
    }
    mesh.tangents[i] = glm::vec4(glm::vec3(t), static_cast<float>(ww));
    mesh.bitangents[i] = glm::vec3(ww * glm::cross(nn, t));
  }
  return stats;
}

glm::vec3 to_tangent_space(const Mesh& mesh, std::size_t vertex, glm::vec3 v) {
  const glm::vec3 t = glm::vec3(mesh.tangents.at(vertex));
  return {glm::dot(v, t), glm::dot(v, mesh.bitangents.at(vertex)), glm::dot(v, mesh.normals.at(vertex))};
}

}  // namespace ffr
