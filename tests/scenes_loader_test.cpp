// tests/scenes_loader_test.cpp — the scene format (scenes/README.md) as scenes/scene.h loads it:
// README.md's passes example renders as specified (DOT3 of texture and primary equals the
// combiners' rational reference at every pixel), every GL enum is accepted by its lower-case
// name, defaults are GL's, images are upright, and every malformed input is a SceneError with
// the file, the JSON pointer of the fault, what was expected and the nearest valid name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "combiners/reference.h"
#include "scenes/default_scene.h"
#include "scenes/image_io.h"
#include "scenes/scene.h"
#include "scenes/scene_json.h"
#include "scenes/scene_names.h"
#include "scenes/technique.h"

namespace ffr {
namespace {

namespace fs = std::filesystem;

const std::string kExamples = std::string(FFRASTER_SOURCE_DIR) + "/scenes/examples";

Scene load_text(const std::string& text, const SceneLimits& limits = {}) { return parse_scene(text, "test.json", kExamples, limits); }

// Loads `text`, expecting a SceneError at `where` whose message contains each of `parts`.
void expect_error(const std::string& text, const std::string& where, std::initializer_list<std::string> parts,
                  const SceneLimits& limits = {}) {
  try {
    load_text(text, limits);
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file, "test.json");
    EXPECT_EQ(e.where, where) << e.what();
    for (const std::string& p : parts) EXPECT_NE(e.message.find(p), std::string::npos) << "message lacks \"" << p << "\": " << e.what();
  }
}

// A one-pass scene around a unit description, on a 4x4 framebuffer.
std::string unit_scene(const std::string& unit, const std::string& extra_pass = "") {
  return R"({"framebuffer": {"width": 4, "height": 4},
    "textures": {"t0": {"file": "noise.png", "min_filter": "nearest", "mag_filter": "nearest"}},
    "meshes": {"screen": {"builtin": "quad"}},
    "passes": [{"mesh": "screen", "units": [)" +
         unit + "]" + extra_pass + "}]}";
}

std::string env_scene(const std::string& env) { return unit_scene(R"({"texture": "t0", "env": )" + env + "}"); }

// ---------------------------------------------------------------------------------------------
// README.md's passes example (scenes/examples/dot3_passes.json)

TEST(SceneLoader, PassesExampleLoadsAsSpecified) {
  const Scene s = load_scene(kExamples + "/dot3_passes.json");
  EXPECT_EQ(s.width, 128);
  EXPECT_EQ(s.height, 128);
  EXPECT_EQ(s.clear_color, (Rgba8{0, 0, 0, 0}));
  ASSERT_EQ(s.passes.size(), 1u);
  ASSERT_EQ(s.meshes.size(), 2u);
  const Pass& p = s.passes[0];
  const TextureUnit& u = p.state.fragment.units[0];
  EXPECT_TRUE(u.enabled);
  EXPECT_EQ(u.format, BaseFormat::Rgba);
  EXPECT_EQ(u.env.mode, TexEnvMode::Combine);
  EXPECT_EQ(u.env.combine_rgb, CombineFunc::Dot3Rgb);
  EXPECT_EQ(u.env.combine_alpha, CombineFunc::Modulate);
  EXPECT_EQ(u.env.source_rgb, (std::array{Source::Texture, Source::PrimaryColor, Source::Constant}));
  EXPECT_EQ(u.env.operand_rgb, (std::array{Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha}));
  EXPECT_EQ(u.env.source_alpha, (std::array{Source::Texture, Source::Previous, Source::Constant}));
  EXPECT_EQ(p.state.samplers[0].min_filter, Filter::Nearest);
  EXPECT_EQ(p.state.samplers[0].mag_filter, Filter::Nearest);
  EXPECT_EQ(p.state.samplers[0].wrap_s, Wrap::Repeat);
  EXPECT_TRUE(p.state.fragment.blend.enabled);
  EXPECT_EQ(p.state.fragment.blend.src_rgb, BlendFactor::One);
  EXPECT_EQ(p.state.fragment.blend.dst_rgb, BlendFactor::One);
  EXPECT_EQ(p.state.fragment.blend.dst_alpha, BlendFactor::Zero);
  EXPECT_FALSE(p.state.depth.test);
  EXPECT_EQ(p.state.depth.func, CompareFunc::Lequal);
  EXPECT_EQ(p.state.current_color, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f));
  EXPECT_EQ(p.state.modelview, glm::mat4(1.0f));
  EXPECT_EQ(p.state.projection, glm::mat4(1.0f));
}

// The quad covers the framebuffer exactly and the 128x128 NEAREST texture maps texel for pixel,
// upright: output pixel (x, y) from the top is the file's pixel (x, y) from the top. Each pixel is
// DOT3_RGB(texel, primary) with alpha texel.a * primary.a, added ONE/ONE to the clear colour —
// exactly what the combiners' rational reference computes for that fragment.
TEST(SceneLoader, PassesExampleRendersDot3OfTextureAndPrimaryPerPixel) {
  const Scene s = load_scene(kExamples + "/dot3_passes.json");
  const Image out = render(s);
  const Image noise = read_image(kExamples + "/noise.png");
  ASSERT_EQ(out.width, 128);
  ASSERT_EQ(out.height, 128);
  ASSERT_EQ(noise.channels, 4);
  const Rgba8 primary{51, 102, 153, 255};  // (0.2, 0.4, 0.6, 1) x 255, exact
  int failures = 0;
  for (int y = 0; y < 128 && failures < 5; ++y) {
    for (int x = 0; x < 128 && failures < 5; ++x) {
      ref::Fragment f;
      f.primary = primary;
      f.texel[0] = {noise.at(x, y, 0), noise.at(x, y, 1), noise.at(x, y, 2), noise.at(x, y, 3)};
      f.dst = {0, 0, 0, 0};
      const Rgba8 want = ref::shade(s.passes[0].state.fragment, f).color;
      const Rgba8 got{out.at(x, y, 0), out.at(x, y, 1), out.at(x, y, 2), out.at(x, y, 3)};
      // And by hand: 4 sum (t - 1/2)(p - 1/2) = sum (2t - 255)(2p - 255) / 255^2, in 8-bit units.
      const Rgba8 t = f.texel[0];
      const int sum = (2 * t.r - 255) * (2 * primary.r - 255) + (2 * t.g - 255) * (2 * primary.g - 255) +
                      (2 * t.b - 255) * (2 * primary.b - 255);
      const int dot = sum <= 0 ? 0 : std::min(255, (sum + 127) / 255);
      if (!(got == want) || got.r != dot || got.g != dot || got.b != dot || got.a != t.a) {
        ++failures;
        ADD_FAILURE() << "pixel " << x << "," << y << " texel " << to_string(t) << ": got " << to_string(got) << ", reference "
                      << to_string(want) << ", by hand " << dot;
      }
    }
  }
}

// A pass without "color" takes the mesh's per-vertex colours; the output is upright (the apex at
// y = 1 in clip space is at the top of the image).
TEST(SceneLoader, PerVertexColoursAndUprightOutput) {
  const Scene s = load_text(R"({"framebuffer": {"width": 64, "height": 64},
    "meshes": {"tris": {"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "colors": [[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]],
                        "indices": [0, 1, 2]}},
    "passes": [{"mesh": "tris"}]})");
  const Image img = render(s);
  auto px = [&](int x, int y) { return Rgba8{img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2), img.at(x, y, 3)}; };
  const Rgba8 bl = px(1, 63), br = px(62, 63), top = px(32, 1);
  EXPECT_GT(bl.r, 200) << to_string(bl);
  EXPECT_GT(br.g, 200) << to_string(br);
  EXPECT_GT(top.b, 200) << to_string(top);
  EXPECT_EQ(px(1, 1), (Rgba8{0, 0, 0, 0}));  // outside the triangle: the clear colour
}

