#!/usr/bin/env bash
# tests/install_test.sh BUILD_DIR SOURCE_DIR — `cmake --install` into a temporary prefix, check the
# layout (and that the installed program reads a JPEG through the installed OpenImageIO module),
# then build and run two consumers against the prefix, each two ways:
#   tests/install/cxx (C++: ffr::Framebuffer, a DrawState, draw(), a scene through scenes/)
#   tests/install/gl  (C: OSMesaCreateContextExt, a triangle, glReadPixels)
# with find_package (CMake, -DCMAKE_PREFIX_PATH) and with pkg-config. Registered in
# tests/CMakeLists.txt as the CTest test `install_test`. Uses the build's compilers. Keeps the
# prefix and the consumers' builds in BUILD_DIR/install_test/ for a look after a failure.
set -euo pipefail

if (($# != 2)); then
  echo "usage: $0 BUILD_DIR SOURCE_DIR" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
work=$build/install_test
prefix=$work/prefix
rm -rf "$work"
mkdir -p "$work"

started=$(date +%s%N)
step() { echo "install_test: $1 ($(( ($(date +%s%N) - started) / 1000000 )) ms)"; }
fail() { echo "install_test: FAILED: $*" >&2; exit 1; }

cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
cxx=$(cache_value CMAKE_CXX_COMPILER)
cc=$(cache_value CMAKE_C_COMPILER)
[[ -x $cxx && -x $cc ]] || fail "no C/C++ compiler in $build/CMakeCache.txt"
command -v pkg-config > /dev/null || fail "pkg-config is not installed (.ci/deps installs it)"

# --- install -----------------------------------------------------------------------------------
cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
step "cmake --install: $(grep -c '^-- Installing' "$work/install.log") files into $prefix"

# --- the layout ----------------------------------------------------------------------------------
pcdir=$(dirname "$(find "$prefix" -name ffraster.pc -path '*/pkgconfig/*' | head -n 1)")
[[ -f $pcdir/ffraster.pc ]] || fail "no pkgconfig/ffraster.pc under $prefix"
libdir=$(dirname "$pcdir")
inc=$prefix/include/ffraster
for f in "$prefix/bin/ffraster" "$libdir/ffraster/libffraster-oiio.so" "$libdir/libffraster_combiners.a" "$libdir/libffraster_raster.a" \
         "$libdir/libffraster_scenes.a" "$inc/ffraster.h" "$inc/combiners/state.h" "$inc/raster/draw.h" \
         "$inc/scenes/scene.h" "$libdir/cmake/ffraster/ffraster-config.cmake" \
         "$libdir/cmake/ffraster/ffraster-config-version.cmake" "$libdir/cmake/ffraster/ffraster-targets.cmake"; do
  [[ -e $f ]] || fail "missing $f"
done
have_gl=0
if [[ -e $libdir/libffraster-gl.so ]]; then
  have_gl=1
  [[ -f $pcdir/ffraster-gl.pc && -f $libdir/cmake/ffraster/ffraster-gl-targets.cmake ]] || fail "ffraster-gl.pc or ffraster-gl-targets.cmake missing"
  soname=$(readelf -d "$libdir/libffraster-gl.so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
  [[ -n $soname && -L $libdir/libffraster-gl.so && -L $libdir/$soname && -f $(readlink -f "$libdir/$soname") ]] ||
    fail "libffraster-gl.so -> $soname -> the library: links missing"
  [[ $(readlink "$libdir/libffraster-gl.so") == "$soname" ]] || fail "libffraster-gl.so does not point at $soname"
  # Only gl* and OSMesa* leave the library (gl/exports.map).
  if nm -D --defined-only "$libdir/libffraster-gl.so" | awk '{print $3}' | grep -v -E '^(gl|OSMesa)' | grep -q .; then
    fail "libffraster-gl.so exports more than gl* and OSMesa*"
  fi
fi
# Every quoted include inside an installed header resolves inside include/ffraster.
while IFS= read -r line; do
  file=${line%%:*}
  [[ ${line#*:} =~ \#include\ \"([^\"]+)\" ]] || continue
  name=${BASH_REMATCH[1]}
  [[ -f $inc/$name || -f ${file%/*}/$name ]] || fail "${file#"$prefix"/} includes \"$name\", which is not installed"
done < <(grep -rH '^#include "' "$inc")
# Relocatable: no installed text file names the build or the source tree.
if grep -rlI -e "$build" -e "$source" "$libdir/cmake" "$pcdir" 2> /dev/null | grep -q .; then
  fail "installed package files name the build or source tree: $(grep -rlI -e "$build" -e "$source" "$libdir/cmake" "$pcdir" | tr '\n' ' ')"
fi
"$prefix/bin/ffraster" render -o "$work/ffraster.png" --size 32x32 > "$work/ffraster.log" 2>&1 ||
  { cat "$work/ffraster.log"; fail "the installed bin/ffraster does not render"; }
[[ -s $work/ffraster.png ]] || fail "bin/ffraster wrote no image"
# OpenImageIO only through the installed module, found from bin/ (not the build tree's).
if readelf -d "$prefix/bin/ffraster" | grep -q 'NEEDED.*libOpenImageIO'; then fail "bin/ffraster links OpenImageIO"; fi
tail -c +2 "$source/tests/fuzz/corpus/texture/d3_jpg" > "$work/t.jpg"  # the seed without its selector byte
LD_DEBUG=files "$prefix/bin/ffraster" normalmap "$work/t.jpg" -o "$work/normals.png" > "$work/ffraster-jpg.log" 2>&1 ||
  { cat "$work/ffraster-jpg.log"; fail "the installed bin/ffraster does not read a JPEG"; }
grep -q "file=$libdir/ffraster/libffraster-oiio.so .*generating link map" "$work/ffraster-jpg.log" ||
  fail "bin/ffraster did not load $libdir/ffraster/libffraster-oiio.so: $(grep 'libffraster-oiio' "$work/ffraster-jpg.log")"
step "layout checked, installed bin/ffraster renders and reads a JPEG through the installed module"

# Runs a consumer and checks what it printed; a GL consumer must have loaded the installed
# libffraster-gl, not a system libOSMesa or libGL.
run_consumer() {
  local exe=$1 expect=$2 out
  out=$("$exe") || fail "$exe: $out"
  [[ $out == *"$expect"* ]] || fail "$exe printed: $out"
  if [[ $(basename "$exe") == gl_consumer ]]; then
    local loaded
    loaded=$(ldd "$exe" | sed -n 's/^[[:space:]]*libffraster-gl\.so[^ ]* => \([^ ]*\) .*/\1/p')
    [[ -n $loaded && $(readlink -f "$loaded") == $(readlink -f "$libdir/libffraster-gl.so") ]] ||
      fail "$exe does not load $libdir/libffraster-gl.so: $(ldd "$exe")"
    if ldd "$exe" | grep -q -E 'libOSMesa|libGL\.'; then fail "$exe also loads libOSMesa or libGL"; fi
  fi
}

# --- CMake: find_package(ffraster) -------------------------------------------------------------
cmake_consumer() {
  local name=$1 lang_flags=$2
  # shellcheck disable=SC2086
  if ! { cmake -S "$source/tests/install/$name" -B "$work/cmake-$name" -DCMAKE_PREFIX_PATH="$prefix" \
           -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF $lang_flags > "$work/cmake-$name.log" 2>&1 &&
         cmake --build "$work/cmake-$name" >> "$work/cmake-$name.log" 2>&1; }; then
    cat "$work/cmake-$name.log"
    fail "the CMake consumer tests/install/$name does not build"
  fi
}
cmake_consumer cxx "-DCMAKE_CXX_COMPILER=$cxx"
run_consumer "$work/cmake-cxx/cxx_consumer" "ffraster C++ consumer: ok"
step "find_package(ffraster COMPONENTS cxx): the C++ consumer builds and runs"
if ((have_gl)); then
  cmake_consumer gl "-DCMAKE_C_COMPILER=$cc"
  run_consumer "$work/cmake-gl/gl_consumer" "ffraster GL consumer: ok"
  step "find_package(ffraster COMPONENTS gl): the C GL consumer builds and runs"
fi

# --- pkg-config ------------------------------------------------------------------------------
export PKG_CONFIG_PATH=$pcdir${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
mkdir -p "$work/pkg-config"
# shellcheck disable=SC2046
"$cxx" -std=c++20 "$source/tests/install/cxx/main.cpp" -o "$work/pkg-config/cxx_consumer" \
  $(pkg-config --cflags --libs ffraster) > "$work/pkg-config/cxx.log" 2>&1 ||
  { cat "$work/pkg-config/cxx.log"; fail "c++ -std=c++20 main.cpp \$(pkg-config --cflags --libs ffraster)"; }
run_consumer "$work/pkg-config/cxx_consumer" "ffraster C++ consumer: ok"
step "pkg-config ffraster: the C++ consumer builds and runs"
if ((have_gl)); then
  # shellcheck disable=SC2046
  "$cc" "$source/tests/install/gl/main.c" -o "$work/pkg-config/gl_consumer" \
    $(pkg-config --cflags --libs ffraster-gl) -Wl,-rpath,"$(pkg-config --variable=libdir ffraster-gl)" \
    > "$work/pkg-config/gl.log" 2>&1 ||
    { cat "$work/pkg-config/gl.log"; fail "cc main.c \$(pkg-config --cflags --libs ffraster-gl)"; }
  run_consumer "$work/pkg-config/gl_consumer" "ffraster GL consumer: ok"
  step "pkg-config ffraster-gl: the C GL consumer builds and runs"
else
  echo "install_test: libffraster-gl is not built here (gl/CMakeLists.txt): the GL consumers are skipped"
fi
step "passed"
