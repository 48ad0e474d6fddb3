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
  set(libs ffraster_combiners)
  if(test_name MATCHES "^(raster|mesa)_")
    if(NOT TARGET ffraster_raster)
      continue()
    endif()
    list(APPEND libs ffraster_raster)
  elseif(test_name MATCHES "^gl_")
    # GL programs' tests: libffraster-gl only (it exports the symbols libOSMesa does).
    if(NOT TARGET ffraster_gl)
      continue()
    endif()
    list(APPEND libs ffraster_raster ffraster_gl)
    if(test_name STREQUAL "gl_conformance_test")
      list(APPEND libs ffraster_gl_peer)
    endif()
  elseif(test_name MATCHES "^scenes_")
    if(NOT TARGET ffraster_scenes)
      continue()
    endif()
    list(APPEND libs ffraster_scenes)
  endif()
  if(test_name MATCHES "^mesa_")
    list(APPEND libs ffraster_mesa_peer)
  endif()
  add_executable(${test_name} ${src})
  target_link_libraries(${test_name} PRIVATE ${libs} GTest::gtest GTest::gtest_main ffraster_warnings)
  target_compile_definitions(${test_name} PRIVATE FFRASTER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             FFRASTER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(test_name MATCHES "^gl_")
    # The library file itself, for the tests that read its dynamic symbol table.
    target_compile_definitions(${test_name} PRIVATE GL_GLEXT_PROTOTYPES=1 FFRASTER_GL_LIBRARY="$<TARGET_FILE:ffraster_gl>")
  endif()
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
