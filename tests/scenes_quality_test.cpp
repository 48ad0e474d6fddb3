// tests/scenes_quality_test.cpp — the per-pixel bump-mapping reference (scenes/bump_reference.h)
// on cases with known answers, the error measure, and `ffraster quality`'s files and exit codes.
// Known answers: a flat height field gives base x N.L, which is the textured technique's render
// (overhead: exactly the base texture); a constant-slope field gives one uniform shade
// max(0, n.l) with n = normalize(-s a, 0, 1); the per-pixel light vector follows the pixel's
// object-space position; coverage is raster's.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "scenes/bump_reference.h"
#include "scenes/cli.h"
#include "scenes/quality.h"

namespace ffr {
namespace {

namespace fs = std::filesystem;

// A plane filling an orthographic view (T = +x, B = +y, N = +z), a textured object, bricks.
constexpr std::string_view kPlane = R"json({
  "framebuffer": {"width": 64, "height": 64},
  "textures": {"bricks": {"generator": {"pattern": "bricks", "size": 64}, "min_filter": "linear", "mag_filter": "linear"}},
  "meshes": {"wall": {"builtin": "plane", "segments": 4}},
  "camera": {"eye": [0, 0, 3], "projection": "orthographic", "height": 2},
  "light": {"type": "directional", "direction": [0, 0, 1]},
  "objects": [{"mesh": "wall", "technique": "textured", "textures": {"base": "bricks"}}]
}
)json";

Scene plane_scene() { return parse_scene(kPlane, "<test>", ""); }

// A one-component texture from a function of the texel (x, y), GL order (row 0 = t = 0).
TextureDef height_texture(int w, int h, Wrap wrap, auto f) {
  TexImage img;
  img.width = w;
  img.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const auto v = static_cast<std::uint8_t>(f(x, y));
      img.texels.push_back({v, v, v, 255});
    }
  TextureDef d;
  d.texture = std::make_shared<const Texture>(Texture::make_2d(BaseFormat::Luminance, {img}));
  d.sampler.min_filter = Filter::Linear;
  d.sampler.mag_filter = Filter::Linear;
  d.sampler.wrap_s = d.sampler.wrap_t = wrap;
  return d;
}

void set_directional(Scene& s, glm::vec3 dir) {
  Light l;
  l.directional = true;
  l.direction = dir;
  s.light = l;
}

// Per covered pixel, the largest and the mean |render - 255 reference| over R, G, B.
struct Diff {
  double max = 0, mean = 0;
  std::int64_t covered = 0;
};
Diff diff(const Image& img, const ReferenceImage& ref) {
  Diff d;
  double sum = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      if (!ref.covered[ref.index(x, y)]) continue;
      ++d.covered;
      for (int k = 0; k < 3; ++k) {
        const double e = std::abs(img.at(x, y, k) - 255.0 * ref.rgb[ref.index(x, y)][k]);
        d.max = std::max(d.max, e);
        sum += e;
      }
    }
  d.mean = sum / (3.0 * static_cast<double>(d.covered));
  return d;
}

ReferenceImage reference(const Scene& s, double strength = 3.0) {
  BumpReferenceParams p;
  p.height = "flat";
  p.strength = strength;
  return bump_reference(s, s.objects[0], p, s.width, s.height);
}

TEST(QualityReference, FlatFieldLitOverheadIsTheTexturedRender) {
  Scene s = plane_scene();
  s.textures["flat"] = height_texture(16, 16, Wrap::Repeat, [](int, int) { return 150; });
  const ReferenceImage ref = reference(s);
  const Image img = render(s);
  const Diff d = diff(img, ref);
  EXPECT_EQ(d.covered, 64 * 64);
  // N.L = 1: the reference is the bilinear base texture in double, the render the same filter
  // rounded once to 8 bits (and modulated by a white colour).
  EXPECT_LE(d.max, 0.5 + 1e-9);
}

TEST(QualityReference, FlatFieldIsTheTexturedRenderTimesNDotL) {
  Scene s = plane_scene();
  s.textures["flat"] = height_texture(16, 16, Wrap::Repeat, [](int, int) { return 37; });
  const glm::vec3 dir = glm::normalize(glm::vec3(0.4f, -0.3f, 0.6f));
  set_directional(s, dir);
  const ReferenceImage ref = reference(s);
  // The reference is base x N.L exactly (checked against the reference itself lit overhead)...
  Scene overhead = s;
  set_directional(overhead, {0, 0, 1});
  const ReferenceImage base = reference(overhead);
  for (std::size_t i = 0; i < ref.rgb.size(); ++i)
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(ref.rgb[i][k], base.rgb[i][k] * static_cast<double>(dir.z), 1e-6);
  // ...and the textured render (N.L in the 8-bit vertex colour, then MODULATE) is within the
  // roundings of the colour, the filter and the product.
  const Diff d = diff(render(s), ref);
  EXPECT_LE(d.max, 1.5);
  EXPECT_LE(d.mean, 0.5);
}

