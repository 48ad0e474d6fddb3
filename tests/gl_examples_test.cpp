// tests/gl_examples_test.cpp — the C programs of gl/examples/ as a user runs them, each in its own
// process (libffraster-gl and Mesa's libOSMesa export the same symbols, so no executable links
// both; this test links neither):
//   - <name> (linked against libffraster-gl) against <name>_mesa (the same source linked against
//     Mesa's libOSMesa): within ±2 per channel on at least 99.9 % of the pixels, the figures
//     printed; the ffraster image must not be flat;
//   - <name> against `ffraster render` of the frame written as a passes-layer scene file by the
//     program's --emit-scene: byte for byte, for the full example and for the --scene-compatible
//     variant, whose scene file is committed as gl/examples/<name>_scene.json (with its textures)
//     and must be what the program writes today;
//   - <name> against gl/examples/<name>.png, the image its README shows.
// The executables' paths come as compile definitions (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <png.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct Example {
  const char* name;
  const char* ffraster;  // linked against libffraster-gl
  const char* mesa;      // linked against libOSMesa, or "" when Mesa was not found
};

const Example kExamples[] = {
    {"dot3", FFRASTER_EXAMPLE_DOT3, FFRASTER_EXAMPLE_DOT3_MESA},
    {"emboss", FFRASTER_EXAMPLE_EMBOSS, FFRASTER_EXAMPLE_EMBOSS_MESA},
};

const fs::path kSource = FFRASTER_SOURCE_DIR;
const char* const kCli = FFRASTER_CLI;

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // top row first, as in the file
};

Image read_png(const fs::path& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    ADD_FAILURE() << path << ": " << image.message;
    return out;
  }
  image.format = PNG_FORMAT_RGBA;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgba.data(), 0, nullptr)) {
    ADD_FAILURE() << path << ": " << image.message;
    out = Image{};
  }
  return out;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a program with its arguments (no shell) and returns its exit status. The environment is
// the test's with LP_NUM_THREADS=1 (llvmpipe need not compete with the other tests for the
// cores) and `extra` ("NAME=VALUE") set.
int run(const std::vector<std::string>& argv, std::vector<std::string> extra = {}) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  extra.emplace_back("LP_NUM_THREADS=1");
  std::vector<std::string> env_strings = extra;
  for (char** e = environ; *e; ++e) {
    const char* eq = std::strchr(*e, '=');
    const std::size_t n = eq ? static_cast<std::size_t>(eq - *e) + 1 : std::strlen(*e);
    bool overridden = false;
    for (const std::string& x : extra) overridden = overridden || x.compare(0, n, *e, n) == 0;
    if (!overridden) env_strings.emplace_back(*e);
  }
  std::vector<char*> env;
  for (std::string& e : env_strings) env.push_back(e.data());
  env.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), env.data()) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) s += (s.empty() ? "" : " ") + a;
  return s;
}

#define RUN_OK(...)                                    \
  do {                                                 \
    const std::vector<std::string> cmd_ = __VA_ARGS__; \
    ASSERT_EQ(run(cmd_), 0) << command_line(cmd_);     \
  } while (0)

struct Agreement {
  std::string report;
  double percent = 0;  // of all pixels, within ±2 on every channel
  int max_diff = 0;
  std::size_t pixels = 0, covered = 0;
};

// ffraster's image against Mesa's: the share within ±2 per channel, over all pixels and over the
// object's (those not the clear colour in either), the largest difference and its histogram.
Agreement agreement(const Image& ours, const Image& mesa) {
  Agreement a;
  const std::uint8_t* background = ours.rgba.data();  // the top-left corner is the clear colour
  std::size_t within = 0, exact = 0, covered_within = 0;
  std::vector<std::size_t> histogram(256, 0);  // by the pixel's largest channel difference
  for (std::size_t i = 0; i < ours.rgba.size(); i += 4, ++a.pixels) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(ours.rgba[i + c] - mesa.rgba[i + c]));
    ++histogram[static_cast<std::size_t>(d)];
    a.max_diff = std::max(a.max_diff, d);
    exact += d == 0;
    within += d <= 2;
    const bool object = std::memcmp(&ours.rgba[i], background, 4) != 0 || std::memcmp(&mesa.rgba[i], background, 4) != 0;
    a.covered += object;
    covered_within += object && d <= 2;
  }
  a.percent = 100.0 * static_cast<double>(within) / static_cast<double>(a.pixels);
  const double covered_percent = a.covered ? 100.0 * static_cast<double>(covered_within) / static_cast<double>(a.covered) : 100.0;
  std::ostringstream report;
  report.setf(std::ios::fixed);
  report.precision(3);
  report << a.percent << " % of " << a.pixels << " pixels within ±2 ("
         << 100.0 * static_cast<double>(exact) / static_cast<double>(a.pixels) << " % exact), " << covered_percent
         << " % of the " << a.covered << " pixels of the object; max difference " << a.max_diff
         << "; pixels by largest difference:";
  for (int d = 0; d <= a.max_diff; ++d)
    if (histogram[static_cast<std::size_t>(d)]) report << " " << d << ":" << histogram[static_cast<std::size_t>(d)];
  a.report = report.str();
  return a;
}

