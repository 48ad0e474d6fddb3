# ffraster_scenes (scene files, meshes, textures, tangent space, techniques) and the program.
find_package(PNG REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO 2.4 target lists /usr/include/opencv4 even without OpenCV installed, and
# CMake then refuses to generate. Keep only the include directories that exist.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    set(kept "")
    foreach(d IN LISTS dirs)
      if(EXISTS "${d}")
        list(APPEND kept "${d}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${kept}")
  endif()
endforeach()
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
# With zlib (which libpng needs anyway), a PNG's compressed image data is checked before libpng
# decodes it, so that damage is reported with its byte offset.
find_package(ZLIB)

file(GLOB FFRASTER_SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FFRASTER_SCENES_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(FFRASTER_SCENES_SOURCES AND TARGET ffraster_raster)
  add_library(ffraster_scenes STATIC ${FFRASTER_SCENES_SOURCES})
  target_include_directories(ffraster_scenes PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(ffraster_scenes PUBLIC ffraster_raster OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
                        tinyobjloader::tinyobjloader PRIVATE PNG::PNG CLI11::CLI11 ffraster_warnings)
  # tinygltf's implementation (Debian's header, scenes/tinygltf.h) is compiled here, not linked
  # from libtinygltf.so, so that the sanitizers and the fuzzers reach it; it is not our code, so
  # without our warning flags.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/tinygltf_impl.cpp PROPERTIES COMPILE_OPTIONS "-w")
  if(ZLIB_FOUND)
    target_link_libraries(ffraster_scenes PRIVATE ZLIB::ZLIB)
    target_compile_definitions(ffraster_scenes PUBLIC FFRASTER_HAVE_ZLIB=1)
  endif()
  # ffraster --version: the project's version and, when the source is a git work tree, the
  # commit it was at when CMake configured (a later commit shows after the next configure).
  set(ffraster_git_commit "")
  find_package(Git QUIET)
  if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                    OUTPUT_VARIABLE ffraster_git_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  endif()
  set_property(SOURCE cli.cpp APPEND PROPERTY COMPILE_DEFINITIONS FFRASTER_VERSION="${PROJECT_VERSION}"
               FFRASTER_GIT_COMMIT="${ffraster_git_commit}")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
    add_executable(ffraster main.cpp)
    target_link_libraries(ffraster PRIVATE ffraster_scenes CLI11::CLI11 ffraster_warnings)
    # The program sits at build/ffraster, where the README's commands call it.
    set_target_properties(ffraster PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  endif()
endif()
