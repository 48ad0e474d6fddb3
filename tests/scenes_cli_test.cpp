// tests/scenes_cli_test.cpp — the ffraster command line: exit status 0 on success, 2 on bad input
// or usage with a message naming the file and the place, no output file written on failure and
// an existing one left untouched, --help everywhere, --size, --trace-pixel, --frames with
// --frame-range, figures, normalmap. Most cases call run_cli() in-process (the program is
// main() { return run_cli(...); }); a few run the built binary through std::system, to check
// the real process exit status and streams.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenes/cli.h"
#include "scenes/image_io.h"
#include "scenes/normalmap.h"
#include "scenes/scene.h"
#include "scenes/texgen.h"

namespace ffr {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = std::string(FFRASTER_BINARY_DIR) + "/ffraster";
const std::string kExamples = std::string(FFRASTER_SOURCE_DIR) + "/scenes/examples";

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ffraster_cli_test_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // run_cli() with the words of `args` (split at spaces; relative paths are in the test's
  // folder), capturing its streams; returns the exit status.
  int run(const std::string& args) {
    std::vector<std::string> words{"ffraster"};
    std::istringstream in(args);
    for (std::string w; in >> w;) {
      if (w.size() > 1 && w.front() == '\'' && w.back() == '\'') w = w.substr(1, w.size() - 2);
      words.push_back(w);
    }
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::ostringstream out, err;
    const fs::path cwd = fs::current_path();
    fs::current_path(dir_);
    const int status = run_cli(static_cast<int>(words.size()), argv.data(), out, err);
    fs::current_path(cwd);
    out_ = out.str();
    err_ = err.str();
    return status;
  }
  // The built program through the shell (`args` in shell syntax).
  int run_binary(const std::string& args) {
    const std::string cmd = "cd '" + dir_.string() + "' && '" + kBinary + "' " + args + " > out.txt 2> err.txt";
    const int status = std::system(cmd.c_str());
    out_ = read(dir_ / "out.txt");
    err_ = read(dir_ / "err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  void write(const std::string& name, const std::string& bytes) { std::ofstream(dir_ / name, std::ios::binary) << bytes; }
  // No stray files: only what the test wrote, the captured streams, and `also`.
  void expect_only(std::initializer_list<std::string> also) {
    for (const auto& e : fs::directory_iterator(dir_)) {
      const std::string n = e.path().filename().string();
      if (n == "out.txt" || n == "err.txt") continue;
      bool expected = false;
      for (const std::string& a : also) expected |= n == a;
      EXPECT_TRUE(expected) << "unexpected file " << n;
    }
  }
  fs::path dir_;
  std::string out_, err_;
};

// The program itself: the process exit status and its streams.
TEST_F(Cli, TheProgramsExitStatusAndStreams) {
  ASSERT_TRUE(fs::exists(kBinary)) << kBinary << " is not built";
  EXPECT_EQ(run_binary("--help"), 0);
  EXPECT_NE(out_.find("render"), std::string::npos);
  EXPECT_EQ(run_binary("render --frobnicate -o x.png"), 2);
  EXPECT_NE(err_.find("frobnicate"), std::string::npos) << err_;
  write("bad.json", R"({"passes": [{"mesh": "nowhere"}]})");
  EXPECT_EQ(run_binary("render bad.json -o x.png"), 2);
  EXPECT_EQ(err_, "ffraster: bad.json: /passes/0/mesh: undefined mesh \"nowhere\" (the scene defines no mesh)\n");
  EXPECT_EQ(run_binary("render '" + kExamples + "/dot3_passes.json' -o x.png"), 0) << err_;
  EXPECT_TRUE(out_.empty() && err_.empty()) << out_ << err_;
  expect_only({"bad.json", "x.png"});
}

TEST_F(Cli, HelpEverywhere) {
  EXPECT_EQ(run("--help"), 0);
  EXPECT_NE(out_.find("render"), std::string::npos);
  EXPECT_NE(out_.find("figures"), std::string::npos);
  EXPECT_NE(out_.find("normalmap"), std::string::npos);
  for (const char* cmd : {"render", "figures", "normalmap"}) {
    EXPECT_EQ(run(std::string(cmd) + " --help"), 0) << cmd;
    EXPECT_NE(out_.find("--output"), std::string::npos) << cmd;
  }
  EXPECT_NE((run("render --help"), out_).find("--trace-pixel"), std::string::npos);
}

TEST_F(Cli, UsageErrorsExit2) {
  EXPECT_EQ(run(""), 2);
  EXPECT_EQ(run("paint -o x.png"), 2);
  EXPECT_EQ(run("render"), 2);  // -o is required
  EXPECT_NE(err_.find("--output"), std::string::npos) << err_;
  EXPECT_EQ(run("render -o x.jpg"), 2);
  EXPECT_NE(err_.find(".png"), std::string::npos) << err_;
  EXPECT_EQ(run("render -o x.png --size 12"), 2);
  EXPECT_NE(err_.find("--size 12"), std::string::npos) << err_;
  EXPECT_EQ(run("render -o x.png --threads many"), 2);
  EXPECT_EQ(run("render -o x.png --frame-range 0:2"), 2);
  EXPECT_NE(err_.find("--frames"), std::string::npos) << err_;
  EXPECT_EQ(run("render -o x.png --frames 4 --frame-range 3:9"), 2);
  EXPECT_EQ(run("render -o x.png --limit framebuffer_pixel=5"), 2);
  EXPECT_NE(err_.find("did you mean"), std::string::npos) << err_;
  EXPECT_EQ(run("render -o x.png --trace-pixel 5"), 2);
  expect_only({});
}

// A 10^8 x 10^8 request fails at once, before any allocation, with the limit named.
TEST_F(Cli, AbsurdSizeFailsAtOnce) {
  EXPECT_EQ(run("render -o x.png --size 100000000x100000000"), 2);
  EXPECT_NE(err_.find("limit"), std::string::npos) << err_;
  write("huge.json", R"({"framebuffer": {"width": 100000000, "height": 100000000}, "passes": []})");
  EXPECT_EQ(run("render huge.json -o x.png"), 2);
  EXPECT_NE(err_.find("huge.json: /framebuffer/width:"), std::string::npos) << err_;
  expect_only({"huge.json"});
}

// --limit takes one NAME=VALUE per use and may come before the scene.
TEST_F(Cli, LimitsCanBeRaisedAndLowered) {
  EXPECT_EQ(run("render --limit framebuffer_side=200 --limit passes=8 '" + kExamples + "/dot3_passes.json' -o p.png"), 0) << err_;
  EXPECT_EQ(run("render --limit framebuffer_side=64 '" + kExamples + "/dot3_passes.json' -o q.png"), 2);
  EXPECT_NE(err_.find("dot3_passes.json: /framebuffer/width: expected an integer in [1, 64], got 128"), std::string::npos) << err_;
  EXPECT_EQ(run("render --limit framebuffer_pixels=100000000 --limit framebuffer_side=16384 -o big.png --size 12000x10 --threads 2"), 0)
      << err_;
  expect_only({"p.png", "big.png"});
}

TEST_F(Cli, RendersTheDefaultSceneAtAnySize) {
  ASSERT_EQ(run("render -o small.png --size 96x48 --threads 2"), 0) << err_;
  const Image img = read_image((dir_ / "small.png").string());
  EXPECT_EQ(img.width, 96);
  EXPECT_EQ(img.height, 48);
  EXPECT_EQ(img.channels, 4);
  expect_only({"small.png"});
}

// Bad scenes: exit 2, one message with the file and the JSON pointer, nothing written, and an
// existing output left as it was.
TEST_F(Cli, BadSceneExit2NamesFileAndPlaceWritesNothing) {
  write("bad.json", R"({"meshes": {"q": {"builtin": "quad"}},
  "passes": [{"mesh": "q", "units": [{}, {"env": {"mode": "combine", "combine_rgb": "dot3_rbg"}}]}]})");
  EXPECT_EQ(run("render bad.json -o out.png"), 2);
  EXPECT_NE(err_.find("bad.json: /passes/0/units/1/env/combine_rgb: unknown combine_rgb \"dot3_rbg\"; did you mean \"dot3_rgb\"?"),
            std::string::npos)
      << err_;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));

  write("out.png", "previous contents");
  EXPECT_EQ(run("render bad.json -o out.png"), 2);
  EXPECT_EQ(read(dir_ / "out.png"), "previous contents");

  write("notjson.json", "{\"passes\": [");
  EXPECT_EQ(run("render notjson.json -o new.png"), 2);
  EXPECT_NE(err_.find("notjson.json: line 1"), std::string::npos) << err_;
  EXPECT_EQ(run("render absent.json -o new.png"), 2);
  EXPECT_NE(err_.find("absent.json"), std::string::npos) << err_;
  write("badtex.json", R"({"textures": {"t": {"file": "nothere.png"}}, "meshes": {"q": {"builtin": "quad"}}, "passes": [{"mesh": "q"}]})");
  EXPECT_EQ(run("render badtex.json -o new.png"), 2);
  EXPECT_NE(err_.find("badtex.json: /textures/t/file:"), std::string::npos) << err_;
  expect_only({"bad.json", "out.png", "notjson.json", "badtex.json"});
}

