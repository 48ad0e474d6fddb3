// scenes/oiio/module.cpp — the one symbol libffraster-oiio.so exports: its Module table
// (scenes/oiio_module.h), under the name that carries the interface's version.
#include "scenes/oiio/parts.h"

namespace ffr::oiio {

namespace {

const Module kModule{open_reader, read_pixels, close_reader, central_tile_u8, central_tile_float, draw};

}  // namespace

extern "C" __attribute__((visibility("default"))) const Module* ffraster_oiio_module_v1() { return &kModule; }

}  // namespace ffr::oiio