TEST(SceneLoader, DefaultsAreGl) {
  const Scene s = load_text(R"({"meshes": {"q": {"builtin": "quad"}}, "passes": [{"mesh": "q"}]})");
  ASSERT_EQ(s.passes.size(), 1u);
  const DrawState& d = s.passes[0].state;
  EXPECT_EQ(d.fragment, FragmentState{});
  EXPECT_EQ(d.depth, DepthState{});
  EXPECT_EQ(d.fog, FogState{});
  EXPECT_EQ(d.cull, CullState{});
  EXPECT_EQ(d.shade_model, ShadeModel::Smooth);
  EXPECT_EQ(d.current_color, glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(s.width, 256);
  EXPECT_EQ(s.clear_depth, 1.0);

  const Scene e = load_text(env_scene(R"({"mode": "combine"})"));
  TexEnv want;
  want.mode = TexEnvMode::Combine;
  EXPECT_EQ(e.passes[0].state.fragment.units[0].env, want);
  EXPECT_EQ(e.passes[0].state.samplers[0].wrap_s, Wrap::Repeat);
}

// Every name of every enum the pipeline supports, in every place it is accepted.
// GL_LINE_SMOOTH, GL_POINT_SMOOTH and GL_POLYGON_SMOOTH: "smooth" in the line and point states
// and the pass's "polygon_smooth" (gl/capture.cpp writes them); off by default.
TEST(SceneLoader, SmoothEnables) {
  const Scene off = load_text(unit_scene(R"({"texture": "t0"})"));
  EXPECT_FALSE(off.passes[0].state.line.smooth || off.passes[0].state.point.smooth || off.passes[0].state.polygon_smooth);
  const Scene on = load_text(unit_scene(R"({"texture": "t0"})",
                                        R"(, "polygon_smooth": true, "line": {"width": 2.5, "smooth": true}, "point": {"smooth": true})"));
  const DrawState& d = on.passes[0].state;
  EXPECT_TRUE(d.line.smooth && d.point.smooth && d.polygon_smooth);
  EXPECT_EQ(d.line.width, 2.5f);
  expect_error(unit_scene(R"({"texture": "t0"})", R"(, "polygon_smooth": 1)"), "/passes/0/polygon_smooth", {});
}

TEST(SceneLoader, EveryGlEnumByItsLowerCaseName) {
  for (const auto& n : names::table<CombineFunc>()) {
    const Scene s = load_text(env_scene(R"({"mode": "combine", "combine_rgb": ")" + std::string(n.name) + "\"}"));
    EXPECT_EQ(s.passes[0].state.fragment.units[0].env.combine_rgb, n.value) << n.name;
  }
  for (const auto& n : names::table<TexEnvMode>()) {
    const Scene s = load_text(env_scene(R"({"mode": ")" + std::string(n.name) + "\"}"));
    EXPECT_EQ(s.passes[0].state.fragment.units[0].env.mode, n.value) << n.name;
  }
  for (const auto& n : names::table<Source>()) {
    for (const char* key : {"source0_rgb", "src1_rgb", "source2_alpha", "src0_alpha"}) {
      const Scene s = load_text(env_scene(R"({"mode": "combine", ")" + std::string(key) + "\": \"" + std::string(n.name) + "\"}"));
      const TexEnv& e = s.passes[0].state.fragment.units[0].env;
      const Source got = std::string(key).find("alpha") != std::string::npos ? e.source_alpha[key[std::string(key).find_first_of("012")] - '0']
                                                                               : e.source_rgb[key[std::string(key).find_first_of("012")] - '0'];
      EXPECT_EQ(got, n.value) << key << " " << n.name;
    }
  }
  for (const auto& n : names::table<Operand>()) {
    const Scene s = load_text(env_scene(R"({"mode": "combine", "operand2_rgb": ")" + std::string(n.name) + "\"}"));
    EXPECT_EQ(s.passes[0].state.fragment.units[0].env.operand_rgb[2], n.value) << n.name;
  }
  for (const auto& n : names::table<BlendFactor>()) {
    const Scene s = load_text(unit_scene("", R"(, "blend": {"src_rgb": ")" + std::string(n.name) + R"(", "dst_alpha": ")" +
                                                 (n.value == BlendFactor::SrcAlphaSaturate ? std::string("zero") : std::string(n.name)) + "\"}"));
    EXPECT_EQ(s.passes[0].state.fragment.blend.src_rgb, n.value) << n.name;
  }
  for (const auto& n : names::table<BlendEquation>()) {
    const Scene s = load_text(unit_scene("", R"(, "blend": {"equation": ")" + std::string(n.name) + "\"}"));
    EXPECT_EQ(s.passes[0].state.fragment.blend.equation_rgb, n.value) << n.name;
    EXPECT_EQ(s.passes[0].state.fragment.blend.equation_alpha, n.value) << n.name;
  }
  for (const auto& n : names::table<CompareFunc>()) {
    const Scene s = load_text(unit_scene("", R"(, "depth": {"func": ")" + std::string(n.name) + R"("}, "alpha_test": {"func": ")" +
                                                 std::string(n.name) + "\"}"));
    EXPECT_EQ(s.passes[0].state.depth.func, n.value) << n.name;
    EXPECT_EQ(s.passes[0].state.fragment.alpha_test.func, n.value) << n.name;
  }
  for (const auto& n : names::table<Filter>()) {
    const Scene s = load_text(unit_scene(R"({"texture": "t0", "min_filter": ")" + std::string(n.name) + "\"}"));
    EXPECT_EQ(s.passes[0].state.samplers[0].min_filter, n.value) << n.name;
  }
  for (const auto& n : names::table<Wrap>()) {
    const Scene s = load_text(unit_scene(R"({"texture": "t0", "wrap_t": ")" + std::string(n.name) + "\"}"));
    EXPECT_EQ(s.passes[0].state.samplers[0].wrap_t, n.value) << n.name;
  }
  for (const auto& n : names::table<BaseFormat>()) {
    // noise.png has 4 channels: every base format fits them.
    const Scene s = load_text(R"({"textures": {"t": {"file": "noise.png", "format": ")" + std::string(n.name) +
                              R"("}}, "meshes": {"q": {"builtin": "quad"}}, "passes": [{"mesh": "q", "units": [{"texture": "t"}]}]})");
    EXPECT_EQ(s.textures.at("t").texture->format(), n.value) << n.name;
  }
  for (const auto& n : names::table<CullFace>()) {
    const Scene s = load_text(unit_scene("", R"(, "cull_face": ")" + std::string(n.name) + "\""));
    EXPECT_TRUE(s.passes[0].state.cull.enabled);
    EXPECT_EQ(s.passes[0].state.cull.mode, n.value) << n.name;
  }
  for (const auto& n : names::table<FogMode>()) {
    const Scene s = load_text(unit_scene("", R"(, "fog": {"mode": ")" + std::string(n.name) + R"(", "start": 0, "end": 2})"));
    EXPECT_EQ(s.passes[0].state.fog.mode, n.value) << n.name;
  }
}

