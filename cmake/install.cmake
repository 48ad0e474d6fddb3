# cmake --install rules: the program, the static libraries, libffraster-gl.so, the headers under
# include/ffraster/, the CMake package (find_package(ffraster): ffraster::ffraster for C++,
# ffraster::gl for the GL library) and the pkg-config files ffraster.pc and ffraster-gl.pc.
# Included at the end of the top-level CMakeLists.txt, once every target exists; it only adds
# targets (ffraster_cxx) and install rules. Everything installed is relocatable: the package and
# the .pc files locate the prefix from where they are, so `cmake --install build --prefix DIR`
# works for any DIR (tests/install_test.sh checks it).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FFRASTER_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ffraster CACHE STRING
    "Where the CMake package goes, relative to the prefix")
set(FFRASTER_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig CACHE STRING
    "Where ffraster.pc and ffraster-gl.pc go, relative to the prefix")

# The folders' targets say PUBLIC ${PROJECT_SOURCE_DIR} for their includes, which install(EXPORT)
# refuses to export. Keep it for the build tree only; the installed targets get include/ffraster
# (INCLUDES DESTINATION below). A no-op for entries already written as $<BUILD_INTERFACE:...>.
function(ffraster_build_interface_includes target)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    return()
  endif()
  set(wrapped "")
  foreach(d IN LISTS dirs)
    set(in_tree FALSE)
    if(NOT d MATCHES "^\\$<")
      cmake_path(IS_PREFIX PROJECT_SOURCE_DIR "${d}" NORMALIZE in_source)
      cmake_path(IS_PREFIX PROJECT_BINARY_DIR "${d}" NORMALIZE in_binary)
      if(in_source OR in_binary)
        set(in_tree TRUE)
      endif()
    endif()
    if(in_tree)
      list(APPEND wrapped "$<BUILD_INTERFACE:${d}>")
    else()
      list(APPEND wrapped "${d}")
    endif()
  endforeach()
  set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${wrapped}")
endfunction()

set(FFRASTER_INSTALL_LIBS "")
foreach(part combiners raster scenes)
  if(TARGET ffraster_${part})
    ffraster_build_interface_includes(ffraster_${part})
    set_target_properties(ffraster_${part} PROPERTIES EXPORT_NAME ${part})
    list(APPEND FFRASTER_INSTALL_LIBS ffraster_${part})
  endif()
endforeach()
if(NOT FFRASTER_INSTALL_LIBS)
  return()
endif()
list(GET FFRASTER_INSTALL_LIBS -1 FFRASTER_TOP_LIB)

# ffraster::ffraster: every static library with its dependencies, the umbrella header's include
# directory, C++20, and -ffp-contract=off (the headers' inline float math rounds as written only
# without FMA contraction, as in the build). The same target is usable in the build tree.
find_package(glm CONFIG QUIET)
add_library(ffraster_cxx INTERFACE)
add_library(ffraster::ffraster ALIAS ffraster_cxx)
set_target_properties(ffraster_cxx PROPERTIES EXPORT_NAME ffraster)
target_link_libraries(ffraster_cxx INTERFACE ${FFRASTER_INSTALL_LIBS})
if(TARGET glm::glm)
  target_link_libraries(ffraster_cxx INTERFACE glm::glm)