TEST(QualityReference, ConstantSlopeGivesAKnownUniformShade) {
  Scene s = plane_scene();
  // H = 2x / 255 along s: a slope of a = 2/255 height units per texel, clamped at the edges.
  constexpr int kW = 128;
  s.textures["flat"] = height_texture(kW, 8, Wrap::ClampToEdge, [](int x, int) { return 2 * x; });
  // A white base, so the reference is the shade itself.
  s.textures["bricks"] = height_texture(4, 4, Wrap::Repeat, [](int, int) { return 255; });
  // The plane turned 90 degrees about z (T = world +y) and a light given in world space: the
  // reference must take the light into object space.
  s.objects[0].model = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1));
  const glm::dvec3 world_dir = glm::normalize(glm::dvec3(0.3, 0.5, 0.8));
  set_directional(s, glm::vec3(world_dir));
  const double strength = 4.0, a = 2.0 / 255.0;
  const ReferenceImage ref = reference(s, strength);
  const glm::dvec3 n = glm::normalize(glm::dvec3(-strength * a, 0, 1));
  const glm::dvec3 l = glm::normalize(glm::dvec3(world_dir.y, -world_dir.x, world_dir.z));  // rotated by -90 degrees
  const double expected = std::max(0.0, glm::dot(n, l));
  ASSERT_GT(expected, 0.5);
  ASSERT_LT(expected, glm::normalize(world_dir).z);  // the slope faces away from this light: darker than flat
  // Within 1e-6: the light direction and the rotation reach the scene as floats.
  int checked = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      // Object-space u runs along world +y (image up); skip the texels clamped at the ends.
      const double u = (ref.height - 1 - y + 0.5) / ref.height;
      if (u * kW < 1.5 || u * kW > kW - 1.5) continue;
      ASSERT_TRUE(ref.covered[ref.index(x, y)]);
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(ref.rgb[ref.index(x, y)][k], expected, 1e-6) << x << "," << y;
      ++checked;
    }
  EXPECT_GT(checked, 60 * 64);
}

// The conventions the reference shares with the DOT3 normal map (v up the image, the sign of
// the slope, the strength in height units per texel): on a ramp up the image (H = 3 row from the
// bottom, central differences give the bilinear slope exactly away from the ends), the DOT3
// render is the reference up to its 8-bit steps.
TEST(QualityReference, ConstantSlopeAlongVIsWhatDot3Renders) {
  const fs::path dir = fs::temp_directory_path() / ("ffraster_quality_ramp_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Image ramp = make_image(8, 64, 1);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 8; ++x) ramp.at(x, y, 0) = static_cast<std::uint8_t>(3 * (63 - y));  // file row 0 = top = high
  write_png((dir / "ramp.png").string(), ramp);
  Image white = make_image(4, 4, 3);
  std::fill(white.data.begin(), white.data.end(), 255);
  write_png((dir / "white.png").string(), white);
  Scene s = parse_scene(R"json({
    "framebuffer": {"width": 64, "height": 64},
    "textures": {
      "white": {"file": "white.png", "min_filter": "linear", "mag_filter": "linear"},
      "flat": {"file": "ramp.png", "format": "luminance", "min_filter": "linear", "mag_filter": "linear", "wrap": "clamp_to_edge"},
      "nm": {"file": "ramp.png", "normal_map": {"strength": 6, "edges": "clamp"}, "min_filter": "linear", "mag_filter": "linear",
             "wrap": "clamp_to_edge"}
    },
    "meshes": {"wall": {"builtin": "plane", "segments": 4}},
    "camera": {"eye": [0, 0, 3], "projection": "orthographic", "height": 2},
    "light": {"type": "directional", "direction": [0.2, 0.6, 0.7]},
    "objects": [{"mesh": "wall", "technique": "dot3", "textures": {"base": "white", "normal": "nm"}}]
  })json",
                        "<test>", dir.string());
  const ReferenceImage ref = reference(s, 6.0);
  const Image img = render(s);
  fs::remove_all(dir);
  // Light from +v onto a slope rising towards +v: darker than the flat N.L.
  const glm::dvec3 l = glm::normalize(glm::dvec3(0.2, 0.6, 0.7));
  const glm::dvec3 n = glm::normalize(glm::dvec3(0, -6 * 3 / 255.0, 1));
  double sum = 0;
  int count = 0;
  for (int y = 8; y < 56; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_NEAR(ref.rgb[ref.index(x, y)].y, glm::dot(n, l), 1e-6);
      sum += std::abs(img.at(x, y, 1) - 255.0 * ref.rgb[ref.index(x, y)].y);
      ++count;
    }
  EXPECT_LT(glm::dot(n, l), l.z - 0.04);
  EXPECT_LT(sum / count, 3.0) << sum / count;
}

