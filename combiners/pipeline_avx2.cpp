// combiners/pipeline_avx2.cpp — the chunk kernels (pipeline_kernels.h) for AVX2; flags in CMakeLists.txt.
#define FFR_ISA_NS isa_avx2
#include "combiners/pipeline_kernels.h"
