// tests/scenes_robust_test.cpp — hostile input through the program: every malformed scene
// below exits with 2 and ONE line on stderr,
//   ffraster: FILE: PLACE: MESSAGE
// whose place is the JSON pointer of the fault (or "line L, column C" of a JSON syntax error, or
// "line N" of an OBJ file), whose message says what was expected and, for an unknown name or
// key, the nearest valid one; no output file is created, an existing output is left byte for
// byte as it was, and no temporary file is left behind. Resource limits: 10^8 x 10^8 requests
// fail at once, in a child process whose time and peak memory are measured. Nothing lost: a
// write cut off by the kernel (RLIMIT_FSIZE), an output that is a folder, a folder that cannot
// be written. Regressions of what fuzzing and probing found (tests/fuzz/regressions/).
// scenes_loader_test.cpp covers the loader's messages in depth; this file covers the program
// end to end, one case per kind of fault.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "scenes/cli.h"
#include "scenes/image_io.h"
#include "scenes/scene.h"

namespace ffr {
namespace {

namespace fs = std::filesystem;

const std::string kBinary = std::string(FFRASTER_BINARY_DIR) + "/ffraster";
const std::string kSource = FFRASTER_SOURCE_DIR;

// CAP_DAC_OVERRIDE and CAP_DAC_READ_SEARCH (linux/capability.h), without the header.
constexpr int kCapDacOverride = 1, kCapDacReadSearch = 2;

struct Child {
  int exit_status = -1;  // -1: killed by a signal or the timeout
  std::string out, err;
  double seconds = 0;
  long peak_rss_kb = 0;
};

struct ChildOptions {
  std::optional<rlim_t> file_size_limit;  // RLIMIT_FSIZE in bytes (SIGXFSZ ignored: write fails with EFBIG)
  bool drop_dac_override = false;         // root without CAP_DAC_OVERRIDE: chmod 000 applies to it too
  double timeout_seconds = 60;
};

// The program as a process, in `dir`: its exit status, streams, wall time and peak RSS (wait4).
Child run_child(const fs::path& dir, const std::vector<std::string>& args, const ChildOptions& o = {}) {
  const fs::path out = dir / "out.txt", err = dir / "err.txt";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(120);
    const int fo = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int fe = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fo < 0 || fe < 0 || ::dup2(fo, 1) < 0 || ::dup2(fe, 2) < 0) ::_exit(121);
    if (o.file_size_limit) {
      ::signal(SIGXFSZ, SIG_IGN);
      struct rlimit lim {};
      lim.rlim_cur = lim.rlim_max = *o.file_size_limit;
      if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(122);
    }
    if (o.drop_dac_override && ::geteuid() == 0) {
      // Dropped from the bounding set, the capabilities are gone after exec even for root.
      if (::prctl(PR_CAPBSET_DROP, kCapDacOverride, 0, 0, 0) != 0 || ::prctl(PR_CAPBSET_DROP, kCapDacReadSearch, 0, 0, 0) != 0)
        ::_exit(123);
    }
    std::vector<char*> argv;
    std::vector<std::string> words{kBinary};
    words.insert(words.end(), args.begin(), args.end());
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    ::execv(kBinary.c_str(), argv.data());
    ::_exit(124);
  }
  Child c;
  int status = 0;
  struct rusage ru {};
  for (;;) {
    const pid_t r = ::wait4(pid, &status, WNOHANG, &ru);
    if (r == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > o.timeout_seconds) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &ru);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  c.peak_rss_kb = ru.ru_maxrss;
  c.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  c.out = slurp(out);
  c.err = slurp(err);
  return c;
}

// Can a child be made to feel chmod 000? Not for root with CAP_DAC_OVERRIDE, unless the
// bounding set can be reduced (CAP_SETPCAP); "" when it can, else why not.
std::string why_permissions_cannot_be_tested(const fs::path& dir) {
  if (::geteuid() != 0) return {};
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(::prctl(PR_CAPBSET_DROP, kCapDacOverride, 0, 0, 0) == 0 ? 0 : 1);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {};
  (void)dir;
  return "running as root without CAP_SETPCAP: chmod 000 does not stop root from reading, and CAP_DAC_OVERRIDE cannot be dropped";
}

class Robust : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ffraster_robust_test_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Small images of every channel count, and a valid OBJ.
    for (int c = 1; c <= 4; ++c) {
      Image img = make_image(8, 8, c);
      for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = static_cast<std::uint8_t>(i * 37 + 11);
      write_png((dir_ / ("c" + std::to_string(c) + ".png")).string(), img);
    }
    write("quad.obj", "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n");
    baseline_ = files();
  }
  void TearDown() override {
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(dir_, ec)) fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }

  void write(const std::string& name, const std::string& bytes) { std::ofstream(dir_ / name, std::ios::binary) << bytes; }
  std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  std::set<std::string> files() const {
    std::set<std::string> s;
    for (const auto& e : fs::directory_iterator(dir_)) s.insert(e.path().filename().string());
    return s;
  }
  // Files that appeared since SetUp other than `expected` and the child's streams.
  std::vector<std::string> new_files(std::initializer_list<std::string> expected = {}) const {
    std::vector<std::string> out;
    for (const std::string& f : files()) {
      if (baseline_.contains(f) || f == "out.txt" || f == "err.txt") continue;
      if (std::find(expected.begin(), expected.end(), f) != expected.end()) continue;
      out.push_back(f);
    }
    return out;
  }

  // run_cli() in the test's folder.
  int run(std::vector<std::string> args) {
    args.insert(args.begin(), "ffraster");
    std::vector<char*> argv;
    for (std::string& w : args) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::ostringstream out, err;
    const fs::path cwd = fs::current_path();
    fs::current_path(dir_);
    const int status = run_cli(static_cast<int>(args.size()), argv.data(), out, err);
    fs::current_path(cwd);
    out_ = out.str();
    err_ = err.str();
    return status;
  }

  // The contract for a bad scene: exit 2; exactly one line on stderr, "ffraster: FILE: WHERE: "
  // followed by a message containing every one of `parts`; no new output; an existing output
  // untouched; nothing else left in the folder. `extra` are further command-line words.
  void expect_rejected(const std::string& scene_file, const std::string& file, const std::string& where,
                       std::initializer_list<std::string> parts, std::vector<std::string> extra = {}) {
    SCOPED_TRACE(scene_file + " -> " + where);
    const auto before = files();
    std::vector<std::string> args{"render", scene_file, "-o", "new.png"};
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EQ(run(args), 2) << err_;
    const std::string prefix = "ffraster: " + file + ": " + (where.empty() ? "" : where + ": ");
    EXPECT_EQ(err_.rfind(prefix, 0), 0u) << "expected the message to start with \"" << prefix << "\", got: " << err_;
    EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << "not one line: " << err_;
    for (const std::string& p : parts) EXPECT_NE(err_.find(p), std::string::npos) << "message lacks \"" << p << "\": " << err_;
    EXPECT_TRUE(out_.empty()) << out_;
    EXPECT_FALSE(fs::exists(dir_ / "new.png"));

    write("old.png", "the previous output");
    args[3] = "old.png";
    EXPECT_EQ(run(args), 2) << err_;
    EXPECT_EQ(read("old.png"), "the previous output");
    fs::remove(dir_ / "old.png");
    EXPECT_EQ(files(), before) << "files appeared or vanished";
  }

  // The same for scene text written to scene.json.
  void expect_bad_scene(const std::string& text, const std::string& where, std::initializer_list<std::string> parts) {
    write("scene.json", text);
    expect_rejected("scene.json", "scene.json", where, parts);
  }

  fs::path dir_;
  std::set<std::string> baseline_;
  std::string out_, err_;
};

// `text` with the first `from` replaced by `to`.
std::string edit(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("edit: \"" + from + "\" is not in the text");
  return text.replace(at, from.size(), to);
}

