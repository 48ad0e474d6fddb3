add_library(ffraster_combiners STATIC
  isa.cpp state.cpp texenv.cpp pipeline.cpp pipeline_sse2.cpp pipeline_avx2.cpp pipeline_avx512.cpp reference.cpp)
target_include_directories(ffraster_combiners PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ffraster_combiners PRIVATE ffraster_warnings)
# The chunk kernels once per instruction set (pipeline_kernels.h), picked at run time
# (combiners/isa.h). Integer code only, so no floating-point flag is involved.
set_source_files_properties(pipeline_sse2.cpp PROPERTIES COMPILE_OPTIONS "-msse2")
set_source_files_properties(pipeline_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mbmi;-mbmi2")
set_source_files_properties(pipeline_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx2;-mbmi;-mbmi2;-mavx512f;-mavx512bw;-mavx512vl;-mavx512dq;-mprefer-vector-width=512")
