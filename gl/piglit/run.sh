#!/usr/bin/env bash
# gl/piglit/run.sh — builds piglit's fixed-function tests against ffraster's stand-in of piglit's
# framework (gl/piglit/piglit_standin.{h,c}) and runs them (gl/piglit/README.md).
#
#   gl/piglit/run.sh PIGLIT_DIR BUILD_DIR [ffraster|mesa|both] [TEST...]
#
# PIGLIT_DIR: a piglit source tree (only its tests/ is read). BUILD_DIR: ffraster's build
# directory, holding gl/libffraster-gl.so (cmake --build BUILD_DIR --target ffraster_gl).
# ffraster (the default) links each test with libffraster-gl; mesa with the system's libOSMesa, as
# the reference; both does each, one executable per library (never both in one). TEST... limits
# the run to the named tests. Executables and logs go to BUILD_DIR/piglit/<library>/.
# Prints one line per test and a summary; exits 1 if a test fails against ffraster (or against
# Mesa when only Mesa runs), 2 on bad usage.
set -u -o pipefail

if [ $# -lt 2 ]; then
  sed -n '4,13p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
PIGLIT_DIR=$(cd "$1" && pwd) || exit 2
BUILD_DIR=$(cd "$2" && pwd) || exit 2
WHICH=${3:-ffraster}
shift $(( $# >= 3 ? 3 : 2 ))
case $WHICH in ffraster) LIBS=(ffraster) ;; mesa) LIBS=(mesa) ;; both) LIBS=(ffraster mesa) ;;
  *) echo "run.sh: unknown library '$WHICH' (ffraster, mesa or both)" >&2; exit 2 ;; esac
HERE=$(cd "$(dirname "$0")" && pwd)
CC=${CC:-cc}
TIMEOUT=${PIGLIT_TIMEOUT:-900}
# One thread each by default: the machine is shared, and it keeps runs comparable.
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} LP_NUM_THREADS=${LP_NUM_THREADS:-1}

