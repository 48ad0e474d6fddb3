// tests/raster_isa_probe.h — the span kernels (raster/span_kernels_impl.h) compiled once more
// per instruction set, into the test only (raster_isa_probe_<isa>.cpp, with the library's flags
// for that file), so that raster_isa_test can check each kernel on its own: the library reaches
// them only through its chunk shader.
#pragma once

#include "combiners/isa.h"
#include "raster/interpolate.h"
#include "raster/span_kernels.h"
#include "raster/texture.h"

namespace ffr {

struct IsaProbe {
  bool (*sample_linear)(const RepeatPotLevel& lvl, const float* s, const float* t, int n, Rgba8* out);
  bool (*sample_nearest)(const RepeatPotLevel& lvl, const float* s, const float* t, int n, Rgba8* out);
  bool (*sample_linear2)(const RepeatPotLevel& a, const RepeatPotLevel& b, const float* s, const float* t, int n, Rgba8* out_a, Rgba8* out_b);
  bool (*sample_nearest2)(const RepeatPotLevel& a, const RepeatPotLevel& b, const float* s, const float* t, int n, Rgba8* out_a, Rgba8* out_b);
  bool (*sample_trilinear)(const RepeatPotChain& c, const Plane* p, const TexGradient& g, const double* l1, const double* l2, const double* inv_p,
                           const float* st_given, int n, Rgba8* out);
  bool (*sample_trilinear2)(const RepeatPotChain& a, const Rgba8* texels_b, const Plane* p, const TexGradient& g, const double* l1,
                            const double* l2, const double* inv_p, const float* st_given, int n, Rgba8* out_a, Rgba8* out_b);
  void (*eval_st)(const Plane* p, double iq, const double* l1, const double* l2, int n, float* s, float* t);
};

// The probe compiled for `isa`, or nullptr when this CPU cannot run it.
const IsaProbe* isa_probe(Isa isa);

}  // namespace ffr
