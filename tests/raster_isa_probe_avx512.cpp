// tests/raster_isa_probe_avx512.cpp — the span kernels compiled for AVX-512 into the test
// (raster_isa_probe.h; flags as the library's span_kernels_avx512.cpp, tests/CMakeLists.txt).
#define FFR_ISA_NS probe_avx512
#include "raster/span_kernels_impl.h"
#include "raster_isa_probe.h"

namespace ffr::probe_avx512 {
extern const IsaProbe kProbe;
const IsaProbe kProbe{sample_linear_repeat_pot,    sample_nearest_repeat_pot,    sample_linear_repeat_pot2, sample_nearest_repeat_pot2,
                      sample_trilinear_repeat_pot, sample_trilinear_repeat_pot2, eval_st};
}  // namespace ffr::probe_avx512