// A fresh folder per test under the build tree, kept afterwards for inspection.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(FFRASTER_BINARY_DIR) / "gl_examples_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The first pixel (x, y from the top left) where two images differ, as text; "" when equal.
std::string first_difference(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    return "sizes " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " + std::to_string(b.width) + "x" +
           std::to_string(b.height);
  std::size_t count = 0, first = a.rgba.size();
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    if (std::memcmp(&a.rgba[i], &b.rgba[i], 4) != 0) {
      if (first == a.rgba.size()) first = i;
      ++count;
    }
  if (count == 0) return "";
  const std::size_t p = first / 4;
  std::ostringstream s;
  s << count << " pixels differ; the first at (" << p % a.width << ", " << p / a.width << ") from the top left: ("
    << +a.rgba[first] << ", " << +a.rgba[first + 1] << ", " << +a.rgba[first + 2] << ", " << +a.rgba[first + 3] << ") vs ("
    << +b.rgba[first] << ", " << +b.rgba[first + 1] << ", " << +b.rgba[first + 2] << ", " << +b.rgba[first + 3] << ")";
  return s.str();
}

void PrintTo(const Example& e, std::ostream* os) { *os << e.name; }

class GlExamples : public ::testing::TestWithParam<Example> {};

std::string param_name(const ::testing::TestParamInfo<Example>& info) { return info.param.name; }

// ffraster and Mesa run the same program; llvmpipe keeps the combiner chain in float, feeds it
// unrounded colours, filters and blends with other roundings (docs/mesa-peer.md), so the images
// agree within a tolerance only.
TEST_P(GlExamples, AgreesWithMesa) {
  const Example& e = GetParam();
  if (!*e.mesa) GTEST_SKIP() << "Mesa's libOSMesa was not found at configure time: no " << e.name << "_mesa";
  const fs::path dir = scratch(std::string(e.name) + "_mesa");
  RUN_OK({e.ffraster, (dir / "ffraster.png").string(), "256"});
  // llvmpipe's default "AoS" texture filtering works in 8 bits and rounds after the s lerp and
  // again after the t lerp (docs/mesa-peer.md); its float path (no_aos_sampling) filters as GL's
  // formula does, which is what the declared datapath rounds once.
  ASSERT_EQ(run({e.mesa, (dir / "mesa.png").string(), "256"}, {"GALLIVM_PERF=no_aos_sampling"}), 0) << e.mesa;
  const Image ours = read_png(dir / "ffraster.png"), mesa = read_png(dir / "mesa.png");
  ASSERT_EQ(ours.width, 256);
  ASSERT_EQ(ours.height, 256);
  ASSERT_EQ(mesa.width, ours.width);
  ASSERT_EQ(mesa.height, ours.height);

  const Agreement a = agreement(ours, mesa);
  std::cout << e.name << ": ffraster vs Mesa (GALLIVM_PERF=no_aos_sampling): " << a.report << "\n";
  RecordProperty("percent_within_2", std::to_string(a.percent));
  RecordProperty("max_diff", a.max_diff);
  EXPECT_GE(a.percent, 99.9) << a.report << "\n(images in " << dir << ")";
  EXPECT_GT(a.covered, a.pixels / 4) << "the sphere should cover a good part of the image";

  // For the record: llvmpipe's default 8-bit filtering, reported, not checked.
  RUN_OK({e.mesa, (dir / "mesa_default.png").string(), "256"});
  const Agreement d = agreement(ours, read_png(dir / "mesa_default.png"));
  std::cout << e.name << ": ffraster vs Mesa (llvmpipe's defaults): " << d.report << "\n";
  RecordProperty("default_percent_within_2", std::to_string(d.percent));
  RecordProperty("default_max_diff", d.max_diff);

  const std::uint8_t* background = ours.rgba.data();
  // Not flat: the object shows relief and lighting, not one colour.
  std::set<std::uint32_t> colours;
  int lo = 255, hi = 0;
  for (std::size_t i = 0; i < ours.rgba.size(); i += 4) {
    if (std::memcmp(&ours.rgba[i], background, 4) == 0) continue;
    colours.insert(static_cast<std::uint32_t>(ours.rgba[i]) << 16 | ours.rgba[i + 1] << 8 | ours.rgba[i + 2]);
    lo = std::min<int>(lo, ours.rgba[i]);
    hi = std::max<int>(hi, ours.rgba[i]);
  }
  std::cout << e.name << ": " << colours.size() << " distinct colours on the object, red from " << lo << " to " << hi << "\n";
  EXPECT_GE(colours.size(), 1000u);
  EXPECT_GE(hi - lo, 100);
}