TEST(SceneLoader, MatricesAndBlendSpellings) {
  const Scene a = load_text(unit_scene("", R"(, "modelview": "identity", "projection": [2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1])"));
  EXPECT_EQ(a.passes[0].state.modelview, glm::mat4(1.0f));
  glm::mat4 p(1.0f);
  p[0][0] = 2;
  p[1][1] = 3;
  p[2][2] = 4;
  p[3] = glm::vec4(5, 6, 7, 1);  // column 3: the translation (column-major)
  EXPECT_EQ(a.passes[0].state.projection, p);
  const Scene b = load_text(unit_scene("", R"(, "projection": [[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [5, 6, 7, 1]])"));
  EXPECT_EQ(b.passes[0].state.projection, p);
  const Scene c = load_text(unit_scene("", R"(, "blend": {"src": "dst_color", "dst": "src_color", "equation": "func_reverse_subtract"})"));
  const BlendState& bs = c.passes[0].state.fragment.blend;
  EXPECT_TRUE(bs.enabled);
  EXPECT_EQ(bs.src_rgb, BlendFactor::DstColor);
  EXPECT_EQ(bs.src_alpha, BlendFactor::DstColor);
  EXPECT_EQ(bs.dst_alpha, BlendFactor::SrcColor);
  EXPECT_EQ(bs.equation_alpha, BlendEquation::FuncReverseSubtract);
}

TEST(SceneLoader, BuiltInScenesAndExamplesLoad) {
  EXPECT_NO_THROW(default_scene());
  for (const Figure& f : figures()) EXPECT_NO_THROW(figure_scene(f)) << f.file_name;
  int count = 0;
  for (const auto& entry : fs::directory_iterator(kExamples)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    EXPECT_NO_THROW(load_scene(entry.path().string())) << entry.path();
  }
  EXPECT_GE(count, 9);
  // The example file of the default scene is the builder's text, byte for byte.
  std::ifstream in(kExamples + "/default.json", std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, default_scene_text());
}

