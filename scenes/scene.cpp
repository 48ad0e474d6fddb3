// scenes/scene.cpp — loading scene files (scenes/README.md), the entry: SceneLimits, the small
// Scene and Pass members, load_scene/parse_scene and the loader's top level and framebuffer.
// Every key is read through a located Node, every value is range-checked, every size is checked
// against SceneLimits before anything is allocated. The loader's other sections are in
// scene_textures.cpp, scene_meshes.cpp, scene_passes.cpp and scene_objects.cpp (scene_loader.h).
#include "scenes/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "combiners/combine.h"
#include "raster/fixed.h"
#include "scenes/input_file.h"
#include "scenes/model.h"
#include "scenes/normalmap.h"
#include "scenes/scene_json.h"
#include "scenes/scene_loader.h"
#include "scenes/scene_names.h"
#include "scenes/tangent.h"
#include "scenes/technique.h"
#include "scenes/texgen.h"

namespace ffr {

using sj::Node;

// ---------------------------------------------------------------------------------------------
// Limits

ImageLimits SceneLimits::image_limits() const {
  ImageLimits l;
  l.max_width = static_cast<int>(std::min<std::int64_t>(max_texture_side, kMaxTextureSize));
  l.max_height = l.max_width;
  l.max_pixels = max_texture_texels;
  l.raise_hint = "raise it with --limit texture_side=N or texture_texels=N";
  return l;
}

MeshLimits SceneLimits::mesh_limits() const {
  MeshLimits l;
  l.max_file_bytes = static_cast<std::uint64_t>(max_obj_bytes);
  l.max_vertices = static_cast<std::uint64_t>(max_vertices);
  l.max_indices = static_cast<std::uint64_t>(max_indices);
  return l;
}

namespace {
struct LimitField {
  std::string_view name;
  std::int64_t SceneLimits::*field;
  std::int64_t max;
  std::string_view meaning;
};
constexpr std::int64_t kHuge = std::int64_t{1} << 40;
const LimitField kLimitFields[] = {
    // raster's fixed-point budget (raster/fixed.h) is the hard maximum of a side.
    {"framebuffer_side", &SceneLimits::max_framebuffer_side, kMaxFramebufferSize, "largest framebuffer width or height"},
    {"framebuffer_pixels", &SceneLimits::max_framebuffer_pixels, kHuge, "largest framebuffer width x height"},
    {"texture_side", &SceneLimits::max_texture_side, kMaxTextureSize, "largest texture width or height"},
    {"texture_texels", &SceneLimits::max_texture_texels, kHuge, "largest texture width x height (per face)"},
    {"vertices", &SceneLimits::max_vertices, std::int64_t{1} << 32, "most vertices in one mesh"},
    {"indices", &SceneLimits::max_indices, std::int64_t{1} << 34, "most indices (3 per triangle) in one mesh"},
    {"passes", &SceneLimits::max_passes, 1 << 24, "most passes in one frame"},
    {"scene_bytes", &SceneLimits::max_scene_bytes, kHuge, "largest scene file"},
    {"obj_bytes", &SceneLimits::max_obj_bytes, kHuge, "largest OBJ file"},
    {"frames", &SceneLimits::max_frames, std::int64_t{1} << 31, "most animation frames"},
};
}  // namespace

std::string SceneLimits::set(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos) return "expected NAME=VALUE, got \"" + std::string(assignment) + "\"";
  const std::string_view key = assignment.substr(0, eq);
  const std::string value(assignment.substr(eq + 1));
  std::vector<std::string_view> names;
  for (const auto& f : kLimitFields) {
    names.push_back(f.name);
    if (f.name != key) continue;
    std::int64_t v = 0;
    std::size_t used = 0;
    try {
      v = std::stoll(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || value.empty() || v < 1 || v > f.max)
      return "limit " + std::string(key) + " must be an integer in [1, " + std::to_string(f.max) + "], got \"" + value + "\"";
    this->*f.field = v;
    return {};
  }
  return "unknown limit \"" + std::string(key) + "\"" + sj::did_you_mean(key, names) + " (limits: " + sj::join_or(names) + ")";
}

std::string SceneLimits::describe() const {
  std::ostringstream s;
  for (const auto& f : kLimitFields) s << "  " << f.name << "=" << this->*f.field << "  (" << f.meaning << ")\n";
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// Small shared pieces

void Pass::bind_textures() {
  for (int u = 0; u < kMaxTextureUnits; ++u) state.textures[u] = textures[u].get();
}

bool Scene::animated() const {
  if (light && light->orbit) return true;
  for (const Object& o : objects)
    if (o.spin) return true;
  return false;
}

std::string_view technique_name(Technique t) { return names::of(t); }

// ---------------------------------------------------------------------------------------------
// The loader: the top level and the framebuffer (the other sections have their own files)

namespace scene_detail {

Scene Loader::load(const sj::Json& json) {
  Node root(file_, json);
  root.expect_object({"description", "framebuffer", "textures", "meshes", "camera", "light", "objects", "passes"},
                     "a scene (the top level)");
  scene_.file = file_;
  scene_.base_dir = base_dir_;
  if (auto d = root.find("description")) d->string();
  if (auto fb = root.find("framebuffer")) framebuffer(*fb);
  if (auto t = root.find("textures")) textures(*t);
  if (auto m = root.find("meshes")) meshes(*m);
  if (auto c = root.find("camera")) camera(*c);
  if (auto l = root.find("light")) light(*l);
  if (auto o = root.find("objects")) objects(*o);
  if (auto p = root.find("passes")) passes(*p);
  if (!root.has("objects") && !root.has("passes"))
    root.fail("a scene needs \"objects\" (techniques) or \"passes\" (raw GL state), or both; it has neither");
  return std::move(scene_);
}

void Loader::check_framebuffer_size(const Node& where, std::int64_t w, std::int64_t h) {
  if (w * h > limits_.max_framebuffer_pixels)
    where.fail("framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " has more than the limit of " +
               std::to_string(limits_.max_framebuffer_pixels) + " pixels (raise it with --limit framebuffer_pixels=N)");
}

void Loader::framebuffer(const Node& n) {
  n.expect_object({"width", "height", "clear_color", "clear_depth"}, "framebuffer");
  const std::int64_t side = limits_.max_framebuffer_side;
  std::int64_t w = scene_.width, h = scene_.height;
  if (auto v = n.find("width")) w = v->integer(1, side);
  if (auto v = n.find("height")) h = v->integer(1, side);
  check_framebuffer_size(n, w, h);
  scene_.width = static_cast<int>(w);
  scene_.height = static_cast<int>(h);
  if (auto v = n.find("clear_color")) scene_.clear_color = read_rgba8(*v);
  if (auto v = n.find("clear_depth")) scene_.clear_depth = v->number(0.0, 1.0);
}

}  // namespace scene_detail

Scene parse_scene(std::string_view text, const std::string& file, const std::string& base_dir, const SceneLimits& limits) {
  if (static_cast<std::int64_t>(text.size()) > limits.max_scene_bytes)
    throw SceneError(file, "", "the scene is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                                   std::to_string(limits.max_scene_bytes) + " (raise it with --limit scene_bytes=N)");
  const sj::Json json = sj::parse(text, file);
  return scene_detail::Loader(file, base_dir, limits).load(json);
}

Scene load_scene(const std::string& path, const SceneLimits& limits) {
  // A FIFO or device is read to its end (`ffraster render <(generate) ...`), at most the limit.
  const std::string text = read_input_file(path, "a scene file", FileKind::RegularOrStream,
                                           static_cast<std::uint64_t>(limits.max_scene_bytes), "raise it with --limit scene_bytes=N");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene(text, path, dir, limits);
}

}  // namespace ffr
