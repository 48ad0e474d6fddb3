// tests/scenes_startup_test.cpp — what a render does not load. Neither the program nor
// libffraster-gl.so depends on OpenImageIO (ldd: not even indirectly); a process that links
// ffraster_scenes (this test, which does not link OIIO) reads and writes PNGs without loading it,
// and its first non-PNG image loads it through the module, libffraster-oiio.so. Without the
// module (FFRASTER_OIIO_MODULE naming a missing or a broken file), a non-PNG image and
// `ffraster quality` are one-line errors with exit status 2, and PNGs still work.
#include <link.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scenes/error.h"
#include "scenes/image_io.h"

namespace ffr {
namespace {

namespace fs = std::filesystem;

// The shared objects loaded into this process.
std::vector<std::string> loaded_objects() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        static_cast<std::vector<std::string>*>(out)->push_back(info->dlpi_name ? info->dlpi_name : "");
        return 0;
      },
      &names);
  return names;
}

bool loaded(const std::string& part) {
  for (const std::string& n : loaded_objects())
    if (n.find(part) != std::string::npos) return true;
  return false;
}

// What `command` prints on stdout.
std::string output_of(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  ::pclose(p);
  return out;
}

std::vector<std::uint8_t> file_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A JPEG: the fuzzer's seed without its selector byte.
std::vector<std::uint8_t> jpeg_bytes() {
  const std::vector<std::uint8_t> seed = file_bytes(fs::path(FFRASTER_SOURCE_DIR) / "tests/fuzz/corpus/texture/d3_jpg");
  return {seed.begin() + 1, seed.end()};
}

TEST(ScenesStartup, NeitherTheProgramNorTheGlLibraryNeedsOpenImageIO) {
  std::vector<std::string> files = {FFRASTER_PROGRAM};
#ifdef FFRASTER_GL_LIBRARY
  files.push_back(FFRASTER_GL_LIBRARY);
#endif
  for (const std::string& f : files) {
    const std::string deps = output_of("ldd '" + f + "' 2>&1");
    ASSERT_NE(deps.find("libc.so"), std::string::npos) << "ldd " << f << ": " << deps;
    EXPECT_EQ(deps.find("libOpenImageIO"), std::string::npos) << f << " loads OpenImageIO:\n" << deps;
    EXPECT_EQ(deps.find("libffraster-oiio"), std::string::npos) << f << " links the module:\n" << deps;
  }
}

TEST(ScenesStartup, PngsLoadNoOpenImageIOAndTheFirstJpegLoadsIt) {
  // (One test, so that the order holds: the module stays loaded once it is.)
  ASSERT_FALSE(loaded("libOpenImageIO")) << "this test must not link OpenImageIO";
  const fs::path dir = fs::temp_directory_path() / ("ffr_startup_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Image img = make_image(16, 8, 4);
  for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = static_cast<std::uint8_t>(i * 7);
  write_png((dir / "a.png").string(), img);
  EXPECT_EQ(read_image((dir / "a.png").string()), img);
  EXPECT_EQ(read_image_memory(encode_png(img), "m.png"), img);
  EXPECT_FALSE(loaded("libOpenImageIO"));
  EXPECT_FALSE(loaded("libffraster-oiio"));

  // (From a file: OIIO 2.4's JPEG reader cannot read from memory.)
  const std::vector<std::uint8_t> j = jpeg_bytes();
  std::ofstream(dir / "t.jpg", std::ios::binary).write(reinterpret_cast<const char*>(j.data()), static_cast<std::streamsize>(j.size()));
  const Image jpeg = read_image((dir / "t.jpg").string());
  fs::remove_all(dir);
  EXPECT_EQ(jpeg.channels, 3);
  EXPECT_TRUE(loaded("libffraster-oiio.so"));
  EXPECT_TRUE(loaded("libOpenImageIO"));
}

class StartupWithoutModule : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ffr_startup_cli_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    const std::vector<std::uint8_t> j = jpeg_bytes();
    std::ofstream(dir_ / "t.jpg", std::ios::binary).write(reinterpret_cast<const char*>(j.data()), static_cast<std::streamsize>(j.size()));
    write_png((dir_ / "h.png").string(), make_image(8, 8, 1));
    std::ofstream(dir_ / "broken.so") << "not a shared object\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  // The program in dir_ with FFRASTER_OIIO_MODULE=module; the exit status, stderr in err_.
  int run(const std::string& module, const std::string& args) {
    const std::string cmd =
        "cd '" + dir_.string() + "' && FFRASTER_OIIO_MODULE='" + module + "' '" FFRASTER_PROGRAM "' " + args + " > out.txt 2> err.txt";
    const int status = std::system(cmd.c_str());
    const std::vector<std::uint8_t> e = file_bytes(dir_ / "err.txt");
    err_.assign(e.begin(), e.end());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  void expect_one_line(const std::string& what) {
    EXPECT_EQ(err_.rfind("ffraster: ", 0), 0u) << err_;
    EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << err_;
    EXPECT_NE(err_.find(what), std::string::npos) << err_;
  }
  fs::path dir_;
  std::string err_;
};

TEST_F(StartupWithoutModule, ANonPngImageIsAOneLineErrorNamingTheFile) {
  const std::string missing = (dir_ / "nowhere" / "libffraster-oiio.so").string();
  EXPECT_EQ(run(missing, "normalmap t.jpg -o n.png"), 2);
  expect_one_line("ffraster: t.jpg: .jpg images are read with OpenImageIO, and its module libffraster-oiio.so was not found (looked for " +
                  missing + ")");
  EXPECT_EQ(run((dir_ / "broken.so").string(), "normalmap t.jpg -o n.png"), 2);
  expect_one_line("t.jpg: .jpg images are read with OpenImageIO, and its module " + (dir_ / "broken.so").string() + " does not load: ");
  EXPECT_FALSE(fs::exists(dir_ / "n.png"));
  // PNGs need no module; with it (the build's, found beside the program) the JPEG reads.
  EXPECT_EQ(run(missing, "normalmap h.png -o n.png"), 0) << err_;
  EXPECT_EQ(run("", "normalmap t.jpg -o n.png"), 0) << err_;
}

TEST_F(StartupWithoutModule, QualityRefusesBeforeMeasuring) {
  EXPECT_EQ(run((dir_ / "nowhere.so").string(), "quality -o q"), 2);
  expect_one_line("ffraster: the charts are drawn with OpenImageIO, and its module libffraster-oiio.so was not found");
  EXPECT_FALSE(fs::exists(dir_ / "q" / "quality.json"));
}

}  // namespace
}  // namespace ffr