// Scene builders around one fault.
std::string pass_scene(const std::string& pass_keys, const std::string& top = "") {
  return R"({"framebuffer": {"width": 8, "height": 8},
  "textures": {"t0": {"file": "c4.png"}, "cube": {"generator": {"pattern": "normalization_cube", "size": 4}}},
  "meshes": {"screen": {"builtin": "quad"}},
  "passes": [{"mesh": "screen")" +
         (pass_keys.empty() ? "" : ", " + pass_keys) + "}]" + top + "}";
}
std::string unit_scene(const std::string& unit) { return pass_scene(R"("units": [)" + unit + "]"); }
std::string env_scene(const std::string& env) { return unit_scene(R"({"texture": "t0", "env": )" + env + "}"); }
std::string texture_scene(const std::string& texture) {
  return R"({"framebuffer": {"width": 8, "height": 8}, "textures": {"t": )" + texture +
         R"(}, "meshes": {"q": {"builtin": "quad"}}, "passes": [{"mesh": "q", "units": [{"texture": "t"}]}]})";
}
std::string mesh_scene(const std::string& mesh) {
  return R"({"framebuffer": {"width": 8, "height": 8}, "meshes": {"m": )" + mesh + R"(}, "passes": [{"mesh": "m"}]})";
}
std::string object_scene(const std::string& object_keys, const std::string& top = "") {
  return R"({"framebuffer": {"width": 8, "height": 8},
  "textures": {"base": {"file": "c3.png"}, "h": {"file": "c1.png"}},
  "meshes": {"ball": {"builtin": "sphere", "segments": 8, "rings": 4}},
  "objects": [{"mesh": "ball")" +
         (object_keys.empty() ? "" : ", " + object_keys) + "}]" + top + "}";
}

// ---------------------------------------------------------------------------------------------
// Item 1: located errors

TEST_F(Robust, NotJson) {
  expect_bad_scene("{\"passes\": [", "line 1, column 13", {"not valid JSON"});
  expect_bad_scene("", "line 1, column 1", {"the file is empty"});
  expect_bad_scene("   \n  \n", "line 3, column 1", {"the file is empty"});
  expect_bad_scene("{\"framebuffer\": {\"clear_depth\": NaN}, \"passes\": []}", "line 1, column 33", {"not valid JSON"});
  expect_bad_scene("{\"framebuffer\": {\"clear_depth\": Infinity}, \"passes\": []}", "line 1, column 33", {"not valid JSON"});
  expect_bad_scene("{\"passes\": []} trailing", "line 1, column 18", {"not valid JSON", "expected end of input"});
  expect_bad_scene("{\"passes\": [],\n \"meshes\": {'q': 1}}", "line 2, column 13", {"not valid JSON"});
  expect_bad_scene(std::string("{\"passes\": []}\0garbage", 22), "line 1, column 15", {"a NUL byte"});
  expect_bad_scene("\x89PNG\r\n\x1a\n", "line 1, column 1", {"not valid JSON"});
  expect_bad_scene(R"({"framebuffer": {"width": 4, "width": 8}, "passes": []})", "/framebuffer/width", {"duplicate key \"width\""});
  expect_bad_scene("[1, 2]", "/", {"expected a scene (the top level), got an array of 2"});
  expect_bad_scene("17", "/", {"expected a scene"});
}

TEST_F(Robust, NanAndInfiniteNumbers) {
  // JSON has no NaN or infinity: the literals are syntax errors and overflowing numbers are
  // refused at their place in the text, wherever they occur.
  expect_bad_scene(R"({"framebuffer": {"clear_depth": 1e999}, "passes": []})", "line 1, column 37", {"number overflow parsing '1e999'"});
  expect_bad_scene(mesh_scene(R"({"positions": [[0, 0, 0], [1, -1e400, 0], [0, 1, 0]]})"), "line 1, column 95", {"number overflow parsing '-1e400'"});
  expect_bad_scene(mesh_scene(R"({"positions": [[0, 0, 0], [1, nan, 0], [0, 1, 0]]})"), "line 1, column 91", {"not valid JSON", "invalid literal"});
  // Finite but beyond what a float can hold or what the pipeline accepts.
  expect_bad_scene(mesh_scene(R"({"positions": [[0, 0, 0], [1e31, 0, 0], [0, 1, 0]]})"), "/meshes/m/positions/1/0",
                   {"expected a number in [-1e+30, 1e+30], got 1e+31"});
  expect_bad_scene(pass_scene(R"("projection": [1e39, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])"), "/passes/0/projection/0",
                   {"expected a number in [-1e+30, 1e+30]"});
}

TEST_F(Robust, WrongTypes) {
  expect_bad_scene(R"({"framebuffer": {"width": "big"}, "passes": []})", "/framebuffer/width",
                   {"expected an integer in [1, 16384], got a string (\"big\")"});
  expect_bad_scene(R"({"framebuffer": {"width": 4.5}, "passes": []})", "/framebuffer/width", {"expected an integer", "4.5"});
  expect_bad_scene(R"({"framebuffer": [8, 8], "passes": []})", "/framebuffer", {"expected framebuffer, got an array of 2"});
  expect_bad_scene(R"({"passes": {}})", "/passes", {"expected an array of passes, got an object"});
  expect_bad_scene(R"({"textures": [], "passes": []})", "/textures", {"expected an object of named textures"});
  expect_bad_scene(mesh_scene("7"), "/meshes/m", {"expected a mesh object"});
  expect_bad_scene(env_scene(R"({"mode": 3})"), "/passes/0/units/0/env/mode", {"expected a string, got the number 3"});
  expect_bad_scene(unit_scene("5"), "/passes/0/units/0", {"expected a texture unit, got the number 5"});
  expect_bad_scene(pass_scene(R"("color_mask": [true, 1, true, true])"), "/passes/0/color_mask/1", {"expected true or false, got the number 1"});
  expect_bad_scene(pass_scene(R"("blend": true)"), "/passes/0/blend", {"expected blend state, got true"});
  expect_bad_scene(pass_scene(R"("color": "red")"), "/passes/0/color", {"expected an array of 3 to 4 numbers"});
  expect_bad_scene(mesh_scene(R"({"positions": [[-1, -1, 0], [1, "x", 0], [0, 1, 0]]})"), "/meshes/m/positions/1/1",
                   {"expected a number, got a string (\"x\")"});
  expect_bad_scene(mesh_scene(R"({"positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]], "indices": [0, "1", 2]})"), "/meshes/m/indices/1",
                   {"expected a vertex index, got a string"});
  expect_bad_scene(object_scene(R"("technique": "textured", "textures": {"base": 3})"), "/objects/0/textures/base", {"expected a string"});
  expect_bad_scene(object_scene("", R"(, "light": {"orbit": "yes"})"), "/light/orbit", {"expected orbit, got a string"});
  expect_bad_scene(object_scene(R"("cull_face": "back")"), "/objects/0/cull_face", {"expected true or false"});
}