// The whole example against the CLI's replay of the scene file the program writes of its frame:
// the GL layer adds no arithmetic, so the bytes are the same.
TEST_P(GlExamples, EqualsCliRenderOfItsSceneFile) {
  const Example& e = GetParam();
  const fs::path dir = scratch(std::string(e.name) + "_cli");
  const fs::path scene = dir / (std::string(e.name) + "_scene.json");
  RUN_OK({e.ffraster, (dir / "gl.png").string(), "256", "--emit-scene", scene.string()});
  RUN_OK({kCli, "render", scene.string(), "-o", (dir / "cli.png").string()});
  const Image gl = read_png(dir / "gl.png"), cli = read_png(dir / "cli.png");
  ASSERT_FALSE(gl.rgba.empty());
  EXPECT_EQ(first_difference(gl, cli), "") << "(images in " << dir << ")";
}

// The --scene-compatible variant against the committed gl/examples/<name>_scene.json: the program
// still writes that file and its textures, and `ffraster render` of the committed file gives the
// program's bytes.
TEST_P(GlExamples, SceneCompatibleEqualsCommittedScene) {
  const Example& e = GetParam();
  const fs::path dir = scratch(std::string(e.name) + "_compatible");
  const std::string scene_name = std::string(e.name) + "_scene.json";
  const fs::path committed = kSource / "gl" / "examples" / scene_name;
  RUN_OK({e.ffraster, (dir / "gl.png").string(), "--scene-compatible", "--emit-scene", (dir / scene_name).string()});
  EXPECT_TRUE(read_text(dir / scene_name) == read_text(committed))
      << committed << " is not what `" << e.name << " --scene-compatible --emit-scene` writes: regenerate it (gl/examples/README.md)";
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string f = entry.path().filename().string();
    if (f == "gl.png" || entry.path().extension() != ".png") continue;
    EXPECT_EQ(first_difference(read_png(entry.path()), read_png(kSource / "gl" / "examples" / f)), "") << "texture " << f;
  }
  RUN_OK({kCli, "render", committed.string(), "-o", (dir / "cli.png").string()});
  const Image gl = read_png(dir / "gl.png"), cli = read_png(dir / "cli.png");
  ASSERT_EQ(gl.width, 128);
  EXPECT_EQ(first_difference(gl, cli), "") << "(images in " << dir << ")";
}

// The images gl/examples/README.md shows are the programs' output at their default size (after a
// deliberate change of the pixels, regenerate them: gl/examples/README.md).
TEST_P(GlExamples, CommittedImageIsCurrent) {
  const Example& e = GetParam();
  const fs::path dir = scratch(std::string(e.name) + "_image");
  RUN_OK({e.ffraster, (dir / "gl.png").string()});
  const fs::path committed = kSource / "gl" / "examples" / (std::string(e.name) + ".png");
  EXPECT_EQ(first_difference(read_png(dir / "gl.png"), read_png(committed)), "")
      << committed << " is not what `" << e.name << " " << committed.filename().string() << "` draws today";
}

INSTANTIATE_TEST_SUITE_P(Examples, GlExamples, ::testing::ValuesIn(kExamples), param_name);

}  // namespace