TEST(QualityReference, PointLightIsPerPixel) {
  Scene s = plane_scene();
  s.textures["flat"] = height_texture(16, 16, Wrap::Repeat, [](int, int) { return 90; });
  s.textures["bricks"] = height_texture(4, 4, Wrap::Repeat, [](int, int) { return 255; });
  Light l;
  l.position = {0.7f, -0.4f, 0.9f};  // close to the plane: N.L varies strongly across it
  s.light = l;
  const ReferenceImage ref = reference(s);
  double lo = 1, hi = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      // The ortho camera maps pixel centres to object-space points of the plane.
      const glm::dvec3 P(-1 + (x + 0.5) * 2.0 / ref.width, 1 - (y + 0.5) * 2.0 / ref.height, 0);
      const double expected = glm::normalize(glm::dvec3(l.position) - P).z;
      ASSERT_NEAR(ref.rgb[ref.index(x, y)].x, expected, 1e-6) << x << "," << y;
      lo = std::min(lo, expected), hi = std::max(hi, expected);
    }
  EXPECT_GT(hi - lo, 0.4);
}

TEST(QualityReference, CoverageIsTheRasterizersOnASphere) {
  Scene s = parse_scene(R"json({
    "framebuffer": {"width": 96, "height": 80},
    "textures": {"white": {"generator": {"pattern": "checker", "size": 8}}},
    "meshes": {"ball": {"builtin": "sphere", "segments": 12, "rings": 7}},
    "camera": {"eye": [0.3, 0.2, 2.6]},
    "objects": [{"mesh": "ball", "technique": "textured", "lighting": false, "textures": {"base": "white"}}]
  })json",
                        "<test>", "");
  s.clear_color = {255, 0, 255, 0};  // alpha 0: the render's alpha says where the sphere is
  const std::vector<std::int64_t> ids = triangle_ids(s, s.objects[0], s.width, s.height);
  const Image img = render(s);
  int covered = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const bool drawn = img.at(x, y, 3) == 255;
      ASSERT_EQ(drawn, ids[static_cast<std::size_t>(y) * s.width + x] >= 0) << x << "," << y;
      covered += drawn;
    }
  EXPECT_GT(covered, 1000);
}

TEST(QualityMeasure, PsnrAndMaeInEightBitUnits) {
  ReferenceImage ref;
  ref.width = 2, ref.height = 1;
  ref.rgb = {glm::dvec3(100, 100, 100) / 255.0, glm::dvec3(7, 8, 9) / 255.0};
  ref.covered = {1, 0};
  Image img = make_image(2, 1, 4);
  for (int k = 0; k < 3; ++k) img.at(0, 0, k) = 100;
  EXPECT_EQ(compare_to_reference(img, ref).psnr_db, kPsnrCap);
  img.at(0, 0, 0) = 103;  // one channel off by 3: MSE 3, MAE 1 (the uncovered pixel is not counted)
  const ErrorStats e = compare_to_reference(img, ref);
  EXPECT_EQ(e.pixels, 1);
  EXPECT_NEAR(e.mae, 1.0, 1e-12);
  EXPECT_NEAR(e.mse, 3.0, 1e-12);
  EXPECT_NEAR(e.psnr_db, 10 * std::log10(255.0 * 255.0 / 3.0), 1e-9);
}

class QualityCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ffraster_quality_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int run(std::vector<std::string> words) {
    words.insert(words.begin(), "ffraster");
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::ostringstream out, err;
    const int status = run_cli(static_cast<int>(words.size()), argv.data(), out, err);
    out_ = out.str(), err_ = err.str();
    return status;
  }
  fs::path dir_;
  std::string out_, err_;
};

TEST_F(QualityCli, WritesItsJsonChartAndFigure) {
  const fs::path out = dir_ / "q";
  ASSERT_EQ(run({"quality", "-o", out.string(), "--size", "64"}), 0) << err_;
  for (const char* f : {"quality.json", "quality_psnr.png", "quality_shift.png", "quality_figure.png"})
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  std::ifstream in(out / "quality.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const QualityOptions o;
  // One record per technique x light (one light overhead), every one measured.
  const std::size_t lights = (o.elevations.size() - 1) * o.azimuths.size() + 1;
  ASSERT_EQ(j["records"].size(), quality_techniques().size() * lights);
  for (const auto& r : j["records"]) {
    EXPECT_EQ(r["pixels"], 64 * 64);
    EXPECT_GT(r["psnr_db"].get<double>(), 10);
  }
  EXPECT_EQ(j["emboss_shift"]["summary"].size(), 2 * o.shift_texture_sizes.size());
  EXPECT_EQ(j["figure"].size(), 2u);
  const Image chart = read_image((out / "quality_psnr.png").string());
  EXPECT_GT(chart.width, 400);
}

TEST_F(QualityCli, AnOutputFolderThatCannotBeMadeIsExit2NamingIt) {
  const fs::path file = dir_ / "plain_file";
  std::ofstream(file) << "x";
  const std::string bad = (file / "sub").string();
  EXPECT_EQ(run({"quality", "-o", bad, "--size", "64"}), 2);
  EXPECT_EQ(err_.rfind("ffraster: " + bad + ": cannot create the output folder", 0), 0u) << err_;
  EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1);
  EXPECT_EQ(run({"quality", "-o", (dir_ / "q").string(), "--size", "7"}), 2);
  EXPECT_NE(err_.find("--size 7"), std::string::npos) << err_;
}

}  // namespace
}  // namespace ffr
