// combiners/pipeline_sse2.cpp — the chunk kernels (pipeline_kernels.h) for SSE2; flags in CMakeLists.txt.
#define FFR_ISA_NS isa_sse2
#include "combiners/pipeline_kernels.h"
