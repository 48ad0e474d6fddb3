// scenes/oiio_module.cpp — finding and loading libffraster-oiio.so (scenes/oiio_module.h).
// In: where the code runs from (dladdr), FFRASTER_OIIO_MODULE. Out: the Module, or why not.
// The places looked in, first match wins:
//   1. the file FFRASTER_OIIO_MODULE names, if it is set (and then nothing else);
//   2. beside the object this code is linked into (the program, libffraster-gl.so, a test):
//      DIR/libffraster-oiio.so — the build tree's build/ffraster has it there;
//   3. where cmake/install.cmake puts it relative to that object: LIBDIR/ffraster/ for a library
//      in LIBDIR, BINDIR/../LIBDIR/ffraster/ for a program in BINDIR (any prefix: relocatable);
//   4. the build tree's module, for the objects inside the build tree (tests, build/gl/);
//   5. LIBDIR/ffraster/ of the prefix the build was configured for (a program elsewhere that
//      links the installed static libraries).
#include "scenes/oiio_module.h"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace ffr::oiio {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFileName = "libffraster-oiio.so";

// Any object of this file: dladdr() says which loaded object holds it.
const char kAnchor = 0;

// The file this code is linked into. The program is named by /proc/self/exe, as dladdr() gives
// only its argv[0] (which may be a bare name found on PATH).
fs::path own_object() {
  Dl_info info{};
  link_map* map = nullptr;
  if (dladdr1(&kAnchor, &info, reinterpret_cast<void**>(&map), RTLD_DL_LINKMAP) == 0 || map == nullptr) return {};
  std::error_code ec;
  if (map->l_name == nullptr || map->l_name[0] == '\0') return fs::read_symlink("/proc/self/exe", ec);
  const fs::path p = fs::canonical(map->l_name, ec);
  return ec ? fs::path(map->l_name) : p;
}

bool inside(const fs::path& dir, const fs::path& root) {
  const fs::path rel = dir.lexically_normal().lexically_relative(root.lexically_normal());
  return !rel.empty() && *rel.begin() != "..";
}

std::vector<fs::path> candidates() {
  if (const char* env = std::getenv("FFRASTER_OIIO_MODULE"); env != nullptr && *env != '\0') return {env};
  std::vector<fs::path> c;
  const fs::path dir = own_object().parent_path();
  if (!dir.empty()) {
    c.push_back(dir / kFileName);
    c.push_back(dir / FFRASTER_OIIO_LIBDIR_TO_MODULE / kFileName);
    c.push_back(dir / FFRASTER_OIIO_BINDIR_TO_MODULE / kFileName);
    if (inside(dir, FFRASTER_OIIO_BUILD_DIR)) c.push_back(FFRASTER_OIIO_BUILD_MODULE);
  }
  c.push_back(FFRASTER_OIIO_INSTALL_MODULE);
  std::vector<fs::path> unique;
  for (const fs::path& p : c) {
    const fs::path n = p.lexically_normal();
    bool seen = false;
    for (const fs::path& u : unique) seen = seen || u == n;
    if (!seen) unique.push_back(n);
  }
  return unique;
}

std::string dl_error() {
  const char* e = dlerror();
  std::string s = e ? e : "unknown error";
  for (char& ch : s)
    if (ch == '\n') ch = ' ';
  return s;
}

struct Loaded {
  const Module* module = nullptr;
  std::string error;
};

Loaded load() {
  const std::vector<fs::path> paths = candidates();
  for (const fs::path& p : paths) {
    std::error_code ec;
    if (!fs::exists(p, ec)) continue;
    // RTLD_NOW: a module that does not fit the libraries it finds fails here, with dlopen's
    // message, rather than at its first call (and costs no measurable time over RTLD_LAZY).
    // RTLD_LOCAL: its symbols and OIIO's stay out of the program's namespace.
    void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) return {nullptr, "its module " + p.string() + " does not load: " + dl_error()};
    const auto entry = reinterpret_cast<ModuleEntry>(dlsym(handle, kModuleEntry));
    if (entry == nullptr) {
      dlclose(handle);
      return {nullptr, p.string() + " is not its module for this ffraster (it has no " + std::string(kModuleEntry) + ")"};
    }
    return {entry(), {}};
  }
  std::string looked;
  for (const fs::path& p : paths) looked += (looked.empty() ? "" : ", ") + p.string();
  return {nullptr, std::string("its module ") + kFileName + " was not found (looked for " + looked + ")"};
}

}  // namespace

const Module* module(std::string* why) {
  static const Loaded loaded = load();
  if (loaded.module == nullptr && why != nullptr) *why = loaded.error;
  return loaded.module;
}

}  // namespace ffr::oiio
