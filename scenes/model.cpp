// scenes/model.cpp — models in scenes: a Model's parts as objects of the techniques layer, their
// textures (base colour, normal maps scaled by glTF's normalTexture.scale, normal maps derived
// from OBJ height maps, the emboss's derived heights), the camera that frames a model, and the
// scene `ffraster render MODEL` draws.
#include "scenes/model.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include "scenes/normalmap.h"
#include "scenes/scene.h"
#include "scenes/scene_json.h"
#include "scenes/technique.h"
#include "scenes/texgen.h"

namespace ffr {

namespace fs = std::filesystem;

ModelOptions model_options(const SceneLimits& limits) {
  ModelOptions o;
  o.max_file_bytes = limits.max_obj_bytes;
  o.mesh = limits.mesh_limits();
  o.images = limits.image_limits();
  return o;
}

std::string model_format(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".gltf" || ext == ".glb" || ext == ".obj") return ext;
  return {};
}

Model load_model(const std::string& path, const ModelOptions& options) {
  const std::string f = model_format(path);
  if (f == ".obj") return load_obj_model(path, options);
  if (f == ".gltf" || f == ".glb") return load_gltf(path, options);
  throw SceneError(path, "", "is not a model file (.gltf, .glb or .obj)");
}

void finish_model_bounds(Model& m) {
  bool any = false;
  glm::vec3 lo(0), hi(0);
  for (const ModelPart& p : m.parts)
    for (std::uint32_t i : p.mesh.indices) {
      const glm::vec4 w = p.transform * glm::vec4(p.mesh.positions[i], 1.0f);
      const glm::vec3 q = glm::vec3(w) / (w.w != 0 ? w.w : 1.0f);
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
      lo = any ? glm::min(lo, q) : q;
      hi = any ? glm::max(hi, q) : q;
      any = true;
    }
  m.bounds_min = lo;
  m.bounds_max = hi;
}

Mesh merged_mesh(const Model& model) {
  Mesh out;
  for (const ModelPart& p : model.parts) {
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(p.transform)));
    for (std::size_t i = 0; i < p.mesh.positions.size(); ++i) {
      const glm::vec4 w = p.transform * glm::vec4(p.mesh.positions[i], 1.0f);
      out.positions.push_back(glm::vec3(w));
      glm::vec3 n = nm * p.mesh.normals[i];
      const float len = glm::length(n);
      out.normals.push_back(len > 0 && std::isfinite(len) ? n / len : glm::vec3(0, 0, 1));
      out.uvs.push_back(i < p.mesh.uvs.size() ? p.mesh.uvs[i] : glm::vec2(0));
    }
    for (std::uint32_t i : p.mesh.indices) out.indices.push_back(base + i);
  }
  return out;
}

namespace {

const ModelMaterial kDefaultMaterial{};

const ModelMaterial& material_of(const Model& m, const ModelPart& p) {
  return p.material >= 0 && static_cast<std::size_t>(p.material) < m.materials.size() ? m.materials[static_cast<std::size_t>(p.material)]
                                                                                       : kDefaultMaterial;
}

// An image as RGB (grey repeated, alpha dropped: models are drawn opaque).
Image to_rgb(const Image& in) {
  if (in.channels == 3) return in;
  Image out;
  out.width = in.width;
  out.height = in.height;
  out.channels = 3;
  out.data.resize(static_cast<std::size_t>(in.width) * in.height * 3);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x)
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = in.at(x, y, in.channels >= 3 ? c : 0);
  return out;
}

bool is_mipmap(Filter f) { return f != Filter::Nearest && f != Filter::Linear; }

TextureDef make_texture(const std::string& pointer, const Image& img, BaseFormat format, const SamplerState& sampler) {
  Texture tex = Texture::make_2d(format, {to_teximage(img, format)});
  if (is_mipmap(sampler.min_filter)) tex.generate_mipmaps();
  return TextureDef{pointer, std::make_shared<const Texture>(std::move(tex)), sampler};
}