TEST_F(Robust, UnknownNamesSuggestTheNearest) {
  expect_bad_scene(env_scene(R"({"mode": "combine", "combine_rgb": "dot3_rbg"})"), "/passes/0/units/0/env/combine_rgb",
                   {"unknown combine_rgb \"dot3_rbg\"; did you mean \"dot3_rgb\"?", "(expected replace, modulate,"});
  expect_bad_scene(env_scene(R"({"mode": "combin"})"), "/passes/0/units/0/env/mode", {"did you mean \"combine\"?"});
  expect_bad_scene(env_scene(R"({"mode": "combine", "source1_rgb": "primary_colour"})"), "/passes/0/units/0/env/source1_rgb",
                   {"did you mean \"primary_color\"?"});
  expect_bad_scene(env_scene(R"({"mode": "combine", "operand0_rgb": "one_minus_src_colour"})"), "/passes/0/units/0/env/operand0_rgb",
                   {"did you mean \"one_minus_src_color\"?"});
  expect_bad_scene(pass_scene(R"("blend": {"src": "one_minus_src_alfa"})"), "/passes/0/blend/src", {"did you mean \"one_minus_src_alpha\"?"});
  expect_bad_scene(pass_scene(R"("blend": {"equation": "func_ad"})"), "/passes/0/blend/equation", {"did you mean \"func_add\"?"});
  expect_bad_scene(pass_scene(R"("depth": {"func": "lequals"})"), "/passes/0/depth/func", {"did you mean \"lequal\"?"});
  expect_bad_scene(pass_scene(R"("alpha_test": {"func": "greather"})"), "/passes/0/alpha_test/func", {"did you mean \"greater\"?"});
  expect_bad_scene(pass_scene(R"("shade_model": "smoth")"), "/passes/0/shade_model", {"did you mean \"smooth\"?"});
  expect_bad_scene(pass_scene(R"("cull_face": "bakc")"), "/passes/0/cull_face", {"did you mean \"back\"?"});
  expect_bad_scene(pass_scene(R"("fog": {"mode": "linaer"})"), "/passes/0/fog/mode", {"did you mean \"linear\"?"});
  expect_bad_scene(unit_scene(R"({"texture": "t0", "wrap": "clamp_to_egde"})"), "/passes/0/units/0/wrap", {"did you mean \"clamp_to_edge\"?"});
  expect_bad_scene(texture_scene(R"({"file": "c4.png", "min_filter": "linear_mipmap_liner"})"), "/textures/t/min_filter",
                   {"did you mean \"linear_mipmap_linear\"?"});
  expect_bad_scene(texture_scene(R"({"file": "c4.png", "format": "rgab"})"), "/textures/t/format", {"unknown format \"rgab\"; did you mean"});
  expect_bad_scene(texture_scene(R"({"generator": {"pattern": "brick", "size": 8}})"), "/textures/t/generator/pattern",
                   {"did you mean \"bricks\"?"});
  expect_bad_scene(texture_scene(R"({"file": "c1.png", "normal_map": {"gradient": "sobell"}})"), "/textures/t/normal_map/gradient",
                   {"did you mean \"sobel\"?"});
  expect_bad_scene(mesh_scene(R"({"builtin": "spehre"})"), "/meshes/m/builtin", {"did you mean \"sphere\"?"});
  expect_bad_scene(mesh_scene(R"({"builtin": "cube", "tangents": "lengyl"})"), "/meshes/m/tangents", {"did you mean \"lengyel\"?"});
  expect_bad_scene(object_scene(R"("technique": "dot4")"), "/objects/0/technique", {"unknown technique \"dot4\"; did you mean \"dot3\"?"});
  expect_bad_scene(object_scene(R"("technique": "emboss", "stage": "halve", "textures": {"height": "h"})"), "/objects/0/stage",
                   {"did you mean \"halved\"?"});
  expect_bad_scene(object_scene("", R"(, "light": {"type": "pointt"})"), "/light/type", {"did you mean \"point\"?"});
  expect_bad_scene(object_scene("", R"(, "camera": {"projection": "perspectiv"})"), "/camera/projection", {"did you mean \"perspective\"?"});
  // GL spellings are forgiven in the suggestion.
  expect_bad_scene(env_scene(R"({"mode": "combine", "combine_rgb": "GL_DOT3_RGB"})"), "/passes/0/units/0/env/combine_rgb",
                   {"did you mean \"dot3_rgb\"?"});
}

TEST_F(Robust, UnknownKeysAreErrorsWithTheNearest) {
  expect_bad_scene(env_scene(R"({"mode": "combine", "combine_rbg": "dot3_rgb"})"), "/passes/0/units/0/env/combine_rbg",
                   {"unknown key \"combine_rbg\" in a texture environment; did you mean \"combine_rgb\"?", "(allowed: mode,"});
  expect_bad_scene(R"({"framebuffer": {"widht": 4}, "passes": []})", "/framebuffer/widht", {"did you mean \"width\"?"});
  expect_bad_scene(R"({"passes": [], "pases": []})", "/pases", {"unknown key \"pases\"", "did you mean \"passes\"?"});
  expect_bad_scene(pass_scene(R"("shade_mode": "flat")"), "/passes/0/shade_mode", {"did you mean \"shade_model\"?"});
  expect_bad_scene(pass_scene(R"("blend": {"src": "one", "enable": true})"), "/passes/0/blend/enable", {"unknown key \"enable\" in blend state"});
  expect_bad_scene(pass_scene(R"("depth": {"tset": true})"), "/passes/0/depth/tset", {"did you mean \"test\"?"});
  expect_bad_scene(unit_scene(R"({"textur": "t0"})"), "/passes/0/units/0/textur", {"did you mean \"texture\"?"});
  expect_bad_scene(texture_scene(R"({"file": "c4.png", "fromat": "rgba"})"), "/textures/t/fromat", {"did you mean \"format\"?"});
  expect_bad_scene(mesh_scene(R"({"builtin": "sphere", "segmnets": 8})"), "/meshes/m/segmnets", {"did you mean \"segments\"?"});
  expect_bad_scene(mesh_scene(R"({"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "colours": []})"), "/meshes/m/colours",
                   {"did you mean \"colors\"?"});
  expect_bad_scene(object_scene(R"("techinque": "gouraud")"), "/objects/0/techinque", {"did you mean \"technique\"?"});
  expect_bad_scene(object_scene(R"("transform": {"rotation": [90, 0, 1, 0]})"), "/objects/0/transform/rotation", {"did you mean \"rotate\"?"});
  expect_bad_scene(object_scene("", R"(, "camera": {"fovy": 30})"), "/camera/fovy", {"did you mean \"fov_y\"?"});
  expect_bad_scene(object_scene("", R"(, "light": {"positon": [1, 2, 3]})"), "/light/positon", {"did you mean \"position\"?"});
  // Keys with '/' and '~' are escaped in the pointer (RFC 6901).
  expect_bad_scene(R"({"framebuffer": {"a/b~c": 1}, "passes": []})", "/framebuffer/a~1b~0c", {"unknown key \"a/b~c\""});
}