// Each technique expands into the passes the article and docs/gl-rules.md §8 prescribe.
TEST(SceneLoader, TechniquesExpandIntoTheirPasses) {
  const Scene s = default_scene();
  ASSERT_EQ(s.objects.size(), 2u);
  const auto dot3 = expand_object(s, s.objects[0], 1024, 512, 0.0);
  ASSERT_EQ(dot3.size(), 1u);
  const FragmentState& f = dot3[0].state.fragment;
  EXPECT_EQ(f.units[0].env.combine_rgb, CombineFunc::Dot3Rgb);
  EXPECT_EQ(f.units[0].env.source_rgb[0], Source::PrimaryColor);
  EXPECT_EQ(f.units[0].env.source_rgb[1], Source::Texture);
  EXPECT_EQ(f.units[1].env.mode, TexEnvMode::Modulate);
  EXPECT_FALSE(f.units[2].enabled);
  EXPECT_FALSE(f.blend.enabled);
  // The primary colour is the range-compressed unit light vector: its length is 1 after decoding.
  for (const glm::vec4& c : dot3[0].geometry->arrays.colors) EXPECT_NEAR(glm::length(glm::vec3(c) * 2.0f - 1.0f), 1.0f, 1e-4f);

  const auto emboss = expand_object(s, s.objects[1], 1024, 512, 0.0);
  ASSERT_EQ(emboss.size(), 3u);
  EXPECT_FALSE(emboss[0].state.fragment.blend.enabled);
  EXPECT_EQ(emboss[1].state.fragment.blend.src_rgb, BlendFactor::One);
  EXPECT_EQ(emboss[1].state.fragment.blend.dst_rgb, BlendFactor::One);
  EXPECT_EQ(emboss[2].state.fragment.blend.src_rgb, BlendFactor::DstColor);
  EXPECT_EQ(emboss[2].state.fragment.blend.dst_rgb, BlendFactor::SrcColor);
  for (const Pass& p : emboss) EXPECT_EQ(p.state.depth.func, CompareFunc::Lequal);
  // Halved + inverted = 127 where the height is flat: the derived textures are H >> 1 and (255 - H) >> 1.
  const TexImage& h = s.textures.at("bricks_height").texture->level(0);
  const TexImage& a = s.textures.at("#halved:bricks_height").texture->level(0);
  const TexImage& b = s.textures.at("#inverted:bricks_height").texture->level(0);
  for (std::size_t i = 0; i < h.texels.size(); i += 97) {
    EXPECT_EQ(a.texels[i].r, h.texels[i].r >> 1);
    EXPECT_EQ(b.texels[i].r, (255 - h.texels[i].r) >> 1);
    EXPECT_EQ(a.texels[i].r + b.texels[i].r, 127);
  }
  // The shifted coordinates of pass 2 differ from pass 1's by at most emboss_shift.
  const auto& t1 = emboss[0].geometry->arrays.texcoords[0];
  const auto& t2 = emboss[1].geometry->arrays.texcoords[0];
  ASSERT_EQ(t1.size(), t2.size());
  for (std::size_t i = 0; i < t1.size(); ++i) EXPECT_LE(glm::length(glm::vec2(t2[i] - t1[i])), 0.008f + 1e-6f);

  const Scene c = load_scene(kExamples + "/dot3_cubemap.json");
  const auto cube = expand_object(c, c.objects[0], 256, 256, 0.0);
  ASSERT_EQ(cube.size(), 2u);
  EXPECT_EQ(cube[0].state.fragment.units[1].env.combine_rgb, CombineFunc::Dot3Rgb);
  EXPECT_EQ(cube[0].textures[1]->target(), TextureTarget::CubeMap);
  EXPECT_EQ(cube[1].state.fragment.blend.src_rgb, BlendFactor::DstColor);
  EXPECT_EQ(cube[1].state.fragment.blend.dst_rgb, BlendFactor::Zero);

  const Scene ec = load_scene(kExamples + "/emboss_combine.json");
  const auto one = expand_object(ec, ec.objects[0], 256, 256, 0.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].state.fragment.units[1].env.combine_rgb, CombineFunc::AddSigned);
  EXPECT_EQ(one[0].state.fragment.units[1].env.source_rgb[0], Source::Texture0);
}

TEST(SceneLoader, LightOrbitMovesTheLight) {
  const Scene s = default_scene();
  const Light a = light_at(s, 0.0), b = light_at(s, 0.25), c = light_at(s, 1.0);
  EXPECT_NEAR(glm::length(a.position - c.position), 0.0f, 1e-4f);
  EXPECT_GT(glm::length(a.position - b.position), 1.0f);
  EXPECT_NEAR(glm::length(a.position), glm::length(b.position), 1e-4f);
}

// ---------------------------------------------------------------------------------------------
// Errors: file, JSON pointer, what was expected, the nearest valid name.

TEST(SceneErrors, NotJson) {
  expect_error("{\"framebuffer\": {\"width\": 4,,}}", "line 1, column 29", {"not valid JSON"});
  expect_error("", "line 1, column 1", {"empty"});
  expect_error("{\"a\": NaN}", "line 1, column 7", {"not valid JSON"});
  expect_error("[1, 2]", "/", {"expected a scene (the top level)"});
}

