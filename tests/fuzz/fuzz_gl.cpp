// tests/fuzz/fuzz_gl.cpp — libFuzzer target for libffraster-gl's entry points: the input is a
// program, one opcode byte then its operands per call, run on a fresh small OSMesa context
// (format, depth and stencil bits from the first byte; 1..16 × 1..16 pixels). Enums come from
// tables of valid tokens with invalid ones mixed in, sizes from small sets that include
// negative and oversized values, floats are raw input bits (NaN, ∞, 1e38). glBegin/glEnd
// sequences, immediate-mode attributes, textures (every external format and type, cube faces,
// 3D textures, mipmaps, copies), client arrays and buffer objects (draws, glArrayElement, mapping),
// glReadPixels/glGetTexImage under any pack state, matrix and attribute stacks, glGet*.
// The contract: no crash, no sanitizer report, no hang, and glGetError only ever returns GL's
// error codes. The harness only hands the library memory it owns: every pointer is into `arena`
// (client data) or `out` (results), and sizes and pixel-store values are bounded so that GL's
// own addressing stays inside them; a draw that would read a client array beyond `arena` (the
// program's fault in GL, e.g. a pointer left from a deleted buffer object) is skipped.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

constexpr int kMaxSide = 16;                 // the colour buffer's width and height
constexpr int kMaxRowLength = 32;            // OSMESA_ROW_LENGTH values stay <= this
constexpr std::size_t kArena = 1 << 15;      // client memory handed to GL
constexpr std::size_t kMaxArrayIndex = 63;   // the largest array element a draw may name

alignas(16) std::uint8_t arena[kArena];
alignas(16) std::uint8_t out[1 << 15];
alignas(16) std::uint8_t color_buffer[kMaxRowLength * kMaxSide * 4];

// Whether GL's addressing of a w × h × d image of at most 16-byte pixels under the pixel store
// (UNPACK_* or PACK_*, as queried now) stays within `limit` bytes: a bound from above, with
// GL 1.5 §3.8.1's image stride (IMAGE_HEIGHT or h rows) and skipped images. An unread image
// (a size <= 0) always fits.
bool volume_fits(bool pack, GLsizei w, GLsizei h, GLsizei d, std::size_t limit) {
  if (w <= 0 || h <= 0 || d <= 0) return true;
  GLint v[5] = {32, 32, 32, 32, 32};  // if a query fails (inside glBegin), the largest values
  const GLenum names[2][5] = {{GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES},
                              {GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES}};
  for (int i = 0; i < 5; ++i) glGetIntegerv(names[pack ? 1 : 0][i], &v[i]);
  auto at_least = [](GLint a, GLsizei b) { return static_cast<std::size_t>(a > b ? a : b); };
  const std::size_t row = at_least(v[0], w) * 16 + 8, image = at_least(v[3], h) * row;
  const std::size_t bytes = (static_cast<std::size_t>(v[4]) + static_cast<std::size_t>(d)) * image +
                            (static_cast<std::size_t>(v[1]) + static_cast<std::size_t>(h)) * row + (static_cast<std::size_t>(v[2]) + static_cast<std::size_t>(w)) * 16;
  return bytes <= limit;
}

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_gl: %s\n", what);
  std::abort();
}

struct Reader {
  const std::uint8_t* p;
  std::size_t n;
  bool empty() const { return n == 0; }
  std::uint8_t byte() {
    if (!n) return 0;
    --n;
    return *p++;
  }
  std::uint16_t u16() { return static_cast<std::uint16_t>(byte() | byte() << 8); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(u16()) | static_cast<std::uint32_t>(u16()) << 16; }
  // Raw bits half the time (NaN, infinities, huge values); a small exact value otherwise.
  float f() {
    const std::uint8_t b = byte();
    if (b & 1) {
      const std::uint32_t bits = u32();
      float v;
      std::memcpy(&v, &bits, 4);
      return v;
    }
    return static_cast<float>(static_cast<int>(b >> 1) - 64) / 16.0f;
  }
  // A float the library may convert to an enum or an int: finite, 0 <= v < 16 (see the note
  // on glTexEnvf/glTexParameterf/glFogf in LLVMFuzzerTestOneInput).
  float uf() { return static_cast<float>(byte()) / 16.0f; }
  template <class T, std::size_t N>
  T pick(const T (&table)[N]) {
    return table[byte() % N];
  }
};

// ---- token tables: valid values with invalid ones among them -------------------------------------

constexpr GLenum kBad = 0x1234;
const GLenum kModes[] = {GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                         GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_QUADS, kBad, 0x000A};
const GLenum kCaps[] = {GL_ALPHA_TEST, GL_BLEND, GL_CULL_FACE, GL_DEPTH_TEST, GL_FOG, GL_SCISSOR_TEST, GL_COLOR_SUM, GL_DITHER,
                        GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_2D, GL_STENCIL_TEST, GL_LIGHTING, GL_NORMALIZE,
                        GL_POLYGON_OFFSET_FILL, GL_MULTISAMPLE, GL_TEXTURE_1D, GL_TEXTURE_3D, GL_POINT_SMOOTH, GL_LINE_SMOOTH,
                        GL_POLYGON_SMOOTH, kBad};
const GLenum kClientCaps[] = {GL_VERTEX_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_SECONDARY_COLOR_ARRAY, GL_FOG_COORD_ARRAY,
                              GL_NORMAL_ARRAY, GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY, GL_VERTEX_ARRAY, kBad};
const GLenum kFactors[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
                           GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR,
                           GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE, kBad};
const GLenum kEquations[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX, GL_ADD};
const GLenum kCompare[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS, GL_ADD};
const GLenum kEnvPnames[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB,
                             GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA, GL_OPERAND0_RGB, GL_OPERAND1_RGB,
                             GL_OPERAND2_RGB, GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA, GL_RGB_SCALE,
                             GL_ALPHA_SCALE, GL_TEXTURE_ENV_COLOR, kBad};
const GLint kEnvValues[] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE, GL_ADD_SIGNED, GL_INTERPOLATE,
                            GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA, GL_DOT3_RGB_EXT, GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR,
                            GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE1, GL_TEXTURE7, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
                            GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, 1, 2, 3, 4, 0, static_cast<GLint>(kBad)};
const GLenum kTexTargets[] = {GL_TEXTURE_2D, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_1D, kBad};
const GLenum kImageTargets[] = {GL_TEXTURE_2D, GL_TEXTURE_2D, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP_POSITIVE_X,
                                GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_CUBE_MAP_POSITIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
                                GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, GL_PROXY_TEXTURE_2D,
                                GL_PROXY_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP, kBad};
const GLenum kTexPnames[] = {GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R,
                             GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_MIN_LOD, GL_TEXTURE_MAX_LOD, GL_TEXTURE_BASE_LEVEL,
                             GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_LOD_BIAS, GL_GENERATE_MIPMAP, GL_TEXTURE_PRIORITY,
                             GL_TEXTURE_COMPARE_MODE, GL_TEXTURE_COMPARE_FUNC, GL_DEPTH_TEXTURE_MODE, kBad};
const GLint kTexValues[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                            GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER,
                            GL_MIRRORED_REPEAT, 0, 1, 2, 3, 15, 1000, GL_COMPARE_R_TO_TEXTURE, GL_LEQUAL, GL_GEQUAL, GL_LESS,
                            GL_GREATER, GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS, GL_NEVER, GL_LUMINANCE, GL_INTENSITY, GL_ALPHA,
                            static_cast<GLint>(kBad)};  // no negative: see the loop
const GLint kInternalFormats[] = {GL_RGBA, GL_RGB, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGBA8, GL_RGB5,
                                  GL_LUMINANCE8_ALPHA8, GL_COMPRESSED_RGBA, 1, 2, 3, 4, 5, 0, GL_DEPTH_COMPONENT,
                                  GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32, static_cast<GLint>(kBad)};
const GLenum kFormats[] = {GL_RGBA, GL_BGRA, GL_RGB, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE,
                           GL_LUMINANCE_ALPHA, GL_RGBA, GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_COLOR_INDEX, GL_ABGR_EXT, kBad};
const GLenum kTypes[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT, GL_UNSIGNED_BYTE,
                         GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
                         GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
                         GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV,
                         GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV, GL_BITMAP, GL_DOUBLE, kBad};