TEST_F(Robust, OutOfRangeValues) {
  expect_bad_scene(R"({"framebuffer": {"width": -5}, "passes": []})", "/framebuffer/width", {"expected an integer in [1, 16384], got -5"});
  expect_bad_scene(R"({"framebuffer": {"height": 0}, "passes": []})", "/framebuffer/height", {"[1, 16384], got 0"});
  expect_bad_scene(R"({"framebuffer": {"width": 100000000, "height": 100000000}, "passes": []})", "/framebuffer/width",
                   {"got 100000000"});
  expect_bad_scene(R"({"framebuffer": {"clear_color": [2, 0, 0, 1]}, "passes": []})", "/framebuffer/clear_color/0", {"[0, 1], got 2"});
  expect_bad_scene(R"({"framebuffer": {"clear_depth": -1}, "passes": []})", "/framebuffer/clear_depth", {"[0, 1], got -1"});
  expect_bad_scene(env_scene(R"({"mode": "combine", "rgb_scale": 3})"), "/passes/0/units/0/env/rgb_scale", {"rgb_scale must be 1, 2 or 4, got 3"});
  expect_bad_scene(env_scene(R"({"mode": "combine", "alpha_scale": 0.5})"), "/passes/0/units/0/env/alpha_scale",
                   {"alpha_scale must be 1, 2 or 4, got 0.5"});
  expect_bad_scene(env_scene(R"({"mode": "combine", "combine_alpha": "dot3_rgba"})"), "/passes/0/units/0/env/combine_alpha",
                   {"combine_rgb only"});
  expect_bad_scene(unit_scene(R"({"texture": "t0", "lod_bias": 17})"), "/passes/0/units/0/lod_bias", {"[-16, 16], got 17"});
  expect_bad_scene(unit_scene(R"({"texture": "t0", "texcoord_set": 8})"), "/passes/0/units/0/texcoord_set", {"[0, 7], got 8"});
  expect_bad_scene(unit_scene("{},{},{},{},{},{},{},{},{}"), "/passes/0/units", {"at most 8 texture units, got an array of 9"});
  expect_bad_scene(pass_scene(R"("viewport": [0, 0, 0, 8])"), "/passes/0/viewport/2", {"[1, 16384], got 0"});
  expect_bad_scene(pass_scene(R"("fog": {"mode": "linear", "start": 1, "end": 1})"), "/passes/0/fog", {"start != end"});
  expect_bad_scene(object_scene("", R"(, "camera": {"fov_y": 180})"), "/camera/fov_y", {"[0.01, 179], got 180"});
  expect_bad_scene(object_scene(R"("region": [0.5, 0, 0.75, 1])"), "/objects/0/region", {"must lie inside [0, 1] x [0, 1]"});
  expect_bad_scene(object_scene(R"("transform": {"scale": 0})"), "/objects/0/transform/scale", {"[1e-06, 1e+06], got 0"});
  expect_bad_scene(texture_scene(R"({"generator": {"pattern": "bricks", "size": 8, "columns": 9}})"), "/textures/t/generator/columns",
                   {"[1, 8], got 9"});
  // Segment counts beyond what the built-ins build (found by probing: an internal error before).
  expect_bad_scene(mesh_scene(R"({"builtin": "sphere", "segments": 5000, "rings": 10})"), "/meshes/m/segments", {"[3, 4096], got 5000"});
  expect_bad_scene(mesh_scene(R"({"builtin": "plane", "segments_x": 4097})"), "/meshes/m/segments_x", {"[1, 4096], got 4097"});
  expect_bad_scene(mesh_scene(R"({"builtin": "torus", "major_segments": 65536, "minor_segments": 3})"), "/meshes/m/major_segments",
                   {"[3, 4096]"});
}

TEST_F(Robust, MeshShapesAndIndices) {
  const std::string tri = R"("positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]])";
  expect_bad_scene(mesh_scene("{" + tri + R"(, "indices": [0, 1, 3]})"), "/meshes/m/indices/2",
                   {"index 3 is past the vertex count (3 vertices: 0..2)"});
  expect_bad_scene(mesh_scene("{" + tri + R"(, "indices": [0, 1, -1]})"), "/meshes/m/indices/2", {"index -1 is past the vertex count"});
  expect_bad_scene(mesh_scene("{" + tri + R"(, "indices": [0, 1, 4294967296]})"), "/meshes/m/indices/2", {"past the vertex count"});
  expect_bad_scene(mesh_scene("{" + tri + R"(, "indices": [0, 1, 2, 0]})"), "/meshes/m/indices", {"not a multiple of 3"});
  expect_bad_scene(mesh_scene(R"({"positions": [[-1, -1], [1, -1, 0], [0, 1, 0]]})"), "/meshes/m/positions/0",
                   {"expected an array of 3 to 4 numbers, got an array of 2"});
  expect_bad_scene(mesh_scene(R"({"positions": [[-1, -1, 0, 1, 5], [1, -1, 0], [0, 1, 0]]})"), "/meshes/m/positions/0",
                   {"got an array of 5"});
  expect_bad_scene(mesh_scene(R"({"positions": [-1, -1, 0, 1, -1, 0, 0, 1, 0]})"), "/meshes/m/positions/0",
                   {"expected an array of 3 to 4 numbers, got the number -1"});
  expect_bad_scene(mesh_scene(R"({"positions": []})"), "/meshes/m/positions", {"expected an array of vertex positions"});
  expect_bad_scene(mesh_scene(R"({"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]})"), "/meshes/m/positions",
                   {"multiple of 3"});
  expect_bad_scene(mesh_scene("{" + tri + R"(, "colors": [[1, 0, 0, 1]]})"), "/meshes/m/colors", {"has 1 colours, but positions has 3"});
  expect_bad_scene(mesh_scene("{" + tri + R"(, "normals": [[0, 0, 1], [0, 0, 1], [0, 1]]})"), "/meshes/m/normals/2",
                   {"an array of 3 numbers"});
  expect_bad_scene(mesh_scene("{" + tri + R"(, "texcoords": [[0, 0], [1, 0], [0, 1]]})"), "/meshes/m/texcoords/0",
                   {"has 2 texture coordinates, but positions has 3"});
  expect_bad_scene(mesh_scene("{" + tri + R"(, "fog_coords": [0, 1]})"), "/meshes/m/fog_coords", {"has 2 fog coordinates"});
  expect_bad_scene(mesh_scene(R"({"builtin": "quad", "positions": [[0, 0, 0]]})"), "/meshes/m/positions", {"unknown key"});
}

