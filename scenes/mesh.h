// scenes/mesh.h — triangle meshes: the built-in shapes and Wavefront OBJ files.
// In: shape parameters, or an OBJ file (read through tinyobjloader, polygons triangulated).
// Out: Mesh, an indexed triangle list with counter-clockwise front faces (GL 1.5 §2.14.1 with
// FrontFace CCW), unit normals and texture coordinates; tangent frames are filled by
// scenes/tangent.h. mesh_vertex_arrays() feeds raster/draw.h's VertexArrays.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "raster/draw.h"

namespace ffr {

// The most segments (and rings) along one direction of a parametric built-in shape; more throws
// std::invalid_argument (the scene loader refuses it first, at the parameter's JSON pointer).
inline constexpr int kMaxMeshSegments = 4096;

struct Mesh {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> tangents;    // xyz unit tangent (direction of increasing u), w = ±1 handedness
  std::vector<glm::vec3> bitangents;  // unit, direction of increasing v
  std::vector<std::uint32_t> indices;  // three per triangle, CCW seen from the front (outside)

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Clip-space quad: corners (-1,-1), (1,-1), (1,1), (-1,1) at z = 0 with uv (0,0), (1,0), (1,1),
// (0,1); normal +z; triangles (0,1,2), (0,2,3). With identity matrices it covers the framebuffer
// exactly, and a NEAREST texture of the framebuffer's size maps texel for pixel.
Mesh make_quad();

// A width x height rectangle in the z = 0 plane centred at the origin, normal +z, subdivided into
// segments_x x segments_y cells; (segments_x + 1) * (segments_y + 1) vertices. u runs along +x,
// v along +y, both 0..1 (so T = +x, B = +y, N = +z). Throws std::invalid_argument on segments < 1.
Mesh make_plane(int segments_x = 1, int segments_y = 1, float width = 2.0f, float height = 2.0f);

// An axis-aligned cube of edge `size` centred at the origin: 24 vertices (4 per face, flat
// normals), every face uv 0..1, upright when seen from outside with +y up (the top face is seen
// with -z up, the bottom with +z up). Per face (T, B, N): +x (-z, +y, +x); -x (+z, +y, -x);
// +y (+x, -z, +y); -y (+x, +z, -y); +z (+x, +y, +z); -z (-x, +y, -z).
Mesh make_cube(float size = 2.0f);

// A latitude-longitude sphere of the given radius with `segments` (>= 3) meridians and `rings`
// (>= 2) parallels. (segments + 1) * (rings + 1) vertices: the seam (u = 0 and u = 1) and the
// poles are duplicated so every vertex has one uv. Position r (sin th sin ph, cos th, sin th cos ph)
// for th in [0, pi] from the north pole (+y) and ph in [0, 2 pi]; u = ph / 2pi, v = 1 - th / pi.
// At ph = 0 (the +z side) T = +x, B = +y, N = +z. The degenerate half of each pole cell is left
// out: 2 * segments * (rings - 1) triangles.
Mesh make_sphere(float radius = 1.0f, int segments = 32, int rings = 16);

// A torus around the z axis (the ring lies in the z = 0 plane): position
// ((R + r cos ps) cos ph, (R + r cos ps) sin ph, r sin ps), u = ph / 2pi along the ring, v = ps / 2pi
// around the tube, normal (cos ps cos ph, cos ps sin ph, sin ps). Seams duplicated:
// (major_segments + 1) * (minor_segments + 1) vertices. Needs major > minor > 0, segments >= 3.
Mesh make_torus(float major_radius = 1.0f, float minor_radius = 0.35f, int major_segments = 48,
                int minor_segments = 24);

// Limits on OBJ files, checked before the mesh is allocated (a documented default that a
// caller may raise).
struct MeshLimits {
  std::uint64_t max_file_bytes = 1ull << 30;  // 1 GiB of OBJ text
  std::uint64_t max_vertices = 1ull << 24;    // 16 M unique vertices (and v/vt/vn records each)
  std::uint64_t max_indices = 3ull << 25;     // 32 M triangles
};

// Loads a Wavefront OBJ file: every object and group into one mesh, polygons triangulated (by
// tinyobjloader), vertices shared where the (v, vt, vn) triple repeats. Corners without normals get
// smooth normals (angle-weighted face normals around their OBJ position); corners without texture
// coordinates get (0, 0).
// Materials (mtllib, usemtl) are ignored. Throws SceneError(path, "line N", ...) for a missing or
// unreadable file, malformed or non-finite numbers, a face index of 0 or out of range, a face with
// fewer than 3 vertices, or sizes over the limits.
Mesh load_obj(const std::string& path, const MeshLimits& limits = {});

// The same from OBJ text in memory; name_for_errors names it in errors.
Mesh parse_obj(const std::string& text, const std::string& name_for_errors, const MeshLimits& limits = {});

// The checks parse_obj() makes before tinyobjloader reads the text (numbers, face indices against
// the records, sizes against the limits), for the other OBJ reader (scenes/model_obj.cpp).
// Returns the number of triangles the faces make (0 when there are no 'f' lines).
std::uint64_t check_obj_text(const std::string& text, const std::string& name_for_errors, const MeshLimits& limits = {});

// Positions (w = 1), normals, and the uvs as (s, t, 0, 1) on texture units [0, uv_units).
VertexArrays mesh_vertex_arrays(const Mesh& mesh, int uv_units = 1);

}  // namespace ffr