TEST_F(Cli, OutputFolderMissingIsBadInput) {
  EXPECT_EQ(run("render -o no/such/dir/x.png --size 16x16"), 2);
  EXPECT_NE(err_.find("x.png"), std::string::npos) << err_;
}

TEST_F(Cli, TracePixel) {
  ASSERT_EQ(run("render '" + kExamples + "/dot3_passes.json' -o t.png --trace-pixel 5,7"), 0) << err_;
  EXPECT_NE(out_.find("trace of pixel 5,7"), std::string::npos) << out_;
  EXPECT_NE(out_.find("window 5,120"), std::string::npos) << out_;
  EXPECT_NE(out_.find("dot3_rgb"), std::string::npos) << out_;
  EXPECT_NE(out_.find("primary (51,102,153,255)"), std::string::npos) << out_;
  EXPECT_NE(out_.find("texel"), std::string::npos) << out_;
  EXPECT_NE(out_.find("blend"), std::string::npos) << out_;
  EXPECT_NE(out_.find("final pixel"), std::string::npos) << out_;
  EXPECT_EQ(run("render '" + kExamples + "/dot3_passes.json' -o t2.png --trace-pixel 128,0"), 2);
  EXPECT_NE(err_.find("outside"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "t2.png"));
}

TEST_F(Cli, FramesAndFrameRange) {
  ASSERT_EQ(run("render '" + kExamples + "/gouraud.json' -o 'f_%02d.png' --size 32x32 --frames 4 --frame-range 1:3"), 0) << err_;
  expect_only({"f_01.png", "f_02.png"});
  ASSERT_EQ(run("render '" + kExamples + "/gouraud.json' -o anim.png --size 32x32 --frames 2"), 0) << err_;
  EXPECT_TRUE(fs::exists(dir_ / "anim_0000.png"));
  EXPECT_TRUE(fs::exists(dir_ / "anim_0001.png"));
  // The light moves: frames differ.
  EXPECT_NE(read_image((dir_ / "anim_0000.png").string()), read_image((dir_ / "anim_0001.png").string()));
  EXPECT_EQ(run("render '" + kExamples + "/dot3_passes.json' -o p.png --frames 2"), 2);
  EXPECT_NE(err_.find("only passes"), std::string::npos) << err_;
  EXPECT_EQ(run("render -o 'x_%d_%d.png' --frames 2"), 2);
}

