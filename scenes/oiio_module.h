// scenes/oiio_module.h — the boundary between ffraster_scenes and libffraster-oiio.so, the
// MODULE library that holds everything ffraster does with OpenImageIO: reading the image formats
// other than PNG (scenes/image_io.cpp) and drawing the charts of `ffraster quality`
// (scenes/drawing.h). OIIO's dependency tree is some 250 shared libraries, whose loading
// (mapping, relocation, static initialisers) was most of a short run's time, so it is no link
// dependency of anything: the module is dlopen()ed by the first call that needs it
// (oiio_module.cpp finds it, scenes/README.md says where). Both sides are built from these sources by one build, so C++ types cross the
// boundary; exceptions do not: every entry is noexcept and reports failure as a message.
// Internal to scenes/ and the module; not installed.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "scenes/drawing.h"
#include "scenes/image.h"

namespace ffr::oiio {

// What a reader reports from the header, before any pixel is read.
struct ImageHeader {
  int width = 0, height = 0, depth = 1, channels = 0;
};

// An open image file or memory buffer, inside the module.
struct Reader;

// Every `error` is a sentence for the user, one line, without the file name (the caller's
// SceneError adds it).
struct Module {
  // Opens `name`, or `bytes` when `from_memory` (then `name` only names them in messages), with
  // OIIO's reader for the extension `ext` and no other. nullptr and `error` when it refuses.
  Reader* (*open)(const std::string& name, const std::string& ext, bool from_memory, std::span<const std::uint8_t> bytes,
                  ImageHeader& header, std::string& error) noexcept;
  // The first subimage as 8 bits per channel into `pixels` (width * height * channels bytes).
  bool (*read)(Reader& reader, std::uint8_t* pixels, std::string& error) noexcept;
  void (*close)(Reader* reader) noexcept;

  // drawing.h's central_tile (from 8 bits and from floats) and draw.
  bool (*central_tile_u8)(const Image& image, int tile, FloatImage& out, std::string& error) noexcept;
  bool (*central_tile_float)(const FloatImage& image, int tile, FloatImage& out, std::string& error) noexcept;
  bool (*draw)(const Drawing& drawing, Image& out, std::string& error) noexcept;
};

// The module's one exported symbol, a function returning its Module (scenes/oiio/module.cpp).
// The name carries the interface's version: change both spellings with any change above, so
// that a module of another ffraster build is refused at dlsym() instead of being called with
// other types.
extern "C" const Module* ffraster_oiio_module_v1();
inline constexpr char kModuleEntry[] = "ffraster_oiio_module_v1";
using ModuleEntry = decltype(&ffraster_oiio_module_v1);

// The module, loaded by the first call (thread-safe, once per process; never unloaded). nullptr
// when it cannot be loaded, with the reason in *why as a clause that names the file and
// dlopen's words ("its module libffraster-oiio.so was not found (looked for ...)"), for the
// caller's sentence (".jpg images are read with OpenImageIO, and " + why).
const Module* module(std::string* why);

}  // namespace ffr::oiio
