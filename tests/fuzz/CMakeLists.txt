# libFuzzer targets: tests/fuzz/fuzz_<name>.cpp, each with a seed corpus in corpus/<name>/.
# Configure with clang: CC=clang CXX=clang++ cmake -S . -B build-fuzz -DFFRASTER_FUZZ=ON
file(GLOB FFRASTER_FUZZERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${FFRASTER_FUZZERS})
  get_filename_component(name ${src} NAME_WE)
  set(libs ffraster_raster)
  if(name MATCHES "^fuzz_(scene|texture|obj|obj_model|gltf)$")
    if(NOT TARGET ffraster_scenes)
      continue()
    endif()
    set(libs ffraster_scenes)
  elseif(name STREQUAL "fuzz_gl")
    # GL calls on an OSMesa context of libffraster-gl (never libOSMesa: the same symbols).
    if(NOT TARGET ffraster_gl)
      continue()
    endif()
    set(libs ffraster_gl)
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${libs})
  # fuzz_frame steers the differential tests' case generator (tests/random_case.h).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # fuzz_scene reads texture and OBJ files from here only (scenes name them relative to it).
  target_compile_definitions(${name} PRIVATE FFRASTER_FUZZ_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/assets")
endforeach()