TEST_F(Cli, FiguresAndNormalmap) {
  ASSERT_EQ(run("figures -o figs"), 0) << err_;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "figs")) {
    EXPECT_EQ(e.path().extension(), ".png");
    EXPECT_EQ(e.path().filename().string().rfind("fig", 0), 0u);
    ++n;
  }
  EXPECT_EQ(n, 9);
  const Image fig9 = read_image((dir_ / "figs" / "fig9_dot3_vs_emboss.png").string());
  EXPECT_GE(fig9.width, 1024);
  EXPECT_GE(fig9.height, 512);

  Image h = make_image(16, 16, 1);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) h.at(x, y, 0) = static_cast<std::uint8_t>(x * 16);
  write_png((dir_ / "h.png").string(), h);
  ASSERT_EQ(run("normalmap h.png -o n.png --strength 2"), 0) << err_;
  const Image nm = read_image((dir_ / "n.png").string());
  EXPECT_EQ(nm.width, 16);
  EXPECT_EQ(nm.channels, 3);
  EXPECT_EQ(run("normalmap missing.png -o n2.png"), 2);
  EXPECT_NE(err_.find("missing.png"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "n2.png"));
  EXPECT_EQ(run("normalmap h.png -o n3.png --gradient fancy"), 2);
}

// An unknown command names itself and lists the commands; no command at all lists them too.
TEST_F(Cli, UnknownCommandNamesItselfAndListsTheCommands) {
  EXPECT_EQ(run("bogus -o x.png"), 2);
  EXPECT_EQ(err_, "ffraster: unknown command 'bogus' (commands: render, figures, quality, normalmap or texture; ffraster --help)\n");
  EXPECT_EQ(run("rendr -o x.png"), 2);
  EXPECT_NE(err_.find("unknown command 'rendr'; did you mean \"render\"?"), std::string::npos) << err_;
  EXPECT_EQ(run(""), 2);
  EXPECT_EQ(err_, "ffraster: give a command: render, figures, quality, normalmap or texture (ffraster --help)\n");
  EXPECT_EQ(run("--frobnicate"), 2);
  EXPECT_NE(err_.find("give a command"), std::string::npos) << err_;
  expect_only({});
}

