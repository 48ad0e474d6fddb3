// scenes/model_obj.cpp — a Wavefront OBJ with its MTL materials as a Model (scenes/model.h).
// The OBJ text is checked line by line first (mesh.h check_obj_text: numbers, indices, limits),
// then tinyobjloader parses it with the text of its mtllib files, read here through the bounded
// file reader. One part per material. Normals: a corner's vn when it has one; otherwise, with
// no `s` statement in the file, smooth over every face sharing the OBJ position (as
// mesh.h load_obj); with `s` statements, smooth within a smoothing group and flat for `s off`
// (group 0); with flat_normals, every face flat. MTL: Kd (and d) the colour, map_Kd the base
// texture, norm a tangent-space normal map, map_bump / bump (-bm) a height map.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <unordered_map>

#include <tiny_obj_loader.h>

#include "scenes/error.h"
#include "scenes/input_file.h"
#include "scenes/model.h"
#include "scenes/tangent.h"

namespace ffr {



namespace {

namespace fs = std::filesystem;

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

struct Scan {
  bool smoothing_statements = false;
  std::size_t points_lines = 0;
  std::vector<std::string> mtllibs;
};

Scan scan(const std::string& text) {
  Scan s;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const auto w = words(std::string_view(text).substr(pos, nl - pos));
    if (!w.empty()) {
      if (w[0] == "s") s.smoothing_statements = true;
      else if (w[0] == "l" || w[0] == "p") ++s.points_lines;
      else if (w[0] == "mtllib")
        for (std::size_t k = 1; k < w.size(); ++k) s.mtllibs.emplace_back(w[k]);
    }
    pos = nl + 1;
  }
  return s;
}

struct Key {
  int v, vt, vn;
  std::int64_t group;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t h = static_cast<std::uint32_t>(k.v);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.vt);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.vn);
    h = h * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(k.group);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

