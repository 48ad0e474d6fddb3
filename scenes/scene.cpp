// scenes/scene.cpp — loading scene files (scenes/README.md): every key is read through a located
// Node, every value is range-checked, every size is checked against SceneLimits before anything
// is allocated, and the result is a Scene whose passes are complete DrawStates.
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

namespace {

template <class E>
E read_name(const Node& n, std::string_view what) {
  return n.name<E>(names::table<E>(), what);
}

// A colour: 3 or 4 components in [0, 1] (alpha 1 when 3).
glm::vec4 read_color(const Node& n) {
  const auto v = n.numbers_between(3, 4, 0.0, 1.0);
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
          v.size() == 4 ? static_cast<float>(v[3]) : 1.0f};
}

// GL's float -> unsigned byte conversion for state (§2.14.9): round to nearest, ties to even.
std::uint8_t to_byte(float c) { return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }
Rgba8 to_rgba8(glm::vec4 c) { return {to_byte(c.r), to_byte(c.g), to_byte(c.b), to_byte(c.a)}; }

Rgba8 read_rgba8(const Node& n) { return to_rgba8(read_color(n)); }

glm::vec3 read_vec3(const Node& n, double lo = -1e30, double hi = 1e30) {
  const auto v = n.numbers(3, lo, hi);
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

glm::vec3 read_direction(const Node& n) {
  const glm::vec3 v = read_vec3(n, -1e6, 1e6);
  if (glm::length(v) < 1e-6f) n.fail("expected a non-zero direction, got [0, 0, 0]");
  return v;
}

// "identity", 16 numbers in column-major order, or 4 columns of 4 numbers.
glm::mat4 read_matrix(const Node& n) {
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
std::vector<std::string_view> keys_of(const auto& map) {
  std::vector<std::string_view> k;
  for (const auto& [name, def] : map)
    if (!name.starts_with('#')) k.push_back(name);
  return k;
}

bool is_mipmap_filter(Filter f) { return f != Filter::Nearest && f != Filter::Linear; }

std::string resolve_path(const std::string& base_dir, const std::string& path) {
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

  Scene load(const sj::Json& json) {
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

 private:
  // --- framebuffer -----------------------------------------------------------------------
  void check_framebuffer_size(const Node& where, std::int64_t w, std::int64_t h) {
    if (w * h > limits_.max_framebuffer_pixels)
      where.fail("framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " has more than the limit of " +
                 std::to_string(limits_.max_framebuffer_pixels) + " pixels (raise it with --limit framebuffer_pixels=N)");
  }

  void framebuffer(const Node& n) {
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

  // --- textures --------------------------------------------------------------------------
  void check_texture_size(const Node& n, std::int64_t w, std::int64_t h) {
    const std::int64_t side = limits_.max_texture_side;
    if (w < 1 || h < 1 || w > side || h > side)
      n.fail("texture size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1.." + std::to_string(side) +
             " (raise it with --limit texture_side=N, at most " + std::to_string(kMaxTextureSize) + ")");
    if (w * h > limits_.max_texture_texels)
      n.fail("texture " + std::to_string(w) + "x" + std::to_string(h) + " has more than the limit of " +
             std::to_string(limits_.max_texture_texels) + " texels (raise it with --limit texture_texels=N)");
  }

  Image read_texture_file(const Node& n) {
    const std::string path = resolve_path(base_dir_, n.string());
    Image img;
    try {
      img = read_image(path, limits_.image_limits());
    } catch (const SceneError& e) {
      n.fail(std::string("cannot use image ") + e.what());
    }
    check_texture_size(n, img.width, img.height);
    return img;
  }

  // generator: {"pattern": "bricks", "width", "height", "columns", "rows", "octaves", "seed", "output"}
  // or {"pattern": "normalization_cube", "size", "rounding"}.
  struct Generated {
    std::optional<Image> image;
    std::optional<std::array<TexImage, 6>> cube;
  };

  Generated generator(const Node& n) {
    if (!n.is_object()) n.fail("expected a generator object such as {\"pattern\": \"bricks\"}, got " + n.describe());
    const Node pn = n.at("pattern");
    static constexpr std::string_view kPatterns[] = {"bricks", "tiles", "checker", "noise", "normalization_cube"};
    const std::string& pattern = pn.string();
    if (std::find(std::begin(kPatterns), std::end(kPatterns), pattern) == std::end(kPatterns))
      pn.fail("unknown pattern \"" + pattern + "\"" + sj::did_you_mean(pattern, kPatterns) + " (expected " +
              sj::join_or(kPatterns) + ")");
    Generated g;
    if (pattern == "normalization_cube") {
      n.expect_object({"pattern", "size", "rounding"}, "a normalization_cube generator");
      int size = 64;
      if (auto s = n.find("size")) size = s->int32(1, 4096);
      check_texture_size(n, size, size);
      CubeMapRounding r = CubeMapRounding::Truncate;
      if (auto v = n.find("rounding")) r = read_name<CubeMapRounding>(*v, "rounding");
      g.cube = normalization_cube_map(size, r);
      return g;
    }
    n.expect_object({"pattern", "width", "height", "size", "columns", "rows", "octaves", "seed", "output"},
                    "a " + pattern + " generator");
    const Pattern p = *pattern_from_name(pattern);
    PatternParams params = default_params(p);
    std::int64_t w = 256, h = 256;
    const std::int64_t side = limits_.max_texture_side;
    if (auto s = n.find("size")) w = h = s->integer(1, side);
    if (auto s = n.find("width")) w = s->integer(1, side);
    if (auto s = n.find("height")) h = s->integer(1, side);
    check_texture_size(n, w, h);
    if (auto v = n.find("columns")) params.columns = v->int32(1, static_cast<int>(w));
    if (auto v = n.find("rows")) params.rows = v->int32(1, static_cast<int>(h));
    if (auto v = n.find("octaves")) params.octaves = v->int32(1, 16);
    if (auto v = n.find("seed")) params.seed = static_cast<std::uint32_t>(v->integer(0, 0xFFFFFFFFll));
    bool height = false;
    if (auto v = n.find("output")) {
      static constexpr std::string_view kOutputs[] = {"color", "height"};
      const std::string& o = v->string();
      if (o != "color" && o != "height")
        v->fail("unknown output \"" + o + "\"" + sj::did_you_mean(o, kOutputs) + " (expected color or height)");
      height = o == "height";
    }
    GeneratedTexture t;
    try {
      t = generate_texture(p, static_cast<int>(w), static_cast<int>(h), params, limits_.image_limits());
    } catch (const SceneError& e) {
      n.fail(e.message);
    } catch (const std::invalid_argument& e) {
      n.fail(e.what());
    }
    g.image = height ? std::move(t.height) : std::move(t.color);
    return g;
  }

  Image normal_map(const Node& n, const Image& height) {
    n.expect_object({"strength", "gradient", "edges"}, "normal_map");
    NormalMapOptions o;
    if (auto v = n.find("strength")) o.strength = v->number(-1000.0, 1000.0);
    if (auto v = n.find("gradient")) o.gradient = read_name<HeightGradient>(*v, "gradient");
    if (auto v = n.find("edges")) o.edges = read_name<HeightEdges>(*v, "edges");
    try {
      return height_to_normal_map(height, o);
    } catch (const std::invalid_argument& e) {
      n.fail(e.what());
    }
  }

  SamplerState sampler(const Node& n, SamplerState s) {
    if (auto v = n.find("min_filter")) s.min_filter = read_name<Filter>(*v, "min_filter");
    if (auto v = n.find("mag_filter")) {
      s.mag_filter = read_name<Filter>(*v, "mag_filter");
      if (is_mipmap_filter(s.mag_filter)) v->fail("mag_filter must be nearest or linear, got \"" + v->string() + "\"");
    }
    if (auto v = n.find("wrap")) s.wrap_s = s.wrap_t = s.wrap_r = read_name<Wrap>(*v, "wrap");
    if (auto v = n.find("wrap_s")) s.wrap_s = read_name<Wrap>(*v, "wrap_s");
    if (auto v = n.find("wrap_t")) s.wrap_t = read_name<Wrap>(*v, "wrap_t");
    if (auto v = n.find("wrap_r")) s.wrap_r = read_name<Wrap>(*v, "wrap_r");
    if (auto v = n.find("border_color")) s.border_color = read_rgba8(*v);
    if (auto v = n.find("min_lod")) s.min_lod = v->number_f(-1000, 1000);
    if (auto v = n.find("max_lod")) s.max_lod = v->number_f(-1000, 1000);
    if (auto v = n.find("base_level")) s.base_level = v->int32(0, 1000);
    if (auto v = n.find("max_level")) s.max_level = v->int32(0, 1000);
    if (auto v = n.find("lod_bias")) s.lod_bias = v->number_f(-kMaxTextureLodBias, kMaxTextureLodBias);
    return s;
  }

  static constexpr std::string_view kSamplerKeys[] = {"min_filter", "mag_filter", "wrap", "wrap_s", "wrap_t", "wrap_r",
                                                      "border_color", "min_lod", "max_lod", "base_level", "max_level",
                                                      "lod_bias"};

  void textures(const Node& n) {
    if (!n.is_object()) n.fail("expected an object of named textures, got " + n.describe());
    for (auto it = n.json().begin(); it != n.json().end(); ++it) {
      const Node t(file_, it.value(), n.pointer() + "/" + sj::escape_token(it.key()));
      if (it.key().empty() || it.key()[0] == '#') t.fail("texture names must not be empty or start with '#' (reserved for derived textures)");
      scene_.textures[it.key()] = texture(t);
    }
  }

  TextureDef texture(const Node& n) {
    std::vector<std::string_view> keys = {"description", "file", "levels", "faces", "generator", "format", "mipmaps", "normal_map"};
    keys.insert(keys.end(), std::begin(kSamplerKeys), std::end(kSamplerKeys));
    n.expect_object(keys, "a texture");
    const int sources = n.has("file") + n.has("levels") + n.has("faces") + n.has("generator");
    if (sources != 1)
      n.fail(sources == 0 ? "a texture needs one of \"file\", \"levels\" (a mipmap chain), \"faces\" (a cube map) or \"generator\""
                          : "a texture takes only one of \"file\", \"levels\", \"faces\" and \"generator\"");
    if (n.has("levels") || (n.has("faces") && n.at("faces").is_array() && n.at("faces").size() == 6 && n.at("faces")[0].is_array()))
      return texture_levels(n);
    TextureDef def;
    def.pointer = n.pointer();
    def.sampler = sampler(n, SamplerState{});
    bool mipmaps = is_mipmap_filter(def.sampler.min_filter);
    if (auto v = n.find("mipmaps")) mipmaps = v->boolean();

    std::optional<Image> image;
    std::array<TexImage, 6> faces{};
    bool cube = false;
    if (auto f = n.find("file")) {
      image = read_texture_file(*f);
    } else if (auto g = n.find("generator")) {
      Generated gen = generator(*g);
      if (gen.cube) {
        cube = true;
        faces = std::move(*gen.cube);
      } else {
        image = std::move(gen.image);
      }
    } else {
      const Node fl = n.at("faces");
      fl.expect_array(6, 6, "an array of 6 image files (+x, -x, +y, -y, +z, -z)");
      cube = true;
      std::optional<BaseFormat> fmt;
      if (auto v = n.find("format")) fmt = read_name<BaseFormat>(*v, "format");
      for (std::size_t i = 0; i < 6; ++i) {
        const Image img = read_texture_file(fl[i]);
        if (img.width != img.height) fl[i].fail("a cube map face must be square, this one is " + std::to_string(img.width) + "x" + std::to_string(img.height));
        const BaseFormat f = fmt.value_or(default_format(img.channels));
        if (std::string why = channel_fit_error(img.channels, f); !why.empty()) fl[i].fail(why);
        faces[i] = to_teximage(img, f);
      }
    }

    if (auto nm = n.find("normal_map")) {
      if (!image) nm->fail("normal_map converts a 2D height image; it cannot apply to a cube map");
      image = normal_map(*nm, *image);
    }

    try {
      if (cube) {
        BaseFormat f = BaseFormat::Rgb;
        if (auto v = n.find("format")) f = read_name<BaseFormat>(*v, "format");
        std::array<std::vector<TexImage>, 6> levels;
        for (int i = 0; i < 6; ++i) levels[i].push_back(std::move(faces[i]));
        Texture t = Texture::make_cube(f, std::move(levels));
        if (mipmaps) t.generate_mipmaps();
        def.texture = std::make_shared<const Texture>(std::move(t));
      } else {
        BaseFormat f = default_format(image->channels);
        if (auto v = n.find("format")) {
          f = read_name<BaseFormat>(*v, "format");
          if (std::string why = channel_fit_error(image->channels, f); !why.empty()) v->fail(why);
        }
        Texture t = Texture::make_2d(f, {to_teximage(*image, f)});
        if (mipmaps) t.generate_mipmaps();
        def.texture = std::make_shared<const Texture>(std::move(t));
      }
    } catch (const std::invalid_argument& e) {
      n.fail(e.what());
    }
    return def;
  }

  // "levels": [file, ...] (a 2D texture's mipmap chain from level 0, GL's glTexImage2D per level)
  // or "faces": six such arrays (a cube map's). The chain is used as given: a chain that does not
  // halve is incomplete for mipmapping filters, as in GL.
  TextureDef texture_levels(const Node& n) {
    if (auto v = n.find("mipmaps")) v->fail("\"mipmaps\" builds a chain; a texture with its levels given has one");
    if (auto v = n.find("normal_map")) v->fail("normal_map converts one height image, not a chain of levels");
    TextureDef def;
    def.pointer = n.pointer();
    def.sampler = sampler(n, SamplerState{});
    std::optional<BaseFormat> fmt;
    if (auto v = n.find("format")) fmt = read_name<BaseFormat>(*v, "format");
    auto chain = [&](const Node& l) {
      const std::size_t count = l.expect_array(1, Texture::kMaxPackedLevels, "an array of image files, level 0 first");
      std::vector<TexImage> out;
      for (std::size_t i = 0; i < count; ++i) {
        const Image img = read_texture_file(l[i]);
        const BaseFormat f = fmt.value_or(default_format(img.channels));
        if (std::string why = channel_fit_error(img.channels, f); !why.empty()) l[i].fail(why);
        if (!fmt) fmt = f;
        out.push_back(to_teximage(img, f));
      }
      return out;
    };
    try {
      if (auto l = n.find("levels")) {
        std::vector<TexImage> levels = chain(*l);
        def.texture = std::make_shared<const Texture>(Texture::make_2d(*fmt, std::move(levels)));
      } else {
        const Node fl = n.at("faces");
        std::array<std::vector<TexImage>, 6> faces;
        for (std::size_t i = 0; i < 6; ++i) faces[i] = chain(fl[i]);
        def.texture = std::make_shared<const Texture>(Texture::make_cube(*fmt, std::move(faces)));
      }
    } catch (const std::invalid_argument& e) {
      n.fail(e.what());
    }
    return def;
  }

  static BaseFormat default_format(int channels) {
    switch (channels) {
      case 1: return BaseFormat::Luminance;
      case 2: return BaseFormat::LuminanceAlpha;
      case 3: return BaseFormat::Rgb;
      default: return BaseFormat::Rgba;
    }
  }

  // --- meshes ----------------------------------------------------------------------------
  void meshes(const Node& n) {
    if (!n.is_object()) n.fail("expected an object of named meshes, got " + n.describe());
    for (auto it = n.json().begin(); it != n.json().end(); ++it) {
      const Node m(file_, it.value(), n.pointer() + "/" + sj::escape_token(it.key()));
      if (it.key().empty() || it.key()[0] == '#') m.fail("mesh names must not be empty or start with '#' (reserved for inline object meshes)");
      scene_.meshes[it.key()] = mesh(m);
    }
  }

  void check_vertex_count(const Node& n, std::int64_t vertices, std::int64_t indices) {
    if (vertices > limits_.max_vertices)
      n.fail("the mesh would have " + std::to_string(vertices) + " vertices, more than the limit of " +
             std::to_string(limits_.max_vertices) + " (raise it with --limit vertices=N)");
    if (indices > limits_.max_indices)
      n.fail("the mesh would have " + std::to_string(indices) + " indices, more than the limit of " +
             std::to_string(limits_.max_indices) + " (raise it with --limit indices=N)");
  }

  Mesh builtin(const Node& n) {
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
  void inline_mesh(const Node& n, Mesh& mesh, VertexArrays& a, std::vector<std::uint32_t>& indices, MeshDef& def) {
    n.expect_object({"description", "tangents", "positions", "colors", "secondary_colors", "normals", "texcoords", "fog_coords", "indices"},
                    "an inline mesh (or use \"builtin\" or \"file\")");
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
    if (auto ix = n.find("indices")) {
      const std::size_t ni = ix->expect_array(3, SIZE_MAX, "an array of vertex indices, three per triangle");
      check_vertex_count(*ix, static_cast<std::int64_t>(count), static_cast<std::int64_t>(ni));
      if (ni % 3 != 0) ix->fail("has " + std::to_string(ni) + " indices, not a multiple of 3 (independent triangles)");
      indices.reserve(ni);
      for (std::size_t i = 0; i < ni; ++i) {
        const Node e = (*ix)[i];
        if (!e.is_number()) e.fail("expected a vertex index, got " + e.describe());
        const std::int64_t k = e.integer(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
        if (k < 0 || k >= static_cast<std::int64_t>(count))
          e.fail("index " + std::to_string(k) + " is past the vertex count (" + std::to_string(count) + " vertices: 0.." +
                 std::to_string(count - 1) + ")");
        indices.push_back(static_cast<std::uint32_t>(k));
      }
    } else {
      if (count % 3 != 0)
        pos.fail("has " + std::to_string(count) + " vertices and there are no \"indices\": without indices the vertex count must be a multiple of 3");
      for (std::size_t i = 0; i < count; ++i) indices.push_back(static_cast<std::uint32_t>(i));
    }
    mesh.indices = indices;
  }

  MeshDef mesh(const Node& n) {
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
    if (def.has_normals && def.has_uvs) {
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

  // --- passes ----------------------------------------------------------------------------
  void passes(const Node& n) {
    const std::size_t count = n.expect_array(0, SIZE_MAX, "an array of passes");
    if (static_cast<std::int64_t>(count) > limits_.max_passes)
      n.fail("has " + std::to_string(count) + " passes, more than the limit of " + std::to_string(limits_.max_passes) +
             " (raise it with --limit passes=N)");
    for (std::size_t i = 0; i < count; ++i) scene_.passes.push_back(n[i].has("clear") ? clear_pass(n[i]) : pass(n[i]));
  }

  // {"clear": {"color": colour, "depth": number, "color_mask": [4 booleans], "scissor": [x, y, w, h]}}:
  // glClear of the buffers named (at least one of color and depth).
  Pass clear_pass(const Node& n) {
    n.expect_object({"clear", "name", "description"}, "a clear pass");
    Pass p;
    p.label = n.pointer();
    if (auto v = n.find("name")) p.label += " (" + v->string() + ")";
    if (auto v = n.find("description")) v->string();
    const Node c = n.at("clear");
    c.expect_object({"color", "depth", "color_mask", "scissor"}, "a clear");
    ClearPass cp;
    if (auto v = c.find("color")) cp.color = true, cp.color_value = read_rgba8(*v);
    if (auto v = c.find("depth")) cp.depth = true, cp.depth_value = v->number(0.0, 1.0);
    if (!cp.color && !cp.depth) c.fail("a clear names \"color\", \"depth\" or both");
    if (auto v = c.find("color_mask")) {
      v->expect_array(4, 4, "[red, green, blue, alpha] booleans");
      for (std::size_t i = 0; i < 4; ++i) cp.color_mask[i] = (*v)[i].boolean();
    }
    if (auto v = c.find("scissor")) cp.scissor = scissor(*v);
    p.clear = cp;
    return p;
  }

  std::array<int, 4> scissor(const Node& v) {
    v.expect_array(4, 4, "[x, y, width, height] in pixels (GL window coordinates, origin at the bottom left)");
    const std::int64_t side = limits_.max_framebuffer_side;
    return {v[0].int32(static_cast<int>(-side), static_cast<int>(side)), v[1].int32(static_cast<int>(-side), static_cast<int>(side)),
            v[2].int32(0, static_cast<int>(side)), v[3].int32(0, static_cast<int>(side))};
  }

  static constexpr std::string_view kSourceKeys[2][3] = {{"source0_rgb", "source1_rgb", "source2_rgb"},
                                                         {"source0_alpha", "source1_alpha", "source2_alpha"}};
  // GL 1.5's spellings (SRCn_RGB) of the same keys.
  static constexpr std::string_view kSrcKeys[2][3] = {{"src0_rgb", "src1_rgb", "src2_rgb"}, {"src0_alpha", "src1_alpha", "src2_alpha"}};
  static constexpr std::string_view kOperandKeys[2][3] = {{"operand0_rgb", "operand1_rgb", "operand2_rgb"},
                                                          {"operand0_alpha", "operand1_alpha", "operand2_alpha"}};

  TexEnv env(const Node& n) {
    std::vector<std::string_view> keys = {"mode", "combine_rgb", "combine_alpha", "rgb_scale", "alpha_scale", "env_color"};
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < 3; ++i) {
        keys.push_back(kSourceKeys[c][i]);
        keys.push_back(kSrcKeys[c][i]);
        keys.push_back(kOperandKeys[c][i]);
      }
    n.expect_object(keys, "a texture environment");
    TexEnv e;
    if (auto v = n.find("mode")) e.mode = read_name<TexEnvMode>(*v, "texture_env_mode");
    if (auto v = n.find("combine_rgb")) e.combine_rgb = read_name<CombineFunc>(*v, "combine_rgb");
    if (auto v = n.find("combine_alpha")) {
      e.combine_alpha = read_name<CombineFunc>(*v, "combine_alpha");
      if (is_dot3(e.combine_alpha))
        v->fail("combine_alpha cannot be \"" + v->string() + "\": DOT3 functions are for combine_rgb only (use dot3_rgba there to write alpha)");
    }
    for (int c = 0; c < 2; ++c) {
      for (int i = 0; i < 3; ++i) {
        auto a = n.find(kSourceKeys[c][i]);
        auto b = n.find(kSrcKeys[c][i]);
        if (a && b) b->fail(std::string(kSrcKeys[c][i]) + " and " + std::string(kSourceKeys[c][i]) + " are the same state; give one");
        if (auto v = a ? a : b) (c == 0 ? e.source_rgb : e.source_alpha)[i] = read_name<Source>(*v, kSourceKeys[c][i]);
        if (auto v = n.find(kOperandKeys[c][i])) {
          const Operand o = read_name<Operand>(*v, kOperandKeys[c][i]);
          if (c == 1 && o != Operand::SrcAlpha && o != Operand::OneMinusSrcAlpha)
            v->fail("an alpha operand must be src_alpha or one_minus_src_alpha, got \"" + v->string() + "\"");
          (c == 0 ? e.operand_rgb : e.operand_alpha)[i] = o;
        }
      }
    }
    auto scale = [&](const char* key, int& out) {
      if (auto v = n.find(key)) {
        if (!v->is_number()) v->fail("expected 1, 2 or 4, got " + v->describe());
        const double d = v->number();
        if (d != 1 && d != 2 && d != 4) v->fail(std::string(key) + " must be 1, 2 or 4, got " + v->json().dump());
        out = static_cast<int>(d);
      }
    };
    scale("rgb_scale", e.rgb_scale);
    scale("alpha_scale", e.alpha_scale);
    if (auto v = n.find("env_color")) e.env_color = read_rgba8(*v);
    return e;
  }

  BlendState blend(const Node& n) {
    n.expect_object({"src", "dst", "src_rgb", "dst_rgb", "src_alpha", "dst_alpha", "equation", "equation_rgb", "equation_alpha", "color"},
                    "blend state");
    BlendState b;
    b.enabled = true;
    auto factor = [&](std::string_view both, std::string_view rgb, std::string_view alpha, BlendFactor& out_rgb, BlendFactor& out_alpha, bool dst) {
      if (auto v = n.find(both)) {
        if (n.has(rgb) || n.has(alpha))
          v->fail(std::string(both) + " sets both " + std::string(rgb) + " and " + std::string(alpha) + "; give either it or them");
        out_rgb = out_alpha = read_name<BlendFactor>(*v, "blend factor");
        if (dst && out_rgb == BlendFactor::SrcAlphaSaturate) v->fail("src_alpha_saturate is a source factor only");
      }
      for (auto [key, out] : {std::pair{rgb, &out_rgb}, std::pair{alpha, &out_alpha}}) {
        if (auto v = n.find(key)) {
          *out = read_name<BlendFactor>(*v, "blend factor");
          if (dst && *out == BlendFactor::SrcAlphaSaturate) v->fail("src_alpha_saturate is a source factor only");
        }
      }
    };
    factor("src", "src_rgb", "src_alpha", b.src_rgb, b.src_alpha, false);
    factor("dst", "dst_rgb", "dst_alpha", b.dst_rgb, b.dst_alpha, true);
    if (auto v = n.find("equation")) {
      if (n.has("equation_rgb") || n.has("equation_alpha")) v->fail("equation sets both equation_rgb and equation_alpha; give either it or them");
      b.equation_rgb = b.equation_alpha = read_name<BlendEquation>(*v, "blend equation");
    }
    if (auto v = n.find("equation_rgb")) b.equation_rgb = read_name<BlendEquation>(*v, "blend equation");
    if (auto v = n.find("equation_alpha")) b.equation_alpha = read_name<BlendEquation>(*v, "blend equation");
    if (auto v = n.find("color")) b.color = read_rgba8(*v);
    return b;
  }

  DepthState depth(const Node& n) {
    n.expect_object({"test", "func", "mask", "range"}, "depth state");
    DepthState d;
    if (auto v = n.find("test")) d.test = v->boolean();
    if (auto v = n.find("func")) d.func = read_name<CompareFunc>(*v, "depth func");
    if (auto v = n.find("mask")) d.mask = v->boolean();
    if (auto v = n.find("range")) {
      const auto r = v->numbers(2, 0.0, 1.0);
      d.range_near = r[0];
      d.range_far = r[1];
    }
    return d;
  }

  Pass pass(const Node& n) {
    n.expect_object({"name", "description", "mesh", "color", "secondary_color", "color_sum", "shade_model", "modelview", "projection",
                     "viewport", "scissor", "cull_face", "front_face", "alpha_test", "fog", "color_mask", "depth", "blend", "units"},
                    "a pass");
    Pass p;
    p.label = n.pointer();
    if (auto v = n.find("name")) p.label += " (" + v->string() + ")";
    if (auto v = n.find("description")) v->string();
    const Node mn = n.at("mesh");
    const std::string mesh_name = mn.reference(keys_of(scene_.meshes), "mesh");
    const MeshDef& md = scene_.meshes.at(mesh_name);
    DrawState& s = p.state;

    bool drop_colors = false;
    if (auto v = n.find("color")) {
      s.current_color = read_color(*v);
      drop_colors = !md.geometry->arrays.colors.empty();
    }
    if (auto v = n.find("secondary_color")) s.current_secondary_color = read_color(*v);
    if (auto v = n.find("color_sum")) s.fragment.color_sum = v->boolean();
    if (auto v = n.find("shade_model")) s.shade_model = read_name<ShadeModel>(*v, "shade_model");
    if (auto v = n.find("modelview")) s.modelview = read_matrix(*v);
    if (auto v = n.find("projection")) s.projection = read_matrix(*v);
    if (auto v = n.find("viewport")) {
      const Node& vp = *v;
      vp.expect_array(4, 4, "[x, y, width, height] in pixels (GL window coordinates, origin at the bottom left)");
      const std::int64_t side = limits_.max_framebuffer_side;
      s.viewport.x = vp[0].int32(static_cast<int>(-side), static_cast<int>(side));
      s.viewport.y = vp[1].int32(static_cast<int>(-side), static_cast<int>(side));
      s.viewport.width = vp[2].int32(1, static_cast<int>(side));
      s.viewport.height = vp[3].int32(1, static_cast<int>(side));
    }
    if (auto v = n.find("scissor")) {
      const auto sc = scissor(*v);
      s.scissor = {true, sc[0], sc[1], sc[2], sc[3]};
    }
    if (auto v = n.find("cull_face")) {
      if (v->is_bool()) {
        if (v->boolean()) v->fail("cull_face takes \"back\", \"front\", \"front_and_back\" or false");
      } else {
        s.cull.enabled = true;
        s.cull.mode = read_name<CullFace>(*v, "cull_face");
      }
    }
    if (auto v = n.find("front_face")) s.cull.front = read_name<FrontFace>(*v, "front_face");
    if (auto v = n.find("alpha_test")) {
      v->expect_object({"func", "ref"}, "alpha test state");
      s.fragment.alpha_test.enabled = true;
      if (auto f = v->find("func")) s.fragment.alpha_test.func = read_name<CompareFunc>(*f, "alpha func");
      if (auto f = v->find("ref")) s.fragment.alpha_test.ref = to_byte(f->number_f(0.0, 1.0));
    }
    if (auto v = n.find("fog")) {
      v->expect_object({"mode", "density", "start", "end", "color", "coord_src"}, "fog state");
      s.fragment.fog = true;
      if (auto f = v->find("mode")) s.fog.mode = read_name<FogMode>(*f, "fog mode");
      if (auto f = v->find("density")) s.fog.density = f->number_f(0.0, 1e6);
      if (auto f = v->find("start")) s.fog.start = f->number_f(-1e6, 1e6);
      if (auto f = v->find("end")) s.fog.end = f->number_f(-1e6, 1e6);
      if (auto f = v->find("color")) s.fragment.fog_color = read_rgba8(*f);
      if (auto f = v->find("coord_src")) s.fog.source = read_name<FogSource>(*f, "fog coord_src");
      if (s.fog.mode == FogMode::Linear && s.fog.start == s.fog.end)
        v->fail("linear fog needs start != end (GL leaves start == end undefined)");
      if (s.fog.source == FogSource::FogCoord && md.geometry->arrays.fog_coords.empty())
        v->fail("coord_src fog_coord needs \"fog_coords\" on mesh \"" + mesh_name + "\"");
    }
    if (auto v = n.find("color_mask")) {
      v->expect_array(4, 4, "[red, green, blue, alpha] booleans");
      for (std::size_t i = 0; i < 4; ++i) s.fragment.color_mask[i] = (*v)[i].boolean();
    }
    if (auto v = n.find("depth")) s.depth = depth(*v);
    if (auto v = n.find("blend")) s.fragment.blend = blend(*v);

    std::array<int, kMaxTextureUnits> set_for_unit{};
    for (int u = 0; u < kMaxTextureUnits; ++u) set_for_unit[u] = u;
    if (auto us = n.find("units")) {
      const std::size_t nu = us->expect_array(0, kMaxTextureUnits, "an array of at most 8 texture units");
      for (std::size_t u = 0; u < nu; ++u) unit((*us)[u], static_cast<int>(u), p, md, set_for_unit[u]);
    }

    // Share the mesh's arrays unless this pass reads them differently.
    bool remap = drop_colors;
    for (int u = 0; u < kMaxTextureUnits; ++u) remap |= set_for_unit[u] != u;
    if (remap) {
      auto g = std::make_shared<Geometry>(*md.geometry);
      if (drop_colors) g->arrays.colors.clear();
      for (int u = 0; u < kMaxTextureUnits; ++u) g->arrays.texcoords[u] = md.geometry->arrays.texcoords[set_for_unit[u]];
      p.geometry = std::move(g);
    } else {
      p.geometry = md.geometry;
    }
    p.bind_textures();
    if (std::string why = validate(s.fragment); !why.empty()) n.fail("invalid GL state: " + why);
    return p;
  }

  void unit(const Node& n, int u, Pass& p, const MeshDef& md, int& set) {
    if (n.is_null()) return;  // null: a disabled unit, like {}
    std::vector<std::string_view> keys = {"texture", "env", "texcoord_set", "texcoord", "texture_matrix"};
    keys.insert(keys.end(), std::begin(kSamplerKeys), std::end(kSamplerKeys));
    n.expect_object(keys, "a texture unit");
    TextureUnit& tu = p.state.fragment.units[u];
    if (auto v = n.find("texture")) {
      const std::string name = v->reference(keys_of(scene_.textures), "texture");
      const TextureDef& td = scene_.textures.at(name);
      p.textures[u] = td.texture;
      p.texture_names[u] = name;
      tu.enabled = true;
      tu.format = td.texture->format();
      p.state.samplers[u] = sampler(n, td.sampler);
    } else {
      for (std::string_view k : kSamplerKeys)
        if (auto v = n.find(k)) v->fail(std::string(k) + " needs a \"texture\" on this unit");
    }
    if (auto v = n.find("env")) tu.env = env(*v);
    if (auto v = n.find("texcoord_set")) {
      set = v->int32(0, kMaxTextureUnits - 1);
      if (md.geometry->arrays.texcoords[set].empty())
        v->fail("mesh has no texture coordinate set " + std::to_string(set));
    }
    if (auto v = n.find("texture_matrix")) p.state.texture_matrix[u] = read_matrix(*v);
    if (auto v = n.find("texcoord")) {
      const auto c = v->numbers_between(2, 4, -1e30, 1e30);
      p.state.current_texcoord[u] = glm::vec4(static_cast<float>(c[0]), static_cast<float>(c[1]), c.size() > 2 ? static_cast<float>(c[2]) : 0.0f,
                                              c.size() > 3 ? static_cast<float>(c[3]) : 1.0f);
    }
  }

  // --- techniques layer ------------------------------------------------------------------
  void camera(const Node& n) {
    n.expect_object({"eye", "target", "up", "projection", "fov_y", "near", "far", "height"}, "camera");
    Camera& c = scene_.camera;
    if (auto v = n.find("eye")) c.eye = read_vec3(*v, -1e6, 1e6);
    if (auto v = n.find("target")) c.target = read_vec3(*v, -1e6, 1e6);
    if (auto v = n.find("up")) c.up = read_direction(*v);
    if (glm::length(c.eye - c.target) < 1e-6f) n.fail("camera eye and target are the same point");
    if (glm::length(glm::cross(glm::normalize(c.target - c.eye), glm::normalize(c.up))) < 1e-4f)
      n.fail("camera up is parallel to the viewing direction");
    if (auto v = n.find("projection")) {
      static constexpr std::string_view kProj[] = {"perspective", "orthographic"};
      const std::string& s = v->string();
      if (s != "perspective" && s != "orthographic")
        v->fail("unknown projection \"" + s + "\"" + sj::did_you_mean(s, kProj) + " (expected perspective or orthographic)");
      c.perspective = s == "perspective";
    }
    if (auto v = n.find("fov_y")) c.fov_y_degrees = v->number_f(0.01, 179.0);
    if (auto v = n.find("near")) c.near = v->number_f(1e-6, 1e6);
    if (auto v = n.find("far")) {
      c.far = v->number_f(1e-6, 1e7);
      if (c.far <= c.near) v->fail("far must be greater than near (" + std::to_string(c.near) + ")");
    }
    if (auto v = n.find("height")) c.ortho_height = v->number_f(1e-6, 1e6);
  }

  Orbit orbit(const Node& n) {
    n.expect_object({"axis", "center", "turns", "phase"}, "orbit");
    Orbit o;
    if (auto v = n.find("axis")) o.axis = read_direction(*v);
    if (auto v = n.find("center")) o.center = read_vec3(*v, -1e6, 1e6);
    if (auto v = n.find("turns")) o.turns = v->number(-1e6, 1e6);
    if (auto v = n.find("phase")) o.phase_degrees = v->number(-1e6, 1e6);
    return o;
  }

  void light(const Node& n) {
    n.expect_object({"type", "position", "direction", "ambient", "orbit"}, "light");
    Light l;
    if (auto v = n.find("type")) {
      static constexpr std::string_view kTypes[] = {"point", "directional"};
      const std::string& s = v->string();
      if (s != "point" && s != "directional")
        v->fail("unknown light type \"" + s + "\"" + sj::did_you_mean(s, kTypes) + " (expected point or directional)");
      l.directional = s == "directional";
    }
    if (auto v = n.find("position")) {
      if (l.directional) v->fail("a directional light has a \"direction\" (towards the light), not a position");
      l.position = read_vec3(*v, -1e6, 1e6);
    }
    if (auto v = n.find("direction")) {
      if (!l.directional) v->fail("a point light has a \"position\"; set \"type\": \"directional\" for a direction");
      l.direction = glm::normalize(read_direction(*v));
    }
    if (auto v = n.find("ambient")) l.ambient = v->number_f(0.0, 1.0);
    if (auto v = n.find("orbit")) l.orbit = orbit(*v);
    scene_.light = l;
  }

  glm::mat4 transform(const Node& n) {
    if (n.is_string() || n.is_array()) return read_matrix(n);
    n.expect_object({"translate", "rotate", "scale", "matrix"}, "a transform ({\"translate\", \"rotate\", \"scale\"}, or a matrix)");
    if (auto m = n.find("matrix")) {
      if (n.has("translate") || n.has("rotate") || n.has("scale")) m->fail("matrix replaces translate, rotate and scale; give one or the others");
      return read_matrix(*m);
    }
    glm::mat4 m(1.0f);
    if (auto v = n.find("translate")) m = glm::translate(m, read_vec3(*v, -1e6, 1e6));
    if (auto v = n.find("rotate")) {
      auto one = [&](const Node& r) {
        const auto a = r.numbers(4, -1e6, 1e6);
        const glm::vec3 axis(static_cast<float>(a[1]), static_cast<float>(a[2]), static_cast<float>(a[3]));
        if (glm::length(axis) < 1e-6f) r.fail("rotation axis is zero; expected [degrees, x, y, z]");
        m = glm::rotate(m, glm::radians(static_cast<float>(a[0])), axis);
      };
      if (v->is_array() && v->size() > 0 && (*v)[0].is_array()) {
        for (std::size_t i = 0; i < v->size(); ++i) one((*v)[i]);
      } else {
        one(*v);
      }
    }
    if (auto v = n.find("scale")) {
      if (v->is_number()) {
        const float s = v->number_f(1e-6, 1e6);
        m = glm::scale(m, glm::vec3(s));
      } else {
        m = glm::scale(m, read_vec3(*v, 1e-6, 1e6));
      }
    }
    return m;
  }

  void objects(const Node& n) {
    const std::size_t count = n.expect_array(0, SIZE_MAX, "an array of objects");
    if (static_cast<std::int64_t>(count) > limits_.max_passes)
      n.fail("has " + std::to_string(count) + " objects, more than the pass limit of " + std::to_string(limits_.max_passes));
    for (std::size_t i = 0; i < count; ++i) {
      Object o = object(n[i], i);
      if (const auto& model = scene_.meshes.at(o.mesh).model) {
        std::optional<Technique> t;
        if (n[i].has("technique")) t = o.technique;
        append_model_objects(scene_, *model, "#model:" + o.mesh, o, t, scene_.objects, scene_.warnings);
      } else {
        scene_.objects.push_back(std::move(o));
      }
    }
  }

  Object object(const Node& n, std::size_t index) {
    n.expect_object({"description", "mesh", "technique", "transform", "spin", "textures", "color", "uv_scale", "emboss_shift", "stage",
                     "lighting", "cull_face", "frame_length", "frame_width", "region"},
                    "an object");
    Object o;
    o.pointer = n.pointer();
    if (auto v = n.find("description")) v->string();
    if (auto v = n.find("technique")) o.technique = read_name<Technique>(*v, "technique");
    const Technique t = o.technique;
    const TechniqueDescriptor& td = technique_descriptor(t);
    const std::string tname(technique_name(t));

    // The mesh: a name, or an inline definition.
    const Node mn = n.at("mesh");
    if (mn.is_object()) {
      const std::string key = "#object" + std::to_string(index);
      scene_.meshes[key] = mesh(mn);
      o.mesh = key;
    } else {
      o.mesh = mn.reference(keys_of(scene_.meshes), "mesh");
    }
    const MeshDef& md = scene_.meshes.at(o.mesh);
    const bool model = md.model != nullptr;  // expanded into its parts by objects()
    if (!md.has_normals && !model) mn.fail("technique " + tname + " needs normals on the mesh");
    if (td.needs_uvs && !model && !md.has_uvs) mn.fail("technique " + tname + " needs texture coordinates (texcoords) on the mesh");
    if (td.needs_tangents && !model && !md.has_tangents) mn.fail("technique " + tname + " needs tangent frames, and they could not be computed");

    if (auto v = n.find("transform")) {
      o.model = transform(*v);
      // The light is moved into object space by the inverse: the matrix must have one.
      const float det = glm::determinant(o.model);
      bool invertible = std::isfinite(det) && det != 0.0f;
      if (invertible) {
        const glm::mat4 inv = glm::inverse(o.model);
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) invertible &= std::isfinite(inv[c][r]) && std::isfinite(o.model[c][r]);
      }
      if (!invertible) v->fail("the transform is singular (it has no inverse)");
    }
    if (auto v = n.find("spin")) {
      v->expect_object({"axis", "turns", "phase"}, "spin");
      Spin s;
      if (auto a = v->find("axis")) s.axis = read_direction(*a);
      if (auto a = v->find("turns")) s.turns = a->number(-1e6, 1e6);
      if (auto a = v->find("phase")) s.phase_degrees = a->number(-1e6, 1e6);
      o.spin = s;
    }
    if (auto v = n.find("color")) o.color = read_color(*v);
    if (auto v = n.find("uv_scale")) {
      const auto s = v->numbers(2, -1e4, 1e4);
      o.uv_scale = {static_cast<float>(s[0]), static_cast<float>(s[1])};
    }
    // The parameters only some techniques take (the descriptor table, scenes/technique.cpp).
    auto param = [&](TechniqueParam p) -> std::optional<Node> {
      auto v = n.find(param_name(p));
      if (v)
        if (std::string why = param_refusal(p, t); !why.empty()) v->fail(why);
      return v;
    };
    if (auto v = param(TechniqueParam::Lighting)) o.lighting = v->boolean();
    if (auto v = n.find("cull_face")) o.cull = v->boolean();
    if (auto v = param(TechniqueParam::EmbossShift)) o.emboss_shift = v->number_f(-1.0, 1.0);
    if (auto v = param(TechniqueParam::Stage)) o.stage = read_name<EmbossStage>(*v, "emboss stage");
    if (auto v = param(TechniqueParam::FrameLength)) o.frame_length = v->number_f(1e-6, 1e6);
    if (auto v = param(TechniqueParam::FrameWidth)) o.frame_width_px = v->number_f(0.1, 100.0);
    if (auto v = n.find("region")) {
      const auto r = v->numbers(4, 0.0, 1.0);
      if (r[2] <= 0 || r[3] <= 0) v->fail("region width and height must be positive");
      if (r[0] + r[2] > 1.0 + 1e-9 || r[1] + r[3] > 1.0 + 1e-9) v->fail("region must lie inside [0, 1] x [0, 1] (x + width <= 1, y + height <= 1)");
      for (int i = 0; i < 4; ++i) o.region[i] = static_cast<float>(r[static_cast<std::size_t>(i)]);
    }

    if (model) {
      if (auto tx = n.find("textures")) tx->fail("a model's textures come from its materials");
      return o;
    }

    // Textures by role (the descriptor table, scenes/technique.cpp).
    if (auto tx = n.find("textures")) {
      if (td.roles.empty()) tx->fail("technique " + tname + " takes no textures");
      std::vector<std::string_view> roles;
      for (TextureRole r : td.roles) roles.push_back(role_name(r));
      tx->expect_object(roles, "the textures of technique " + tname);
      const auto names = keys_of(scene_.textures);
      for (TextureRole r : {TextureRole::Base, TextureRole::Height, TextureRole::Normal, TextureRole::Cube})
        if (auto v = tx->find(role_name(r))) role_texture(o, r) = v->reference(names, "texture");
      if (!o.cube.empty() && scene_.textures.at(o.cube).texture->target() != TextureTarget::CubeMap)
        tx->at("cube").fail("texture \"" + o.cube + "\" is not a cube map");
      for (const std::string* s : {&o.base, &o.height, &o.normal})
        if (!s->empty() && scene_.textures.at(*s).texture->target() != TextureTarget::Texture2D)
          tx->fail("texture \"" + *s + "\" is a cube map; this role needs a 2D texture");
    }
    for (const RoleNeed& r : td.required) {
      const std::string role(role_name(r.role));
      switch (r.need) {
        case Need::FullEmboss:
          if (o.stage != EmbossStage::Full) break;
          [[fallthrough]];
        case Need::Always:
          if (role_texture(o, r.role).empty()) n.fail("technique " + tname + " needs a \"" + role + "\" texture in \"textures\"");
          break;
        case Need::NormalOrHeight:
          if (o.normal.empty() && o.height.empty())
            n.fail("technique " + tname + " needs a \"normal\" texture (or a \"height\" texture to derive it from)");
          break;
      }
    }
    derive_textures(scene_, o);
    return o;
  }

  const std::string& file_;
  std::string base_dir_;
  const SceneLimits& limits_;
  Scene scene_;
};

}  // namespace

Scene parse_scene(std::string_view text, const std::string& file, const std::string& base_dir, const SceneLimits& limits) {
  if (static_cast<std::int64_t>(text.size()) > limits.max_scene_bytes)
    throw SceneError(file, "", "the scene is " + std::to_string(text.size()) + " bytes, more than the limit of " +
                                   std::to_string(limits.max_scene_bytes) + " (raise it with --limit scene_bytes=N)");
  const sj::Json json = sj::parse(text, file);
  return Loader(file, base_dir, limits).load(json);
}

Scene load_scene(const std::string& path, const SceneLimits& limits) {
  // A FIFO or device is read to its end (`ffraster render <(generate) ...`), at most the limit.
  const std::string text = read_input_file(path, "a scene file", FileKind::RegularOrStream,
                                           static_cast<std::uint64_t>(limits.max_scene_bytes), "raise it with --limit scene_bytes=N");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene(text, path, dir, limits);
}

}  // namespace ffr
