// scenes/scene_meshes.cpp — the scene loader's meshes section (scenes/README.md "meshes"): the
// built-in shapes, OBJ files, glTF and OBJ models, and inline vertex arrays with their indices,
// every count checked against SceneLimits; tangent frames where normals and uvs allow.
#include "scenes/scene_loader.h"

namespace ffr::scene_detail {

void Loader::meshes(const Node& n) {
  if (!n.is_object()) n.fail("expected an object of named meshes, got " + n.describe());
  for (auto it = n.json().begin(); it != n.json().end(); ++it) {
    const Node m(file_, it.value(), n.pointer() + "/" + sj::escape_token(it.key()));
    if (it.key().empty() || it.key()[0] == '#') m.fail("mesh names must not be empty or start with '#' (reserved for inline object meshes)");
    scene_.meshes[it.key()] = mesh(m);
  }
}

void Loader::check_vertex_count(const Node& n, std::int64_t vertices, std::int64_t indices) {
  if (vertices > limits_.max_vertices)
    n.fail("the mesh would have " + std::to_string(vertices) + " vertices, more than the limit of " +
           std::to_string(limits_.max_vertices) + " (raise it with --limit vertices=N)");
  if (indices > limits_.max_indices)
    n.fail("the mesh would have " + std::to_string(indices) + " indices, more than the limit of " +
           std::to_string(limits_.max_indices) + " (raise it with --limit indices=N)");
}

Mesh Loader::builtin(const Node& n) {
  const Node b = n.at("builtin");
  static constexpr std::string_view kBuiltins[] = {"quad", "plane", "cube", "sphere", "torus"};
  const std::string& kind = b.string();
  if (std::find(std::begin(kBuiltins), std::end(kBuiltins), kind) == std::end(kBuiltins))
    b.fail("unknown builtin mesh \"" + kind + "\"" + sj::did_you_mean(kind, kBuiltins) + " (expected " + sj::join_or(kBuiltins) + ")");
  const std::int64_t seg_max = kMaxMeshSegments;
  if (kind == "quad") {
    n.expect_object({"builtin", "description", "tangents"}, "a builtin quad");
    return make_quad();
  }
  if (kind == "plane") {
    n.expect_object({"builtin", "description", "tangents", "segments", "segments_x", "segments_y", "width", "height"}, "a builtin plane");
    std::int64_t sx = 1, sy = 1;
    if (auto v = n.find("segments")) sx = sy = v->integer(1, seg_max);
    if (auto v = n.find("segments_x")) sx = v->integer(1, seg_max);
    if (auto v = n.find("segments_y")) sy = v->integer(1, seg_max);
    float w = 2, h = 2;
    if (auto v = n.find("width")) w = v->number_f(1e-6, 1e6);
    if (auto v = n.find("height")) h = v->number_f(1e-6, 1e6);
    check_vertex_count(n, (sx + 1) * (sy + 1), 6 * sx * sy);
    return make_plane(static_cast<int>(sx), static_cast<int>(sy), w, h);
  }
  if (kind == "cube") {
    n.expect_object({"builtin", "description", "tangents", "size"}, "a builtin cube");
    float s = 2;
    if (auto v = n.find("size")) s = v->number_f(1e-6, 1e6);
    return make_cube(s);
  }
  if (kind == "sphere") {
    n.expect_object({"builtin", "description", "tangents", "radius", "segments", "rings"}, "a builtin sphere");
    float r = 1;
    std::int64_t seg = 32, rings = 16;
    if (auto v = n.find("radius")) r = v->number_f(1e-6, 1e6);
    if (auto v = n.find("segments")) seg = v->integer(3, seg_max);
    if (auto v = n.find("rings")) rings = v->integer(2, seg_max);
    check_vertex_count(n, (seg + 1) * (rings + 1), 6 * seg * (rings - 1));
    return make_sphere(r, static_cast<int>(seg), static_cast<int>(rings));
  }
  n.expect_object({"builtin", "description", "tangents", "major_radius", "minor_radius", "major_segments", "minor_segments"},
                  "a builtin torus");
  float major = 1, minor = 0.35f;
  std::int64_t ms = 48, mn = 24;
  if (auto v = n.find("major_radius")) major = v->number_f(1e-6, 1e6);
  if (auto v = n.find("minor_radius")) {
    minor = v->number_f(1e-6, 1e6);
    if (minor >= major) v->fail("minor_radius must be smaller than major_radius (" + std::to_string(major) + ")");
  }
  if (auto v = n.find("major_segments")) ms = v->integer(3, seg_max);
  if (auto v = n.find("minor_segments")) mn = v->integer(3, seg_max);
  check_vertex_count(n, (ms + 1) * (mn + 1), 6 * ms * mn);
  return make_torus(major, minor, static_cast<int>(ms), static_cast<int>(mn));
}

// Inline arrays. Fills `mesh` (for techniques) and `arrays` (for passes).
void Loader::inline_mesh(const Node& n, Mesh& mesh, VertexArrays& a, std::vector<std::uint32_t>& indices, MeshDef& def) {
  n.expect_object({"description", "tangents", "positions", "colors", "secondary_colors", "normals", "texcoords", "fog_coords", "indices",
                   "primitive", "edge_masks"},
                  "an inline mesh (or use \"builtin\" or \"file\")");
  if (auto p = n.find("primitive")) def.primitive = read_name<Primitive>(*p, "mesh primitive");
  const Primitive prim = def.primitive;
  const Node pos = n.at("positions");
  const std::size_t count = pos.expect_array(1, SIZE_MAX, "an array of vertex positions ([x, y, z] or [x, y, z, w])");
  check_vertex_count(pos, static_cast<std::int64_t>(count), 0);
  a.positions.reserve(count);
  mesh.positions.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto v = pos[i].numbers_between(3, 4, -1e30, 1e30);
    const glm::vec4 p(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                      v.size() == 4 ? static_cast<float>(v[3]) : 1.0f);
    a.positions.push_back(p);
    mesh.positions.emplace_back(p);
  }
  auto same_count = [&](const Node& arr, std::string_view what) {
    arr.expect_array(0, SIZE_MAX, "an array of " + std::string(what));
    if (arr.size() != count)
      arr.fail("has " + std::to_string(arr.size()) + " " + std::string(what) + ", but positions has " + std::to_string(count) +
               " (one per vertex)");
  };
  if (auto c = n.find("colors")) {
    same_count(*c, "colours");
    for (std::size_t i = 0; i < count; ++i) a.colors.push_back(read_color((*c)[i]));
  }
  if (auto c = n.find("secondary_colors")) {
    same_count(*c, "secondary colours");
    for (std::size_t i = 0; i < count; ++i) a.secondary_colors.push_back(read_color((*c)[i]));
  }
  if (auto c = n.find("normals")) {
    same_count(*c, "normals");
    for (std::size_t i = 0; i < count; ++i) {
      const glm::vec3 v = read_vec3((*c)[i], -1e6, 1e6);
      a.normals.push_back(v);
      const float len = glm::length(v);
      mesh.normals.push_back(len > 0 ? v / len : glm::vec3(0, 0, 1));
    }
    def.has_normals = true;
  }
  if (auto c = n.find("fog_coords")) {
    same_count(*c, "fog coordinates");
    for (std::size_t i = 0; i < count; ++i) a.fog_coords.push_back((*c)[i].number_f(-1e30, 1e30));
  }
  if (auto t = n.find("texcoords")) {
    const std::size_t sets = t->expect_array(1, kMaxTextureUnits,
                                             "an array of 1 to 8 texture coordinate sets (one per unit), each an array of [s, t], [s, t, r] or [s, t, r, q]");
    for (std::size_t s = 0; s < sets; ++s) {
      const Node set = (*t)[s];
      same_count(set, "texture coordinates");
      for (std::size_t i = 0; i < count; ++i) {
        const auto v = set[i].numbers_between(2, 4, -1e30, 1e30);
        a.texcoords[s].emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]), v.size() > 2 ? static_cast<float>(v[2]) : 0.0f,
                                    v.size() > 3 ? static_cast<float>(v[3]) : 1.0f);
        if (s == 0) mesh.uvs.emplace_back(a.texcoords[0].back());
      }
    }
    def.has_uvs = true;
  }
  // Independent triangles take three indices each, segments two, points and strips any number
  // (a strip at least two); a strip's null is a restart: the next index begins a new strip.
  const std::size_t group = prim == Primitive::Triangles ? 3 : prim == Primitive::Lines ? 2 : 1;
  const char* what = prim == Primitive::Triangles ? "three per triangle"
                     : prim == Primitive::Lines   ? "two per segment"
                     : prim == Primitive::Points  ? "one per point"
                                                  : "a strip's vertices in order, null between two strips";
  if (auto ix = n.find("indices")) {
    const std::size_t ni = ix->expect_array(prim == Primitive::Points ? 1 : prim == Primitive::Triangles ? 3 : 2, SIZE_MAX,
                                            std::string("an array of vertex indices, ") + what);
    check_vertex_count(*ix, static_cast<std::int64_t>(count), static_cast<std::int64_t>(ni));
    if (ni % group != 0)
      ix->fail("has " + std::to_string(ni) + " indices, not a multiple of " + std::to_string(group) +
               (prim == Primitive::Triangles ? " (independent triangles)" : " (independent segments)"));
    indices.reserve(ni);
    for (std::size_t i = 0; i < ni; ++i) {
      const Node e = (*ix)[i];
      if (prim == Primitive::LineStrip && e.is_null()) {
        indices.push_back(kPrimitiveRestart);
        def.restarts = true;
        continue;
      }
      if (!e.is_number()) e.fail("expected a vertex index, got " + e.describe());
      const std::int64_t k = e.integer(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
      if (k < 0 || k >= static_cast<std::int64_t>(count))
        e.fail("index " + std::to_string(k) + " is past the vertex count (" + std::to_string(count) + " vertices: 0.." +
               std::to_string(count - 1) + ")");
      indices.push_back(static_cast<std::uint32_t>(k));
    }
  } else {
    if (count % group != 0)
      pos.fail("has " + std::to_string(count) + " vertices and there are no \"indices\": without indices the vertex count must be a multiple of " +
               std::to_string(group));
    for (std::size_t i = 0; i < count; ++i) indices.push_back(static_cast<std::uint32_t>(i));
  }
  mesh.indices = indices;
  if (auto em = n.find("edge_masks")) {
    if (prim != Primitive::Triangles) em->fail("edge_masks belong to a mesh of triangles");
    const std::size_t ne = em->expect_array(0, SIZE_MAX, "an array of edge masks, one per triangle (bit k: the edge from its vertex k to k + 1 is a boundary)");
    if (ne != indices.size() / 3)
      em->fail("has " + std::to_string(ne) + " edge masks for " + std::to_string(indices.size() / 3) + " triangles (one per triangle)");
    for (std::size_t i = 0; i < ne; ++i) a.edge_masks.push_back(static_cast<std::uint8_t>((*em)[i].integer(0, 7)));
  }
}