// glTF normalTexture.scale: n = normalize((2 c - 1) * (scale, scale, 1)), repacked.
Image scale_normals(const Image& rgb, float scale) {
  if (scale == 1.0f) return rgb;
  Image out = rgb;
  for (int y = 0; y < rgb.height; ++y)
    for (int x = 0; x < rgb.width; ++x) {
      glm::dvec3 n(rgb.at(x, y, 0) / 127.5 - 1.0, rgb.at(x, y, 1) / 127.5 - 1.0, rgb.at(x, y, 2) / 127.5 - 1.0);
      n.x *= scale;
      n.y *= scale;
      const double len = glm::length(n);
      n = len > 0 && std::isfinite(len) ? n / len : glm::dvec3(0, 0, 1);
      for (int c = 0; c < 3; ++c) out.at(x, y, c) = pack_signed_unit(n[c]);
    }
  return out;
}

}  // namespace

Technique part_technique(const Model& model, const ModelPart& part, std::optional<Technique> requested, std::string& why) {
  why.clear();
  const ModelMaterial& m = material_of(model, part);
  const bool uvs = part.has_uvs, frames = uvs && part.has_tangents;
  const bool base = uvs && m.base.image >= 0;
  const bool normal = frames && (m.normal.image >= 0 || m.height.image >= 0);
  const bool height = frames && m.height.image >= 0;
  const Technique best = normal ? Technique::Dot3 : base ? Technique::Textured : Technique::Gouraud;
  if (!requested) return best;
  switch (*requested) {
    case Technique::Gouraud: return Technique::Gouraud;
    case Technique::Textured:
      if (uvs) return Technique::Textured;
      why = "no texture coordinates";
      return Technique::Gouraud;
    case Technique::Dot3:
    case Technique::Dot3Cubemap:
      if (normal) return *requested;
      why = uvs ? "no normal map or height map" : "no texture coordinates";
      return best;
    case Technique::Emboss:
    case Technique::EmbossCombine:
      if (height) return *requested;
      why = !uvs ? "no texture coordinates" : m.normal.image >= 0 ? "a normal map but no height map (emboss needs heights: OBJ map_bump or bump)"
                                                                   : "no height map (emboss needs heights: OBJ map_bump or bump)";
      return best;
    case Technique::TangentFrames:
      if (frames) return Technique::TangentFrames;
      why = "no texture coordinates";
      return Technique::Gouraud;
  }
  return best;
}

