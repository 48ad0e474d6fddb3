# libffraster-gl: OpenGL 1.x entry points and the OSMesa context API over raster/ (gl/README.md).
# The entry-point table is generated from the system's <GL/gl.h> and <GL/glext.h>, so every
# exported prototype is the header's; only gl* and OSMesa* symbols leave the library.
find_path(FFRASTER_GL_INCLUDE GL/gl.h)
find_path(FFRASTER_OSMESA_INCLUDE GL/osmesa.h)
find_package(Python3 COMPONENTS Interpreter)
if(NOT FFRASTER_GL_INCLUDE OR NOT FFRASTER_OSMESA_INCLUDE OR NOT Python3_Interpreter_FOUND)
  message(STATUS "GL/OSMesa headers or python3 not found: libffraster-gl is not built")
  return()
endif()

set(entry_points ${CMAKE_CURRENT_BINARY_DIR}/entry_points.c)
add_custom_command(
  OUTPUT ${entry_points}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_entry_points.py
          ${FFRASTER_GL_INCLUDE}/GL/gl.h ${FFRASTER_GL_INCLUDE}/GL/glext.h ${entry_points}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_entry_points.py ${FFRASTER_GL_INCLUDE}/GL/gl.h ${FFRASTER_GL_INCLUDE}/GL/glext.h
  COMMENT "Generating the GL entry-point table from the system headers")

file(GLOB FFRASTER_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ffraster_gl SHARED ${FFRASTER_GL_SOURCES} ${entry_points})
add_library(ffraster::gl ALIAS ffraster_gl)
set_target_properties(ffraster_gl PROPERTIES OUTPUT_NAME ffraster-gl VERSION ${PROJECT_VERSION} SOVERSION 0
                      C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_definitions(ffraster_gl PRIVATE GL_GLEXT_PROTOTYPES=1)
target_include_directories(ffraster_gl PRIVATE ${PROJECT_SOURCE_DIR} INTERFACE ${FFRASTER_GL_INCLUDE})
# scenes/ only for FFRASTER_CAPTURE's scene files and PNGs (gl -> scenes, capture only).
target_link_libraries(ffraster_gl PRIVATE ffraster_raster ffraster_scenes ffraster_warnings)
# Nothing but the GL and OSMesa entry points is exported: the static libraries' symbols stay inside.
target_link_options(ffraster_gl PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
if(NOT FFRASTER_SANITIZE AND NOT FFRASTER_FUZZ)
  # Every symbol resolved inside the library (the sanitizer runtimes come from the executable).
  target_link_options(ffraster_gl PRIVATE -Wl,--no-undefined)
endif()
set_property(TARGET ffraster_gl APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
set_source_files_properties(${entry_points} PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
add_subdirectory(examples)
