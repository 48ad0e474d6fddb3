// scenes/drawing.cpp — scenes/drawing.h's tiles and drawings, handed to the OpenImageIO module
// (scenes/oiio_module.h), its failures turned back into exceptions on this side.
#include "scenes/drawing.h"

#include <stdexcept>
#include <string>

#include "scenes/error.h"
#include "scenes/oiio_module.h"

namespace ffr {

namespace {

const oiio::Module& drawing_module() {
  std::string why;
  const oiio::Module* m = oiio::module(&why);
  if (m == nullptr) throw SceneError("", "", "the charts are drawn with OpenImageIO, and " + why);
  return *m;
}

}  // namespace

FloatImage central_tile(const Image& image, int tile) {
  FloatImage out;
  std::string error;
  if (!drawing_module().central_tile_u8(image, tile, out, error)) throw std::runtime_error(error);
  return out;
}

FloatImage central_tile(const FloatImage& image, int tile) {
  FloatImage out;
  std::string error;
  if (!drawing_module().central_tile_float(image, tile, out, error)) throw std::runtime_error(error);
  return out;
}

void check_can_draw() { (void)drawing_module(); }

Image draw(const Drawing& drawing) {
  Image out;
  std::string error;
  if (!drawing_module().draw(drawing, out, error)) throw std::runtime_error(error);
  return out;
}

}  // namespace ffr