void append_model_objects(Scene& scene, const Model& model, const std::string& prefix, const Object& proto,
                          std::optional<Technique> requested, std::vector<Object>& out, std::vector<std::string>& warnings) {
  const std::string file = model.file;
  for (const std::string& w : model.warnings) warnings.push_back(file + ": " + w);
  // Images as textures, once per (image, role).
  auto image_texture = [&](int image, const std::string& role, const ModelTextureRef& ref, float scale) -> std::string {
    const std::string name = prefix + "/" + role + std::to_string(image) + (scale != 1.0f ? "@" + std::to_string(scale) : "") + "/" +
                             std::to_string(static_cast<int>(ref.sampler.min_filter)) + std::to_string(static_cast<int>(ref.sampler.wrap_s)) +
                             std::to_string(static_cast<int>(ref.sampler.wrap_t));
    if (scene.textures.contains(name)) return name;
    const ModelImage& mi = model.images.at(static_cast<std::size_t>(image));
    const std::string pointer = file + " " + mi.label;
    if (role == "base") {
      scene.textures[name] = make_texture(pointer, to_rgb(mi.image), BaseFormat::Rgb, ref.sampler);
    } else if (role == "normal") {
      scene.textures[name] = make_texture(pointer, scale_normals(to_rgb(mi.image), scale), BaseFormat::Rgb, ref.sampler);
    } else if (role == "height") {
      Image grey = mi.image;
      if (grey.channels != 1) {
        Image g;
        g.width = grey.width;
        g.height = grey.height;
        g.channels = 1;
        g.data.resize(static_cast<std::size_t>(g.width) * g.height);
        for (int y = 0; y < g.height; ++y)
          for (int x = 0; x < g.width; ++x) g.at(x, y, 0) = grey.at(x, y, 0);
        grey = std::move(g);
      }
      scene.textures[name] = make_texture(pointer, grey, BaseFormat::Luminance, ref.sampler);
    } else {  // "bumpnormal": the normal map of a height map, strength = -bm
      NormalMapOptions o;
      o.strength = scale;
      scene.textures[name] = make_texture(pointer, height_to_normal_map(mi.image, o), BaseFormat::Rgb, ref.sampler);
    }
    return name;
  };
  auto white = [&]() -> std::string {
    const std::string name = "#model-white";
    if (!scene.textures.contains(name)) {
      Image w = make_image(1, 1, 3);
      std::fill(w.data.begin(), w.data.end(), std::uint8_t{255});
      SamplerState s;
      s.min_filter = Filter::Nearest;
      s.mag_filter = Filter::Nearest;
      scene.textures[name] = make_texture("", w, BaseFormat::Rgb, s);
    }
    return name;
  };

  std::map<std::string, std::size_t> fallbacks;  // "dot3 -> textured (why)" -> parts
  std::size_t singular = 0;
  for (std::size_t k = 0; k < model.parts.size(); ++k) {
    const ModelPart& part = model.parts[k];
    const ModelMaterial& mat = material_of(model, part);
    Object o = proto;
    o.pointer = proto.pointer + " " + part.label;
    o.model = proto.model * part.transform;
    const float det = glm::determinant(o.model);
    if (!std::isfinite(det) || std::abs(det) < 1e-30f) {
      ++singular;
      continue;
    }
    std::string why;
    o.technique = part_technique(model, part, requested, why);
    if (!why.empty())
      ++fallbacks[std::string(technique_name(*requested)) + " as " + std::string(technique_name(o.technique)) + " (" + why + ")"];
    o.color = proto.color * mat.color;
    o.cull = proto.cull && !mat.double_sided;
    o.base = o.normal = o.height = o.cube = "";
    const Technique t = o.technique;
    if (t != Technique::Gouraud && t != Technique::TangentFrames)
      o.base = mat.base.image >= 0 ? image_texture(mat.base.image, "base", mat.base, 1.0f) : white();
    if (t == Technique::Dot3 || t == Technique::Dot3Cubemap) {
      if (mat.normal.image >= 0) o.normal = image_texture(mat.normal.image, "normal", mat.normal, mat.normal_scale);
      else o.normal = image_texture(mat.height.image, "bumpnormal", mat.height, mat.bump_multiplier);
    }
    if (t == Technique::Emboss || t == Technique::EmbossCombine) o.height = image_texture(mat.height.image, "height", mat.height, 1.0f);
    // The textures the technique derives (the emboss's halved heights, DOT3's cube map), as
    // the scene loader derives them for its objects: scenes/technique.cpp's descriptor table.
    derive_textures(scene, o);
    // The part's mesh.
    const std::string mesh_name = prefix + "/part" + std::to_string(k);
    if (!scene.meshes.contains(mesh_name)) {
      MeshDef def;
      def.pointer = o.pointer;
      def.mesh = part.mesh;
      def.has_normals = def.mesh.normals.size() == def.mesh.positions.size();
      def.has_uvs = part.has_uvs;
      def.has_tangents = part.has_tangents;
      auto g = std::make_shared<Geometry>();
      g->arrays = mesh_vertex_arrays(def.mesh, kMaxTextureUnits);
      g->indices = def.mesh.indices;
      def.geometry = std::move(g);
      scene.meshes[mesh_name] = std::move(def);
    }
    o.mesh = mesh_name;
    out.push_back(std::move(o));
  }
  for (const auto& [what, count] : fallbacks)
    warnings.push_back(file + ": technique " + what + ": " + std::to_string(count) + " part" + (count == 1 ? "" : "s"));
  if (singular > 0) warnings.push_back(file + ": skipped " + std::to_string(singular) + " part(s) whose node matrix is singular");
}