TEST(SceneErrors, DuplicateKeyAndNonFiniteNumber) {
  expect_error(R"({"framebuffer": {"width": 4, "width": 8}})", "/framebuffer/width", {"duplicate key"});
  // nlohmann's lexer refuses numbers beyond a double itself, at their place in the text.
  expect_error(R"({"framebuffer": {"clear_depth": 1e999}})", "line 1, column 37", {"number overflow parsing '1e999'"});
  expect_error(R"({"framebuffer": {"clear_depth": -1e400}, "passes": []})", "line 1, column 38", {"number overflow"});
}

TEST(SceneErrors, WrongTypes) {
  expect_error(R"({"framebuffer": {"width": "big"}, "passes": []})", "/framebuffer/width", {"expected an integer", "a string (\"big\")"});
  expect_error(R"({"framebuffer": {"width": 4.5}, "passes": []})", "/framebuffer/width", {"expected an integer"});
  expect_error(R"({"passes": {}})", "/passes", {"expected an array of passes"});
  expect_error(env_scene(R"({"mode": 3})"), "/passes/0/units/0/env/mode", {"expected a string"});
  expect_error(unit_scene("", R"(, "color_mask": [true, 1, true, true])"), "/passes/0/color_mask/1", {"expected true or false"});
}

TEST(SceneErrors, UnknownNamesSuggestTheNearest) {
  expect_error(env_scene(R"({"mode": "combine", "combine_rgb": "dot3_rbg"})"), "/passes/0/units/0/env/combine_rgb",
               {"unknown combine_rgb \"dot3_rbg\"", "did you mean \"dot3_rgb\"?", "expected replace, modulate"});
  expect_error(env_scene(R"({"mode": "combine", "combine_rgb": "GL_DOT3_RGB"})"), "/passes/0/units/0/env/combine_rgb",
               {"did you mean \"dot3_rgb\"?"});
  expect_error(env_scene(R"({"mode": "combine", "source1_rgb": "primary_colour"})"), "/passes/0/units/0/env/source1_rgb",
               {"did you mean \"primary_color\"?"});
  expect_error(unit_scene("", R"(, "blend": {"src": "one_minus_src_alfa"})"), "/passes/0/blend/src", {"did you mean \"one_minus_src_alpha\"?"});
  expect_error(unit_scene("", R"(, "depth": {"func": "lequals"})"), "/passes/0/depth/func", {"did you mean \"lequal\"?"});
  expect_error(unit_scene(R"({"texture": "t0", "wrap": "clamp_to_egde"})"), "/passes/0/units/0/wrap", {"did you mean \"clamp_to_edge\"?"});
  expect_error(R"({"meshes": {"m": {"builtin": "sphere"}}, "objects": [{"mesh": "m", "technique": "dot4"}]})", "/objects/0/technique",
               {"unknown technique", "did you mean \"dot3\"?"});
  expect_error(R"({"meshes": {"m": {"builtin": "spehre"}}, "passes": []})", "/meshes/m/builtin", {"did you mean \"sphere\"?"});
}

TEST(SceneErrors, UnknownKeysAreErrors) {
  expect_error(env_scene(R"({"mode": "combine", "combine_rbg": "dot3_rgb"})"), "/passes/0/units/0/env/combine_rbg",
               {"unknown key \"combine_rbg\"", "did you mean \"combine_rgb\"?"});
  expect_error(R"({"framebuffer": {"widht": 4}, "passes": []})", "/framebuffer/widht", {"did you mean \"width\"?"});
  expect_error(R"({"passes": [], "pases": []})", "/pases", {"did you mean \"passes\"?"});
  expect_error(unit_scene("", R"(, "blend": {"src": "one", "enable": true})"), "/passes/0/blend/enable", {"unknown key"});
  expect_error(R"({"meshes": {"m": {"builtin": "sphere", "radius": 1, "segmnets": 8}}, "passes": []})", "/meshes/m/segmnets",
               {"did you mean \"segments\"?"});
}

TEST(SceneErrors, OutOfRangeValues) {
  expect_error(env_scene(R"({"mode": "combine", "rgb_scale": 3})"), "/passes/0/units/0/env/rgb_scale", {"must be 1, 2 or 4", "3"});
  expect_error(env_scene(R"({"mode": "combine", "operand0_alpha": "src_color"})"), "/passes/0/units/0/env/operand0_alpha",
               {"src_alpha or one_minus_src_alpha"});
  expect_error(env_scene(R"({"mode": "combine", "combine_alpha": "dot3_rgb"})"), "/passes/0/units/0/env/combine_alpha", {"combine_rgb only"});
  expect_error(R"({"framebuffer": {"width": -5}, "passes": []})", "/framebuffer/width", {"expected an integer in [1, 16384]"});
  expect_error(R"({"framebuffer": {"width": 0}, "passes": []})", "/framebuffer/width", {"[1, 16384]"});
  expect_error(R"({"framebuffer": {"clear_color": [2, 0, 0, 1]}, "passes": []})", "/framebuffer/clear_color/0", {"[0, 1]"});
  expect_error(unit_scene("", R"(, "blend": {"dst": "src_alpha_saturate"})"), "/passes/0/blend/dst", {"source factor only"});
  std::string nine;
  for (int i = 0; i < 9; ++i) nine += std::string(i ? "," : "") + "{}";
  expect_error(unit_scene(nine), "/passes/0/units", {"at most 8"});
}