TEST_F(Robust, UndefinedTexturesAndMeshes) {
  expect_bad_scene(unit_scene(R"({"texture": "t1"})"), "/passes/0/units/0/texture",
                   {"undefined texture \"t1\"; did you mean \"t0\"? (defined: cube or t0)"});
  expect_bad_scene(edit(pass_scene(""), R"("mesh": "screen")", R"("mesh": "scren")"), "/passes/0/mesh",
                   {"undefined mesh \"scren\"; did you mean \"screen\"?"});
  expect_bad_scene(R"({"passes": [{"mesh": "screen"}]})", "/passes/0/mesh", {"undefined mesh \"screen\" (the scene defines no mesh)"});
  expect_bad_scene(edit(object_scene(""), R"("mesh": "ball")", R"("mesh": "bal")"), "/objects/0/mesh", {"did you mean \"ball\"?"});
  expect_bad_scene(object_scene(R"("technique": "textured", "textures": {"base": "bsae"})"), "/objects/0/textures/base",
                   {"undefined texture \"bsae\"; did you mean \"base\"?"});
  expect_bad_scene(object_scene(R"("technique": "textured")"), "/objects/0", {"needs a \"base\" texture"});
  expect_bad_scene(object_scene(R"("technique": "dot3_cubemap", "textures": {"base": "base", "height": "h", "cube": "base"})"),
                   "/objects/0/textures/cube", {"texture \"base\" is not a cube map"});
  expect_bad_scene(edit(pass_scene(R"("units": [{"texture": "t0"}])"), R"("t0": {"file": "c4.png"})", R"("#t0": {"file": "c4.png"})"),
                   "/textures/#t0", {"must not be empty or start with '#'"});
  // Derived textures are not names a scene can use.
  expect_bad_scene(object_scene(R"("technique": "emboss", "textures": {"height": "h", "base": "base"})",
                                R"(, "passes": [{"mesh": "ball", "units": [{"texture": "#halved:h"}]}])"),
                   "/passes/0/units/0/texture", {"undefined texture \"#halved:h\""});
}

TEST_F(Robust, ImageFilesMissingTruncatedCorrupt) {
  auto bad_file = [&](const std::string& name, std::initializer_list<std::string> parts) {
    write("scene.json", texture_scene(R"({"file": ")" + name + R"("})"));
    expect_rejected("scene.json", "scene.json", "/textures/t/file", parts);
  };
  bad_file("missing.png", {"cannot use image missing.png: no such file"});
  write("empty.png", "");
  bad_file("empty.png", {"empty.png: is empty (0 bytes)"});
  bad_file(".", {"is a directory"});
  write("text.png", "this is not a PNG at all, it is text");
  bad_file("text.png", {"not a readable image", "png reader"});
  const std::string png = read("c4.png");
  write("half.png", png.substr(0, png.size() / 2));
  bad_file("half.png", {"truncated PNG"});
  write("head.png", png.substr(0, 30));
  bad_file("head.png", {"truncated PNG"});
  std::string flipped = png;
  flipped[flipped.size() / 2] ^= 0x40;
  write("flipped.png", flipped);
  bad_file("flipped.png", {"corrupt PNG: CRC mismatch"});
  write("c4.xyz", png);
  bad_file("c4.xyz", {"image format \".xyz\" is not supported (the extension chooses the reader: png, jpg,"});
  write("c4.gif", png);
  bad_file("c4.gif", {"image format \".gif\" is not supported"});
  write("noext", png);
  bad_file("noext", {"has no file name extension"});
  // The reader the extension names, and only that one: a PNG named .jpg is not a JPEG.
  write("png.jpg", png);
  bad_file("png.jpg", {"the jpeg reader refuses it"});
  // Other decoders: a TGA and a BMP cut inside their pixels.
  {
    Image img = make_image(16, 16, 4);
    OIIO::ImageSpec spec(16, 16, 4, OIIO::TypeDesc::UINT8);
    for (const char* ext : {"tga", "bmp"}) {
      const std::string name = std::string("cut.") + ext;
      auto out = OIIO::ImageOutput::create(name);
      ASSERT_TRUE(out && out->open((dir_ / name).string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, img.data.data()) && out->close());
      const std::string bytes = read(name);
      write(name, bytes.substr(0, 18 + 100));
    }
  }
  bad_file("cut.tga", {"cannot decode the image", "end of file"});
  bad_file("cut.bmp", {"cut.bmp"});
  // A FIFO or a device would block or never end (found by probing: a hang before).
  ASSERT_EQ(::mkfifo((dir_ / "fifo.png").c_str(), 0644), 0);
  bad_file("fifo.png", {"is not a regular file"});
  bad_file("/dev/zero", {"cannot use image /dev/zero: is not a regular file"});
  // A cube map face is located at its index.
  write("scene.json", texture_scene(R"({"faces": ["c3.png", "c3.png", "c3.png", "gone.png", "c3.png", "c3.png"]})"));
  expect_rejected("scene.json", "scene.json", "/textures/t/faces/3", {"gone.png: no such file"});
}

TEST_F(Robust, UnreadableFiles) {
  if (const std::string why = why_permissions_cannot_be_tested(dir_); !why.empty()) GTEST_SKIP() << why;
  write("locked.png", read("c4.png"));
  write("locked.obj", read("quad.obj"));
  write("locked.json", pass_scene(""));
  fs::permissions(dir_ / "locked.png", fs::perms::none);
  fs::permissions(dir_ / "locked.obj", fs::perms::none);
  fs::permissions(dir_ / "locked.json", fs::perms::none);
  write("tex.json", texture_scene(R"({"file": "locked.png"})"));
  write("obj.json", mesh_scene(R"({"file": "locked.obj"})"));
  ChildOptions o;
  o.drop_dac_override = true;
  for (const auto& [scene, where, part] : {std::tuple<std::string, std::string, std::string>{"tex.json", "tex.json: /textures/t/file: ", "locked.png: cannot open: Permission denied"},
                                           {"obj.json", "obj.json: /meshes/m/file: ", "locked.obj: cannot open: Permission denied"},
                                           {"locked.json", "locked.json: ", "cannot open: Permission denied"}}) {
    write("old.png", "the previous output");
    const Child c = run_child(dir_, {"render", scene, "-o", "old.png"}, o);
    EXPECT_EQ(c.exit_status, 2) << c.err;
    EXPECT_EQ(c.err.rfind("ffraster: " + where, 0), 0u) << c.err;
    EXPECT_NE(c.err.find(part), std::string::npos) << c.err;
    EXPECT_EQ(read("old.png"), "the previous output");
    const Child d = run_child(dir_, {"render", scene, "-o", "new.png"}, o);
    EXPECT_EQ(d.exit_status, 2) << d.err;
    EXPECT_FALSE(fs::exists(dir_ / "new.png"));
  }
  fs::remove(dir_ / "old.png");
  EXPECT_TRUE(new_files({"locked.png", "locked.obj", "locked.json", "tex.json", "obj.json"}).empty());
}

TEST_F(Robust, ObjFilesMissingTruncatedCorrupt) {
  auto bad_obj = [&](const std::string& text, const std::string& file, const std::string& where, std::initializer_list<std::string> parts) {
    write("m.obj", text);
    write("scene.json", mesh_scene(R"({"file": "m.obj"})"));
    expect_rejected("scene.json", file, where, parts);
  };
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // Faults on a line: the OBJ file and its line, and which scene mesh asked for it.
  bad_obj(tri + "f 1 2 7\n", "m.obj", "line 4", {"vertex index 7 is out of range (3 vertices in the file)", "(mesh /meshes/m/file of scene.json)"});
  bad_obj(tri + "f 1 2 0\n", "m.obj", "line 4", {"index 0 is not valid (OBJ indices start at 1)"});
  bad_obj(tri + "f 1 2 -4\n", "m.obj", "line 4", {"out of range"});
  bad_obj(tri + "f 1 2", "m.obj", "line 4", {"a face needs at least 3 vertices, got 2"});  // cut inside the last line
  bad_obj("v 0 0 0\nv 1 0", "m.obj", "line 2", {"'v' needs 3 to 7 numbers, got 2"});          // cut inside a vertex
  bad_obj("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "m.obj", "line 2", {"'x' is not a finite number"});
  bad_obj("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "m.obj", "line 2", {"'nan' is not a finite number"});
  bad_obj("v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", "m.obj", "line 3", {"'inf' is not a finite number"});
  bad_obj(tri + "vn 0 0 -infinity\nf 1//1 2//1 3//1\n", "m.obj", "line 4", {"'-infinity' is not a finite number"});
  bad_obj("v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n", "m.obj", "line 2", {"does not fit a float"});
  bad_obj(tri + "f 1/1 2 3\n", "m.obj", "line 4", {"out of range"});
  bad_obj(tri + "vt 0 0\nf 1/1 2 3\n", "m.obj", "line 5", {"mix forms"});
  // Faults of the whole file: at the scene's key.
  bad_obj(tri, "scene.json", "/meshes/m/file", {"cannot use OBJ m.obj: has no faces"});
  bad_obj("", "scene.json", "/meshes/m/file", {"has no faces"});
  bad_obj(std::string("v 0 0 0\0\xff\xfe", 11), "scene.json", "/meshes/m/file", {"contains a NUL byte"});
  write("scene.json", mesh_scene(R"({"file": "gone.obj"})"));
  expect_rejected("scene.json", "scene.json", "/meshes/m/file", {"cannot use OBJ gone.obj: no such file"});
  write("scene.json", mesh_scene(R"({"file": "."})"));
  expect_rejected("scene.json", "scene.json", "/meshes/m/file", {"is a directory"});
  write("scene.json", mesh_scene(R"({"file": "/dev/urandom"})"));
  expect_rejected("scene.json", "scene.json", "/meshes/m/file", {"is not a regular file"});
}

TEST_F(Robust, ChannelCountMustFitTheFormat) {
  auto bad_format = [&](const std::string& file, const std::string& format, const std::string& part) {
    write("scene.json", texture_scene(R"({"file": ")" + file + R"(", "format": ")" + format + R"("})"));
    expect_rejected("scene.json", "scene.json", "/textures/t/format", {part});
  };
  bad_format("c1.png", "rgba", "format rgba needs 3 or 4 channels (RGB or RGBA); the image has 1 channel");
  bad_format("c2.png", "rgb", "format rgb needs 3 or 4 channels (RGB or RGBA); the image has 2 channels");
  bad_format("c1.png", "luminance_alpha", "needs an alpha channel (2 or 4 channels); the image has 1 channel");
  bad_format("c3.png", "luminance_alpha", "the image has 3 channels");
  bad_format("c3.png", "alpha", "format alpha needs an alpha channel or a single channel");
  // Cube map faces, at the face.
  write("scene.json", texture_scene(R"({"faces": ["c3.png", "c3.png", "c3.png", "c3.png", "c1.png", "c3.png"], "format": "rgb"})"));
  expect_rejected("scene.json", "scene.json", "/textures/t/faces/4", {"format rgb needs 3 or 4 channels"});
  // What fits loads.
  for (const auto& [file, format] : {std::pair{"c1.png", "luminance"}, {"c1.png", "alpha"}, {"c2.png", "luminance_alpha"}, {"c3.png", "rgba"},
                                     {"c4.png", "alpha"}, {"c4.png", "intensity"}}) {
    write("ok.json", texture_scene(std::string(R"({"file": ")") + file + R"(", "format": ")" + format + R"("})"));
    EXPECT_EQ(run({"render", "ok.json", "-o", "ok.png"}), 0) << file << " " << format << ": " << err_;
  }
}

TEST_F(Robust, TheSceneFileItself) {
  expect_rejected("absent.json", "absent.json", "", {"no such file"});
  fs::create_directory(dir_ / "adir.json");
  expect_rejected("adir.json", "adir.json", "", {"is a directory, not a scene file"});
  ASSERT_EQ(::symlink("loop2.json", (dir_ / "loop1.json").c_str()), 0);
  ASSERT_EQ(::symlink("loop1.json", (dir_ / "loop2.json").c_str()), 0);
  expect_rejected("loop1.json", "loop1.json", "", {"cannot access:"});
  write("scene.json", pass_scene(""));
  expect_rejected("scene.json", "scene.json", "", {"is 2", "more than the limit of 100", "--limit scene_bytes"}, {"--limit", "scene_bytes=100"});
}

// ---------------------------------------------------------------------------------------------
// Item 2: resource limits, checked before allocating. The child's wall time and peak RSS are
// measured against a run that renders a tiny scene: a limit check must not cost memory. A
// refusal from the header of an image that OpenImageIO reads is measured against a tiny scene
// with a PPM texture, which loads the module too: OIIO's libraries are a fixed cost.

class RobustLimits : public Robust {
 protected:
  void SetUp() override {
    Robust::SetUp();
    write("tiny.json", pass_scene(""));
    baseline_rss_kb_ = peak_rss_of_rendering("tiny.json");
  }
  long peak_rss_of_rendering(const std::string& scene) {
    const Child c = run_child(dir_, {"render", scene, "-o", "tiny.png"});
    EXPECT_EQ(c.exit_status, 0) << scene << ": " << c.err;
    fs::remove(dir_ / "tiny.png");
    return c.peak_rss_kb;
  }
  // Runs the program; expects exit 2, a message starting with `prefix` and containing `part`,
  // within 20 s (a sanitized build included) and `rss_allowance_kb` over the baseline.
  void expect_fast_refusal(const std::vector<std::string>& args, const std::string& prefix, const std::string& part,
                           long rss_allowance_kb = 64 * 1024) {
    SCOPED_TRACE(prefix);
    ChildOptions o;
    o.timeout_seconds = 30;
    const Child c = run_child(dir_, args, o);
    EXPECT_EQ(c.exit_status, 2) << c.err;
    EXPECT_EQ(c.err.rfind("ffraster: " + prefix, 0), 0u) << c.err;
    EXPECT_NE(c.err.find(part), std::string::npos) << c.err;
    EXPECT_LT(c.seconds, 20.0);
    EXPECT_LT(c.peak_rss_kb, baseline_rss_kb_ + rss_allowance_kb) << "baseline " << baseline_rss_kb_ << " KiB";
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  }
  // expect_fast_refusal for an image read through the OpenImageIO module.
  void expect_fast_module_refusal(const std::vector<std::string>& args, const std::string& prefix, const std::string& part) {
    write("tiny.ppm", "P6\n2 2\n255\n" + std::string(12, '\x80'));
    write("tiny_ppm.json", texture_scene(R"({"file": "tiny.ppm"})"));
    const long plain = baseline_rss_kb_;
    baseline_rss_kb_ = peak_rss_of_rendering("tiny_ppm.json");
    expect_fast_refusal(args, prefix, part);
    baseline_rss_kb_ = plain;
  }
  long baseline_rss_kb_ = 0;
};

std::string read_regression(const std::string& name) {
  std::ifstream in(fs::path(kSource) / "tests" / "fuzz" / "regressions" / name, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A PNG whose IHDR claims w x h (valid CRCs, a few bytes of data).
std::string png_header_claiming(std::uint32_t w, std::uint32_t h) {
  auto be32 = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  auto crc = [](const std::string& s) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : s) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xffffffffu;
  };
  auto chunk = [&](const std::string& type, const std::string& data) { return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc(type + data)); };
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", be32(w) + be32(h) + std::string("\x08\x06\x00\x00\x00", 5)) +
         chunk("IDAT", std::string("\x78\x9c\x03\x00\x00\x00\x00\x01", 8)) + chunk("IEND", "");
}

// A corrupt BMP that crashed OIIO 2.4's reader (found by fuzz_texture): through the program, a
// located error like any other corrupt image.
TEST_F(Robust, BmpRleWithoutColourTableIsCorrupt) {
  write("rle.bmp", read_regression("texture-bmp-rle4-32bpp-no-palette.bin").substr(1));
  write("scene.json", texture_scene(R"({"file": "rle.bmp"})"));
  expect_rejected("scene.json", "scene.json", "/textures/t/file",
                  {"rle.bmp: corrupt BMP: RLE4 compression needs 4 bits per pixel, the header says 32"});
}

TEST_F(RobustLimits, AbsurdFramebuffersFailAtOnce) {
  // Past raster's 16384-pixel side no --limit helps, and the message says so.
  expect_fast_refusal({"render", "-o", "x.png", "--size", "100000000x100000000"},
                      "--size 100000000x100000000: a side can be at most 16384 pixels", "no --limit raises it");
  write("huge.json", R"({"framebuffer": {"width": 100000000, "height": 100000000}, "passes": []})");
  expect_fast_refusal({"render", "huge.json", "-o", "x.png"}, "huge.json: /framebuffer/width: ", "got 100000000");
  write("wide.json", R"({"framebuffer": {"width": 16384, "height": 16384}, "passes": []})");
  expect_fast_refusal({"render", "wide.json", "-o", "x.png"}, "wide.json: /framebuffer: ", "--limit framebuffer_pixels=N");
  // The side cannot be raised past raster's fixed-point budget (found by testing: 20000 was
  // accepted, then raster's Framebuffer refused it as an internal error).
  expect_fast_refusal({"render", "huge.json", "-o", "x.png", "--limit", "framebuffer_side=20000"}, "--limit framebuffer_side=20000: ",
                      "must be an integer in [1, 16384]");
  // The pixel limit raised far (2^40), a 16384 x 16384 request is still checked by raster's own size.
  expect_fast_refusal({"render", "wide.json", "-o", "x.png", "--limit", "framebuffer_pixels=1000000000000", "--size", "16385x2"},
                      "--size 16385x2: a side can be at most 16384 pixels", "no --limit raises it");
}

TEST_F(RobustLimits, AbsurdTexturesFailAtOnce) {
  write("gen.json", texture_scene(R"({"generator": {"pattern": "noise", "width": 100000000, "height": 100000000}})"));
  expect_fast_refusal({"render", "gen.json", "-o", "x.png"}, "gen.json: /textures/t/generator/width: ", "[1, 8192], got 100000000");
  write("cube.json", texture_scene(R"({"generator": {"pattern": "normalization_cube", "size": 100000000}})"));
  expect_fast_refusal({"render", "cube.json", "-o", "x.png"}, "cube.json: /textures/t/generator/size: ", "got 100000000");
  // File headers that claim 10^8 x 10^8: refused from the header, before any pixel is allocated.
  write("huge.png", png_header_claiming(100000000, 100000000));
  write("png.json", texture_scene(R"({"file": "huge.png"})"));
  expect_fast_refusal({"render", "png.json", "-o", "x.png"}, "png.json: /textures/t/file: ",
                      "huge.png: image size 100000000x100000000 exceeds the limit of 8192x8192");
  write("huge.ppm", "P6\n100000000 100000000\n255\n" + std::string(64, '\0'));
  write("ppm.json", texture_scene(R"({"file": "huge.ppm"})"));
  expect_fast_module_refusal({"render", "ppm.json", "-o", "x.png"}, "ppm.json: /textures/t/file: ", "exceeds the limit");
  std::string tga(18, '\0');
  tga[2] = 2;                               // uncompressed true colour
  tga[12] = tga[13] = tga[14] = tga[15] = '\xff';  // 65535 x 65535
  tga[16] = 32;
  write("huge.tga", tga + std::string(64, '\0'));
  write("tga.json", texture_scene(R"({"file": "huge.tga"})"));
  expect_fast_module_refusal({"render", "tga.json", "-o", "x.png"}, "tga.json: /textures/t/file: ", "65535x65535 exceeds the limit");
  // A BMP whose RLE data OIIO would decode inside open() into a buffer sized from the header
  // (134217732 x 4: 2 GiB cleared before any check could run; found by fuzz_texture).
  write("huge.bmp", read_regression("texture-bmp-rle-134217732x4.bin").substr(1));
  write("bmp.json", texture_scene(R"({"file": "huge.bmp"})"));
  expect_fast_refusal({"render", "bmp.json", "-o", "x.png"}, "bmp.json: /textures/t/file: ", "134217732x4 exceeds the limit of 8192x8192");
  // OpenEXR allocates what attributes and the data window declare while opening (found by
  // fuzz_texture: an attribute of 2 GiB): both are checked against the file and the limits first.
  {
    std::ifstream seed(kSource + "/tests/fuzz/corpus/texture/exr_h3", std::ios::binary);
    const std::string exr = std::string((std::istreambuf_iterator<char>(seed)), std::istreambuf_iterator<char>()).substr(1);
    std::string window = exr;
    const std::size_t at = window.find(std::string("dataWindow\0box2i\0", 17));
    ASSERT_NE(at, std::string::npos);
    window.replace(at + 17 + 4 + 8, 8, std::string("\xff\xe0\xf5\x05\xff\xe0\xf5\x05", 8));  // xmax = ymax = 99999999
    write("window.exr", window);
    write("window.json", texture_scene(R"({"file": "window.exr"})"));
    expect_fast_refusal({"render", "window.json", "-o", "x.png"}, "window.json: /textures/t/file: ",
                        "window.exr: image size 100000000x100000000 exceeds the limit of 8192x8192");
    std::string attr = exr;
    const std::size_t ch = attr.find(std::string("channels\0chlist\0", 16));
    ASSERT_NE(ch, std::string::npos);
    attr.replace(ch + 16, 4, std::string("\xf0\xff\xff\x7f", 4));
    write("attr.exr", attr);
    write("attr.json", texture_scene(R"({"file": "attr.exr"})"));
    expect_fast_refusal({"render", "attr.json", "-o", "x.png"}, "attr.json: /textures/t/file: ",
                        "corrupt EXR: attribute 'channels' declares 2147483632 bytes");
  }
  // Within the side limit but over the texel limit.
  write("many.png", png_header_claiming(8192, 8192));
  write("many.json", texture_scene(R"({"file": "many.png"})"));
  expect_fast_refusal({"render", "many.json", "-o", "x.png", "--limit", "texture_texels=1000000"}, "many.json: /textures/t/file: ",
                      "image size 8192x8192 is more than the limit of 1000000 pixels (raise it with --limit texture_side=N or texture_texels=N)");
}

TEST_F(RobustLimits, AbsurdVertexAndIndexCountsFailAtOnce) {
  // 4097 x 4097 = 16.8 M vertices, over the default 4 M.
  write("sphere.json", mesh_scene(R"({"builtin": "sphere", "segments": 4096, "rings": 4096})"));
  expect_fast_refusal({"render", "sphere.json", "-o", "x.png"}, "sphere.json: /meshes/m: ", "16785409 vertices, more than the limit of 4194304");
  // Vertices allowed, then the 100 M indices of that plane are refused.
  write("plane.json", mesh_scene(R"({"builtin": "plane", "segments": 4096})"));
  expect_fast_refusal({"render", "plane.json", "-o", "x.png", "--limit", "vertices=100000000"}, "plane.json: /meshes/m: ",
                      "100663296 indices, more than the limit of 12582912");
  // OBJ counts, line by line, before tinyobjloader allocates.
  std::string obj;
  for (int i = 0; i < 20; ++i) obj += "v " + std::to_string(i) + " 0 0\n";
  obj += "f";
  for (int i = 1; i <= 20; ++i) obj += " " + std::to_string(i);
  write("m.obj", obj + "\n");
  write("obj.json", mesh_scene(R"({"file": "m.obj"})"));
  expect_fast_refusal({"render", "obj.json", "-o", "x.png", "--limit", "vertices=10"}, "m.obj: line 11: ", "more than 10 'v' records");
  expect_fast_refusal({"render", "obj.json", "-o", "x.png", "--limit", "indices=30"}, "m.obj: line 21: ", "more than 10 triangles");
  write("inline.json", mesh_scene(R"({"positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [0, 1, 2, 0, 1, 2]})"));
  expect_fast_refusal({"render", "inline.json", "-o", "x.png", "--limit", "indices=3"}, "inline.json: /meshes/m/indices: ",
                      "6 indices, more than the limit of 3");
  // Passes after expanding the techniques: 2000 emboss objects are 6000 passes.
  std::string objects;
  for (int i = 0; i < 2000; ++i) objects += std::string(i ? "," : "") + R"({"mesh": "q", "technique": "emboss", "textures": {"height": "h", "base": "h"}})";
  write("passes.json", R"({"framebuffer": {"width": 8, "height": 8}, "textures": {"h": {"file": "c1.png"}}, "meshes": {"q": {"builtin": "quad"}},
    "objects": [)" + objects + "]}");
  expect_fast_refusal({"render", "passes.json", "-o", "x.png"}, "passes.json: ", "expands to 6000 passes, more than the limit of 4096");
}

TEST_F(RobustLimits, EndlessInputsAreCutAtTheLimit) {
  // A scene from a device or pipe is read in chunks up to scene_bytes (found by probing:
  // /dev/zero was read without a bound).
  expect_fast_refusal({"render", "/dev/zero", "-o", "x.png", "--limit", "scene_bytes=1000000"}, "/dev/zero: ",
                      "is larger than the limit of 1000000 bytes");
  // At the default limit the 64 MiB read are held (twice, while the string grows; ASan keeps
  // freed blocks in quarantine), but no more.
  expect_fast_refusal({"render", "/dev/zero", "-o", "x.png"}, "/dev/zero: ", "is larger than the limit of 67108864 bytes", 320 * 1024);
}

TEST_F(RobustLimits, TheLimitsAreDocumentedAndCanBeRaised) {
  std::ifstream in(kSource + "/scenes/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const SceneLimits d;
  for (const auto& [name, value] : {std::pair{"framebuffer_side", d.max_framebuffer_side}, {"framebuffer_pixels", d.max_framebuffer_pixels},
                                    {"texture_side", d.max_texture_side}, {"texture_texels", d.max_texture_texels},
                                    {"vertices", d.max_vertices}, {"indices", d.max_indices}, {"passes", d.max_passes},
                                    {"frames", d.max_frames}}) {
    EXPECT_NE(readme.find(std::string("| `") + name + "` |"), std::string::npos) << name << " is not in the README's limits table";
    EXPECT_NE(SceneLimits{}.describe().find(std::string(name) + "=" + std::to_string(value)), std::string::npos) << name;
  }
  EXPECT_NE(readme.find("--limit NAME=VALUE"), std::string::npos);
  EXPECT_EQ(run({"render", "--help"}), 0);
  EXPECT_NE(out_.find("framebuffer_pixels=33554432"), std::string::npos) << out_;
  // Raised, the same scene renders.
  // Lowered and raised again, the same request fails and then renders.
  write("wide.json", R"({"framebuffer": {"width": 1000, "height": 2}, "passes": []})");
  EXPECT_EQ(run({"render", "wide.json", "-o", "wide.png", "--limit", "framebuffer_side=999"}), 2);
  EXPECT_NE(err_.find("wide.json: /framebuffer/width: expected an integer in [1, 999], got 1000"), std::string::npos) << err_;
  EXPECT_EQ(run({"render", "wide.json", "-o", "wide.png", "--limit", "framebuffer_pixels=1999"}), 2);
  EXPECT_EQ(run({"render", "wide.json", "-o", "wide.png", "--limit", "framebuffer_pixels=1999", "--limit", "framebuffer_pixels=2000"}), 0) << err_;
  EXPECT_EQ(read_image((dir_ / "wide.png").string()).width, 1000);
  std::string passes;
  for (int i = 0; i <= 4096; ++i) passes += std::string(i ? "," : "") + R"({"mesh": "q"})";
  write("many.json", R"({"framebuffer": {"width": 4, "height": 4}, "meshes": {"q": {"builtin": "quad"}}, "passes": [)" + passes + "]}");
  EXPECT_EQ(run({"render", "many.json", "-o", "many.png"}), 2);
  EXPECT_NE(err_.find("many.json: /passes: has 4097 passes, more than the limit of 4096 (raise it with --limit passes=N)"), std::string::npos)
      << err_;
  EXPECT_EQ(run({"render", "many.json", "-o", "many.png", "--limit", "passes=4097"}), 0) << err_;
}

// ---------------------------------------------------------------------------------------------
// Item 3: nothing lost. Outputs go to a temporary file in the same folder, renamed into place
// only when complete.

TEST_F(Robust, AWriteCutOffByTheKernelLeavesTheOldOutput) {
  write("scene.json", pass_scene(R"("units": [{"texture": "t0"}])"));
  write("old.png", "the previous output");
  ChildOptions o;
  // Bytes: the 128x128 PNG of the magnified texture is larger (8 KB). Not less than 1 KiB: LLVM's
  // OpenMP runtime (clang builds, .ci/sanitize) sizes a registration file in /dev/shm at its
  // start-up and aborts the process when that write fails ("OMP: Error #179").
  o.file_size_limit = 4096;
  const Child c = run_child(dir_, {"render", "scene.json", "-o", "old.png", "--size", "128x128"}, o);
  EXPECT_EQ(c.exit_status, 2) << c.err;
  EXPECT_EQ(c.err.rfind("ffraster: old.png: cannot write the temporary file: File too large", 0), 0u) << c.err;
  EXPECT_EQ(read("old.png"), "the previous output");
  const Child d = run_child(dir_, {"render", "scene.json", "-o", "new.png", "--size", "128x128"}, o);
  EXPECT_EQ(d.exit_status, 2) << d.err;
  EXPECT_TRUE(new_files({"scene.json", "old.png"}).empty());
}

TEST_F(Robust, AnOutputThatCannotBeWrittenIsBadInputAndChangesNothing) {
  write("scene.json", pass_scene(""));
  fs::create_directory(dir_ / "taken.png");
  EXPECT_EQ(run({"render", "scene.json", "-o", "taken.png"}), 2);
  EXPECT_NE(err_.find("ffraster: taken.png: is a directory"), std::string::npos) << err_;
  EXPECT_TRUE(fs::is_directory(dir_ / "taken.png"));
  EXPECT_EQ(run({"render", "scene.json", "-o", "no/such/folder/x.png"}), 2);
  EXPECT_NE(err_.find("the folder no/such/folder does not exist"), std::string::npos) << err_;
  EXPECT_TRUE(new_files({"scene.json", "taken.png"}).empty());
  if (const std::string why = why_permissions_cannot_be_tested(dir_); !why.empty()) GTEST_SKIP() << why;
  fs::create_directory(dir_ / "ro");
  std::ofstream(dir_ / "ro" / "old.png") << "the previous output";
  fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  ChildOptions o;
  o.drop_dac_override = true;
  const Child c = run_child(dir_, {"render", "scene.json", "-o", "ro/old.png"}, o);
  EXPECT_EQ(c.exit_status, 2) << c.err;
  EXPECT_NE(c.err.find("ffraster: ro/old.png: cannot create a temporary file in ro: Permission denied"), std::string::npos) << c.err;
  fs::permissions(dir_ / "ro", fs::perms::owner_all);
  EXPECT_EQ(read("ro/old.png"), "the previous output");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "ro"), fs::directory_iterator{}), 1);
}

TEST_F(Robust, AFailedFrameLeavesTheFramesBeforeItAndNoTemporary) {
  write("anim.json", object_scene(""));
  fs::create_directory(dir_ / "f_0002.png");  // frame 2 cannot be written
  EXPECT_EQ(run({"render", "anim.json", "-o", "f.png", "--frames", "4"}), 2);
  EXPECT_NE(err_.find("ffraster: f_0002.png: is a directory"), std::string::npos) << err_;
  EXPECT_TRUE(fs::exists(dir_ / "f_0000.png"));
  EXPECT_TRUE(fs::exists(dir_ / "f_0001.png"));
  EXPECT_FALSE(fs::exists(dir_ / "f_0003.png"));
  EXPECT_TRUE(new_files({"anim.json", "f_0000.png", "f_0001.png", "f_0002.png"}).empty());
}

// ---------------------------------------------------------------------------------------------
// Regressions: every input the fuzzers found (tests/fuzz/regressions/<target>-<what>), loaded as
// its fuzzer loads it; each must now fail cleanly or load.

TEST(RobustRegressions, FuzzFindingsFailCleanly) {
  const fs::path dir = fs::path(kSource) / "tests" / "fuzz" / "regressions";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name == "README.md") continue;
    SCOPED_TRACE(name);
    const auto t0 = std::chrono::steady_clock::now();
    std::ifstream in(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ++n;
    if (name.starts_with("scene-")) {
      SceneLimits limits;
      limits.max_framebuffer_side = 64;
      limits.max_framebuffer_pixels = 64 * 64;
      limits.max_texture_side = 64;
      limits.max_texture_texels = 64 * 64;
      limits.max_vertices = 2048;
      limits.max_indices = 3 * 2048;
      limits.max_passes = 32;
      try {
        const Scene s = parse_scene(bytes, name, kSource + "/tests/fuzz/assets", limits);
        RenderOptions o;
        o.threads = 1;
        (void)render(s, o, limits);
      } catch (const SceneError&) {
      }
    } else if (name.starts_with("texture-")) {
      // tests/fuzz/fuzz_texture.cpp's selector byte.
      static const char* const kNames[] = {"fuzz.png", "fuzz.tga", "fuzz.bmp", "fuzz.jpg", "fuzz.tif", "fuzz.ppm", "fuzz.hdr", "fuzz", "fuzz.exr"};
      ASSERT_FALSE(bytes.empty());
      ImageLimits limits{256, 256};
      try {
        const auto* p = reinterpret_cast<const std::uint8_t*>(bytes.data());
        (void)read_image_memory(std::span(p + 1, bytes.size() - 1), kNames[p[0] % std::size(kNames)], limits);
      } catch (const SceneError&) {
      }
    } else if (name.starts_with("obj-")) {
      MeshLimits limits;
      limits.max_vertices = 4096;
      limits.max_indices = 3 * 4096;
      try {
        (void)parse_obj(bytes, name, limits);
      } catch (const SceneError&) {
      }
    } else {
      ADD_FAILURE() << "a regression input must be named scene-*, texture-* or obj-*";
    }
    // Several were timeouts (> 10 s under ASan); each takes milliseconds now.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 2.0);
  }
  EXPECT_GT(n, 0);
}

}  // namespace
}  // namespace ffr