// --version: CMake's PROJECT_VERSION, and the git commit when the build was configured in a
// git work tree.
TEST_F(Cli, Version) {
  EXPECT_EQ(run("--version"), 0);
  EXPECT_TRUE(std::regex_match(out_, std::regex(R"(ffraster \d+\.\d+(\.\d+)*( \(git [0-9a-f]{7,40}\))?\n)"))) << out_;
  EXPECT_TRUE(err_.empty()) << err_;
  if (fs::exists(fs::path(FFRASTER_SOURCE_DIR) / ".git")) {
    EXPECT_NE(out_.find("(git "), std::string::npos) << out_;
  }
  EXPECT_NE((run("--help"), out_).find("--version"), std::string::npos);
}

// --frames 0 is refused like any other count below 1, not taken as "no --frames".
TEST_F(Cli, FramesZeroIsRefused) {
  EXPECT_EQ(run("render -o x.png --size 8x8 --frames 0"), 2);
  EXPECT_EQ(err_, "ffraster: --frames 0: expected 1..1000000\n");
  EXPECT_EQ(run("render -o x.png --size 8x8 --frames -3"), 2);
  EXPECT_EQ(err_, "ffraster: --frames -3: expected 1..1000000\n");
  EXPECT_EQ(run("render -o x.png --size 8x8 --frames 0 --frame-range 0:1"), 2);
  EXPECT_EQ(run("render -o x.png --size 8x8 --frames 1"), 0) << err_;
  expect_only({"x_0000.png"});
}

// %% is a literal % in every output name: with a frame conversion, without one (then _NNNN is
// added), and in a single render; a conversion without --frames is an error, not a file name.
TEST_F(Cli, PercentPercentIsAlwaysALiteralPercent) {
  ASSERT_EQ(run("render -o 'a%%b.png' --size 8x8"), 0) << err_;
  ASSERT_EQ(run("render -o 'c%%_%02d.png' --size 8x8 --frames 2"), 0) << err_;
  ASSERT_EQ(run("render -o 'd%%.png' --size 8x8 --frames 1"), 0) << err_;
  ASSERT_EQ(run("render -o 'e_%4d%%.png' --size 8x8 --frames 1"), 0) << err_;
  expect_only({"a%b.png", "c%_00.png", "c%_01.png", "d%_0000.png", "e_   0%.png"});
  EXPECT_EQ(run("render -o 'f_%04d.png' --size 8x8"), 2);
  EXPECT_EQ(err_, "ffraster: -o f_%04d.png: a frame number conversion needs --frames N (%% for a literal %)\n");
  EXPECT_EQ(run("render -o 'g%.png' --size 8x8"), 2);
  EXPECT_EQ(run("render -o 'g%s.png' --size 8x8 --frames 1"), 2);
  EXPECT_EQ(run("render -o 'g%%%d%d.png' --size 8x8 --frames 1"), 2);
  EXPECT_NE(err_.find("one frame number conversion, not 2"), std::string::npos) << err_;
  expect_only({"a%b.png", "c%_00.png", "c%_01.png", "d%_0000.png", "e_   0%.png"});
}

