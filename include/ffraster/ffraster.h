// ffraster/ffraster.h — the whole C++ API in one include: the 8-bit fragment pipeline
// (combiners/), the rasterizer and its draw() (raster/), and scenes, meshes, textures and the
// bump-mapping techniques (scenes/). Installed as <ffraster/ffraster.h>; the headers it includes
// sit beside it in include/ffraster/ and include each other as "raster/draw.h", so the
// ffraster::ffraster target (CMake) and ffraster.pc put both include/ and include/ffraster/ on the
// include path. Needs C++20. Everything is in namespace ffr.
#pragma once

// combiners/: GL fixed-function fragment state, the 8-bit primitives, the span pipeline.
#include "combiners/blend.h"
#include "combiners/combine.h"
#include "combiners/isa.h"
#include "combiners/pipeline.h"
#include "combiners/reference.h"
#include "combiners/state.h"
#include "combiners/texenv.h"
#include "combiners/unorm8.h"

// raster/: Framebuffer, VertexArrays, DrawState, draw() and draw_reference(); textures, pixel
// traces and the GL pixel-path conversions.
#include "raster/convert.h"
#include "raster/draw.h"
#include "raster/framebuffer.h"
#include "raster/pixels.h"
#include "raster/texture.h"
#include "raster/trace.h"

// scenes/: scene files, meshes, tangent frames, procedural textures, normal maps, image files,
// the techniques, the built-in scenes, the per-pixel reference and its measurement, the CLI.
#include "scenes/bump_reference.h"
#include "scenes/cli.h"
#include "scenes/default_scene.h"
#include "scenes/error.h"
#include "scenes/image_io.h"
#include "scenes/mesh.h"
#include "scenes/normalmap.h"
#include "scenes/quality.h"
#include "scenes/scene.h"
#include "scenes/tangent.h"
#include "scenes/technique.h"
#include "scenes/texgen.h"