# name | source under tests/ | arguments (piglit's tests/opengl.py names and arguments; -auto is
# added unless the arguments say -noauto, for a test that probes only when not automatic)
TESTS=(
  "texunits|general/texunits.c|"
  "tex-skipped-unit|texturing/tex-skipped-unit.c|"
  "tex-border-1|texturing/tex-border-1.c|"
  "gl-1.3-texture-env|spec/gl-1.3/texture-env.c|"
  "ext_texture_env_combine-combine|spec/ext_texture_env_combine/combine.c|"
  "crossbar|texturing/crossbar.c|"
  "crossbar-probed|texturing/crossbar.c|-noauto"
  "gl-1.0-blend-func|spec/gl-1.0/blend.c|"
  "blendminmax|general/blendminmax.c|"
  "blendsquare|general/blendsquare.c|"
  "fog-modes|general/fog-modes.c|"
  "ext_fog_coord-modes|spec/ext_fog_coord/modes.c|"
  "depthfunc|general/depthfunc.c|"
  "gl-1.0-no-op-paths|spec/gl-1.0/no-op-paths.c|"
  "linestipple|general/linestipple.c|"
  "lineloop|general/lineloop.c|"
  "line-flat-clip-color|general/line-flat-clip-color.c|"
  "line-aa-width|general/line-aa-width.c|"
  "gl-1.0-polygon-line-aa|spec/gl-1.0/polygon-line-aa.c|"
  "polygon-mode|general/polygon-mode.c|"
  "polygon-mode-offset|general/polygon-mode-offset.c|"
  "polygon-offset|general/polygon-offset.c|"
  "point-line-no-cull|general/point-line-no-cull.c|"
  "provoking-vertex|general/provoking-vertex.c|"
  "stencil-wrap|general/stencil-wrap.c|"
  "user-clip|general/user-clip.c|"
  "dlist-clear|general/dlist-clear.c|"
  "dlist-color-material|general/dlist-color-material.c|"
  "dlist-fdo3129-01|general/dlist-fdo3129-01.c|"
  "dlist-fdo3129-02|general/dlist-fdo3129-02.c|"
  "dlist-fdo31590|general/dlist-fdo31590.c|"
  "gl-1.0-dlist-beginend|spec/gl-1.0/dlist-beginend.c|"
  "gl-1.0-dlist-materials|spec/gl-1.0/dlist-materials.c|"
  "gl-1.0-dlist-shademodel|spec/gl-1.0/dlist-shademodel.c|"
  "gl-1.0-long-dlist|spec/gl-1.0/long-dlist.c|"
  "lineloop-dlist|general/lineloop.c|-dlist"
  "gl-1.4-dlist-multidrawarrays|spec/gl-1.4/dlist-multidrawarrays.c|"
  "gl-1.1-read-pixels-after-display-list|spec/gl-1.1/read-pixels-after-display-list.c|"
  "gl-1.0-dlist-bitmap|spec/gl-1.0/dlist-bitmap.c|"
  "gl-1.0-drawpixels-depth-test|spec/gl-1.0/drawpixels-depth-test.c|"
  "gl-1.0-drawpixels-stencil-test|spec/gl-1.0/drawpixels-stencil-test.c|"
  "gl-1.0-scissor-copypixels|spec/gl-1.0/scissor-copypixels.c|"
  "copypixels-draw-sync|general/copypixels-draw-sync.c|"
  "copypixels-sync|general/copypixels-sync.c|"
  "draw-copypixels-sync|general/draw-copypixels-sync.c|"
  "draw-pixel-with-texture|general/draw-pixel-with-texture.c|"
  "drawpix-z|general/drawpix-z.c|"
  "gl-1.1-xor-copypixels|spec/gl-1.1/xor-copypixels.c|"
  "gl-1.0-rendermode-feedback|spec/gl-1.0/rendermode-feedback.c|"
  "select-gl11|general/select.c|gl11"
  "select-depth|general/select.c|depth"
  "select-stencil|general/select.c|stencil"
  "select-alpha|general/select.c|alpha"
  "select-scissor|general/select.c|scissor"
  "texwrap-1D|texturing/texwrap.c|1D GL_RGBA8"
  "texwrap-1D-bordercolor|texturing/texwrap.c|1D GL_RGBA8 bordercolor"
  "texwrap-1D-proj|texturing/texwrap.c|1D GL_RGBA8 proj"
  "texwrap-2D|texturing/texwrap.c|2D GL_RGBA8"
  "texwrap-2D-bordercolor|texturing/texwrap.c|2D GL_RGBA8 bordercolor"
  "texwrap-2D-proj|texturing/texwrap.c|2D GL_RGBA8 proj"
  "texwrap-2D-proj-bordercolor|texturing/texwrap.c|2D GL_RGBA8 proj bordercolor"
  "texwrap-3D|texturing/texwrap.c|3D GL_RGBA8"
  "texwrap-3D-bordercolor|texturing/texwrap.c|3D GL_RGBA8 bordercolor"
  "texwrap-3D-proj|texturing/texwrap.c|3D GL_RGBA8 proj"
  "gl-1.0-spot-light|spec/gl-1.0/spot-light.c|"
  "infinite-spot-light|general/infinite-spot-light.c|"
  "two-sided-lighting|general/two-sided-lighting.c|"
  "two-sided-lighting-separate-specular|general/two-sided-lighting-separate-specular.c|"
  "gl-1.0-texgen|spec/gl-1.0/texgen.c|"
  "texgen|general/texgen.c|"
  "gl-1.1-color-material-array|spec/gl-1.1/color-material-array.c|"
  "gl-1.1-color-material-unused-normal-array|spec/gl-1.1/color-material-unused-normal-array.c|"
  "draw-arrays-colormaterial|general/draw-arrays-colormaterial.c|"
  "gl-1.0-scissor-clear|spec/gl-1.0/scissor-clear.c|"
  "gl-1.0-scissor-depth-clear|spec/gl-1.0/scissor-depth-clear.c|"
  "gl-1.0-scissor-depth-clear-negative-xy|spec/gl-1.0/scissor-depth-clear-negative-xy.c|"
  "gl-1.0-scissor-many|spec/gl-1.0/scissor-many.c|"
  "gl-1.0-scissor-offscreen|spec/gl-1.0/scissor-offscreen.c|"
  "gl-1.0-scissor-polygon|spec/gl-1.0/scissor-polygon.c|"
  "gl-1.0-scissor-stencil-clear|spec/gl-1.0/scissor-stencil-clear.c|"
  "gl-1.0-push-no-attribs|spec/gl-1.0/push-no-attribs.c|"
  "push-pop-texture-state|general/push-pop-texture-state.c|"
  "gl-1.0-user-clip-all-planes|spec/gl-1.0/user-clip-all-planes.c|"
  "gl-1.0-edgeflag|spec/gl-1.0/edgeflag.c|"
  "gl-1.0-edgeflag-const|spec/gl-1.0/edgeflag-const.c|"
  "gl-1.0-edgeflag-quads|spec/gl-1.0/edgeflag-quads.c|"
  "gl-1.0-long-line-loop|spec/gl-1.0/long-line-loop.c|"
  "clipflat|general/clipflat.c|"
  "degenerate-prims|general/degenerate-prims.c|"
  "longprim|general/longprim.c|"
  "gl-1.0-rastercolor|spec/gl-1.0/rastercolor.c|"
  "gl-1.0-ortho-pos|spec/gl-1.0/orthpos.c|"
  "gl-1.0-readpixsanity|spec/gl-1.0/readpix.c|"
  "gl-1.0-empty-begin-end-clause|spec/gl-1.0/empty-begin-end-clause.c|"
  "gl-1.0-textured-triangle|spec/gl-1.0/textured-triangle.c|"
  "gl-1.1-draw-arrays-start|spec/gl-1.1/draw-arrays-start.c|"
  "gl-1.1-set-vertex-color-after-draw|spec/gl-1.1/set-vertex-color-after-draw.c|"
  "array-stride|general/array-stride.c|"
  "clear-accum|general/clear-accum.c|"
  "depthrange-clear|general/depthrange-clear.c|"
  "fragment-center|general/fragment-center.c|"
  "geterror-invalid-enum|general/geterror-invalid-enum.c|"
  "geterror-inside-begin|general/geterror-inside-begin.c|"
  "quad-invariance|general/quad-invariance.c|"
  "stencil-drawpixels|general/stencil-drawpixels.c|"
  "varray-disabled|general/varray-disabled.c|"
)