endif()
target_include_directories(ffraster_cxx INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_features(ffraster_cxx INTERFACE cxx_std_20)
target_compile_options(ffraster_cxx INTERFACE -ffp-contract=off)

# The static libraries link ffraster_warnings privately, which still appears in their link
# interface ($<LINK_ONLY:...>, nothing is compiled with it): it is exported as
# ffraster::internal_warnings for that reason only.
set_target_properties(ffraster_warnings PROPERTIES EXPORT_NAME internal_warnings)

if(TARGET ffraster)
  install(TARGETS ffraster RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The OpenImageIO module, where scenes/oiio_module.cpp looks for it: not linked by anything, so
# in no export set.
if(TARGET ffraster_oiio)
  install(TARGETS ffraster_oiio LIBRARY DESTINATION ${FFRASTER_INSTALL_MODULEDIR})
endif()
install(TARGETS ${FFRASTER_INSTALL_LIBS} ffraster_cxx ffraster_warnings EXPORT ffraster-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ffraster ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ffraster-targets NAMESPACE ffraster:: FILE ffraster-targets.cmake
        DESTINATION ${FFRASTER_INSTALL_CMAKEDIR})

# Headers, folder structure kept: include/ffraster/combiners/state.h, .../raster/draw.h, ...
# Not installed: the ISA kernels' bodies (compiled into the libraries), the bundled parsers'
# internals and the private headers shared by the parts of one component.
foreach(part combiners raster scenes)
  if(NOT TARGET ffraster_${part})
    continue()
  endif()
  file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${part}/*.h)
  list(FILTER headers EXCLUDE REGEX "/(pipeline_kernels|span_kernels_impl|tinygltf|model_gltf_schema|image_io_internal|scene_loader|drawing|oiio_module)\\.h$")
  install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ffraster/${part})
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/include/ffraster/ffraster.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ffraster)

# libffraster-gl.so with its SONAME links, in its own export set: ffraster::gl needs none of the
# C++ dependencies, so a C project can ask for it alone (find_package(ffraster COMPONENTS gl)).
set(FFRASTER_HAVE_GL 0)
if(TARGET ffraster_gl)
  ffraster_build_interface_includes(ffraster_gl)
  set(FFRASTER_HAVE_GL 1)
  set_target_properties(ffraster_gl PROPERTIES EXPORT_NAME gl)
  install(TARGETS ffraster_gl EXPORT ffraster-gl-targets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT ffraster-gl-targets NAMESPACE ffraster:: FILE ffraster-gl-targets.cmake
          DESTINATION ${FFRASTER_INSTALL_CMAKEDIR})
endif()

# What the package config has to find again: the packages of the imported targets in the
# exported targets' link interfaces (Package::Target, by convention found as find_package(Package)),
# read off the targets themselves because the folders find their dependencies in their own scope
# (ZLIB, PNG, ... are not visible here). Their compile definitions go to ffraster.pc too.
set(FFRASTER_DEP_PACKAGES "")
set(FFRASTER_DEP_DEFINITIONS "")
foreach(t IN LISTS FFRASTER_INSTALL_LIBS ITEMS ffraster_cxx)
  get_target_property(libs ${t} INTERFACE_LINK_LIBRARIES)
  foreach(l IN LISTS libs)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" l "${l}")
    if(l MATCHES "^([A-Za-z0-9_]+)::" AND NOT CMAKE_MATCH_1 STREQUAL "ffraster")
      if(CMAKE_MATCH_1 STREQUAL "PkgConfig")
        message(WARNING "${t} links ${l}: the installed ffraster package does not find pkg-config modules again")
      else()
        list(APPEND FFRASTER_DEP_PACKAGES ${CMAKE_MATCH_1})
      endif()
    endif()
  endforeach()
  get_target_property(defs ${t} INTERFACE_COMPILE_DEFINITIONS)
  if(defs)
    list(APPEND FFRASTER_DEP_DEFINITIONS ${defs})
  endif()
endforeach()
list(REMOVE_DUPLICATES FFRASTER_DEP_PACKAGES)
list(REMOVE_DUPLICATES FFRASTER_DEP_DEFINITIONS)
set(FFRASTER_FIND_DEPENDENCIES "")
foreach(pkg IN LISTS FFRASTER_DEP_PACKAGES)
  if(pkg STREQUAL "glm")
    string(APPEND FFRASTER_FIND_DEPENDENCIES "  find_dependency(glm CONFIG)\n")
  else()
    string(APPEND FFRASTER_FIND_DEPENDENCIES "  find_dependency(${pkg})\n")
  endif()
endforeach()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ffraster-config.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/ffraster-config.cmake
                              INSTALL_DESTINATION ${FFRASTER_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/ffraster-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/ffraster-config.cmake ${PROJECT_BINARY_DIR}/cmake/ffraster-config-version.cmake
        DESTINATION ${FFRASTER_INSTALL_CMAKEDIR})

# pkg-config: prefix=${pcfiledir}/<back to the prefix>, so the files hold no absolute path.
if(IS_ABSOLUTE "${FFRASTER_INSTALL_PKGCONFIGDIR}")
  set(FFRASTER_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  set(FFRASTER_PC_PREFIX "\${pcfiledir}")
  string(REPLACE "/" ";" pc_parts "${FFRASTER_INSTALL_PKGCONFIGDIR}")
  foreach(p IN LISTS pc_parts)
    if(p)
      string(APPEND FFRASTER_PC_PREFIX "/..")
    endif()
  endforeach()
endif()
foreach(dir LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${dir}}")
    set(FFRASTER_PC_${dir} "${CMAKE_INSTALL_${dir}}")
  else()
    set(FFRASTER_PC_${dir} "\${prefix}/${CMAKE_INSTALL_${dir}}")
  endif()
endforeach()
# ffraster.pc: the static libraries need their dependencies at link time, so they are in
# Requires and Libs (not the .private fields, which plain `pkg-config --libs` leaves out).
set(FFRASTER_PC_REQUIRES "")
set(FFRASTER_PC_LIBS "")
set(FFRASTER_PC_CFLAGS "-ffp-contract=off")
foreach(def IN LISTS FFRASTER_DEP_DEFINITIONS)
  string(APPEND FFRASTER_PC_CFLAGS " -D${def}")
endforeach()
# The packages' pkg-config names; OpenMP is a flag, CLI11 is header-only and used inside only.
set(FFRASTER_PC_NAME_ZLIB zlib)
set(FFRASTER_PC_NAME_PNG libpng)
set(FFRASTER_PC_NAME_OpenMP "")
set(FFRASTER_PC_NAME_CLI11 "")
foreach(pkg IN LISTS FFRASTER_DEP_PACKAGES)
  if(DEFINED FFRASTER_PC_NAME_${pkg})
    list(APPEND FFRASTER_PC_REQUIRES ${FFRASTER_PC_NAME_${pkg}})
  else()
    list(APPEND FFRASTER_PC_REQUIRES ${pkg})
  endif()
endforeach()
foreach(lib IN LISTS FFRASTER_INSTALL_LIBS)
  list(PREPEND FFRASTER_PC_LIBS "-l${lib}")  # scenes before raster before combiners
endforeach()
if(OpenMP_CXX_FOUND)
  list(APPEND FFRASTER_PC_LIBS ${OpenMP_CXX_FLAGS})
endif()
foreach(lib IN LISTS CMAKE_DL_LIBS)
  list(APPEND FFRASTER_PC_LIBS -l${lib})  # dlopen() of the OpenImageIO module
endforeach()
list(JOIN FFRASTER_PC_REQUIRES " " FFRASTER_PC_REQUIRES)
list(JOIN FFRASTER_PC_LIBS " " FFRASTER_PC_LIBS)
configure_file(${PROJECT_SOURCE_DIR}/cmake/ffraster.pc.in ${PROJECT_BINARY_DIR}/cmake/ffraster.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/ffraster.pc DESTINATION ${FFRASTER_INSTALL_PKGCONFIGDIR})
if(FFRASTER_HAVE_GL)
  # The GL and OSMesa headers are the system's (the entry points are generated from them).
  set(FFRASTER_PC_GL_CFLAGS "")
  if(NOT FFRASTER_GL_INCLUDE IN_LIST CMAKE_C_IMPLICIT_INCLUDE_DIRECTORIES)
    set(FFRASTER_PC_GL_CFLAGS "-I${FFRASTER_GL_INCLUDE}")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/ffraster-gl.pc.in ${PROJECT_BINARY_DIR}/cmake/ffraster-gl.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/cmake/ffraster-gl.pc DESTINATION ${FFRASTER_INSTALL_PKGCONFIGDIR})
endif()
