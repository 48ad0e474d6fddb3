// scenes/tangent.h — per-vertex tangent frames (T, B, N) for bump mapping in tangent space
// (docs/article.md §3). In: a Mesh with positions, uvs, normals and indices. Out: its
// tangents (unit T, w = handedness) and bitangents (unit B); the normals stay as they are.
//
// Per triangle, with edges dP1 = p2 - p1, dP2 = p3 - p1 and (du1, dv1), (du2, dv2) in uv:
//   dP = du T + dv B  =>  T = (dv2 dP1 - dv1 dP2) / det,  B = (du1 dP2 - du2 dP1) / det,
//   det = du1 dv2 - du2 dv1.
// The article reaches the same numbers axis by axis (its per-axis plane normal n has n.x = det),
// Lengyel (2001) as one 2x2 solve; they differ in what is done with the sums afterwards.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "scenes/mesh.h"

namespace ffr {

enum class TangentMethod : std::uint8_t {
  // The article's per-axis method, errata fixed: for each axis a the plane through
  // (a, u, v) of the three vertices, n = (dA1, du1, dv1) x (dA2, du2, dv2), T.a += -n.y / n.x,
  // B.a += -n.z / n.x (the third vertex's B with z/x too), triangles with n.x == 0 skipped;
  // then T and B normalised per vertex.
  Article,
  // Lengyel's per-triangle solve, the sums Gram-Schmidt-orthogonalised against the normal.
  Lengyel,
};

struct TangentOptions {
  TangentMethod method = TangentMethod::Lengyel;
  // Gram-Schmidt T against N, then B = w (N x T). Always done for Lengyel; for Article, false
  // keeps the article's normalised B (not orthogonal to T or N in general).
  bool orthogonalize = true;
  // Vertices with the same position and normal (bit for bit, -0 = +0: the duplicated uv seams
  // of the built-ins and of OBJ files) pool their sums when their handedness agrees and their
  // tangents are coherent (|sum of unit T| >= 0.9 x count), so the frame is continuous across the
  // seam. The coherence test keeps a pole's copies (tangents fanned around it) apart.
  bool weld_seams = true;
  friend bool operator==(const TangentOptions&, const TangentOptions&) = default;
};

struct TangentStats {
  std::size_t degenerate_triangles = 0;  // det == 0 (or not finite): contributed nothing
  std::size_t fallback_vertices = 0;     // no usable sum: T chosen perpendicular to N, w = +1
};

// Handedness: w = +1 when (T x B) . N >= 0 (the uv mapping is not mirrored), else -1, so that a
// shader or the CPU can rebuild B = w (N x T). Mirrored halves must not share vertices (their sums
// would cancel); OBJ exporters and the built-ins duplicate such vertices.
// Throws std::invalid_argument when the mesh has no uvs or normals of the positions' size, or an
// index past the vertex count.
TangentStats compute_tangents(Mesh& mesh, const TangentOptions& options = {});

// A vector in tangent space at one vertex: (v.T, v.B, v.N) with the stored T (xyz), B and N, in
// the article's corrected order (docs/article.md §4: blue = along N). Needs compute_tangents first.
glm::vec3 to_tangent_space(const Mesh& mesh, std::size_t vertex, glm::vec3 v);

}  // namespace ffr