// Image sizes: small valid ones, 0, negative, past GL_MAX_TEXTURE_SIZE (never with data).
const GLsizei kSizes[] = {1, 2, 3, 4, 8, 16, 17, 1, 2, 4, 0, -1};
const GLenum kStorePnames[] = {GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
                               GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
                               GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_SWAP_BYTES,
                               GL_PACK_LSB_FIRST, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES, kBad};
// Pixel-store values: every one keeps GL's addressing of a 17 × 17 image of 16-byte pixels
// well inside 16 KiB (rows <= 32 pixels, <= 8 skipped rows and pixels).
const GLint kStoreValues[] = {0, 1, 2, 3, 4, 5, 7, 8, 16, 32, -1, -8};
// 3D textures: image targets with a 2D and an invalid one mixed in, depths with 0 and -1.
const GLenum kImageTargets3D[] = {GL_TEXTURE_3D, GL_TEXTURE_3D, GL_TEXTURE_3D, GL_PROXY_TEXTURE_3D, GL_TEXTURE_2D, kBad};
const GLsizei kDepths[] = {1, 2, 3, 4, 5, 1, 2, 0, -1};
const GLenum kArrayTypes[] = {GL_FLOAT, GL_SHORT, GL_INT, GL_DOUBLE, GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, kBad};
const GLenum kIndexTypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_FLOAT};
const GLenum kBufferTargets[] = {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_ARRAY_BUFFER, kBad};
const GLenum kUsages[] = {GL_STATIC_DRAW, GL_DYNAMIC_DRAW, GL_STREAM_READ, GL_STATIC_COPY, GL_READ_ONLY};
const GLenum kAccess[] = {GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE, GL_STATIC_DRAW};
const GLenum kBufferPnames[] = {GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED, kBad};
const GLenum kInterleaved[] = {GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F,
                               GL_T4F_V4F, GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F,
                               GL_T4F_C4F_N3F_V4F, kBad};
const GLenum kMatrixModes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, kBad};
const GLenum kLights[] = {GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT7, GL_LIGHT0 + 8, kBad};
const GLenum kLightPnames[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF,
                               GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION, GL_SHININESS, kBad};
const GLenum kModelPnames[] = {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL, kBad};
const GLint kModelValues[] = {GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR, 0, 1, static_cast<GLint>(kBad)};
const GLenum kFaces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT};
const GLenum kMaterialPnames[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES, kBad};
const GLenum kCoords[] = {GL_S, GL_T, GL_R, GL_Q, kBad};
const GLenum kTexGenPnames[] = {GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE, kBad};
const GLint kTexGenModes[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP, GL_NORMAL_MAP, static_cast<GLint>(kBad)};
const GLenum kVertexCaps[] = {GL_LIGHTING, GL_LIGHT0, GL_LIGHT3, GL_LIGHT0 + 8, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL,
                              GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q, GL_CLIP_PLANE0, GL_CLIP_PLANE5,
                              GL_CLIP_PLANE0 + 6};
const GLenum kFogPnames[] = {GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END, GL_FOG_COLOR, GL_FOG_COORD_SRC, GL_FOG_INDEX, kBad};
const GLint kFogValues[] = {GL_LINEAR, GL_EXP, GL_EXP2, GL_FOG_COORD, GL_FRAGMENT_DEPTH, 0, 1, 3};  // no negative: see the loop
const GLenum kHints[] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT, kBad};
const GLenum kHintModes[] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE, kBad};
const GLenum kGetPnames[] = {GL_VIEWPORT, GL_MODELVIEW_MATRIX, GL_TRANSPOSE_PROJECTION_MATRIX, GL_TEXTURE_MATRIX, GL_CURRENT_COLOR,
                             GL_CURRENT_TEXTURE_COORDS, GL_COLOR_CLEAR_VALUE, GL_DEPTH_RANGE, GL_BLEND_COLOR, GL_FOG_COLOR,
                             GL_TEXTURE_BINDING_2D, GL_ACTIVE_TEXTURE, GL_ATTRIB_STACK_DEPTH, GL_MAX_TEXTURE_SIZE,
                             GL_COMPRESSED_TEXTURE_FORMATS, GL_CURRENT_NORMAL, GL_ALPHA_TEST_REF, GL_UNPACK_ALIGNMENT,
                             GL_VERTEX_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY_SIZE, GL_LIGHT0, kBad};
const GLenum kDrawBuffers[] = {GL_FRONT, GL_BACK, GL_NONE, GL_FRONT_AND_BACK, GL_AUX0, GL_LEFT, kBad};
const GLenum kAttribMasks[] = {GL_ALL_ATTRIB_BITS, GL_COLOR_BUFFER_BIT, GL_ENABLE_BIT, GL_TEXTURE_BIT, GL_VIEWPORT_BIT,
                               GL_DEPTH_BUFFER_BIT | GL_FOG_BIT, GL_SCISSOR_BIT | GL_POLYGON_BIT, 0};
const GLenum kOsmesaFormats[] = {OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR};

GLenum unit(Reader& in) {
  const std::uint8_t b = in.byte();
  return b < 240 ? static_cast<GLenum>(GL_TEXTURE0 + (b & 7)) : static_cast<GLenum>(GL_TEXTURE0 + (b & 15) + 4);  // some past 7
}

// ---- the harness's view of client arrays ------------------------------------------------------

bool inside_begin() {
  // GL_MATRIX_MODE is always queryable outside glBegin/glEnd; inside, the query is refused.
  GLint v = -1;
  glGetIntegerv(GL_MATRIX_MODE, &v);
  return v == -1;
}

int type_bytes(GLint type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
  }
}

// Whether every enabled client array (one not sourced from a buffer object) holds elements
// 0..max_index inside the arena. `any_client_fails`: also fail for any enabled client array (for
// indices read from a buffer object, whose values the harness does not bound).
bool arrays_safe(std::size_t max_index, bool any_client_fails) {
  struct A {
    GLenum cap, binding, pointer, size, type, stride;
  };
  static constexpr A kArrays[] = {
      {GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_BUFFER_BINDING, GL_VERTEX_ARRAY_POINTER, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE,
       GL_VERTEX_ARRAY_STRIDE},
      {GL_COLOR_ARRAY, GL_COLOR_ARRAY_BUFFER_BINDING, GL_COLOR_ARRAY_POINTER, GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE,
       GL_COLOR_ARRAY_STRIDE},
      {GL_SECONDARY_COLOR_ARRAY, GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, GL_SECONDARY_COLOR_ARRAY_POINTER,
       GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_TYPE, GL_SECONDARY_COLOR_ARRAY_STRIDE},
      {GL_NORMAL_ARRAY, GL_NORMAL_ARRAY_BUFFER_BINDING, GL_NORMAL_ARRAY_POINTER, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE},
      {GL_FOG_COORD_ARRAY, GL_FOG_COORD_ARRAY_BUFFER_BINDING, GL_FOG_COORD_ARRAY_POINTER, 0, GL_FOG_COORD_ARRAY_TYPE,
       GL_FOG_COORD_ARRAY_STRIDE},
      {GL_INDEX_ARRAY, GL_INDEX_ARRAY_BUFFER_BINDING, GL_INDEX_ARRAY_POINTER, 0, GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE},
      {GL_EDGE_FLAG_ARRAY, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, GL_EDGE_FLAG_ARRAY_POINTER, 0, 0, GL_EDGE_FLAG_ARRAY_STRIDE},
  };
  auto check = [&](const A& a) {
    if (!glIsEnabled(a.cap)) return true;
    GLint binding = 0, size = a.cap == GL_NORMAL_ARRAY ? 3 : 1, type = GL_UNSIGNED_BYTE, stride = 0;
    glGetIntegerv(a.binding, &binding);
    if (binding) return true;  // bounds-checked by the library
    if (any_client_fails) return false;
    void* p = nullptr;
    glGetPointerv(a.pointer, &p);
    if (a.size) glGetIntegerv(a.size, &size);
    if (a.type) glGetIntegerv(a.type, &type);
    glGetIntegerv(a.stride, &stride);
    const std::size_t elem = static_cast<std::size_t>(size) * static_cast<std::size_t>(type_bytes(type));
    const std::size_t step = stride ? static_cast<std::size_t>(stride) : elem;
    const auto at = reinterpret_cast<std::uintptr_t>(p), lo = reinterpret_cast<std::uintptr_t>(arena);
    return at >= lo && at - lo + max_index * step + elem <= kArena;
  };
  for (const A& a : kArrays)
    if (!check(a)) return false;
  GLint client_active = GL_TEXTURE0;
  glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &client_active);
  bool ok = true;
  for (GLenum u = 0; u < 8 && ok; ++u) {
    glClientActiveTexture(GL_TEXTURE0 + u);
    ok = check({GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY_POINTER,
                GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE});
  }
  glClientActiveTexture(static_cast<GLenum>(client_active));
  return ok;
}

