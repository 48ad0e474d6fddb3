// combiners/pipeline_avx512.cpp — the chunk kernels (pipeline_kernels.h) for AVX-512; flags in CMakeLists.txt.
#define FFR_ISA_NS isa_avx512
#include "combiners/pipeline_kernels.h"
