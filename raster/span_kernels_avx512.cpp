// raster/span_kernels_avx512.cpp — the chunk shader (shade_chunk_impl.h, over the kernels of
// span_kernels_impl.h) compiled for AVX-512 (flags in raster/CMakeLists.txt); chosen at run time by
// chunk_shader() when the CPU has it.
#if !defined(__AVX512BW__)
#error "span_kernels_avx512.cpp needs its ISA flags (see raster/CMakeLists.txt)"
#endif
#define FFR_ISA_NS isa_avx512
#include "raster/span_kernels_impl.h"
#include "raster/shade_chunk_impl.h"