// A scene that asks for 10^8 x 10^8 pixels, or a texture or mesh over the limits, fails before
// anything is allocated, naming the limit and how to raise it.
TEST(SceneErrors, ResourceLimitsBeforeAllocation) {
  expect_error(R"({"framebuffer": {"width": 100000000, "height": 100000000}, "passes": []})", "/framebuffer/width", {"[1, 16384]"});
  expect_error(R"({"framebuffer": {"width": 16384, "height": 16384}, "passes": []})", "/framebuffer", {"limit", "--limit framebuffer_pixels"});
  expect_error(R"({"textures": {"t": {"generator": {"pattern": "noise", "width": 100000000, "height": 100000000}}}, "passes": []})",
               "/textures/t/generator/width", {"[1, 8192]"});
  expect_error(R"({"meshes": {"m": {"builtin": "sphere", "segments": 4096, "rings": 4096}}, "passes": []})", "/meshes/m",
               {"vertices", "--limit vertices"});
  SceneLimits tight;
  tight.max_vertices = 2;
  expect_error(R"({"meshes": {"m": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}}, "passes": []})", "/meshes/m/positions",
               {"more than the limit of 2"}, tight);
  tight = {};
  tight.max_scene_bytes = 10;
  expect_error(R"({"passes": []     })", "", {"more than the limit"}, tight);
  // Raising a limit lets the same scene through.
  SceneLimits big;
  EXPECT_EQ(big.set("framebuffer_pixels=300000000"), "");
  EXPECT_EQ(big.max_framebuffer_pixels, 300000000);
  EXPECT_NE(big.set("framebuffer_pixel=3"), "");
  EXPECT_NE(big.set("framebuffer_pixel=3").find("did you mean \"framebuffer_pixels\""), std::string::npos);
  EXPECT_NE(big.set("vertices=-1"), "");
}

TEST(SceneErrors, MeshShapes) {
  const std::string head = R"({"meshes": {"tris": )";
  const std::string tail = R"(}, "passes": [{"mesh": "tris"}]})";
  expect_error(head + R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "indices": [0, 1, 3]})" + tail, "/meshes/tris/indices/2",
               {"index 3 is past the vertex count"});
  expect_error(head + R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "indices": [0, 1, -1]})" + tail, "/meshes/tris/indices/2",
               {"past the vertex count"});
  expect_error(head + R"({"positions": [[-1, -1], [1, -1, 0], [0, 1, 0]]})" + tail, "/meshes/tris/positions/0",
               {"expected an array of 3 to 4 numbers"});
  expect_error(head + R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "colors": [[1, 0, 0, 1]]})" + tail, "/meshes/tris/colors",
               {"has 1 colours, but positions has 3"});
  expect_error(head + R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "texcoords": [[0, 0], [1, 0], [0, 1]]})" + tail,
               "/meshes/tris/texcoords/0", {"texture coordinates"});
  expect_error(head + R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0], [1, 1, 0]]})" + tail, "/meshes/tris/positions",
               {"multiple of 3"});
  expect_error(head + R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "indices": [0, 1]})" + tail, "/meshes/tris/indices",
               {"three per triangle", "got an array of 2"});
  expect_error(head + R"({"positions": [[-1, -1, 0], [1, "x", 0], [0, 1, 0]]})" + tail, "/meshes/tris/positions/1/1", {"expected a number"});
}

TEST(SceneErrors, UndefinedReferences) {
  expect_error(unit_scene(R"({"texture": "t1"})"), "/passes/0/units/0/texture", {"undefined texture \"t1\"", "did you mean \"t0\"?"});
  expect_error(R"({"meshes": {"screen": {"builtin": "quad"}}, "passes": [{"mesh": "scren"}]})", "/passes/0/mesh",
               {"undefined mesh \"scren\"", "did you mean \"screen\"?"});
  expect_error(R"({"passes": [{"mesh": "screen"}]})", "/passes/0/mesh", {"the scene defines no mesh"});
  expect_error(R"({"meshes": {"m": {"builtin": "sphere"}}, "objects": [{"mesh": "m", "technique": "dot3", "textures": {"base": "b"}}]})",
               "/objects/0/textures/base", {"undefined texture"});
  expect_error(R"({"meshes": {"m": {"builtin": "sphere"}}, "textures": {"b": {"file": "noise.png"}},
                   "objects": [{"mesh": "m", "technique": "dot3", "textures": {"base": "b"}}]})",
               "/objects/0", {"needs a \"normal\" texture"});
  expect_error(R"({"meshes": {"m": {"builtin": "sphere"}}, "objects": [{"mesh": "m", "technique": "dot3", "emboss_shift": 0.1}]})",
               "/objects/0/emboss_shift", {"parameter of emboss"});
  expect_error(R"({"meshes": {"m": {"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}}, "objects": [{"mesh": "m", "technique": "dot3"}]})",
               "/objects/0/mesh", {"needs normals"});
  expect_error(R"({"meshes": {"m": {"builtin": "quad"}}})", "/", {"needs \"objects\""});
}

class SceneFileErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ffraster_loader_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
  }
  std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  void expect_file_error(const std::string& scene, const std::string& where, const std::string& part) {
    write("scene.json", scene);
    const std::string path = (dir_ / "scene.json").string();
    try {
      load_scene(path);
      ADD_FAILURE() << "no error";
    } catch (const SceneError& e) {
      EXPECT_EQ(e.file, path);
      EXPECT_EQ(e.where, where) << e.what();
      EXPECT_NE(e.message.find(part), std::string::npos) << e.what();
    }
  }
  std::string texture_scene(const std::string& file, const std::string& format = "rgba") {
    return R"({"textures": {"t0": {"file": ")" + file + R"(", "format": ")" + format +
           R"("}}, "meshes": {"q": {"builtin": "quad"}}, "passes": [{"mesh": "q", "units": [{"texture": "t0"}]}]})";
  }
  fs::path dir_;
};

