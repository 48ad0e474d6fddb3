# ffraster_scenes (scene files, meshes, textures, tangent space, techniques) and the program;
# libffraster-oiio.so, the module that holds everything done with OpenImageIO, which nothing
# links: ffraster_scenes dlopen()s it on the first non-PNG image or chart (scenes/oiio_module.h).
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
# Visible everywhere: the tests that make image files with OIIO link it directly.
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES IMPORTED_GLOBAL TRUE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
# With zlib (which libpng needs anyway), a PNG's compressed image data is checked before libpng
# decodes it, so that damage is reported with its byte offset.
find_package(ZLIB)

file(GLOB FFRASTER_SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FFRASTER_SCENES_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(FFRASTER_SCENES_SOURCES AND TARGET ffraster_raster)
  # The module: its own sources in oiio/, a few of scenes/'s headers, OIIO. Beside build/ffraster
  # in the build tree, in FFRASTER_INSTALL_MODULEDIR when installed (cmake/install.cmake).
  file(GLOB FFRASTER_OIIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/oiio/*.cpp)
  add_library(ffraster_oiio MODULE ${FFRASTER_OIIO_SOURCES})
  target_include_directories(ffraster_oiio PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(ffraster_oiio PRIVATE OpenImageIO::OpenImageIO ffraster_warnings)
  set_target_properties(ffraster_oiio PROPERTIES OUTPUT_NAME ffraster-oiio LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(NOT FFRASTER_SANITIZE AND NOT FFRASTER_FUZZ)
    # Every symbol resolved inside the module (the sanitizer runtimes come from the executable).
    target_link_options(ffraster_oiio PRIVATE -Wl,--no-undefined)
  endif()

  add_library(ffraster_scenes STATIC ${FFRASTER_SCENES_SOURCES})
  target_include_directories(ffraster_scenes PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(ffraster_scenes PUBLIC ffraster_raster nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader
                        PRIVATE PNG::PNG ${CMAKE_DL_LIBS} CLI11::CLI11 ffraster_warnings)
  # Whatever links ffraster_scenes may load the module, so it is built first.
  add_dependencies(ffraster_scenes ffraster_oiio)
  # Where oiio_module.cpp looks for it (the list is in its header comment).
  if(IS_ABSOLUTE "${FFRASTER_INSTALL_MODULEDIR}")
    set(module_dir ${FFRASTER_INSTALL_MODULEDIR})
  else()
    set(module_dir ${CMAKE_INSTALL_PREFIX}/${FFRASTER_INSTALL_MODULEDIR})
  endif()
  file(RELATIVE_PATH bindir_to_module ${CMAKE_INSTALL_FULL_BINDIR} ${module_dir})
  file(RELATIVE_PATH libdir_to_module ${CMAKE_INSTALL_FULL_LIBDIR} ${module_dir})
  set_property(SOURCE oiio_module.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               FFRASTER_OIIO_BINDIR_TO_MODULE="${bindir_to_module}" FFRASTER_OIIO_LIBDIR_TO_MODULE="${libdir_to_module}"
               FFRASTER_OIIO_BUILD_DIR="${PROJECT_BINARY_DIR}" FFRASTER_OIIO_BUILD_MODULE="$<TARGET_FILE:ffraster_oiio>"
               FFRASTER_OIIO_INSTALL_MODULE="${module_dir}/libffraster-oiio.so")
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
