# ffraster_raster: geometry, scanline rasterization, interpolation, textures, fragment ops.
file(GLOB FFRASTER_RASTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FFRASTER_RASTER_SOURCES)
  add_library(ffraster_raster STATIC ${FFRASTER_RASTER_SOURCES})
  target_include_directories(ffraster_raster PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(ffraster_raster PUBLIC ffraster_combiners PRIVATE ffraster_warnings)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(ffraster_raster PUBLIC OpenMP::OpenMP_CXX)
  endif()
endif()
# The span kernels, one translation unit per instruction set (raster/span_kernels_impl.h), picked
# at run time. The kernels' float arithmetic must round as written: -ffp-contract=off (the whole
# build) keeps the compiler from fusing multiplies and adds. AVX-512F implies FMA in clang and
# every AVX-512 CPU has it, so that file does not say -mno-fma (clang would drop AVX-512 for it).
# The flags are also the test's (tests/raster_isa_probe_<isa>.cpp compiles the kernels again).
set(FFRASTER_SPAN_FLAGS_sse2 "-msse2;-fno-strict-aliasing;-fno-trapping-math;-fno-math-errno")
set(FFRASTER_SPAN_FLAGS_avx2 "-mavx2;-mbmi;-mbmi2;-mno-fma;-fno-strict-aliasing;-fno-trapping-math;-fno-math-errno")
set(FFRASTER_SPAN_FLAGS_avx512
    "-mavx2;-mbmi;-mbmi2;-mavx512f;-mavx512bw;-mavx512vl;-mavx512dq;-mprefer-vector-width=512;-fno-strict-aliasing;-fno-trapping-math;-fno-math-errno")
foreach(isa sse2 avx2 avx512)
  set(FFRASTER_SPAN_FLAGS_${isa} "${FFRASTER_SPAN_FLAGS_${isa}}" PARENT_SCOPE)
endforeach()
set_source_files_properties(span_kernels_sse2.cpp PROPERTIES COMPILE_OPTIONS "${FFRASTER_SPAN_FLAGS_sse2}")
set_source_files_properties(span_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "${FFRASTER_SPAN_FLAGS_avx2}")
set_source_files_properties(span_kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS "${FFRASTER_SPAN_FLAGS_avx512}")