TEST_F(SceneFileErrors, MissingTruncatedCorruptImages) {
  expect_file_error(texture_scene("missing.png"), "/textures/t0/file", "missing.png");
  write("corrupt.png", "this is not a PNG at all");
  expect_file_error(texture_scene("corrupt.png"), "/textures/t0/file", "corrupt.png");
  const std::string png = read(kExamples + "/noise.png");
  write("truncated.png", png.substr(0, png.size() / 2));
  expect_file_error(texture_scene("truncated.png"), "/textures/t0/file", "truncated.png");
}

TEST_F(SceneFileErrors, ChannelCountMustFitTheFormat) {
  Image grey = make_image(4, 4, 1);
  write_png((dir_ / "grey.png").string(), grey);
  expect_file_error(texture_scene("grey.png", "rgba"), "/textures/t0/format", "1");
  expect_file_error(texture_scene("grey.png", "luminance_alpha"), "/textures/t0/format", "1");
  write("ok.json", texture_scene("grey.png", "luminance"));
  EXPECT_NO_THROW(load_scene((dir_ / "ok.json").string()));
}

TEST_F(SceneFileErrors, ObjErrorsNameTheObjLine) {
  write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  write("scene.json", R"({"meshes": {"m": {"file": "bad.obj"}}, "passes": [{"mesh": "m"}]})");
  try {
    load_scene((dir_ / "scene.json").string());
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(e.file.find("bad.obj"), std::string::npos) << e.what();
    EXPECT_EQ(e.where, "line 4") << e.what();
    EXPECT_NE(e.message.find("/meshes/m/file"), std::string::npos) << e.what();
  }
  write("scene2.json", R"({"meshes": {"m": {"file": "nothere.obj"}}, "passes": [{"mesh": "m"}]})");
  try {
    load_scene((dir_ / "scene2.json").string());
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    // A fault of the whole file is located at the scene's key, as for images.
    EXPECT_EQ(e.where, "/meshes/m/file") << e.what();
    EXPECT_NE(e.message.find("nothere.obj: no such file"), std::string::npos) << e.what();
  }
}

TEST_F(SceneFileErrors, SceneFileItself) {
  try {
    load_scene((dir_ / "absent.json").string());
    ADD_FAILURE();
  } catch (const SceneError& e) {
    EXPECT_NE(e.message.find("no such file"), std::string::npos);
  }
  try {
    load_scene(dir_.string());
    ADD_FAILURE();
  } catch (const SceneError& e) {
    EXPECT_NE(e.message.find("directory"), std::string::npos);
  }
}

// Hostile edits of the examples (seeded): every value replaced by numbers out of range, wrong
// types, nulls; keys and array elements dropped or duplicated. Loading must either succeed or
// throw SceneError, and a scene that loads must render (small) or throw SceneError: never
// another exception, never a crash.
TEST(SceneErrors, MutatedScenesFailCleanly) {
  const char* bases[] = {"dot3_passes.json", "passes_state.json", "gouraud.json", "tangent_frames.json", "textured.json", "dot3.json"};
  SceneLimits limits;
  limits.max_vertices = 20000;
  limits.max_indices = 120000;
  limits.max_texture_side = 512;
  limits.max_texture_texels = 1 << 18;
  std::mt19937 rng(20240611);
  const sj::Json replacements[] = {-1, 0, 1, 2, 3, 4, 0.5, -0.5, 1e9, -1e9, 65536, 1e300, "", "x", "dot3_rgb", nullptr, true,
                                   sj::Json::object(), sj::Json::array(), sj::Json::array({1, 2, 3}), sj::Json::array({0, 0, 0, 0})};
  int loaded = 0, rejected = 0;
  for (const char* base : bases) {
    std::ifstream in(kExamples + "/" + base);
    const sj::Json original = sj::Json::parse(in);
    for (int round = 0; round < 60; ++round) {
      sj::Json j = original;
      const int edits = 1 + static_cast<int>(rng() % 3);
      for (int e = 0; e < edits; ++e) {
        // Walk down to a random node.
        sj::Json* node = &j;
        sj::Json* parent = nullptr;
        std::string key;
        std::size_t index = 0;
        while ((node->is_object() || node->is_array()) && !node->empty() && rng() % 4 != 0) {
          parent = node;
          if (node->is_object()) {
            auto it = node->begin();
            std::advance(it, static_cast<long>(rng() % node->size()));
            key = it.key();
            node = &it.value();
          } else {
            index = rng() % node->size();
            node = &(*node)[index];
          }
        }
        const auto op = static_cast<unsigned>(rng() % 6);
        if (op == 0 && parent && parent->is_object()) {
          parent->erase(key);
        } else if (op == 1 && parent && parent->is_array()) {
          if (rng() % 2)
            parent->erase(index);
          else
            parent->push_back((*parent)[index]);
        } else {
          *node = replacements[rng() % std::size(replacements)];
        }
      }
      const std::string text = j.dump();
      try {
        const Scene s = parse_scene(text, "mutated.json", kExamples, limits);
        ++loaded;
        RenderOptions o;
        o.width = 32;
        o.height = 32;
        try {
          (void)render(s, o, limits);
        } catch (const SceneError&) {
        } catch (const std::exception& ex) {
          ADD_FAILURE() << "render threw " << ex.what() << " for\n" << text;
        }
      } catch (const SceneError& ex) {
        ++rejected;
        EXPECT_FALSE(ex.message.empty());
      } catch (const std::exception& ex) {
        ADD_FAILURE() << "load threw " << ex.what() << " (not a SceneError) for\n" << text;
      }
    }
  }
  EXPECT_GT(loaded, 10);
  EXPECT_GT(rejected, 100);
}