// The --size over-limit hint suggests only --limit values that --limit accepts, and exactly
// what the size needs: rerun with them, the size is accepted.
TEST_F(Cli, SizeHintSuggestsOnlyWhatLimitAccepts) {
  const std::regex suggestion(R"(--limit ([a-z_]+=\d+))");
  write("small.json", R"({"framebuffer": {"width": 8, "height": 8}, "passes": []})");
  for (const std::string& c : {std::string("--size 16384x16384"), std::string("--size 16384x2049"),
                               std::string("--limit framebuffer_side=100 --size 200x10"),
                               std::string("--limit framebuffer_pixels=1000 --limit framebuffer_side=64 --size 100x100"),
                               std::string("--limit framebuffer_pixels=1000 --size 50x50")}) {
    EXPECT_EQ(run("render small.json -o x.png " + c), 2) << c;
    SceneLimits limits;
    std::string raised;
    int n = 0;
    for (std::sregex_iterator it(err_.begin(), err_.end(), suggestion), end; it != end; ++it, ++n) {
      EXPECT_EQ(limits.set((*it)[1].str()), "") << c << ": " << err_;
      raised += " --limit " + (*it)[1].str();
    }
    EXPECT_GE(n, 1) << c << ": " << err_;
    // Small enough to render here: the suggestion is enough.
    if (c.find("16384") == std::string::npos) {
      EXPECT_EQ(run("render small.json -o y.png " + c + raised), 0) << c << raised << ": " << err_;
    }
  }
  // Over raster's maximum side no --limit helps, and the hint suggests none.
  EXPECT_EQ(run("render -o x.png --size 100000000x100000000"), 2);
  EXPECT_EQ(err_.find("--limit framebuffer_side"), std::string::npos) << err_;
  EXPECT_NE(err_.find("at most 16384"), std::string::npos) << err_;
  EXPECT_EQ(run("render -o x.png --size 16385x1"), 2);
  EXPECT_EQ(err_.find("--limit framebuffer_side"), std::string::npos) << err_;
  expect_only({"small.json", "y.png"});
}

// One NAME=VALUE per --limit: what follows is the scene, not a second limit.
TEST_F(Cli, LimitTakesOneValuePerUse) {
  ASSERT_EQ(run("render --limit passes=9 '" + kExamples + "/dot3_passes.json' -o p.png"), 0) << err_;
  EXPECT_EQ(read_image((dir_ / "p.png").string()).width, 128);  // the scene's size, not the default scene's
  ASSERT_EQ(run("render --limit passes=9 --limit frames=5 '" + kExamples + "/dot3_passes.json' -o q.png"), 0) << err_;
  EXPECT_EQ(run("render --limit passes=9 frames=5 '" + kExamples + "/dot3_passes.json' -o r.png"), 2);
  EXPECT_EQ(run("render -o s.png --limit"), 2);
  EXPECT_NE((run("render --help"), out_).find("--limit NAME=VALUE"), std::string::npos) << out_;
  expect_only({"p.png", "q.png"});
}

