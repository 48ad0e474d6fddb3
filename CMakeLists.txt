# ffraster: a CPU rasterizer for the OpenGL 1.3-1.5 fixed-function multitexture pipeline,
# bit-exact at 8-bit precision. Dependencies point one way: scenes -> raster -> combiners.
cmake_minimum_required(VERSION 3.25)
project(ffraster VERSION 0.1 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FFRASTER_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FFRASTER_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(FFRASTER_NATIVE "Compile everything for the build machine's CPU (-march=native)" OFF)
option(FFRASTER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FFRASTER_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
option(FFRASTER_WITH_OSMESA "Link OSMesa (llvmpipe) into tests and benchmarks when found" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also link into libffraster-gl.so.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Float math that feeds 8-bit results must not be contracted into FMAs: the reference and the
# fast paths, and every CPU, have to round identically.
add_compile_options(-ffp-contract=off)
if(FFRASTER_NATIVE)
  add_compile_options(-march=native)
endif()
if(FFRASTER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(FFRASTER_FUZZ)
  # Coverage instrumentation for the libraries; the fuzz executables add -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_library(ffraster_warnings INTERFACE)
target_compile_options(ffraster_warnings INTERFACE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion)

find_package(OpenMP)

# Install layout shared by the folders and cmake/install.cmake: libffraster-oiio.so, the module
# scenes/ loads at run time, goes into a folder of its own under the library folder.
include(GNUInstallDirs)
set(FFRASTER_INSTALL_MODULEDIR ${CMAKE_INSTALL_LIBDIR}/ffraster CACHE STRING
    "Where libffraster-oiio.so goes, relative to the prefix")

add_subdirectory(combiners)
add_subdirectory(raster)
add_subdirectory(scenes)
add_subdirectory(gl)

# Mesa's llvmpipe through OSMesa: the real OpenGL that tests/mesa_*_test.cpp and the benchmarks
# compare against. Optional: without it those are skipped.
if(FFRASTER_WITH_OSMESA AND TARGET ffraster_raster)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  endif()
  if(OSMESA_FOUND)
    add_library(ffraster_mesa_peer STATIC tests/mesa_peer.cpp)
    target_include_directories(ffraster_mesa_peer PUBLIC ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(ffraster_mesa_peer PUBLIC ffraster_raster PkgConfig::OSMESA PRIVATE ffraster_warnings)
  endif()
endif()

# The same DrawState -> GL translation driving libffraster-gl instead: tests/gl_conformance_test
# draws random states through the GL API and requires raster's bytes. Never linked with OSMesa.
if(TARGET ffraster_gl AND TARGET ffraster_raster)
  add_library(ffraster_gl_peer STATIC tests/mesa_peer.cpp)
  target_include_directories(ffraster_gl_peer PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(ffraster_gl_peer PUBLIC ffraster_raster ffraster_gl PRIVATE ffraster_warnings)
endif()

if(FFRASTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FFRASTER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FFRASTER_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# cmake --install: the program, the libraries, the headers, the CMake package, pkg-config files.
include(cmake/install.cmake)
