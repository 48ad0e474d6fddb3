// raster/span_kernels.cpp — the span kernels of each instruction set (combiners/isa.h picks one).
#include "raster/span_kernels.h"

namespace ffr {
namespace isa_sse2 { extern const SpanKernels kKernels; }
namespace isa_avx2 { extern const SpanKernels kKernels; }
namespace isa_avx512 { extern const SpanKernels kKernels; }

const SpanKernels* span_kernels(Isa isa) {
  if (isa == Isa::Auto) isa = auto_isa();
  if (!isa_supported(isa)) return nullptr;
  switch (isa) {
    case Isa::Avx512: return &isa_avx512::kKernels;
    case Isa::Avx2: return &isa_avx2::kKernels;
    default: return &isa_sse2::kKernels;
  }
}

}  // namespace ffr