// A client pointer into the arena, or (for a buffer object bound to ARRAY_BUFFER) an offset.
const void* array_pointer(Reader& in) {
  const std::uint8_t b = in.byte();
  if (b & 0x80) return reinterpret_cast<const void*>(static_cast<std::uintptr_t>(b & 0x3f));  // an offset
  return arena + (b & 0x7f) * 8;
}

void check_error() {
  const GLenum e = glGetError();
  switch (e) {
    case GL_NO_ERROR: case GL_INVALID_ENUM: case GL_INVALID_VALUE: case GL_INVALID_OPERATION: case GL_STACK_OVERFLOW:
    case GL_STACK_UNDERFLOW: case GL_OUT_OF_MEMORY:
      return;
    default: fail("glGetError returned something that is not a GL error");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  const std::uint8_t head = in.byte();
  const GLenum format = kOsmesaFormats[head % 5];
  const GLint depth = (head & 0x08) ? 0 : 24, stencil = (head & 0x10) ? 8 : 0, accum = (head & 0x20) ? 16 : 0;
  OSMesaContext ctx = OSMesaCreateContextExt(format, depth, stencil, accum, nullptr);
  if (!ctx) fail("OSMesaCreateContextExt refused a valid format");
  int width = 1 + (in.byte() & 15), height = 1 + (in.byte() & 15);
  std::memset(color_buffer, 0x5a, sizeof color_buffer);
  if (!OSMesaMakeCurrent(ctx, color_buffer, GL_UNSIGNED_BYTE, width, height)) fail("OSMesaMakeCurrent refused a valid buffer");
  static const bool arena_filled = [] {  // GL only reads the arena
    for (std::size_t i = 0; i < kArena; ++i) arena[i] = static_cast<std::uint8_t>(i * 131 + (i >> 8));
    return true;
  }();
  (void)arena_filled;
  bool begin_arrays_safe = false;  // the client arrays' state at the last glBegin (frozen inside)
  // Display lists: the name being compiled (GL_LIST_INDEX, as last seen outside glBegin), the
  // calls of other lists and the commands it holds so far, and the lists called from outside one.
  // A list only calls lists of smaller names (so no list reaches itself), at most 3 times, and
  // holds at most 64 commands; at most 16 lists are called from outside: every input stays fast.
  GLuint compiling = 0;
  int list_calls = 0, list_commands = 0, outer_calls = 0;
  auto update_compiling = [&] {
    GLint v = -1;
    glGetIntegerv(GL_LIST_INDEX, &v);
    if (v >= 0) compiling = static_cast<GLuint>(v);
    list_calls = list_commands = 0;
  };
  GLuint names[8] = {};

  // Library bugs kept out of the inputs (undefined behaviour, reported; the floats of these calls
  // come from Reader::uf(), their integers are never negative): glTexEnv*, glTexParameter* (the
  // integer forms too) and glFog*(GL_FOG_MODE or GL_FOG_COORD_SRC) convert their value to GLenum
  // (through a double) before checking it, which is undefined for a negative, NaN or >= 2^32
  // value; glGetTexEnviv(GL_TEXTURE_LOD_BIAS) and glGetTexParameteriv (LODs, bias) convert a
  // float state to GLint unchecked, undefined beyond 2^31.
  while (!in.empty()) {
    const std::uint8_t op = in.byte();
    if (compiling && ++list_commands > 64) {
      glEndList();
      update_compiling();
    }
    switch (op % 50) {
      case 0: {
        const bool was_inside = inside_begin();
        if (!was_inside) begin_arrays_safe = arrays_safe(kMaxArrayIndex, false);
        glBegin(in.pick(kModes));
        break;
      }
      case 1: glEnd(); break;
      case 2: {
        const std::uint8_t k = in.byte();
        const float x = in.f(), y = in.f(), z = in.f(), w = in.f();
        if (k % 3 == 0) glVertex2f(x, y);
        else if (k % 3 == 1) glVertex3f(x, y, z);
        else glVertex4f(x, y, z, w);
        break;
      }
      case 3: {
        const std::uint8_t k = in.byte();
        if (k & 1) glColor4ub(in.byte(), in.byte(), in.byte(), in.byte());
        else glColor4f(in.f(), in.f(), in.f(), in.f());
        break;
      }
      case 4: {
        const std::uint8_t k = in.byte();
        const float s = in.f(), t = in.f();
        if (k & 1) glMultiTexCoord4f(unit(in), s, t, in.f(), in.f());
        else glTexCoord2f(s, t);
        break;
      }
      case 5: {  // a run of vertices on a small grid, with colours and texture coordinates
        const int n = in.byte() % 17;
        for (int i = 0; i < n; ++i) {
          const std::uint8_t b = in.byte();
          glColor3ub(static_cast<GLubyte>(b * 37), static_cast<GLubyte>(b * 11), b);
          glMultiTexCoord2f(GL_TEXTURE0 + (b & 1), static_cast<float>(b & 7) / 4.0f, static_cast<float>(b >> 5) / 4.0f);
          glVertex3f(static_cast<float>(b & 15) / 7.5f - 1.0f, static_cast<float>(b >> 4) / 7.5f - 1.0f,
                     static_cast<float>(b & 3) / 2.0f - 0.75f);
        }
        break;
      }
      case 6: {
        const GLenum cap = in.pick(kCaps);
        if (in.byte() & 1) glEnable(cap);
        else glDisable(cap);
        break;
      }
      case 7: {
        const std::uint8_t k = in.byte();
        if (k % 4 == 0) glBlendFunc(in.pick(kFactors), in.pick(kFactors));
        else if (k % 4 == 1) glBlendFuncSeparate(in.pick(kFactors), in.pick(kFactors), in.pick(kFactors), in.pick(kFactors));
        else if (k % 4 == 2) glBlendEquationSeparate(in.pick(kEquations), in.pick(kEquations));
        else glBlendColor(in.f(), in.f(), in.f(), in.f());
        break;
      }
      case 8: {
        const GLenum pname = in.pick(kEnvPnames);
        const std::uint8_t k = in.byte();
        if (pname == GL_TEXTURE_ENV_COLOR || (k & 3) == 0) {
          const GLfloat v[4] = {in.uf(), in.uf(), in.uf(), in.uf()};
          glTexEnvfv(k & 4 ? GL_TEXTURE_FILTER_CONTROL : GL_TEXTURE_ENV, (k & 4) ? GL_TEXTURE_LOD_BIAS : pname, v);
        } else {
          glTexEnvi(k == 255 ? kBad : GL_TEXTURE_ENV, pname, in.pick(kEnvValues));
        }
        break;
      }
      case 9: {
        const GLenum target = in.pick(kTexTargets), pname = in.pick(kTexPnames);
        if (in.byte() & 1) {
          const GLfloat v[4] = {in.uf(), in.uf(), in.uf(), in.uf()};
          glTexParameterfv(target, pname, v);
        } else {
          glTexParameteri(target, pname, in.pick(kTexValues));
        }
        break;
      }
      case 10: glBindTexture(in.pick(kTexTargets), in.byte() % 9); break;
      case 11: case 12: {  // glTexImage2D / glTexSubImage2D
        const GLenum target = in.pick(kImageTargets);
        const GLint level = static_cast<GLint>(in.byte() % 18) - 1;
        const GLint internal = in.pick(kInternalFormats);
        GLsizei w = in.pick(kSizes), h = in.pick(kSizes);
        const std::uint8_t k = in.byte();
        const GLint border = k & 0x40 ? 1 : 0;
        const GLenum fmt = in.pick(kFormats), type = in.pick(kTypes);
        const void* pixels = (k & 0x80) ? nullptr : arena + (k & 0x3f) * 16;
        if (op % 40 == 11) {
          if ((k & 0x30) == 0x30) w = 1 << 20, pixels = nullptr;  // over GL_MAX_TEXTURE_SIZE
          glTexImage2D(target, level, internal, w, h, border, fmt, type, pixels);
        } else {
          const GLint xo = static_cast<GLint>(in.byte() % 20) - 2, yo = static_cast<GLint>(in.byte() % 20) - 2;
          glTexSubImage2D(target, level, xo, yo, w, h, fmt, type, pixels);
        }
        break;
      }
      case 13: {
        const GLenum target = in.pick(kImageTargets);
        const GLint level = static_cast<GLint>(in.byte() % 6) - 1;
        const GLint x = static_cast<GLint>(in.byte() % 24) - 4, y = static_cast<GLint>(in.byte() % 24) - 4;
        const GLsizei w = in.pick(kSizes), h = in.pick(kSizes);
        const std::uint8_t k = in.byte();
        if (k & 1) glCopyTexImage2D(target, level, static_cast<GLenum>(in.pick(kInternalFormats)), x, y, w, h, (k >> 1) & 1);
        else glCopyTexSubImage2D(target, level, static_cast<GLint>(in.byte() % 6) - 1, static_cast<GLint>(in.byte() % 6) - 1, x, y, w, h);
        break;
      }
      case 14: {
        const GLenum target = in.pick(kImageTargets);
        const GLint level = static_cast<GLint>(in.byte() % 6) - 1;
        glGetTexImage(target, level, in.pick(kFormats), in.pick(kTypes), out);
        break;
      }
      case 15: {
        const GLint x = static_cast<GLint>(in.byte() % 40) - 12, y = static_cast<GLint>(in.byte() % 40) - 12;
        const GLsizei w = in.pick(kSizes), h = in.pick(kSizes);
        glReadPixels(x, y, w, h, in.pick(kFormats), in.pick(kTypes), out);
        break;
      }
      case 16: {
        const GLenum pname = in.pick(kStorePnames);
        const GLint v = in.pick(kStoreValues);
        if (in.byte() & 1) glPixelStorei(pname, v);
        else glPixelStoref(pname, static_cast<GLfloat>(v));
        break;
      }
      case 17: {
        const std::uint8_t k = in.byte();
        switch (k % 14) {
          case 0: glMatrixMode(in.pick(kMatrixModes)); break;
          case 1: glPushMatrix(); break;
          case 2: glPopMatrix(); break;
          case 3: glLoadIdentity(); break;
          case 4: glTranslatef(in.f(), in.f(), in.f()); break;
          case 5: glRotatef(in.f(), in.f(), in.f(), in.f()); break;
          case 6: glScalef(in.f(), in.f(), in.f()); break;
          case 7: glOrtho(in.f(), in.f(), in.f(), in.f(), in.f(), in.f()); break;
          case 8: glFrustum(in.f(), in.f(), in.f(), in.f(), in.f(), in.f()); break;
          case 9: case 10: case 11: case 12: {
            GLfloat m[16];
            for (float& v : m) v = in.f();
            if (k % 14 == 9) glLoadMatrixf(m);
            else if (k % 14 == 10) glMultMatrixf(m);
            else if (k % 14 == 11) glLoadTransposeMatrixf(m);
            else glMultTransposeMatrixf(m);
            break;
          }
          default: glActiveTexture(unit(in)); break;
        }
        break;
      }
      case 18: {
        const std::uint8_t k = in.byte();
        if (k % 4 == 0) glPushAttrib(in.pick(kAttribMasks));
        else if (k % 4 == 1) glPopAttrib();
        else if (k % 4 == 2) glPushClientAttrib(k & 4 ? GL_CLIENT_PIXEL_STORE_BIT : GL_CLIENT_ALL_ATTRIB_BITS);
        else glPopClientAttrib();
        break;
      }
      case 19: {
        const std::uint8_t k = in.byte();
        const GLint sz = static_cast<GLint>(in.byte() % 6);
        const GLenum type = in.pick(kArrayTypes);
        const GLsizei stride = (in.byte() % 9) * 4 - 4;  // -4 (invalid), 0 (packed), 4..28
        const void* p = array_pointer(in);
        switch (k % 7) {
          case 0: glVertexPointer(sz, type, stride, p); break;
          case 1: glColorPointer(sz, type, stride, p); break;
          case 2: glTexCoordPointer(sz, type, stride, p); break;
          case 3: glSecondaryColorPointer(sz, type, stride, p); break;
          case 4: glFogCoordPointer(type, stride, p); break;
          case 5: glNormalPointer(type, stride, p); break;
          default: glEdgeFlagPointer(stride, p); break;
        }
        break;
      }
      case 20: {
        const std::uint8_t k = in.byte();
        if (k % 3 == 0) glClientActiveTexture(unit(in));
        else if (k % 3 == 1) glEnableClientState(in.pick(kClientCaps));
        else glDisableClientState(in.pick(kClientCaps));
        break;
      }
      case 21: {
        const GLenum mode = in.pick(kModes);
        const GLint first = static_cast<GLint>(in.byte() % 34) - 1;
        const GLsizei count = static_cast<GLsizei>(in.byte() % 34) - 1;
        // Inside glBegin the call fails before reading, unless a list compiles it: then it reads
        // every enabled array, which the queries cannot inspect inside glBegin (and
        // glEnableClientState may have changed since it): not made then.
        const bool inside = inside_begin();
        if (inside ? !compiling : arrays_safe(static_cast<std::size_t>(first > 0 ? first : 0) + (count > 0 ? count : 0), false))
          glDrawArrays(mode, first, count);
        break;
      }
      case 22: {  // glDrawElements / glDrawRangeElements / glMultiDrawElements
        const std::uint8_t k = in.byte();
        const GLenum mode = in.pick(kModes), type = in.pick(kIndexTypes);
        const GLsizei count = static_cast<GLsizei>(in.byte() % 34) - 1;
        GLint element_buffer = 0;
        const bool inside = inside_begin();
        if (!inside) glGetIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &element_buffer);
        const void* indices = nullptr;
        if (element_buffer) {
          if (!arrays_safe(0, true)) break;  // indices from a buffer object: only buffer-object arrays
          indices = reinterpret_cast<const void*>(static_cast<std::uintptr_t>(in.byte() % 16));
        } else {
          if (inside && compiling) break;  // the element buffer cannot be asked for inside glBegin
          if (!inside && !arrays_safe(kMaxArrayIndex, false)) break;
          auto* p = out + 16384;  // the indices, each <= kMaxArrayIndex
          for (GLsizei i = 0; i < (count > 0 ? count : 0); ++i) {
            const std::uint32_t v = in.byte() % (kMaxArrayIndex + 1);
            if (type == GL_UNSIGNED_SHORT) {
              const auto s = static_cast<std::uint16_t>(v);
              std::memcpy(p + 2 * i, &s, 2);
            } else if (type == GL_UNSIGNED_INT) {
              std::memcpy(p + 4 * i, &v, 4);
            } else {
              p[i] = static_cast<std::uint8_t>(v);
            }
          }
          indices = p;
        }
        if (k % 3 == 0) glDrawElements(mode, count, type, indices);
        else if (k % 3 == 1) glDrawRangeElements(mode, in.byte() % 8, in.byte() % 70, count, type, indices);
        else {
          const GLsizei counts[2] = {count, count > 3 ? count - 3 : count};
          const void* const list[2] = {indices, indices};
          glMultiDrawElements(mode, counts, type, list, static_cast<GLsizei>(in.byte() % 4) - 1);
        }
        break;
      }
      case 23: {
        const GLint i = static_cast<GLint>(in.byte() % (kMaxArrayIndex + 2)) - 1;
        const bool inside = inside_begin();
        if (inside ? begin_arrays_safe && !compiling : arrays_safe(kMaxArrayIndex, false)) glArrayElement(i);
        break;
      }
      case 24: {
        const std::uint8_t k = in.byte();
        const GLenum target = in.pick(kBufferTargets);
        switch (k % 6) {
          case 0: glGenBuffers(static_cast<GLsizei>(k >> 3) % 5 - 1, names); break;
          case 1: glBindBuffer(target, in.byte() % 6); break;
          case 2: {
            const std::uint8_t s = in.byte();
            const GLsizeiptr bytes = s == 255 ? -1 : static_cast<GLsizeiptr>(s) * 16;
            // Size 0 with data: memcpy to the empty vector's NULL, undefined (a library bug, reported).
            glBufferData(target, bytes, (k & 0x40) || bytes == 0 ? nullptr : arena + in.byte(), in.pick(kUsages));
            break;
          }
          case 3: glBufferSubData(target, static_cast<GLintptr>(in.byte()) - 4, in.byte() * 4, arena + in.byte()); break;
          case 4: glGetBufferSubData(target, static_cast<GLintptr>(in.byte()) - 4, in.byte() * 4, out); break;
          default: {
            const GLuint del[2] = {static_cast<GLuint>(in.byte() % 6), static_cast<GLuint>(in.byte() % 6)};
            glDeleteBuffers(static_cast<GLsizei>(k >> 6) - 1, del);
          }
        }
        break;
      }
      case 25: {
        const GLenum target = in.pick(kBufferTargets);
        const std::uint8_t k = in.byte();
        if (k & 1) {
          void* p = glMapBuffer(target, in.pick(kAccess));
          GLint bytes = 0;
          if (p && !inside_begin()) {
            glGetBufferParameteriv(target, GL_BUFFER_SIZE, &bytes);
            for (GLint i = 0; i < bytes && i < 64; ++i) static_cast<std::uint8_t*>(p)[i] = in.byte();
          }
        } else if (k & 2) {
          (void)glUnmapBuffer(target);
        } else if (k & 4) {
          GLint v;
          glGetBufferParameteriv(target, in.pick(kBufferPnames), &v);
        } else {
          void* p;
          glGetBufferPointerv(target, k & 8 ? kBad : GL_BUFFER_MAP_POINTER, &p);
        }
        break;
      }
      case 26: {
        const std::uint8_t k = in.byte();
        if (k % 3 == 0) glClearColor(in.f(), in.f(), in.f(), in.f());
        else if (k % 3 == 1) glClearDepth(in.f());
        else glClear(static_cast<GLbitfield>(in.byte() & 1 ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : in.u32() & 0x4f0fu));
        break;
      }
      case 27: {
        const std::uint8_t k = in.byte();
        const GLint x = static_cast<GLint>(in.byte() % 40) - 12, y = static_cast<GLint>(in.byte() % 40) - 12;
        const GLsizei w = static_cast<GLsizei>(in.byte() % 40) - 2, h = static_cast<GLsizei>(in.byte() % 40) - 2;
        if (k % 3 == 0) glViewport(x, y, (k & 8) ? 1 << 30 : w, h);
        else if (k % 3 == 1) glScissor(x, y, w, h);
        else glDepthRange(in.f(), in.f());
        break;
      }
      case 28: {
        const GLenum pname = in.byte() & 0x80 ? static_cast<GLenum>(in.u16()) : in.pick(kGetPnames);
        switch (in.byte() % 4) {
          case 0: glGetIntegerv(pname, reinterpret_cast<GLint*>(out)); break;
          case 1: glGetFloatv(pname, reinterpret_cast<GLfloat*>(out)); break;
          case 2: glGetBooleanv(pname, reinterpret_cast<GLboolean*>(out)); break;
          default: glGetDoublev(pname, reinterpret_cast<GLdouble*>(out));
        }
        break;
      }
      case 29: {
        const std::uint8_t k = in.byte();
        if (k % 4 == 0) glFinish();
        else if (k % 4 == 1) glFlush();
        else if (k % 4 == 2) OSMesaPixelStore(OSMESA_Y_UP, k & 4);
        else {
          // Row lengths the colour buffer holds at any width (<= 16) and height (<= 16).
          static const GLint kRowLengths[] = {0, 1, 16, 20, kMaxRowLength, -1};
          OSMesaPixelStore(k & 4 ? OSMESA_ROW_LENGTH : kBad, kRowLengths[(k >> 3) % 6]);
        }
        break;
      }
      case 30: glActiveTexture(unit(in)); break;
      case 31: {
        // Never NULL: glInterleavedArrays computes its arrays' pointers from it by pointer
        // arithmetic, undefined on NULL (a library bug, reported), though a buffer object's
        // offset 0 is GL's usual argument.
        const GLenum f = in.pick(kInterleaved);
        const GLsizei stride = static_cast<GLsizei>(in.byte() % 20) * 4 - 4;
        const void* p = array_pointer(in);
        if (!p) p = reinterpret_cast<const void*>(std::uintptr_t{4});
        glInterleavedArrays(f, stride, p);
        break;
      }
      case 32: {
        const std::uint8_t k = in.byte();
        switch (k % 10) {
          case 0: {
            const GLenum pname = in.pick(kFogPnames);
            const bool token = pname == GL_FOG_MODE || pname == GL_FOG_COORD_SRC;
            const GLfloat v[4] = {token ? in.uf() : in.f(), in.f(), in.f(), in.f()};
            if (k & 0x10) glFogfv(pname, v);
            else glFogi(pname, in.pick(kFogValues));
            break;
          }
          case 1: glAlphaFunc(in.pick(kCompare), in.f()); break;
          case 2: glDepthFunc(in.pick(kCompare)); break;
          case 3: glShadeModel(k & 0x10 ? GL_FLAT : k & 0x20 ? GL_SMOOTH : kBad); break;
          case 4: glCullFace(k & 0x10 ? GL_FRONT : k & 0x20 ? GL_FRONT_AND_BACK : GL_BACK); break;
          case 5: glFrontFace(k & 0x10 ? GL_CW : GL_CCW); break;
          case 6: glColorMask(k & 0x10, k & 0x20, k & 0x40, k & 0x80); break;
          case 7: glDepthMask(k & 0x10); break;
          case 8: glHint(in.pick(kHints), in.pick(kHintModes)); break;
          default: {
            const GLenum b = in.pick(kDrawBuffers);
            if (k & 0x10) glDrawBuffer(b);
            else glReadBuffer(b);
          }
        }
        break;
      }
      case 33: glRectf(in.f(), in.f(), in.f(), in.f()); break;
      case 34: {
        const std::uint8_t k = in.byte();
        if (k & 1) glGenTextures(static_cast<GLsizei>(k >> 1) % 9 - 1, names);
        else {
          const GLuint del[3] = {static_cast<GLuint>(in.byte() % 9), static_cast<GLuint>(in.byte() % 9), names[in.byte() % 8]};
          glDeleteTextures(static_cast<GLsizei>(k >> 1) % 4 - 1, del);
        }
        break;
      }
      case 35: {
        const GLenum mode = in.pick(kModes);
        const GLint first[3] = {static_cast<GLint>(in.byte() % 20), static_cast<GLint>(in.byte() % 20), static_cast<GLint>(in.byte() % 20) - 1};
        const GLsizei count[3] = {static_cast<GLsizei>(in.byte() % 20), static_cast<GLsizei>(in.byte() % 20),
                                  static_cast<GLsizei>(in.byte() % 20) - 1};
        const bool inside = inside_begin();
        if (inside ? !compiling : arrays_safe(40, false)) glMultiDrawArrays(mode, first, count, static_cast<GLsizei>(in.byte() % 5) - 1);
        break;
      }
      case 36: {
        const std::uint8_t k = in.byte();
        switch (k % 6) {
          case 0: glGetTexLevelParameteriv(in.pick(kImageTargets), static_cast<GLint>(in.byte() % 18) - 1,
                                           static_cast<GLenum>(GL_TEXTURE_WIDTH + in.byte() % 8), reinterpret_cast<GLint*>(out));
            break;
          case 1: glGetTexParameterfv(in.pick(kTexTargets), in.pick(kTexPnames), reinterpret_cast<GLfloat*>(out)); break;
          case 2: glGetTexEnviv(k & 0x40 ? GL_TEXTURE_FILTER_CONTROL : GL_TEXTURE_ENV, in.pick(kEnvPnames), reinterpret_cast<GLint*>(out)); break;
          case 3: (void)glGetString(static_cast<GLenum>(GL_VENDOR + in.byte() % 5)); break;
          case 4: (void)glIsEnabled(in.pick(kCaps)); break;
          default: (void)glIsTexture(in.byte() % 9); (void)glIsBuffer(in.byte() % 6);
        }
        break;
      }
      case 37: check_error(); break;
      case 38: {  // a new size for the same buffer, or the OSMesa queries
        const std::uint8_t k = in.byte();
        if (k & 1) {
          if (inside_begin()) break;  // a MakeCurrent inside glBegin: GL leaves it undefined
          width = 1 + (in.byte() & 15), height = 1 + (in.byte() & 15);
          if (!OSMesaMakeCurrent(ctx, color_buffer, GL_UNSIGNED_BYTE, width, height)) fail("OSMesaMakeCurrent refused a resize");
        } else {
          GLint w, h, f;
          void* p;
          if (OSMesaGetColorBuffer(ctx, &w, &h, &f, &p) && p != color_buffer) fail("OSMesaGetColorBuffer: another buffer");
          if (OSMesaGetDepthBuffer(ctx, &w, &h, &f, &p) && (w != width || h != height)) fail("OSMesaGetDepthBuffer: another size");
          OSMesaGetIntegerv(OSMESA_WIDTH + (k >> 1) % 8, &w);
        }
        break;
      }
      case 40: {  // lights: every form, any values (the library checks ranges; NaN and inf included)
        const std::uint8_t k = in.byte();
        const GLenum light = in.pick(kLights), pname = in.pick(kLightPnames);
        GLfloat v[4] = {in.f(), in.f(), in.f(), in.f()};
        if (k % 5 == 4) v[0] = static_cast<float>(in.byte() % 200) - 10.0f;  // often within the valid ranges
        const GLint iv[4] = {static_cast<GLint>(in.u32()), static_cast<GLint>(in.u32()), static_cast<GLint>(in.byte()) - 8, 1};
        switch (k % 4) {
          case 0: glLightf(light, pname, v[0]); break;
          case 1: glLightfv(light, pname, v); break;
          case 2: glLighti(light, pname, iv[2]); break;
          default: glLightiv(light, pname, iv); break;
        }
        break;
      }
      case 41: {  // light model, materials, colour material, normals
        const std::uint8_t k = in.byte();
        const GLfloat v[4] = {in.f(), in.f(), in.f(), in.f()};
        const GLint iv[4] = {in.pick(kModelValues), static_cast<GLint>(in.u32()), static_cast<GLint>(in.byte()), 0};
        switch (k % 8) {
          case 0:
            if (in.byte() & 1) glLightModelfv(in.pick(kModelPnames), v);
            else glLightModelf(in.pick(kModelPnames), v[0]);
            break;
          case 1: glLightModeli(in.pick(kModelPnames), iv[0]); break;
          case 2: glLightModeliv(in.pick(kModelPnames), iv); break;
          case 3: glMaterialfv(in.pick(kFaces), in.pick(kMaterialPnames), v); break;
          case 4:
            if (in.byte() & 1) glMateriali(in.pick(kFaces), in.pick(kMaterialPnames), iv[2]);
            else glMaterialf(in.pick(kFaces), in.pick(kMaterialPnames), v[0]);  // the scalar float form reads one value
            break;
          case 5: glColorMaterial(in.pick(kFaces), in.pick(kMaterialPnames)); break;
          case 6: glNormal3f(v[0], v[1], v[2]); break;
          default: glNormal3b(static_cast<GLbyte>(in.byte()), static_cast<GLbyte>(in.byte()), static_cast<GLbyte>(in.byte())); break;
        }
        break;
      }
      case 42: {  // texture coordinate generation, user clip planes, the provoking vertex, points
        const std::uint8_t k = in.byte();
        const GLenum coord = in.pick(kCoords), pname = in.pick(kTexGenPnames);
        const GLdouble d[4] = {in.f(), in.f(), in.f(), in.f()};
        const GLfloat f[4] = {static_cast<GLfloat>(d[0]), static_cast<GLfloat>(d[1]), static_cast<GLfloat>(d[2]), static_cast<GLfloat>(d[3])};
        switch (k % 8) {
          case 6: glPointSize(in.byte() & 1 ? f[0] : static_cast<GLfloat>(in.byte() % 12)); break;
          case 7: {
            static const GLenum kPointPnames[] = {GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX, GL_POINT_FADE_THRESHOLD_SIZE,
                                                  GL_POINT_DISTANCE_ATTENUATION, kBad};
            glPointParameterfv(in.pick(kPointPnames), f);
            break;
          }
          case 0: glTexGeni(coord, GL_TEXTURE_GEN_MODE, in.pick(kTexGenModes)); break;
          case 1: glTexGenfv(coord, pname, f); break;
          case 2: glTexGendv(coord, pname, d); break;
          case 3: glClipPlane(static_cast<GLenum>(GL_CLIP_PLANE0 + in.byte() % 7), d); break;
          case 4: glGetClipPlane(static_cast<GLenum>(GL_CLIP_PLANE0 + in.byte() % 7), reinterpret_cast<GLdouble*>(out)); break;
          default: glProvokingVertexEXT(in.byte() & 1 ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION); break;
        }
        break;
      }
      case 43: {  // the vertex stage's enables and queries
        const std::uint8_t k = in.byte();
        switch (k % 6) {
          case 0: glEnable(in.pick(kVertexCaps)); break;
          case 1: glDisable(in.pick(kVertexCaps)); break;
          case 2: glGetLightiv(in.pick(kLights), in.pick(kLightPnames), reinterpret_cast<GLint*>(out)); break;
          case 3: glGetMaterialfv(in.pick(kFaces), in.pick(kMaterialPnames), reinterpret_cast<GLfloat*>(out)); break;
          case 4: glGetTexGeniv(in.pick(kCoords), in.pick(kTexGenPnames), reinterpret_cast<GLint*>(out)); break;
          default: glGetMaterialiv(in.pick(kFaces), in.pick(kMaterialPnames), reinterpret_cast<GLint*>(out)); break;
        }
        break;
      }
      case 44: {  // lines: width, stipple (any factor: GL clamps it), their enables and queries
        const std::uint8_t k = in.byte();
        switch (k % 5) {
          case 0: glLineWidth(in.byte() & 1 ? static_cast<GLfloat>(in.f()) : static_cast<GLfloat>(in.byte() % 12)); break;
          case 1: glLineStipple(static_cast<GLint>(in.byte()) * (in.byte() & 1 ? 1 : -3), static_cast<GLushort>(in.byte() | in.byte() << 8)); break;
          case 2: (in.byte() & 1 ? glEnable : glDisable)(in.byte() & 1 ? GL_LINE_STIPPLE : GL_LINE_SMOOTH); break;
          case 3: {
            static const GLenum kLinePnames[] = {GL_LINE_WIDTH, GL_LINE_STIPPLE_PATTERN, GL_LINE_STIPPLE_REPEAT, GL_ALIASED_LINE_WIDTH_RANGE,
                                                 GL_LINE_WIDTH_RANGE, GL_LINE_WIDTH_GRANULARITY, GL_LINE_STIPPLE, GL_LINE_SMOOTH,
                                                 GL_POLYGON_SMOOTH, GL_SMOOTH_POINT_SIZE_GRANULARITY};
            glGetFloatv(in.pick(kLinePnames), reinterpret_cast<GLfloat*>(out));
            break;
          }
          default: glPushAttrib(GL_LINE_BIT), glLineWidth(3.0f), glPopAttrib(); break;
        }
        break;
      }
      case 45: {  // stencil, logic op, polygon modes, edge flags, polygon stipple
        static const GLenum kStencilOps[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP, kBad};
        static const GLenum kFuncs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS, kBad};
        static const GLenum kPolyFaces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, kBad};
        static const GLenum kPolyModes[] = {GL_FILL, GL_LINE, GL_POINT, kBad};
        const std::uint8_t k = in.byte();
        switch (k % 9) {
          case 0: glStencilFunc(in.pick(kFuncs), static_cast<GLint>(in.byte()) - 20, in.byte()); break;
          case 1: glStencilOp(in.pick(kStencilOps), in.pick(kStencilOps), in.pick(kStencilOps)); break;
          case 2: glStencilMask(in.byte()), glClearStencil(in.byte()), glClear(GL_STENCIL_BUFFER_BIT); break;
          case 3: glLogicOp(static_cast<GLenum>(GL_CLEAR + in.byte() % 17)); break;
          case 4: (in.byte() & 1 ? glEnable : glDisable)(in.byte() & 1 ? GL_COLOR_LOGIC_OP : GL_POLYGON_STIPPLE); break;
          case 5: glPolygonMode(in.pick(kPolyFaces), in.pick(kPolyModes)); break;
          case 6: glEdgeFlag(in.byte() & 1); break;
          case 7: {
            // The unpack modes (at most 32 rows and pixels skipped, rows of 32 bits aligned to at
            // most 8 bytes) make GL read up to (32 + 31) · 8 + 8 bytes: the mask has room for them.
            GLubyte mask[1024];
            for (std::size_t i = 0; i < sizeof mask; ++i) mask[i] = i < 128 ? in.byte() : static_cast<GLubyte>(i * 37);
            glPolygonStipple(mask);
            glGetPolygonStipple(reinterpret_cast<GLubyte*>(out));
            break;
          }
          default: (in.byte() & 1 ? glEnable : glDisable)(in.byte() & 1 ? GL_POLYGON_OFFSET_LINE : GL_POLYGON_OFFSET_POINT); break;
        }
        break;
      }
      case 46: {  // display lists
        static const GLenum kListModes[] = {GL_COMPILE, GL_COMPILE_AND_EXECUTE, kBad};
        static const GLenum kNameTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT,
                                            GL_FLOAT, GL_2_BYTES, GL_3_BYTES, GL_4_BYTES, kBad};
        // Names a call may run: below the list being compiled (glCallLists adds the base, at most 2).
        auto allowed = [&](GLuint name) { return compiling ? name < compiling && list_calls < 3 : outer_calls < 16; };
        const std::uint8_t k = in.byte();
        switch (k % 14) {
          case 13: {  // selection and feedback: the buffers (of `out`, at most 64 words and 1024
                      // floats), the mode, the name stack, pass-through tokens
            static const GLenum kModesR[] = {GL_RENDER, GL_SELECT, GL_SELECT, GL_FEEDBACK, GL_FEEDBACK, kBad};
            static const GLenum kFeedbackTypes[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE, kBad};
            const std::uint8_t e = in.byte();
            switch (e % 8) {
              case 0: glSelectBuffer(static_cast<GLsizei>(in.byte() % 66) - 1, reinterpret_cast<GLuint*>(out + 8192)); break;
              case 6: {
                const GLsizei size = static_cast<GLsizei>(in.byte()) * 4 - 1;  // -1 .. 1019
                const GLenum type = in.pick(kFeedbackTypes);
                glFeedbackBuffer(size, type, in.byte() % 16 ? reinterpret_cast<GLfloat*>(out + 12288) : nullptr);
                break;
              }
              case 7: glPassThrough(in.f()); break;
              case 1: (void)glRenderMode(in.pick(kModesR)); break;
              case 2: glInitNames(); break;
              case 3: glLoadName(in.byte()); break;
              case 4: glPushName(in.byte()); break;
              default: glPopName();
            }
            break;
          }
          case 12: {  // evaluators: maps of small orders from the arena's floats, grids, meshes, points
            static const GLenum kMeshModes[] = {GL_POINT, GL_LINE, GL_FILL, kBad};
            const std::uint8_t e = in.byte();
            const GLenum t1 = static_cast<GLenum>(GL_MAP1_COLOR_4 + in.byte() % 10), t2 = static_cast<GLenum>(GL_MAP2_COLOR_4 + in.byte() % 10);
            const GLint order = static_cast<GLint>(in.byte() % 6), stride = static_cast<GLint>(in.byte() % 6);
            // At most 6 points of stride 5 (and rows of 6 · 5): inside the arena's first KiB.
            const auto* pts = reinterpret_cast<const GLfloat*>(arena);
            switch (e % 8) {
              case 0: glMap1f(t1, in.f(), in.f(), stride, order, pts); break;
              case 1: glMap2f(t2, 0, 1, stride, order, in.f(), in.f(), stride * 6, static_cast<GLint>(in.byte() % 6), pts); break;
              case 2: (in.byte() & 1 ? glEnable : glDisable)(in.byte() & 1 ? t1 : (in.byte() & 1 ? t2 : GL_AUTO_NORMAL)); break;
              case 3: glMapGrid1f(static_cast<GLint>(in.byte() % 9) - 1, in.f(), in.f()); break;
              case 4: glMapGrid2f(static_cast<GLint>(in.byte() % 9) - 1, in.f(), in.f(), static_cast<GLint>(in.byte() % 9) - 1, in.f(), in.f()); break;
              case 5: glEvalMesh1(in.pick(kMeshModes), static_cast<GLint>(in.byte() % 12) - 2, static_cast<GLint>(in.byte() % 12) - 2); break;
              case 6:
                glEvalMesh2(in.pick(kMeshModes), static_cast<GLint>(in.byte() % 10) - 2, static_cast<GLint>(in.byte() % 10) - 2,
                            static_cast<GLint>(in.byte() % 10) - 2, static_cast<GLint>(in.byte() % 10) - 2);
                break;
              default:
                if (in.byte() & 1) glEvalCoord2f(in.f(), in.f()), glEvalPoint2(in.byte() % 9, in.byte() % 9);
                else glEvalCoord1f(in.f()), glEvalPoint1(in.byte() % 9);
                glGetMapfv(in.byte() & 1 ? t1 : t2, static_cast<GLenum>(GL_COEFF + in.byte() % 4), reinterpret_cast<GLfloat*>(out));
            }
            break;
          }
          case 11: {  // pixel rectangles at the raster position (image bounds as glTexSubImage2D's)
            static const GLenum kCopyTypes[] = {GL_COLOR, GL_COLOR, GL_DEPTH, GL_STENCIL, kBad};
            const GLsizei w = in.pick(kSizes), h = in.pick(kSizes);
            const std::uint8_t b = in.byte();
            const void* pixels = (b & 0x80) ? nullptr : arena + (b & 0x3f) * 16;
            static const GLenum kTransfer[] = {GL_MAP_COLOR, GL_MAP_STENCIL, GL_INDEX_SHIFT, GL_INDEX_OFFSET, GL_RED_SCALE, GL_GREEN_BIAS,
                                               GL_ALPHA_SCALE, GL_DEPTH_SCALE, GL_DEPTH_BIAS, kBad};
            switch (b % 6) {
              case 4: glPixelTransferf(in.pick(kTransfer), in.f()); break;
              case 5: {
                // A map of up to 300 entries (above GL_MAX_PIXEL_MAP_TABLE too) from the arena.
                const GLenum map = static_cast<GLenum>(GL_PIXEL_MAP_I_TO_I + in.byte() % 11);
                const GLsizei size = static_cast<GLsizei>(in.u16() % 301) - 1;
                glPixelMapfv(map, size, reinterpret_cast<const GLfloat*>(arena));
                glGetPixelMapfv(map, reinterpret_cast<GLfloat*>(out));
                break;
              }
              case 0: glDrawPixels(w, h, in.pick(kFormats), in.pick(kTypes), pixels); break;
              case 1: glBitmap(w, h, in.f(), in.f(), in.f(), in.f(), static_cast<const GLubyte*>(pixels)); break;
              case 2: glCopyPixels(static_cast<GLint>(in.byte() % 24) - 4, static_cast<GLint>(in.byte() % 24) - 4, w, h, in.pick(kCopyTypes)); break;
              default: glPixelZoom(in.f(), in.f());
            }
            break;
          }
          case 10: {  // the accumulation buffer
            static const GLenum kAccumOps[] = {GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD, kBad};
            const std::uint8_t a = in.byte();
            if (a % 3 == 0) glClearAccum(in.f(), in.f(), in.f(), in.f()), glClear(GL_ACCUM_BUFFER_BIT);
            else glAccum(in.pick(kAccumOps), in.f());
            break;
          }
          case 7: {  // occlusion queries
            static const GLenum kQueryTargets[] = {GL_SAMPLES_PASSED, GL_SAMPLES_PASSED, kBad};
            static const GLenum kQueryPnames[] = {GL_QUERY_RESULT, GL_QUERY_RESULT_AVAILABLE, GL_CURRENT_QUERY, GL_QUERY_COUNTER_BITS, kBad};
            GLuint ids[3] = {in.byte() % 5u, in.byte() % 5u, in.byte() % 5u};
            switch (in.byte() % 6) {
              case 0: glGenQueries(static_cast<GLsizei>(in.byte() % 4) - 1, ids); break;
              case 1: glDeleteQueries(static_cast<GLsizei>(in.byte() % 4) - 1, ids); break;
              case 2: glBeginQuery(in.pick(kQueryTargets), ids[0]); break;
              case 3: glEndQuery(in.pick(kQueryTargets)); break;
              case 4: glGetQueryiv(in.pick(kQueryTargets), in.pick(kQueryPnames), reinterpret_cast<GLint*>(out)); break;
              default:
                (in.byte() & 1 ? glGetQueryObjectiv(ids[0], in.pick(kQueryPnames), reinterpret_cast<GLint*>(out))
                               : glGetQueryObjectuiv(ids[0], in.pick(kQueryPnames), reinterpret_cast<GLuint*>(out)));
                (void)glIsQuery(ids[1]);
            }
            break;
          }
          case 0:
          case 8:
            glNewList(in.byte() % 7, in.pick(kListModes));
            update_compiling();
            break;
          case 1:
          case 9:
            glEndList();
            update_compiling();
            break;
          case 2: {
            const GLuint n = in.byte() % 8;
            if (!allowed(n)) break;
            compiling ? ++list_calls : ++outer_calls;
            glCallList(n);
            begin_arrays_safe = false;  // a list may have begun a primitive the harness did not see
            break;
          }
          case 3: {
            const GLenum type = in.pick(kNameTypes);
            const GLsizei n = static_cast<GLsizei>(in.byte() % 4) - 1;
            // Small names in every type's bytes (the n-byte types big-endian, floats exact).
            std::uint8_t names_bytes[16] = {};
            bool ok = true;
            for (GLsizei i = 0; i < (n > 0 ? n : 0); ++i) {
              const std::uint8_t v = in.byte() % 5;
              ok = ok && allowed(v + 2u);
              switch (type) {
                case GL_SHORT: case GL_UNSIGNED_SHORT: { const std::uint16_t w = v; std::memcpy(names_bytes + 2 * i, &w, 2); break; }
                case GL_INT: case GL_UNSIGNED_INT: { const std::uint32_t w = v; std::memcpy(names_bytes + 4 * i, &w, 4); break; }
                case GL_FLOAT: { const float w = v; std::memcpy(names_bytes + 4 * i, &w, 4); break; }
                case GL_2_BYTES: names_bytes[2 * i + 1] = v; break;
                case GL_3_BYTES: names_bytes[3 * i + 2] = v; break;
                case GL_4_BYTES: names_bytes[4 * i + 3] = v; break;
                default: names_bytes[i] = v;
              }
            }
            if (!ok) break;
            compiling ? list_calls += 1 : outer_calls += 1;
            glCallLists(n, type, names_bytes);
            begin_arrays_safe = false;
            break;
          }
          case 4: (void)glGenLists(static_cast<GLsizei>(in.byte() % 5) - 1); break;
          case 5: glDeleteLists(in.byte() % 7, static_cast<GLsizei>(in.byte() % 4) - 1); break;
          default:
            if (!compiling) glListBase(in.byte() % 3);
            (void)glIsList(in.byte() % 7);
            glGetIntegerv(in.byte() & 1 ? GL_LIST_MODE : GL_LIST_BASE, reinterpret_cast<GLint*>(out));
        }
        break;
      }
      case 47: case 48: {  // glTexImage3D / glTexSubImage3D
        const GLenum target = in.pick(kImageTargets3D);
        const GLint level = static_cast<GLint>(in.byte() % 14) - 1;
        const GLint internal = in.pick(kInternalFormats);
        GLsizei w = in.pick(kSizes), h = in.pick(kSizes), d = in.pick(kDepths);
        const std::uint8_t k = in.byte();
        const GLint border = k & 0x40 ? 1 : 0;
        const GLenum fmt = in.pick(kFormats), type = in.pick(kTypes);
        const std::size_t offset = (k & 0x3fu) * 16u;
        const void* pixels = (k & 0x80) || !volume_fits(false, w, h, d, kArena - offset) ? nullptr : arena + offset;
        if (op % 50 == 47) {
          // Past GL_MAX_3D_TEXTURE_SIZE, or within it but past the texel limit (GL_OUT_OF_MEMORY):
          // never with data.
          if ((k & 0x30) == 0x30) w = 1 << 12, pixels = nullptr;
          else if ((k & 0x31) == 0x21) w = h = d = 2048, pixels = nullptr;
          glTexImage3D(target, level, internal, w, h, d, border, fmt, type, pixels);
        } else {
          const GLint xo = static_cast<GLint>(in.byte() % 20) - 2, yo = static_cast<GLint>(in.byte() % 20) - 2;
          const GLint zo = static_cast<GLint>(in.byte() % 8) - 2;
          glTexSubImage3D(target, level, xo, yo, zo, w, h, d, fmt, type, pixels);
        }
        break;
      }
      case 49: {  // glCopyTexSubImage3D, glGetTexImage of a 3D level, the 3D binding, enable, WRAP_R; 1D images
        const GLint level = static_cast<GLint>(in.byte() % 6) - 1;
        switch (in.byte() % 6) {
          case 4: {  // glTexImage1D (border 0 or 1, the proxy too) or glTexSubImage1D
            const std::uint8_t k = in.byte();
            const GLenum target = k & 0x40 ? GL_PROXY_TEXTURE_1D : (k & 0x20 ? GL_TEXTURE_2D : GL_TEXTURE_1D);
            const GLsizei w = in.pick(kSizes);
            const GLenum fmt = in.pick(kFormats), type = in.pick(kTypes);
            const void* pixels = (k & 0x80) ? nullptr : arena + (k & 0x1f) * 16;
            if (k & 1) glTexImage1D(target, level, in.pick(kInternalFormats), w, (k >> 1) & 1, fmt, type, pixels);
            else glTexSubImage1D(target, level, static_cast<GLint>(in.byte() % 20) - 2, w, fmt, type, pixels);
            break;
          }
          case 5: {  // glCopyTexImage1D (border 0 or 1) or glCopyTexSubImage1D
            const std::uint8_t k = in.byte();
            const GLint x = static_cast<GLint>(in.byte() % 24) - 4, y = static_cast<GLint>(in.byte() % 24) - 4;
            const GLsizei w = in.pick(kSizes);
            if (k & 1) glCopyTexImage1D(GL_TEXTURE_1D, level, static_cast<GLenum>(in.pick(kInternalFormats)), x, y, w, (k >> 1) & 1);
            else glCopyTexSubImage1D(GL_TEXTURE_1D, level, static_cast<GLint>(in.byte() % 6) - 1, x, y, w);
            break;
          }
          case 0: {
            const GLint x = static_cast<GLint>(in.byte() % 24) - 4, y = static_cast<GLint>(in.byte() % 24) - 4;
            const GLsizei w = in.pick(kSizes), h = in.pick(kSizes);
            const GLint xo = static_cast<GLint>(in.byte() % 6) - 1, yo = static_cast<GLint>(in.byte() % 6) - 1;
            glCopyTexSubImage3D(in.pick(kImageTargets3D), level, xo, yo, static_cast<GLint>(in.byte() % 6) - 1, x, y, w, h);
            break;
          }
          case 1: {
            GLint size[3] = {0, 0, 0};
            glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_WIDTH, &size[0]);
            glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_HEIGHT, &size[1]);
            glGetTexLevelParameteriv(GL_TEXTURE_3D, level, GL_TEXTURE_DEPTH, &size[2]);
            if (volume_fits(true, size[0], size[1], size[2], sizeof out)) glGetTexImage(GL_TEXTURE_3D, level, in.pick(kFormats), in.pick(kTypes), out);
            break;
          }
          case 2: glBindTexture(GL_TEXTURE_3D, in.byte() % 9); break;
          default:
            (in.byte() & 1 ? glEnable : glDisable)(GL_TEXTURE_3D);
            glTexParameteri(GL_TEXTURE_3D, in.byte() & 1 ? GL_TEXTURE_WRAP_R : GL_TEXTURE_MIN_FILTER, in.pick(kTexValues));
        }
        break;
      }
      default: {  // texture objects' parameters in one go: a complete, sampled texture
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, in.byte() & 1 ? GL_NEAREST : GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, in.byte() & 1);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, in.pick(kEnvValues));
        break;
      }
    }
  }
  glFinish();
  check_error();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  return 0;
}