std::string trim_warning(std::string s) {
  if (auto p = s.find('\n'); p != std::string::npos) s.resize(p);
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

Model parse_obj_model(const std::string& obj, const std::string& mtl, const std::string& name, const std::string& base_dir,
                      const ModelOptions& options) {
  Model model;
  model.file = name;
  const std::uint64_t triangles = check_obj_text(obj, name, options.mesh);
  const Scan sc = scan(obj);
  if (triangles == 0) {
    if (sc.points_lines > 0)
      throw SceneError(name, "", "has nothing ffraster can draw: " + std::to_string(sc.points_lines) +
                                     " point and line elements ('p', 'l') are skipped (ffraster draws triangles) and there are no faces");
    throw SceneError(name, "", "has no faces ('f' lines)");
  }
  if (sc.points_lines > 0)
    model.warnings.push_back("skipped " + std::to_string(sc.points_lines) + " point and line elements ('p', 'l'; ffraster draws triangles)");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromString(obj, mtl, config)) {
    std::string err = trim_warning(reader.Error());
    throw SceneError(name, "", "cannot parse OBJ: " + err);
  }
  if (!reader.Warning().empty()) model.warnings.push_back("tinyobjloader: " + trim_warning(reader.Warning()));
  const tinyobj::attrib_t& at = reader.GetAttrib();
  const std::size_t nv = at.vertices.size() / 3, nt = at.texcoords.size() / 2, nn = at.normals.size() / 3;

  // Materials and their textures (a texture that cannot be read is a warning: the model is
  // drawn without it).
  std::map<std::string, int> image_of;
  auto texture = [&](const std::string& tex, const std::string& what, const std::string& mat) -> ModelTextureRef {
    ModelTextureRef r;
    r.sampler.min_filter = Filter::LinearMipmapLinear;
    r.sampler.mag_filter = Filter::Linear;
    if (tex.empty()) return r;
    if (auto it = image_of.find(tex); it != image_of.end()) {
      r.image = it->second;
      return r;
    }
    std::string path = tex;
    std::replace(path.begin(), path.end(), '\\', '/');
    if (base_dir.empty()) {
      model.warnings.push_back("material \"" + mat + "\": " + what + " \"" + tex + "\" cannot be read from memory; drawn without it");
      image_of[tex] = -1;
      return r;
    }
    path = (fs::path(base_dir) / path).lexically_normal().string();
    try {
      ModelImage mi;
      mi.label = tex;
      mi.image = read_image(path, options.images);
      r.image = static_cast<int>(model.images.size());
      model.images.push_back(std::move(mi));
    } catch (const SceneError& e) {
      model.warnings.push_back("material \"" + mat + "\": " + what + " \"" + tex + "\": " + e.message + "; drawn without it");
    }
    image_of[tex] = r.image;
    return r;
  };
  for (const tinyobj::material_t& m : reader.GetMaterials()) {
    ModelMaterial mm;
    mm.label = "material \"" + m.name + "\"";
    auto unit = [](double x) { return static_cast<float>(std::isfinite(x) ? std::clamp(x, 0.0, 1.0) : 1.0); };
    mm.color = glm::vec4(unit(m.diffuse[0]), unit(m.diffuse[1]), unit(m.diffuse[2]), 1.0f);
    mm.base = texture(m.diffuse_texname, "map_Kd", m.name);
    mm.normal = texture(m.normal_texname, "norm", m.name);
    mm.height = texture(m.bump_texname, "map_bump", m.name);
    if (std::isfinite(m.bump_texopt.bump_multiplier)) mm.bump_multiplier = static_cast<float>(m.bump_texopt.bump_multiplier);
    // OBJ has no face-culling convention and exporters wind faces either way: drawn two-sided.
    mm.double_sided = true;
    model.materials.push_back(std::move(mm));
  }
  int default_material = -1;

  // The triangles, grouped by material.
  struct Tri {
    tinyobj::index_t c[3];
    int material;
    unsigned group;
  };
  std::vector<Tri> tris;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    const auto& idx = shape.mesh.indices;
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t fv = shape.mesh.num_face_vertices[f];
      if (fv == 3 && offset + 3 <= idx.size()) {
        Tri t{};
        for (int c = 0; c < 3; ++c) {
          const tinyobj::index_t& i = idx[offset + static_cast<std::size_t>(c)];
          if (i.vertex_index < 0 || static_cast<std::size_t>(i.vertex_index) >= nv ||
              (i.texcoord_index >= 0 && static_cast<std::size_t>(i.texcoord_index) >= nt) ||
              (i.normal_index >= 0 && static_cast<std::size_t>(i.normal_index) >= nn))
            throw SceneError(name, "", "face index out of range after parsing");
          t.c[c] = i;
        }
        int mid = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
        if (mid < 0 || static_cast<std::size_t>(mid) >= model.materials.size()) {
          if (default_material < 0) {
            ModelMaterial d;
            d.label = "the faces without a material";
            d.double_sided = true;
            default_material = static_cast<int>(model.materials.size());
            model.materials.push_back(std::move(d));
          }
          mid = default_material;
        }
        t.material = mid;
        t.group = f < shape.mesh.smoothing_group_ids.size() ? shape.mesh.smoothing_group_ids[f] : 0;
        tris.push_back(t);
      }
      offset += fv;
    }
  }
  if (tris.empty()) throw SceneError(name, "", "has no triangles after triangulation");

  auto pos = [&](int v) {
    const auto k = static_cast<std::size_t>(v);
    return glm::dvec3(at.vertices[3 * k], at.vertices[3 * k + 1], at.vertices[3 * k + 2]);
  };
  auto flat_face = [&](const Tri& t) { return options.flat_normals || (sc.smoothing_statements && t.group == 0); };
  // Angle-weighted face normals around each (position, smoothing group) (Thuermer and Wuethrich).
  std::unordered_map<std::uint64_t, glm::dvec3> acc;
  auto smooth_key = [&](int v, unsigned g) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)) << 32 | (sc.smoothing_statements ? g : 0u); };
  std::vector<glm::dvec3> face_normal(tris.size());
  for (std::size_t k = 0; k < tris.size(); ++k) {
    const Tri& t = tris[k];
    const glm::dvec3 p[3] = {pos(t.c[0].vertex_index), pos(t.c[1].vertex_index), pos(t.c[2].vertex_index)};
    const glm::dvec3 fn = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double len = glm::length(fn);
    face_normal[k] = len > 0 && std::isfinite(len) ? fn / len : glm::dvec3(0, 0, 1);
    if (flat_face(t) || !(len > 0) || !std::isfinite(len)) continue;
    for (int c = 0; c < 3; ++c) {
      if (t.c[c].normal_index >= 0) continue;
      const glm::dvec3 e1 = p[(c + 1) % 3] - p[c], e2 = p[(c + 2) % 3] - p[c];
      const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
      acc[smooth_key(t.c[c].vertex_index, t.group)] += fn * (angle / len);
    }
  }

  std::map<int, std::size_t> part_of;
  std::vector<std::unordered_map<Key, std::uint32_t, KeyHash>> lookups;
  for (std::size_t k = 0; k < tris.size(); ++k) {
    const Tri& t = tris[k];
    auto [it, inserted] = part_of.try_emplace(t.material, model.parts.size());
    if (inserted) {
      ModelPart p;
      p.material = t.material;
      p.label = t.material >= 0 ? model.materials[static_cast<std::size_t>(t.material)].label : "the faces without a material";
      model.parts.push_back(std::move(p));
      lookups.emplace_back();
    }
    ModelPart& part = model.parts[it->second];
    auto& lookup = lookups[it->second];
    const bool flat = flat_face(t);
    for (int c = 0; c < 3; ++c) {
      const tinyobj::index_t& i = t.c[c];
      const bool given_normal = i.normal_index >= 0 && !options.flat_normals;
      const std::int64_t group = given_normal ? -1 : flat ? -2 - static_cast<std::int64_t>(k) : static_cast<std::int64_t>(sc.smoothing_statements ? t.group : 0);
      const Key key{i.vertex_index, i.texcoord_index < 0 ? -1 : i.texcoord_index, given_normal ? i.normal_index : -1, group};
      auto [li, fresh] = lookup.try_emplace(key, static_cast<std::uint32_t>(part.mesh.positions.size()));
      if (fresh) {
        if (part.mesh.positions.size() >= options.mesh.max_vertices)
          throw SceneError(name, "", "more than " + std::to_string(options.mesh.max_vertices) + " vertices in one material (the limit)");
        part.mesh.positions.push_back(glm::vec3(pos(i.vertex_index)));
        const auto tk = static_cast<std::size_t>(key.vt);
        part.mesh.uvs.push_back(key.vt >= 0 ? glm::vec2(at.texcoords[2 * tk], at.texcoords[2 * tk + 1]) : glm::vec2(0, 0));
        if (key.vt >= 0) part.has_uvs = true;
        glm::dvec3 n(0);
        if (given_normal) {
          const auto q = static_cast<std::size_t>(i.normal_index);
          n = glm::dvec3(at.normals[3 * q], at.normals[3 * q + 1], at.normals[3 * q + 2]);
        } else if (flat) {
          n = face_normal[k];
        } else {
          n = acc[smooth_key(i.vertex_index, t.group)];
        }
        const double len = glm::length(n);
        part.mesh.normals.push_back(len > 0 && std::isfinite(len) ? glm::vec3(n / len) : glm::vec3(face_normal[k]));
      }
      part.mesh.indices.push_back(li->second);
    }
  }
  for (ModelPart& p : model.parts) {
    if (p.mesh.indices.size() > options.mesh.max_indices)
      throw SceneError(name, "", "more than " + std::to_string(options.mesh.max_indices / 3) + " triangles in one material (the limit)");
    if (p.has_uvs) {
      compute_tangents(p.mesh);
      p.has_tangents = true;
    }
  }
  finish_model_bounds(model);
  return model;
}

Model load_obj_model(const std::string& path, const ModelOptions& options) {
  const std::string text = read_input_file(path, "an OBJ file", FileKind::Regular, static_cast<std::uint64_t>(options.max_file_bytes),
                                           "raise it with --limit obj_bytes=N");
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  std::string mtl;
  std::vector<std::string> warnings;
  for (const std::string& lib : scan(text).mtllibs) {
    std::string rel = lib;
    std::replace(rel.begin(), rel.end(), '\\', '/');
    const std::string p = (fs::path(dir) / rel).lexically_normal().string();
    try {
      mtl += read_input_file(p, "an MTL file", FileKind::Regular, static_cast<std::uint64_t>(options.max_file_bytes),
                             "raise it with --limit obj_bytes=N");
      mtl += "\n";
    } catch (const SceneError& e) {
      warnings.push_back("mtllib " + lib + ": " + e.message + "; its materials are drawn in white");
    }
  }
  Model m = parse_obj_model(text, mtl, path, dir, options);
  m.warnings.insert(m.warnings.begin(), warnings.begin(), warnings.end());
  return m;
}

}  // namespace ffr