MeshDef model_mesh(const sj::Node& n, const std::string& base_dir, const SceneLimits& limits, const std::string& scene_file) {
  const bool gltf = n.has("gltf");
  if (gltf && n.has("obj")) n.fail("a mesh takes \"gltf\" or \"obj\", not both");
  if (gltf)
    n.expect_object({"gltf", "description"}, "a glTF model mesh");
  else
    n.expect_object({"obj", "description", "flat_normals"}, "an OBJ model mesh");
  const sj::Node f = n.at(gltf ? "gltf" : "obj");
  fs::path p(f.string());
  if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
  const std::string path = p.lexically_normal().string();
  ModelOptions o = model_options(limits);
  if (auto v = n.find("flat_normals")) o.flat_normals = v->boolean();
  Model m;
  try {
    m = gltf ? load_gltf(path, o) : load_obj_model(path, o);
  } catch (const SceneError& e) {
    if (e.where.empty()) f.fail("cannot use model " + std::string(e.what()));
    throw SceneError(e.file, e.where, e.message + " (mesh " + f.where() + " of " + (scene_file.empty() ? "the scene" : scene_file) + ")");
  }
  MeshDef def;
  def.pointer = n.pointer();
  def.mesh = merged_mesh(m);
  def.has_normals = true;
  def.has_uvs = std::all_of(m.parts.begin(), m.parts.end(), [](const ModelPart& q) { return q.has_uvs; });
  auto g = std::make_shared<Geometry>();
  g->arrays = mesh_vertex_arrays(def.mesh, kMaxTextureUnits);
  g->indices = def.mesh.indices;
  def.geometry = std::move(g);
  def.model = std::make_shared<const Model>(std::move(m));
  return def;
}

Camera model_camera(const Model& model, int* width_hint, int* height_hint) {
  Camera c;
  if (!model.cameras.empty()) {
    const ModelCamera& m = model.cameras.front();
    c.eye = m.eye;
    c.target = m.target;
    c.up = m.up;
    c.perspective = m.perspective;
    c.fov_y_degrees = m.fov_y_degrees;
    c.near = m.near;
    c.far = m.far;
    c.ortho_height = m.ortho_height;
    if (width_hint && height_hint && m.aspect > 0 && std::isfinite(m.aspect)) {
      *height_hint = 512;
      *width_hint = std::clamp(static_cast<int>(std::lround(512.0 * m.aspect)), 16, 4096);
    }
    return c;
  }
  const glm::vec3 center = 0.5f * (model.bounds_min + model.bounds_max);
  const float radius = std::max(0.5f * glm::length(model.bounds_max - model.bounds_min), 1e-4f);
  const float distance = radius / std::sin(glm::radians(c.fov_y_degrees * 0.5f)) * 1.05f;
  const glm::vec3 dir = glm::normalize(glm::vec3(0.45f, 0.35f, 1.0f));
  c.eye = center + dir * distance;
  c.target = center;
  c.up = {0, 1, 0};
  c.near = std::max(distance - 1.5f * radius, distance * 0.01f);
  c.far = distance + 1.5f * radius;
  return c;
}

glm::vec3 model_light_position(const Model& model, const Camera& camera) {
  const float radius = std::max(0.5f * glm::length(model.bounds_max - model.bounds_min), 1e-4f);
  glm::vec3 fwd = camera.target - camera.eye;
  if (!(glm::length(fwd) > 0)) fwd = {0, 0, -1};
  fwd = glm::normalize(fwd);
  glm::vec3 right = glm::cross(fwd, camera.up);
  right = glm::length(right) > 0 ? glm::normalize(right) : glm::vec3(1, 0, 0);
  const glm::vec3 up = glm::cross(right, fwd);
  return camera.eye + radius * (1.5f * up - 1.5f * right);
}

Scene model_scene(const std::string& path, std::optional<Technique> technique, const SceneLimits& limits, bool flat_normals) {
  ModelOptions o = model_options(limits);
  o.flat_normals = flat_normals;
  const Model model = load_model(path, o);
  Scene s;
  s.file = path;
  s.base_dir = fs::path(path).parent_path().string();
  s.width = s.height = 512;
  s.clear_color = {26, 26, 31, 255};
  s.camera = model_camera(model, &s.width, &s.height);
  Light l;
  l.position = model_light_position(model, s.camera);
  l.ambient = 0.1f;
  s.light = l;
  Object proto;
  proto.pointer = fs::path(path).filename().string();
  append_model_objects(s, model, "#model", proto, technique, s.objects, s.warnings);
  if (s.objects.empty()) throw SceneError(path, "", "has nothing ffraster can draw");
  return s;
}

}  // namespace ffr