for lib in "${LIBS[@]}"; do
  if [ "$lib" = ffraster ] && [ ! -e "$BUILD_DIR/gl/libffraster-gl.so" ]; then
    echo "run.sh: $BUILD_DIR/gl/libffraster-gl.so is missing (build the ffraster_gl target)" >&2
    exit 2
  fi
  out=$BUILD_DIR/piglit/$lib
  mkdir -p "$out"
  # The stand-in once per library (it calls OSMesa*, resolved by the library it is linked with).
  "$CC" -std=gnu11 -O1 -g -Wall -Wextra -Werror -c "$HERE/piglit_standin.c" -o "$out/piglit_standin.o" || exit 1
done

declare -A RESULT
selected() {
  [ ${#SELECT[@]} -eq 0 ] && return 0
  for s in "${SELECT[@]}"; do [ "$s" = "$1" ] && return 0; done
  return 1
}
SELECT=("$@")
for s in "${SELECT[@]}"; do
  # grep without -q reads all of its input: -q stops at the first match, and printf's SIGPIPE
  # would then fail the pipeline under pipefail.
  printf '%s\n' "${TESTS[@]}" | grep "^$s|" > /dev/null || { echo "run.sh: no test named '$s'" >&2; exit 2; }
done

for entry in "${TESTS[@]}"; do
  IFS='|' read -r name src args <<<"$entry"
  selected "$name" || continue
  for lib in "${LIBS[@]}"; do
    out=$BUILD_DIR/piglit/$lib
    case $lib in
      ffraster) LINK=(-L"$BUILD_DIR/gl" -lffraster-gl "-Wl,-rpath,$BUILD_DIR/gl") ;;
      mesa) LINK=(-lOSMesa) ;;
    esac
    log=$out/$name.log
    # piglit's own sources, unchanged; a piglit call the stand-in lacks is an implicit
    # declaration, which is an error here (piglit's other warnings only go to the log).
    # _GNU_SOURCE as piglit builds its tests (some call asprintf).
    if ! "$CC" -std=gnu11 -D_GNU_SOURCE -O1 -g -Werror=implicit-function-declaration -Werror=implicit-int \
         -I"$HERE/include" \
         "$PIGLIT_DIR/tests/$src" "$out/piglit_standin.o" "${LINK[@]}" -lm -o "$out/$name" >"$log" 2>&1; then
      RESULT[$name,$lib]=build-error
      continue
    fi
    if [ "$args" = -noauto ]; then args=; else args="$args -auto"; fi
    # shellcheck disable=SC2086
    (cd "$out" && timeout "$TIMEOUT" "./$name" $args) >>"$log" 2>&1
    rc=$?
    r=$(sed -n 's/^PIGLIT: {"result": "\([a-z]*\)" }$/\1/p' "$log" | tail -1)
    if [ -z "$r" ]; then
      if [ $rc -eq 124 ]; then r=timeout; else r="crash($rc)"; fi
    elif [ "$r" != fail ] && [ $rc -ne 0 ]; then
      r="crash($rc)"  # reported, then died on the way out
    fi
    RESULT[$name,$lib]=$r
  done
  line=$(printf '%-34s' "$name")
  for lib in "${LIBS[@]}"; do line+=$(printf ' %-9s %-12s' "$lib:" "${RESULT[$name,$lib]}"); done
  echo "$line"
done

status=0
for lib in "${LIBS[@]}"; do
  declare -A count=()
  for entry in "${TESTS[@]}"; do
    IFS='|' read -r name _ _ <<<"$entry"
    selected "$name" || continue
    r=${RESULT[$name,$lib]}
    count[$r]=$(( ${count[$r]:-0} + 1 ))
    case $r in pass|skip|warn) ;; *) if [ "$lib" = ffraster ] || [ "${#LIBS[@]}" -eq 1 ]; then status=1; fi ;; esac
  done
  summary="$lib:"
  for r in $(printf '%s\n' "${!count[@]}" | sort); do summary+=" ${count[$r]} $r,"; done
  echo "${summary%,}  (logs: $BUILD_DIR/piglit/$lib/)"
  unset count
done
exit $status