// Every error is one line on stderr, "ffraster: ...", exit 2, nothing on stdout; in-process,
// and the image and parse errors also in the real process, where a library printing on its
// own would show.
TEST_F(Cli, ErrorsAreOneLine) {
  ASSERT_TRUE(fs::exists(kBinary)) << kBinary << " is not built";
  ASSERT_EQ(run("texture bricks -o b.png --size 64"), 0) << err_;
  const std::string png = read(dir_ / "b.png");
  write("trunc.png", png.substr(0, 100));
  write("damaged.png", png.substr(0, 60) + std::string(200, 'x') + png.substr(260));
  for (const char* ext : {"jpg", "exr", "tif", "tga", "hdr", "bmp", "ppm", "obj"}) write(std::string("garbage.") + ext, "garbage\n");
  write("bad.json", R"({"passes": [{"mesh": "nowhere"}]})");
  write("syntax.json", "{\"passes\": [\n  {\"mesh\": }\n]}");
  write("obj.json", R"({"meshes": {"m": {"file": "garbage.obj"}}, "passes": [{"mesh": "m"}]})");
  write("tex.json", R"({"textures": {"t": {"file": "damaged.png"}}, "meshes": {"q": {"builtin": "quad"}},
                        "passes": [{"mesh": "q", "units": [{"texture": "t"}]}]})");
  const std::vector<std::string> bad = {
      "", "bogus", "--frobnicate", "render", "render --frobnicate -o x.png", "render -o x.jpg", "render -o x.png --size 12",
      "render -o x.png --size 100000000x100000000", "render -o x.png --size 16384x16384", "render -o x.png --threads many",
      "render -o x.png --threads -1", "render -o x.png --frames 0", "render -o x.png --frames -3", "render -o x.png --frame-range 0:2",
      "render -o x.png --frames 4 --frame-range 3:9", "render -o x.png --limit framebuffer_pixel=5", "render -o x.png --limit passes=0",
      "render -o x.png --limit", "render -o x.png --trace-pixel 5", "render -o x.png --trace-pixel 5000,1", "render -o 'x%.png'",
      "render -o 'x_%d.png'", "render -o 'x_%d_%d.png' --frames 2", "render -o no/such/dir/x.png", "render absent.json -o x.png",
      "render bad.json -o x.png", "render syntax.json -o x.png", "render obj.json -o x.png", "render tex.json -o x.png",
      "render /dev/null -o x.png", "render . -o x.png", "render '" + kExamples + "/dot3_passes.json' -o x.png --frames 2",
      "figures", "figures -o /proc/no", "quality -o q --size 5", "quality -o q --threads -2", "normalmap -o x.png",
      "normalmap trunc.png -o x.png", "normalmap damaged.png -o x.png", "normalmap garbage.jpg -o x.png",
      "normalmap garbage.exr -o x.png", "normalmap garbage.tif -o x.png", "normalmap garbage.tga -o x.png",
      "normalmap garbage.hdr -o x.png", "normalmap garbage.bmp -o x.png", "normalmap garbage.ppm -o x.png",
      "normalmap . -o x.png", "normalmap b.png -o x.png --strength nan", "normalmap b.png -o x.png --gradient fancy",
      "normalmap b.png -o x.png --edges fancy", "texture", "texture -o x.png", "texture brick -o x.png",
      "texture bricks -o x.tif", "texture bricks -o x.png --size 0", "texture bricks -o x.png --size 9x99999",
      "texture bricks -o x.png --face +x", "texture bricks -o x.png --columns 0", "texture noise -o x.png --octaves 17",
      "texture bricks -o x.png --strength 2", "texture normalization_cube -o x.png",
      "texture normalization_cube -o x.png --face +w", "texture normalization_cube -o x.png --face +x --size 8x9",
      "texture normalization_cube -o x.png --face +x --rounding up", "texture normalization_cube -o x.png --face +x --seed 2"};
  for (const std::string& args : bad) {
    const bool process = args.find("garbage") != std::string::npos || args.find("trunc") != std::string::npos ||
                         args.find("damaged") != std::string::npos || args.find("tex.json") != std::string::npos ||
                         args.find("frobnicate") != std::string::npos || args.find("bogus") != std::string::npos;
    for (const bool binary : {false, true}) {
      if (binary && !process) continue;
      EXPECT_EQ(binary ? run_binary(args) : run(args), 2) << args << ": " << err_;
      EXPECT_TRUE(out_.empty()) << args << ": " << out_;
      EXPECT_EQ(err_.rfind("ffraster: ", 0), 0u) << args << ": " << err_;
      EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << args << ": " << err_;
      EXPECT_TRUE(err_.ends_with("\n")) << args << ": " << err_;
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

// `ffraster texture NAME -o FILE`: every built-in generated texture, with the bytes the scenes'
// generators make; the README's `normalmap height.png` example works from nothing.
TEST_F(Cli, TextureWritesEveryBuiltInTexture) {
  std::vector<std::string> names;
  for (const char* p : {"bricks", "tiles", "checker", "noise"})
    for (const char* suffix : {"", "_height", "_normal"}) names.push_back(std::string(p) + suffix);
  EXPECT_EQ(run("texture --help"), 0);
  const std::string help = out_;
  std::ifstream readme_in(std::string(FFRASTER_SOURCE_DIR) + "/scenes/README.md");
  const std::string readme((std::istreambuf_iterator<char>(readme_in)), std::istreambuf_iterator<char>());
  for (const std::string& n : names) {
    EXPECT_NE(help.find(" " + n), std::string::npos) << n << " is not in texture --help";
    EXPECT_NE(readme.find("`" + n + "`"), std::string::npos) << n << " is not in scenes/README.md";
    ASSERT_EQ(run("texture " + n + " -o " + n + ".png --size 64x32"), 0) << n << ": " << err_;
    const Image img = read_image((dir_ / (n + ".png")).string());
    EXPECT_EQ(img.width, 64) << n;
    EXPECT_EQ(img.height, 32) << n;
    const Pattern p = *pattern_from_name(n.substr(0, n.find('_')));
    const GeneratedTexture t = generate_texture(p, 64, 32);
    if (n.ends_with("_height"))
      EXPECT_EQ(img, t.height) << n;
    else if (n.ends_with("_normal"))
      EXPECT_EQ(img, height_to_normal_map(t.height)) << n;
    else
      EXPECT_EQ(img, t.color) << n;
  }
  EXPECT_NE(help.find("normalization_cube"), std::string::npos);
  EXPECT_NE(readme.find("`normalization_cube`"), std::string::npos);
  const auto cube = normalization_cube_map(64);
  const char* faces[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  for (int f = 0; f < 6; ++f) {
    const std::string file = std::string("face") + std::to_string(f) + ".png";
    ASSERT_EQ(run(std::string("texture normalization_cube --face ") + faces[f] + " -o " + file), 0) << faces[f] << ": " << err_;
    const Image img = read_image((dir_ / file).string());
    const Image rgba = image_from_teximage(cube[static_cast<std::size_t>(f)]);
    ASSERT_EQ(img.channels, 3);
    ASSERT_EQ(img.width, 64);
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(img.at(x, y, c), rgba.at(x, y, c)) << faces[f] << " " << x << "," << y;
  }
  // Options: the default size, the pattern parameters, the normal map's strength.
  ASSERT_EQ(run("texture bricks -o b.png"), 0) << err_;
  EXPECT_EQ(read_image((dir_ / "b.png").string()), generate_texture(Pattern::Bricks, 256, 256).color);
  ASSERT_EQ(run("texture checker -o c.png --size 32 --columns 2 --rows 4 --seed 7"), 0) << err_;
  PatternParams pp = default_params(Pattern::Checker);
  pp.columns = 2, pp.rows = 4, pp.seed = 7;
  EXPECT_EQ(read_image((dir_ / "c.png").string()), generate_texture(Pattern::Checker, 32, 32, pp).color);
  ASSERT_EQ(run("texture bricks_normal -o n3.png --strength 3"), 0) << err_;
  NormalMapOptions nm;
  nm.strength = 3;
  EXPECT_EQ(read_image((dir_ / "n3.png").string()), height_to_normal_map(generate_texture(Pattern::Bricks, 256, 256).height, nm));
  // The README's example, from nothing.
  fs::create_directories(dir_ / "out");
  ASSERT_EQ(run("texture bricks_height -o out/height.png"), 0) << err_;
  ASSERT_EQ(run("normalmap out/height.png -o out/normals.png --strength 2"), 0) << err_;
  EXPECT_EQ(read_image((dir_ / "out/normals.png").string()).channels, 3);
}

// The READMEs' example commands write into out/ (git-ignored), never into the repository root.
TEST_F(Cli, ReadmeExamplesWriteIntoOut) {
  std::ifstream gi(std::string(FFRASTER_SOURCE_DIR) + "/.gitignore");
  const std::string gitignore((std::istreambuf_iterator<char>(gi)), std::istreambuf_iterator<char>());
  EXPECT_NE(("\n" + gitignore).find("\n/out/\n"), std::string::npos) << gitignore;
  const std::regex output(R"(build/ffraster (render|figures|quality|normalmap|texture)\b[^\n]*? -o ([^ \n`]+))");
  int n = 0;
  for (const char* file : {"README.md", "scenes/README.md"}) {
    std::ifstream in(std::string(FFRASTER_SOURCE_DIR) + "/" + file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::sregex_iterator it(text.begin(), text.end(), output), end; it != end; ++it, ++n)
      EXPECT_EQ((*it)[2].str().rfind("out/", 0), 0u) << file << ": " << (*it)[0];
  }
  EXPECT_GE(n, 10);
}

}  // namespace
}  // namespace ffr
