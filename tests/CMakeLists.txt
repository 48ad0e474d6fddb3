# One GoogleTest executable per tests/<name>_test.cpp, so a test file links only what it needs
# and the suite runs in parallel under CTest. The file name's prefix says what it tests:
# combiners_*, raster_*, scenes_*, mesa_* (differential tests against OSMesa/llvmpipe), docs_*
# (the tracked documentation: no reference outside the repository, every relative link resolves),
# gl_* (libffraster-gl through the system's GL and OSMesa headers; never linked with libOSMesa,
# which exports the same symbols).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB FFRASTER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${FFRASTER_TEST_SOURCES})
  get_filename_component(test_name ${src} NAME_WE)
  if(test_name MATCHES "^mesa_" AND NOT TARGET ffraster_mesa_peer)
    message(STATUS "OSMesa not found: ${test_name} is skipped")
    continue()
  endif()
  # gl_examples_test runs the gl/examples programs as processes and links no GL (see below).
  if(test_name STREQUAL "gl_examples_test" AND NOT (TARGET dot3 AND TARGET ffraster))
    continue()
  endif()
  set(libs ffraster_combiners)
  if(test_name MATCHES "^(raster|mesa)_")
    if(NOT TARGET ffraster_raster)
      continue()
    endif()
    list(APPEND libs ffraster_raster)
  elseif(test_name MATCHES "^gl_" AND NOT test_name STREQUAL "gl_examples_test")
    # GL programs' tests: libffraster-gl only (it exports the symbols libOSMesa does).
    if(NOT TARGET ffraster_gl)
      continue()
    endif()
    list(APPEND libs ffraster_raster ffraster_gl)
    if(test_name STREQUAL "gl_conformance_test")
      list(APPEND libs ffraster_gl_peer)
    elseif(test_name STREQUAL "gl_capture_test")
      list(APPEND libs ffraster_scenes)
    endif()
  elseif(test_name MATCHES "^scenes_")
    if(NOT TARGET ffraster_scenes)
      continue()
    endif()
    list(APPEND libs ffraster_scenes)
    # Tests that make image files with OpenImageIO itself, or compare with its decoder, link it;
    # nothing else does (scenes_startup_test checks that a PNG needs no OIIO).
    if(test_name MATCHES "^scenes_(image|png|robust)_test$")
      list(APPEND libs OpenImageIO::OpenImageIO)
    endif()
    if(test_name STREQUAL "scenes_png_test")
      find_package(ZLIB REQUIRED)  # it writes PNGs byte by byte
      list(APPEND libs ZLIB::ZLIB)
    endif()
  endif()
  if(test_name MATCHES "^mesa_")
    list(APPEND libs ffraster_mesa_peer)
  endif()
  add_executable(${test_name} ${src})
  if(test_name STREQUAL "raster_isa_test")
    # The kernels once more per instruction set, with the library's flags (raster_isa_probe.h).
    foreach(isa sse2 avx2 avx512)
      target_sources(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/raster_isa_probe_${isa}.cpp)
      set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/raster_isa_probe_${isa}.cpp PROPERTIES COMPILE_OPTIONS "${FFRASTER_SPAN_FLAGS_${isa}}")
    endforeach()
  endif()
  target_link_libraries(${test_name} PRIVATE ${libs} GTest::gtest GTest::gtest_main ffraster_warnings)
  target_compile_definitions(${test_name} PRIVATE FFRASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             FFRASTER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(test_name MATCHES "^gl_" AND NOT test_name STREQUAL "gl_examples_test")
    # The library file itself, for the tests that read its dynamic symbol table.
    target_compile_definitions(${test_name} PRIVATE GL_GLEXT_PROTOTYPES=1 FFRASTER_GL_LIBRARY="$<TARGET_FILE:ffraster_gl>")
  endif()
  if(test_name MATCHES "^gl_" AND TARGET ffraster)
    # Tests that replay captured frames run the program in a separate process.
    target_compile_definitions(${test_name} PRIVATE FFRASTER_PROGRAM="$<TARGET_FILE:ffraster>")
    add_dependencies(${test_name} ffraster)
  endif()
  if(test_name STREQUAL "scenes_startup_test")
    # The files whose dependencies it reads, and the program it runs without the module.
    target_compile_definitions(${test_name} PRIVATE FFRASTER_PROGRAM="$<TARGET_FILE:ffraster>")
    add_dependencies(${test_name} ffraster)
    if(TARGET ffraster_gl)
      target_compile_definitions(${test_name} PRIVATE FFRASTER_GL_LIBRARY="$<TARGET_FILE:ffraster_gl>")
      add_dependencies(${test_name} ffraster_gl)
    endif()
  endif()
  if(test_name STREQUAL "gl_checklist_test")
    # It holds gl/README.md's entry-point checklist to the headers the library is built from.
    target_compile_definitions(${test_name} PRIVATE FFRASTER_GL_HEADER_DIR="${FFRASTER_GL_INCLUDE}/GL")
  endif()
  if(test_name STREQUAL "gl_api_test")
    # 438 cases of well under a millisecond each: one CTest entry, not one process per case.
    add_test(NAME gl_api_test COMMAND ${test_name})
    set_tests_properties(gl_api_test PROPERTIES TIMEOUT 600)
  else()
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# Tests whose expectations come from the GL specification alone also run, built unchanged, against
# Mesa's libOSMesa (a separate executable: both libraries export the same symbols), which checks
# the expectations against an independent implementation.
if(TARGET ffraster_mesa_peer)
  foreach(test_name gl_state_test gl_select_test)
    add_executable(${test_name}_mesa ${CMAKE_CURRENT_SOURCE_DIR}/${test_name}.cpp)
    target_link_libraries(${test_name}_mesa PRIVATE PkgConfig::OSMESA GTest::gtest GTest::gtest_main ffraster_warnings)
    target_compile_definitions(${test_name}_mesa PRIVATE GL_GLEXT_PROTOTYPES=1 FFRASTER_TEST_ON_MESA=1)
    gtest_discover_tests(${test_name}_mesa TEST_PREFIX mesa. DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endforeach()
endif()

# install_test: cmake --install into a temporary prefix (BUILD/install_test/prefix), then a C++
# and a C GL consumer built against it with find_package and with pkg-config. Not in sanitizer
# or fuzzing builds: their libraries need the sanitizer runtimes in every consumer's link.
if(NOT FFRASTER_SANITIZE AND NOT FFRASTER_FUZZ AND TARGET ffraster_scenes)
  add_test(NAME install_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_test PROPERTIES TIMEOUT 600 LABELS install)
endif()

# gl_examples_test runs the programs of gl/examples/ and the ffraster CLI as processes: their
# paths as compile definitions (the *_mesa ones empty when Mesa's libOSMesa was not found).
if(TARGET gl_examples_test)
  set(example_defs FFRASTER_CLI="$<TARGET_FILE:ffraster>")
  foreach(name dot3 emboss)
    string(TOUPPER ${name} upper)
    list(APPEND example_defs FFRASTER_EXAMPLE_${upper}="$<TARGET_FILE:${name}>")
    if(TARGET ${name}_mesa)
      list(APPEND example_defs FFRASTER_EXAMPLE_${upper}_MESA="$<TARGET_FILE:${name}_mesa>")
      add_dependencies(gl_examples_test ${name}_mesa)
    else()
      list(APPEND example_defs FFRASTER_EXAMPLE_${upper}_MESA="")
    endif()
    add_dependencies(gl_examples_test ${name})
  endforeach()
  add_dependencies(gl_examples_test ffraster)
  target_compile_definitions(gl_examples_test PRIVATE ${example_defs})
  find_package(PNG REQUIRED)
  target_link_libraries(gl_examples_test PRIVATE PNG::PNG)
endif()
