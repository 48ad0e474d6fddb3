// raster/span_kernels.cpp — the chunk shader of each instruction set (combiners/isa.h picks one).
#include "raster/span_kernels.h"

namespace ffr {
namespace isa_sse2 { extern const ChunkShader kChunkShader; }
namespace isa_avx2 { extern const ChunkShader kChunkShader; }
namespace isa_avx512 { extern const ChunkShader kChunkShader; }

ChunkShader chunk_shader(Isa isa) {
  if (isa == Isa::Auto) isa = auto_isa();
  if (!isa_supported(isa)) return nullptr;
  switch (isa) {
    case Isa::Avx512: return isa_avx512::kChunkShader;
    case Isa::Avx2: return isa_avx2::kChunkShader;
    default: return isa_sse2::kChunkShader;
  }
}

}  // namespace ffr
