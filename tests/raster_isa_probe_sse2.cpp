// tests/raster_isa_probe_sse2.cpp — the span kernels compiled for SSE2 into the test
// (raster_isa_probe.h; flags as the library's span_kernels_sse2.cpp, tests/CMakeLists.txt).
#define FFR_ISA_NS probe_sse2
#include "raster/span_kernels_impl.h"
#include "raster_isa_probe.h"

namespace ffr::probe_sse2 {
extern const IsaProbe kProbe;
const IsaProbe kProbe{sample_linear_repeat_pot,    sample_nearest_repeat_pot,    sample_linear_repeat_pot2, sample_nearest_repeat_pot2,
                      sample_trilinear_repeat_pot, sample_trilinear_repeat_pot2, eval_st};
}  // namespace ffr::probe_sse2