TEST(SceneErrors, SingularTransformAndHugeCoordinates) {
  expect_error(R"({"meshes": {"m": {"builtin": "sphere"}}, "objects": [{"mesh": "m", "transform": {"matrix": [0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}}]})",
               "/objects/0/transform", {"singular"});
  expect_error(R"({"meshes": {"m": {"builtin": "sphere"}}, "objects": [{"mesh": "m", "transform": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}]})",
               "/objects/0/transform", {"singular"});
  // Coordinates near the float range go through every technique without an exception.
  for (const char* t : {"gouraud", "textured", "emboss", "emboss_combine", "dot3", "dot3_cubemap", "tangent_frames"}) {
    const Scene s = load_text(std::string(R"({"textures": {"h": {"generator": {"pattern": "noise", "size": 16}}},
      "meshes": {"m": {"positions": [[1e30, 0, 0], [0, 1e30, 0], [-1e30, -1e30, 1e30]], "normals": [[0, 0, 1], [0, 0, 1], [0, 0, 1]],
                       "texcoords": [[[0, 0], [1, 0], [0, 1]]]}},
      "objects": [{"mesh": "m", "technique": ")") + t + "\"" +
                              (std::string(t) == "gouraud" || std::string(t) == "tangent_frames" ? ""
                               : std::string(t) == "textured"                          ? R"(, "textures": {"base": "h"})"
                                                                                        : R"(, "textures": {"base": "h", "height": "h"})") +
                              "}]}");
    RenderOptions o;
    o.width = o.height = 16;
    EXPECT_NO_THROW(render(s, o)) << t;
  }
}

TEST(SceneJson, EditDistanceAndNearest) {
  EXPECT_EQ(sj::edit_distance("dot3_rbg", "dot3_rgb"), 2u);
  EXPECT_EQ(sj::edit_distance("", "abc"), 3u);
  EXPECT_EQ(sj::edit_distance("kitten", "sitting"), 3u);
  const std::string_view names[] = {"replace", "modulate", "dot3_rgb", "dot3_rgba"};
  EXPECT_EQ(sj::nearest("dot3rgb", names), "dot3_rgb");
  EXPECT_EQ(sj::nearest("zzzzzzzzzz", names), "");
  EXPECT_EQ(sj::escape_token("a/b~c"), "a~1b~0c");
}


// ---------------------------------------------------------------------------------------------
// The keys GL captures need: clear passes, scissor boxes, texture matrices, explicit mip levels.

TEST(SceneLoader, ClearPassesScissorAndTextureMatrix) {
  const Scene s = load_text(R"({"framebuffer": {"width": 8, "height": 4, "clear_color": [0, 0, 0, 1]},
    "textures": {"t0": {"levels": ["noise.png"], "min_filter": "nearest", "mag_filter": "nearest"}},
    "meshes": {"screen": {"builtin": "quad"}},
    "passes": [{"clear": {"color": [1, 0, 0, 1], "color_mask": [true, false, true, true], "scissor": [2, 0, 4, 4]}},
               {"mesh": "screen", "color": [0, 1, 0, 1], "scissor": [0, 0, 2, 4]},
               {"mesh": "screen", "scissor": [6, 0, 2, 2], "units": [{"texture": "t0", "env": {"mode": "replace"},
                 "texture_matrix": [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.25, 0, 0, 1]}]}]})");
  ASSERT_EQ(s.passes.size(), 3u);
  ASSERT_TRUE(s.passes[0].clear);
  EXPECT_EQ(s.passes[1].state.scissor, (ScissorState{true, 0, 0, 2, 4}));
  EXPECT_EQ(s.passes[2].state.texture_matrix[0][3][0], 0.25f);
  EXPECT_EQ(s.passes[2].state.texture_matrix[0][0][0], 2.0f);
  const Image img = render(s);
  auto px = [&](int x, int y) { const std::uint8_t* p = &img.data[(static_cast<std::size_t>(y) * 8 + x) * 4]; return Rgba8{p[0], p[1], p[2], p[3]}; };
  EXPECT_EQ(px(0, 0), (Rgba8{0, 255, 0, 255}));  // the scissored draw
  EXPECT_EQ(px(3, 0), (Rgba8{255, 0, 0, 255}));  // the masked clear kept green 0
  EXPECT_EQ(px(6, 0), (Rgba8{0, 0, 0, 255}));    // outside the third draw's scissor (rows 0-1 from the bottom)
}

TEST(SceneErrors, ClearPassesAndLevels) {
  const std::string head = R"({"meshes": {"screen": {"builtin": "quad"}}, "passes": [)";
  expect_error(head + R"({"clear": {}}]})", "/passes/0/clear", {"names \"color\", \"depth\", \"stencil\" or several"});
  expect_error(head + R"({"clear": {"depth": 2}}]})", "/passes/0/clear/depth", {});
  expect_error(head + R"({"clear": {"depth": 1}, "mesh": "screen"}]})", "/passes/0/mesh", {});
  expect_error(head + R"({"mesh": "screen", "scissor": [0, 0, -1, 2]}]})", "/passes/0/scissor/2", {});
  expect_error(R"({"textures": {"t": {"levels": ["noise.png"], "mipmaps": true}}, "meshes": {"screen": {"builtin": "quad"}},
    "passes": [{"mesh": "screen"}]})", "/textures/t/mipmaps", {"levels given"});
}

}  // namespace
}  // namespace ffr