MeshDef Loader::mesh(const Node& n) {
  if (!n.is_object())
    n.fail("expected a mesh object ({\"builtin\": \"sphere\"}, {\"file\": \"x.obj\"}, {\"gltf\": \"x.glb\"}, {\"obj\": \"x.obj\"} or inline arrays), got " +
           n.describe());
  MeshDef def;
  def.pointer = n.pointer();
  auto geometry = std::make_shared<Geometry>();
  if (n.has("gltf") || n.has("obj")) return model_mesh(n, base_dir_, limits_, file_);
  if (n.has("builtin") || n.has("file")) {
    if (n.has("builtin") && n.has("file")) n.fail("a mesh takes \"builtin\" or \"file\", not both");
    if (n.has("builtin")) {
      def.mesh = builtin(n);
    } else {
      n.expect_object({"file", "description", "tangents"}, "an OBJ mesh");
      const Node f = n.at("file");
      const std::string path = resolve_path(base_dir_, f.string());
      try {
        def.mesh = load_obj(path, limits_.mesh_limits());
      } catch (const SceneError& e) {
        // A fault on a line of the OBJ is located there, naming the scene mesh that asked for
        // it; a fault of the whole file (missing, unreadable, too large, no faces) is located
        // at the scene's "file" key, as image files are.
        if (e.where.empty()) f.fail("cannot use OBJ " + std::string(e.what()));
        throw SceneError(e.file, e.where, e.message + " (mesh " + f.where() + " of " + (file_.empty() ? "the scene" : file_) + ")");
      }
    }
    def.has_normals = def.mesh.normals.size() == def.mesh.positions.size();
    def.has_uvs = def.mesh.uvs.size() == def.mesh.positions.size();
    geometry->arrays = mesh_vertex_arrays(def.mesh, kMaxTextureUnits);
    geometry->indices = def.mesh.indices;
  } else {
    inline_mesh(n, def.mesh, geometry->arrays, geometry->indices, def);
  }
  TangentOptions to;
  if (auto t = n.find("tangents")) to.method = read_name<TangentMethod>(*t, "tangent method");
  if (def.has_normals && def.has_uvs && def.primitive == Primitive::Triangles) {
    try {
      compute_tangents(def.mesh, to);
      def.has_tangents = true;
    } catch (const std::invalid_argument& e) {
      n.fail(std::string("cannot compute tangent frames: ") + e.what());
    }
  }
  def.geometry = std::move(geometry);
  return def;
}

}  // namespace ffr::scene_detail
