// scenes/scene_textures.cpp — the scene loader's textures section (scenes/README.md "textures"):
// image files, mipmap chains and cube map faces, the generators, normal maps from heights and
// the sampler keys, each size checked against SceneLimits before anything is allocated.
#include "scenes/scene_loader.h"

namespace ffr::scene_detail {

void Loader::check_texture_size(const Node& n, std::int64_t w, std::int64_t h) {
  const std::int64_t side = limits_.max_texture_side;
  if (w < 1 || h < 1 || w > side || h > side)
    n.fail("texture size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1.." + std::to_string(side) +
           " (raise it with --limit texture_side=N, at most " + std::to_string(kMaxTextureSize) + ")");
  if (w * h > limits_.max_texture_texels)
    n.fail("texture " + std::to_string(w) + "x" + std::to_string(h) + " has more than the limit of " +
           std::to_string(limits_.max_texture_texels) + " texels (raise it with --limit texture_texels=N)");
}

Image Loader::read_texture_file(const Node& n) {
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

Loader::Generated Loader::generator(const Node& n) {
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

Image Loader::normal_map(const Node& n, const Image& height) {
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

SamplerState Loader::sampler(const Node& n, SamplerState s) {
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

void Loader::textures(const Node& n) {
  if (!n.is_object()) n.fail("expected an object of named textures, got " + n.describe());
  for (auto it = n.json().begin(); it != n.json().end(); ++it) {
    const Node t(file_, it.value(), n.pointer() + "/" + sj::escape_token(it.key()));
    if (it.key().empty() || it.key()[0] == '#') t.fail("texture names must not be empty or start with '#' (reserved for derived textures)");
    scene_.textures[it.key()] = texture(t);
  }
}

TextureDef Loader::texture(const Node& n) {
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
TextureDef Loader::texture_levels(const Node& n) {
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

BaseFormat Loader::default_format(int channels) {
  switch (channels) {
    case 1: return BaseFormat::Luminance;
    case 2: return BaseFormat::LuminanceAlpha;
    case 3: return BaseFormat::Rgb;
    default: return BaseFormat::Rgba;
  }
}

}  // namespace ffr::scene_detail
