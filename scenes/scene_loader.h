// scenes/scene_loader.h — private to the scene loader's parts: the Loader class that reads a
// scene file (scenes/README.md) into a Scene, and the small located readers its parts share.
// Its members are defined by section: scene.cpp (the top level, the framebuffer),
// scene_textures.cpp, scene_meshes.cpp, scene_passes.cpp and scene_objects.cpp.
#pragma once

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
#include "scenes/scene_names.h"
#include "scenes/tangent.h"
#include "scenes/technique.h"
#include "scenes/texgen.h"

namespace ffr::scene_detail {

using sj::Node;


template <class E>
inline E read_name(const Node& n, std::string_view what) {
  return n.name<E>(names::table<E>(), what);
}

// A colour: 3 or 4 components in [0, 1] (alpha 1 when 3).
inline glm::vec4 read_color(const Node& n) {
  const auto v = n.numbers_between(3, 4, 0.0, 1.0);
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
          v.size() == 4 ? static_cast<float>(v[3]) : 1.0f};
}

// GL's float -> unsigned byte conversion for state (§2.14.9): round to nearest, ties to even.
inline std::uint8_t to_byte(float c) { return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }
inline Rgba8 to_rgba8(glm::vec4 c) { return {to_byte(c.r), to_byte(c.g), to_byte(c.b), to_byte(c.a)}; }

inline Rgba8 read_rgba8(const Node& n) { return to_rgba8(read_color(n)); }

inline glm::vec3 read_vec3(const Node& n, double lo = -1e30, double hi = 1e30) {
  const auto v = n.numbers(3, lo, hi);
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

inline glm::vec3 read_direction(const Node& n) {
  const glm::vec3 v = read_vec3(n, -1e6, 1e6);
  if (glm::length(v) < 1e-6f) n.fail("expected a non-zero direction, got [0, 0, 0]");
  return v;
}

// "identity", 16 numbers in column-major order, or 4 columns of 4 numbers.
inline glm::mat4 read_matrix(const Node& n) {
  if (n.is_string()) {
    if (n.string() != "identity") n.fail("expected \"identity\" or 16 numbers (column-major), got " + n.describe());
    return glm::mat4(1.0f);
  }
  if (!n.is_array()) n.fail("expected \"identity\", 16 numbers (column-major) or 4 columns of 4 numbers, got " + n.describe());
  glm::mat4 m(1.0f);
  if (n.size() == 4 && n[0].is_array()) {
    for (int c = 0; c < 4; ++c) {
      const auto col = n[c].numbers(4, -1e30, 1e30);
      for (int r = 0; r < 4; ++r) m[c][r] = static_cast<float>(col[r]);
    }
    return m;
  }
  const auto v = n.numbers(16, -1e30, 1e30);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = static_cast<float>(v[static_cast<std::size_t>(c * 4 + r)]);
  return m;
}

// The names a scene file may refer to (derived and inline entries start with '#').
inline std::vector<std::string_view> keys_of(const auto& map) {
  std::vector<std::string_view> k;
  for (const auto& [name, def] : map)
    if (!name.starts_with('#')) k.push_back(name);
  return k;
}

inline bool is_mipmap_filter(Filter f) { return f != Filter::Nearest && f != Filter::Linear; }

inline std::string resolve_path(const std::string& base_dir, const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
  return p.lexically_normal().string();
}


// ---------------------------------------------------------------------------------------------
// The loader

class Loader {
 public:
  Loader(const std::string& file, std::string base_dir, const SceneLimits& limits)
      : file_(file), base_dir_(std::move(base_dir)), limits_(limits) {}

  Scene load(const sj::Json& json);

 private:
  // --- framebuffer -----------------------------------------------------------------------
  void check_framebuffer_size(const Node& where, std::int64_t w, std::int64_t h);

  void framebuffer(const Node& n);

  // --- textures --------------------------------------------------------------------------
  void check_texture_size(const Node& n, std::int64_t w, std::int64_t h);

  Image read_texture_file(const Node& n);

  // generator: {"pattern": "bricks", "width", "height", "columns", "rows", "octaves", "seed", "output"}
  // or {"pattern": "normalization_cube", "size", "rounding"}.
  struct Generated {
    std::optional<Image> image;
    std::optional<std::array<TexImage, 6>> cube;
  };

  Generated generator(const Node& n);

  Image normal_map(const Node& n, const Image& height);

  SamplerState sampler(const Node& n, SamplerState s);

  static constexpr std::string_view kSamplerKeys[] = {"min_filter", "mag_filter", "wrap", "wrap_s", "wrap_t", "wrap_r",
                                                      "border_color", "min_lod", "max_lod", "base_level", "max_level",
                                                      "lod_bias"};

  void textures(const Node& n);

  TextureDef texture(const Node& n);

  // "levels": [file, ...] (a 2D texture's mipmap chain from level 0, GL's glTexImage2D per level)
  // or "faces": six such arrays (a cube map's). The chain is used as given: a chain that does not
  // halve is incomplete for mipmapping filters, as in GL.
  TextureDef texture_levels(const Node& n);

  static BaseFormat default_format(int channels);

  // --- meshes ----------------------------------------------------------------------------
  void meshes(const Node& n);

  void check_vertex_count(const Node& n, std::int64_t vertices, std::int64_t indices);

  Mesh builtin(const Node& n);

  // Inline arrays. Fills `mesh` (for techniques) and `arrays` (for passes).
  void inline_mesh(const Node& n, Mesh& mesh, VertexArrays& a, std::vector<std::uint32_t>& indices, MeshDef& def);

  MeshDef mesh(const Node& n);

  // --- passes ----------------------------------------------------------------------------
  void passes(const Node& n);

  // {"clear": {"color": colour, "depth": number, "color_mask": [4 booleans], "scissor": [x, y, w, h]}}:
  // glClear of the buffers named (at least one of color and depth).
  Pass clear_pass(const Node& n);

  std::array<int, 4> scissor(const Node& v);

  static constexpr std::string_view kSourceKeys[2][3] = {{"source0_rgb", "source1_rgb", "source2_rgb"},
                                                         {"source0_alpha", "source1_alpha", "source2_alpha"}};
  // GL 1.5's spellings (SRCn_RGB) of the same keys.
  static constexpr std::string_view kSrcKeys[2][3] = {{"src0_rgb", "src1_rgb", "src2_rgb"}, {"src0_alpha", "src1_alpha", "src2_alpha"}};
  static constexpr std::string_view kOperandKeys[2][3] = {{"operand0_rgb", "operand1_rgb", "operand2_rgb"},
                                                          {"operand0_alpha", "operand1_alpha", "operand2_alpha"}};

  TexEnv env(const Node& n);

  BlendState blend(const Node& n);

  DepthState depth(const Node& n);
  LightingState lighting(const Node& n);

  Pass pass(const Node& n);

  void unit(const Node& n, int u, Pass& p, const MeshDef& md, int& set);

  // --- techniques layer ------------------------------------------------------------------
  void camera(const Node& n);

  Orbit orbit(const Node& n);

  void light(const Node& n);

  glm::mat4 transform(const Node& n);

  void objects(const Node& n);

  Object object(const Node& n, std::size_t index);

  const std::string& file_;
  std::string base_dir_;
  const SceneLimits& limits_;
  Scene scene_;
};

}  // namespace ffr::scene_detail
