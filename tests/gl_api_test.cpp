// tests/gl_api_test.cpp — libffraster-gl's API as a GL 1.5 program sees it, through the system's
// <GL/gl.h>, <GL/glext.h> and <GL/osmesa.h> only (no ffraster header):
//   * errors: for each implemented entry point, the error GL 1.5 says it raises (INVALID_ENUM,
//     INVALID_VALUE, INVALID_OPERATION, STACK_OVERFLOW/UNDERFLOW), and that the offending call
//     changes no state (a snapshot of every queryable state before and after); every state-changing
//     call between glBegin and glEnd is INVALID_OPERATION and ignored; glGetError keeps the first;
//   * the OSMesa API: context creation (core profile, version > 1, RGB_565 refused), MakeCurrent,
//     GetColorBuffer/GetDepthBuffer/GetIntegerv, OSMESA_Y_UP and OSMESA_ROW_LENGTH in the buffer's
//     layout, the byte order of RGBA/BGRA/ARGB/RGB/BGR, OSMesaGetProcAddress;
//   * glGetString, the library's exported symbols (its ELF dynamic symbol table);
//   * the pixel path with exact expected values computed here from the spec's formulas: glReadPixels
//     for every format × type (packed types included) and the pack state; glTexImage2D for every
//     external format × type, read back by glGetTexImage and by drawing a texel-for-pixel quad;
//     the unpack state (alignment, row length, skips, swap bytes).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <elf.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

// ---- a context per test -------------------------------------------------------------------------

constexpr int kW = 8, kH = 8;

class Gl : public ::testing::Test {
 protected:
  std::vector<std::uint8_t> buf = std::vector<std::uint8_t>(kW * kH * 4, 0);
  OSMesaContext ctx = nullptr;
  void SetUp() override {
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    ASSERT_NE(ctx, nullptr);
    ASSERT_EQ(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH), GL_TRUE);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }
  void TearDown() override {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

// ---- a snapshot of the queryable state ----------------------------------------------------------

struct Entry {
  std::string what;
  double v;
};
using Snapshot = std::vector<Entry>;

constexpr GLenum kStatePnames[] = {
    GL_ALPHA_TEST, GL_BLEND, GL_CULL_FACE, GL_DEPTH_TEST, GL_FOG, GL_SCISSOR_TEST, GL_COLOR_SUM, GL_DITHER, GL_NORMALIZE,
    GL_RESCALE_NORMAL, GL_LIGHTING, GL_COLOR_LOGIC_OP, GL_STENCIL_TEST, GL_MULTISAMPLE, GL_POLYGON_OFFSET_FILL,
    GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_VERTEX_ARRAY, GL_COLOR_ARRAY,
    GL_SECONDARY_COLOR_ARRAY, GL_NORMAL_ARRAY, GL_FOG_COORD_ARRAY, GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY, GL_CURRENT_COLOR,
    GL_CURRENT_SECONDARY_COLOR, GL_CURRENT_NORMAL, GL_CURRENT_FOG_COORD, GL_CURRENT_INDEX, GL_EDGE_FLAG, GL_MATRIX_MODE,
    GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH, GL_VIEWPORT,
    GL_DEPTH_RANGE, GL_SCISSOR_BOX, GL_SHADE_MODEL, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_COLOR_WRITEMASK,
    GL_DEPTH_WRITEMASK, GL_STENCIL_WRITEMASK, GL_INDEX_WRITEMASK, GL_COLOR_CLEAR_VALUE, GL_DEPTH_CLEAR_VALUE,
    GL_STENCIL_CLEAR_VALUE, GL_INDEX_CLEAR_VALUE, GL_DRAW_BUFFER, GL_READ_BUFFER, GL_ALPHA_TEST_FUNC, GL_ALPHA_TEST_REF,
    GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA, GL_BLEND_DST_ALPHA, GL_BLEND_EQUATION_RGB,
    GL_BLEND_EQUATION_ALPHA, GL_BLEND_COLOR, GL_DEPTH_FUNC, GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START, GL_FOG_END,
    GL_FOG_INDEX, GL_FOG_COLOR, GL_FOG_COORD_SRC, GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT,
    GL_LINE_SMOOTH_HINT, GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT, GL_TEXTURE_COMPRESSION_HINT,
    GL_SAMPLE_COVERAGE_VALUE, GL_SAMPLE_COVERAGE_INVERT, GL_ACTIVE_TEXTURE, GL_CLIENT_ACTIVE_TEXTURE, GL_PACK_SWAP_BYTES,
    GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS, GL_PACK_ALIGNMENT,
    GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES, GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH,
    GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_ALIGNMENT, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES,
    GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE, GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY_BUFFER_BINDING,
    GL_COLOR_ARRAY_SIZE, GL_COLOR_ARRAY_TYPE, GL_COLOR_ARRAY_STRIDE, GL_COLOR_ARRAY_BUFFER_BINDING,
    GL_SECONDARY_COLOR_ARRAY_SIZE, GL_SECONDARY_COLOR_ARRAY_TYPE, GL_SECONDARY_COLOR_ARRAY_STRIDE,
    GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE, GL_FOG_COORD_ARRAY_TYPE, GL_FOG_COORD_ARRAY_STRIDE,
    GL_INDEX_ARRAY_TYPE, GL_INDEX_ARRAY_STRIDE, GL_EDGE_FLAG_ARRAY_STRIDE, GL_ARRAY_BUFFER_BINDING,
    GL_ELEMENT_ARRAY_BUFFER_BINDING, GL_ATTRIB_STACK_DEPTH, GL_CLIENT_ATTRIB_STACK_DEPTH,
    GL_COLOR_MATERIAL, GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER, GL_LIGHT_MODEL_AMBIENT,
    GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2,
    GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7, GL_PROVOKING_VERTEX, GL_CLIP_PLANE0, GL_CLIP_PLANE1,
    GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5, GL_POLYGON_OFFSET_FACTOR, GL_POLYGON_OFFSET_UNITS,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_POINT_SIZE, GL_POINT_SIZE_MIN, GL_POINT_SIZE_MAX,
    GL_POINT_FADE_THRESHOLD_SIZE, GL_POINT_DISTANCE_ATTENUATION, GL_POINT_SMOOTH,
};
constexpr GLenum kLightPnames[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                                   GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION};
constexpr GLenum kMaterialPnames[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_COLOR_INDEXES};

constexpr GLenum kEnvPnames[] = {
    GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB,    GL_COMBINE_ALPHA,  GL_SOURCE0_RGB,    GL_SOURCE1_RGB,    GL_SOURCE2_RGB,
    GL_SOURCE0_ALPHA,    GL_SOURCE1_ALPHA,  GL_SOURCE2_ALPHA,  GL_OPERAND0_RGB,   GL_OPERAND1_RGB,   GL_OPERAND2_RGB,
    GL_OPERAND0_ALPHA,   GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA, GL_RGB_SCALE,      GL_ALPHA_SCALE,    GL_TEXTURE_ENV_COLOR,
};
constexpr GLenum kTexPnames[] = {
    GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_TEXTURE_WRAP_S,    GL_TEXTURE_WRAP_T,     GL_TEXTURE_WRAP_R,
    GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_MIN_LOD,  GL_TEXTURE_MAX_LOD,   GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL,
    GL_TEXTURE_LOD_BIAS,   GL_GENERATE_MIPMAP,    GL_TEXTURE_PRIORITY,
};
constexpr GLenum kClientPointers[] = {GL_VERTEX_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER, GL_SECONDARY_COLOR_ARRAY_POINTER,
                                      GL_NORMAL_ARRAY_POINTER, GL_FOG_COORD_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER,
                                      GL_EDGE_FLAG_ARRAY_POINTER};

std::string hex(GLenum e) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04x", e);
  return b;
}

Snapshot snapshot() {
  Snapshot s;
  auto add = [&](const std::string& what, const double* v, int n) {
    for (int i = 0; i < n; ++i) s.push_back({what + "[" + std::to_string(i) + "]", v[i]});
  };
  auto getd = [&](const std::string& prefix, GLenum pname) {
    double v[16];
    std::fill(std::begin(v), std::end(v), -1234.5);
    glGetDoublev(pname, v);
    add(prefix + "glGet " + hex(pname), v, 16);
  };
  for (GLenum p : kStatePnames) getd("", p);
  for (int i = 0; i < 6; ++i) {
    double eq[4] = {-7, -7, -7, -7};
    glGetClipPlane(static_cast<GLenum>(GL_CLIP_PLANE0 + i), eq);
    add("clip plane " + std::to_string(i), eq, 4);
  }
  for (int l = 0; l < 8; ++l)
    for (GLenum p : kLightPnames) {
      float v[4] = {-7, -7, -7, -7};
      glGetLightfv(static_cast<GLenum>(GL_LIGHT0 + l), p, v);
      const double d[4] = {v[0], v[1], v[2], v[3]};
      add("light " + std::to_string(l) + " " + hex(p), d, 4);
    }
  for (GLenum face : {GL_FRONT, GL_BACK})
    for (GLenum p : kMaterialPnames) {
      float v[4] = {-7, -7, -7, -7};
      glGetMaterialfv(face, p, v);
      const double d[4] = {v[0], v[1], v[2], v[3]};
      add("material " + hex(face) + " " + hex(p), d, 4);
    }
  GLint active = 0, client_active = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &client_active);
  for (int u = 0; u < 8; ++u) {
    const std::string unit = "unit " + std::to_string(u) + " ";
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
    for (GLenum p : {GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MATRIX, GL_TEXTURE_STACK_DEPTH, GL_TEXTURE_BINDING_2D,
                     GL_TEXTURE_BINDING_CUBE_MAP, GL_CURRENT_TEXTURE_COORDS, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                     GL_TEXTURE_GEN_Q})
      getd(unit, p);
    for (GLenum coord : {GL_S, GL_T, GL_R, GL_Q})
      for (GLenum p : {GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE}) {
        double v[4] = {-7, -7, -7, -7};
        glGetTexGendv(coord, p, v);
        add(unit + "texgen " + hex(coord) + " " + hex(p), v, 4);
      }
    for (GLenum p : kEnvPnames) {
      float v[4] = {-7, -7, -7, -7};
      glGetTexEnvfv(GL_TEXTURE_ENV, p, v);
      const double d[4] = {v[0], v[1], v[2], v[3]};
      add(unit + "env " + hex(p), d, 4);
    }
    float bias = -7;
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias);
    const double bd = bias;
    add(unit + "filter control lod bias", &bd, 1);
    for (GLenum target : {GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP}) {
      for (GLenum p : kTexPnames) {
        float v[4] = {-7, -7, -7, -7};
        glGetTexParameterfv(target, p, v);
        const double d[4] = {v[0], v[1], v[2], v[3]};
        add(unit + "texparameter " + hex(target) + " " + hex(p), d, 4);
      }
    }
    for (GLint level = 0; level < 3; ++level)
      for (GLenum p : {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_INTERNAL_FORMAT}) {
        GLint v = -7;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, level, p, &v);
        const double d = v;
        add(unit + "level " + std::to_string(level) + " " + hex(p), &d, 1);
      }
    glClientActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + u));
    for (GLenum p : {GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_TYPE,
                     GL_TEXTURE_COORD_ARRAY_STRIDE, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING})
      getd(unit, p);
    void* ptr = nullptr;
    glGetPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &ptr);
    const double pd = static_cast<double>(reinterpret_cast<std::uintptr_t>(ptr));
    add(unit + "texcoord pointer", &pd, 1);
  }
  glActiveTexture(static_cast<GLenum>(active));
  glClientActiveTexture(static_cast<GLenum>(client_active));
  for (GLenum p : kClientPointers) {
    void* ptr = nullptr;
    glGetPointerv(p, &ptr);
    const double pd = static_cast<double>(reinterpret_cast<std::uintptr_t>(ptr));
    add("pointer " + hex(p), &pd, 1);
  }
  for (GLuint name = 1; name <= 8; ++name) {
    const double t = glIsTexture(name), b = glIsBuffer(name);
    add("glIsTexture " + std::to_string(name), &t, 1);
    add("glIsBuffer " + std::to_string(name), &b, 1);
  }
  for (GLenum target : {GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER}) {
    GLint bound = 0;
    glGetIntegerv(target == GL_ARRAY_BUFFER ? GL_ARRAY_BUFFER_BINDING : GL_ELEMENT_ARRAY_BUFFER_BINDING, &bound);
    if (!bound) continue;
    for (GLenum p : {GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS, GL_BUFFER_MAPPED}) {
      GLint v = -7;
      glGetBufferParameteriv(target, p, &v);
      const double d = v;
      add("buffer " + hex(target) + " " + hex(p), &d, 1);
    }
  }
  // The bound 2D image of unit 0, when there is a small one.
  GLint w = 0, h = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
  if (w > 0 && h > 0 && w * h <= 4096) {
    std::vector<std::uint8_t> img(static_cast<std::size_t>(w) * h * 4 + 64);
    GLint align = 4;
    glGetIntegerv(GL_PACK_ALIGNMENT, &align);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    for (std::size_t i = 0; i < img.size(); ++i) {
      const double d = img[i];
      add("texel byte " + std::to_string(i), &d, 1);
    }
  }
  return s;
}

void expect_same(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.size(), b.size()) << "the snapshots differ in length";
  int shown = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].v == b[i].v || (std::isnan(a[i].v) && std::isnan(b[i].v))) continue;
    ADD_FAILURE() << a[i].what << ": " << a[i].v << " before, " << b[i].v << " after";
    if (++shown == 10) return;
  }
}

// ---- errors: every case starts from a fresh context ---------------------------------------------

struct ErrorCase {
  const char* name;
  void (*setup)();  // may be nullptr; must leave no error
  void (*call)();
  GLenum error;
};

std::ostream& operator<<(std::ostream& o, const ErrorCase& c) { return o << c.name; }

std::uint8_t g_bytes[4096];  // client memory for the cases' pointers
GLuint g_name = 0;
const GLfloat g_floats[4] = {0.5f, 0.5f, 0.5f, 1.0f};
GLfloat g_floats_out[16];
GLint g_ints_out[16];

void bind_texture_2x2() {
  glGenTextures(1, &g_name);
  glBindTexture(GL_TEXTURE_2D, g_name);
  const std::uint8_t px[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
}
void bind_buffer_16() {
  glGenBuffers(1, &g_name);
  glBindBuffer(GL_ARRAY_BUFFER, g_name);
  glBufferData(GL_ARRAY_BUFFER, 16, g_bytes, GL_STATIC_DRAW);
}

constexpr GLenum kBad = 0x1234;  // no GL token

const ErrorCase kErrorCases[] = {
    // enables and fixed-function state
    {"EnableBadCap", nullptr, [] { glEnable(kBad); }, GL_INVALID_ENUM},
    {"DisableBadCap", nullptr, [] { glDisable(kBad); }, GL_INVALID_ENUM},
    {"IsEnabledBadCap", nullptr, [] { (void)glIsEnabled(kBad); }, GL_INVALID_ENUM},
    {"ShadeModelBad", nullptr, [] { glShadeModel(GL_LINE); }, GL_INVALID_ENUM},
    // lighting
    {"EnableLight8", nullptr, [] { glEnable(GL_LIGHT0 + 8); }, GL_INVALID_ENUM},
    {"LightBadLight", nullptr, [] { glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1.0f); }, GL_INVALID_ENUM},
    {"LightBadPname", nullptr, [] { glLightf(GL_LIGHT0, kBad, 1.0f); }, GL_INVALID_ENUM},
    {"LightfAmbientIsAVector", nullptr, [] { glLightf(GL_LIGHT0, GL_AMBIENT, 1.0f); }, GL_INVALID_ENUM},
    {"LightiPositionIsAVector", nullptr, [] { glLighti(GL_LIGHT1, GL_POSITION, 1); }, GL_INVALID_ENUM},
    {"LightSpotExponentAbove128", nullptr, [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5f); }, GL_INVALID_VALUE},
    {"LightSpotExponentNegative", nullptr, [] { glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, -1); }, GL_INVALID_VALUE},
    {"LightSpotCutoff91", nullptr, [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 91.0f); }, GL_INVALID_VALUE},
    {"LightSpotCutoffNaN", nullptr, [] { glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, std::nanf("")); }, GL_INVALID_VALUE},
    {"LightNegativeAttenuation", nullptr, [] { glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, -0.5f); }, GL_INVALID_VALUE},
    {"LightModelBadPname", nullptr, [] { glLightModelf(kBad, 1.0f); }, GL_INVALID_ENUM},
    {"LightModelfAmbientIsAVector", nullptr, [] { glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1.0f); }, GL_INVALID_ENUM},
    {"LightModelBadColorControl", nullptr, [] { glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SPECULAR); }, GL_INVALID_ENUM},
    {"MaterialBadFace", nullptr, [] { glMaterialf(GL_FRONT_LEFT, GL_SHININESS, 1.0f); }, GL_INVALID_ENUM},
    {"MaterialBadPname", nullptr, [] { glMaterialfv(GL_FRONT, GL_POSITION, g_floats); }, GL_INVALID_ENUM},
    {"MaterialfAmbientIsAVector", nullptr, [] { glMaterialf(GL_FRONT, GL_AMBIENT, 1.0f); }, GL_INVALID_ENUM},
    {"MaterialShininessAbove128", nullptr, [] { glMateriali(GL_BACK, GL_SHININESS, 129); }, GL_INVALID_VALUE},
    {"ColorMaterialBadFace", nullptr, [] { glColorMaterial(GL_LEFT, GL_DIFFUSE); }, GL_INVALID_ENUM},
    {"ColorMaterialBadMode", nullptr, [] { glColorMaterial(GL_FRONT, GL_SHININESS); }, GL_INVALID_ENUM},
    {"GetLightBadLight", nullptr, [] { glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, g_floats_out); }, GL_INVALID_ENUM},
    {"GetLightBadPname", nullptr, [] { glGetLightiv(GL_LIGHT0, GL_SHININESS, g_ints_out); }, GL_INVALID_ENUM},
    {"GetMaterialFrontAndBack", nullptr, [] { glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, g_floats_out); }, GL_INVALID_ENUM},
    {"ClipPlaneBadPlane", nullptr,
     [] {
       const GLdouble eq[4] = {1, 0, 0, 0};
       glClipPlane(GL_CLIP_PLANE0 + 6, eq);
     },
     GL_INVALID_ENUM},
    {"EnableClipPlane6", nullptr, [] { glEnable(GL_CLIP_PLANE0 + 6); }, GL_INVALID_ENUM},
    {"GetClipPlaneBadPlane", nullptr,
     [] {
       GLdouble eq[4];
       glGetClipPlane(GL_LIGHT0, eq);
     },
     GL_INVALID_ENUM},
    {"PointSizeZero", nullptr, [] { glPointSize(0.0f); }, GL_INVALID_VALUE},
    {"PointSizeNaN", nullptr, [] { glPointSize(std::nanf("")); }, GL_INVALID_VALUE},
    {"PointParameterBadPname", nullptr, [] { glPointParameterf(kBad, 1.0f); }, GL_INVALID_ENUM},
    {"PointParameterNegativeMin", nullptr, [] { glPointParameterf(GL_POINT_SIZE_MIN, -1.0f); }, GL_INVALID_VALUE},
    {"PointParameterNegativeThreshold", nullptr, [] { glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, -2); }, GL_INVALID_VALUE},
    {"PointParameterfAttenuationIsAVector", nullptr, [] { glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f); }, GL_INVALID_ENUM},
    {"ProvokingVertexBad", nullptr, [] { glProvokingVertexEXT(GL_FIRST_VERTEX_CONVENTION + 7); }, GL_INVALID_ENUM},
    {"TexGenBadCoord", nullptr, [] { glTexGeni(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR); }, GL_INVALID_ENUM},
    {"TexGenBadPname", nullptr, [] { glTexGeni(GL_S, kBad, GL_OBJECT_LINEAR); }, GL_INVALID_ENUM},
    {"TexGenBadMode", nullptr, [] { glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR); }, GL_INVALID_ENUM},
    {"TexGenSphereMapForR", nullptr, [] { glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); }, GL_INVALID_ENUM},
    {"TexGenReflectionMapForQ", nullptr, [] { glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP); }, GL_INVALID_ENUM},
    {"TexGenNormalMapForQ", nullptr, [] { glTexGenf(GL_Q, GL_TEXTURE_GEN_MODE, static_cast<GLfloat>(GL_NORMAL_MAP)); }, GL_INVALID_ENUM},
    {"TexGenfPlaneIsAVector", nullptr, [] { glTexGenf(GL_T, GL_OBJECT_PLANE, 1.0f); }, GL_INVALID_ENUM},
    {"GetTexGenBadCoord", nullptr, [] { glGetTexGenfv(kBad, GL_TEXTURE_GEN_MODE, g_floats_out); }, GL_INVALID_ENUM},
    {"GetTexGenBadPname", nullptr, [] { glGetTexGeniv(GL_S, GL_TEXTURE_ENV_MODE, g_ints_out); }, GL_INVALID_ENUM},
    {"GetMaterialBadPname", nullptr, [] { glGetMaterialiv(GL_FRONT, GL_SPOT_CUTOFF, g_ints_out); }, GL_INVALID_ENUM},
    {"CullFaceBad", nullptr, [] { glCullFace(GL_CW); }, GL_INVALID_ENUM},
    {"FrontFaceBad", nullptr, [] { glFrontFace(GL_FRONT); }, GL_INVALID_ENUM},
    {"DepthFuncBad", nullptr, [] { glDepthFunc(GL_ADD); }, GL_INVALID_ENUM},
    {"AlphaFuncBad", nullptr, [] { glAlphaFunc(GL_BLEND, 0.5f); }, GL_INVALID_ENUM},
    {"BlendFuncBadSrc", nullptr, [] { glBlendFunc(kBad, GL_ONE); }, GL_INVALID_ENUM},
    {"BlendFuncSaturateAsDst", nullptr, [] { glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE); }, GL_INVALID_ENUM},
    {"BlendFuncSeparateBadAlpha", nullptr, [] { glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, kBad); }, GL_INVALID_ENUM},
    {"BlendEquationBad", nullptr, [] { glBlendEquation(GL_ADD); }, GL_INVALID_ENUM},
    {"BlendEquationSeparateBad", nullptr, [] { glBlendEquationSeparate(GL_FUNC_ADD, GL_ADD); }, GL_INVALID_ENUM},
    {"HintBadMode", nullptr, [] { glHint(GL_FOG_HINT, GL_ADD); }, GL_INVALID_ENUM},
    {"HintBadTarget", nullptr, [] { glHint(kBad, GL_NICEST); }, GL_INVALID_ENUM},
    {"FogModeBad", nullptr, [] { glFogi(GL_FOG_MODE, GL_ADD); }, GL_INVALID_ENUM},
    {"FogDensityNegative", nullptr, [] { glFogf(GL_FOG_DENSITY, -1.0f); }, GL_INVALID_VALUE},
    {"FogBadPname", nullptr, [] { glFogf(kBad, 1.0f); }, GL_INVALID_ENUM},
    {"FogCoordSrcBad", nullptr, [] { glFogi(GL_FOG_COORD_SRC, GL_ADD); }, GL_INVALID_ENUM},
    {"DrawBufferBad", nullptr, [] { glDrawBuffer(kBad); }, GL_INVALID_ENUM},
    {"DrawBufferBackOfSingleBuffered", nullptr, [] { glDrawBuffer(GL_BACK); }, GL_INVALID_OPERATION},
    {"DrawBufferAux0", nullptr, [] { glDrawBuffer(GL_AUX0); }, GL_INVALID_OPERATION},
    {"ReadBufferBad", nullptr, [] { glReadBuffer(kBad); }, GL_INVALID_ENUM},
    {"ReadBufferBackOfSingleBuffered", nullptr, [] { glReadBuffer(GL_BACK); }, GL_INVALID_OPERATION},
    {"ClearBadBits", nullptr, [] { glClear(GL_COLOR_BUFFER_BIT | 0x1); }, GL_INVALID_VALUE},
    {"ViewportNegativeWidth", nullptr, [] { glViewport(0, 0, -1, 4); }, GL_INVALID_VALUE},
    {"ViewportNegativeHeight", nullptr, [] { glViewport(1, 1, 4, -4); }, GL_INVALID_VALUE},
    {"ScissorNegativeWidth", nullptr, [] { glScissor(0, 0, -1, 4); }, GL_INVALID_VALUE},
    {"ScissorNegativeHeight", nullptr, [] { glScissor(0, 0, 4, -1); }, GL_INVALID_VALUE},
    // matrices
    {"MatrixModeBad", nullptr, [] { glMatrixMode(kBad); }, GL_INVALID_ENUM},
    {"OrthoLeftEqualsRight", nullptr, [] { glOrtho(1, 1, 0, 1, -1, 1); }, GL_INVALID_VALUE},
    {"OrthoNearEqualsFar", nullptr, [] { glOrtho(0, 1, 0, 1, 2, 2); }, GL_INVALID_VALUE},
    {"FrustumNearZero", nullptr, [] { glFrustum(-1, 1, -1, 1, 0, 10); }, GL_INVALID_VALUE},
    {"FrustumFarNegative", nullptr, [] { glFrustum(-1, 1, -1, 1, 1, -10); }, GL_INVALID_VALUE},
    {"FrustumBottomEqualsTop", nullptr, [] { glFrustum(-1, 1, 1, 1, 1, 10); }, GL_INVALID_VALUE},
    {"PushModelviewOverflow",
     [] {
       GLint max = 0;
       glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max);
       glTranslatef(1, 2, 3);
       for (GLint i = 1; i < max; ++i) glPushMatrix();
     },
     [] { glPushMatrix(); }, GL_STACK_OVERFLOW},
    {"PushProjectionOverflow",
     [] {
       GLint max = 0;
       glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max);
       glMatrixMode(GL_PROJECTION);
       for (GLint i = 1; i < max; ++i) glPushMatrix();
     },
     [] { glPushMatrix(); }, GL_STACK_OVERFLOW},
    {"PushTextureOverflow",
     [] {
       GLint max = 0;
       glGetIntegerv(GL_MAX_TEXTURE_STACK_DEPTH, &max);
       glActiveTexture(GL_TEXTURE3);
       glMatrixMode(GL_TEXTURE);
       for (GLint i = 1; i < max; ++i) glPushMatrix();
     },
     [] { glPushMatrix(); }, GL_STACK_OVERFLOW},
    {"PopModelviewUnderflow", [] { glTranslatef(1, 2, 3); }, [] { glPopMatrix(); }, GL_STACK_UNDERFLOW},
    {"PopProjectionUnderflow", [] { glMatrixMode(GL_PROJECTION); }, [] { glPopMatrix(); }, GL_STACK_UNDERFLOW},
    {"PopTextureUnderflow", [] { glMatrixMode(GL_TEXTURE); }, [] { glPopMatrix(); }, GL_STACK_UNDERFLOW},
    {"PopModelviewUnderflowAfterPushPop",
     [] {
       glPushMatrix();
       glPopMatrix();
     },
     [] { glPopMatrix(); }, GL_STACK_UNDERFLOW},
    {"PushAttribOverflow",
     [] {
       GLint max = 0;
       glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
       for (GLint i = 0; i < max; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);
       glEnable(GL_BLEND);
     },
     [] { glPushAttrib(GL_ALL_ATTRIB_BITS); }, GL_STACK_OVERFLOW},
    {"PopAttribUnderflow", [] { glEnable(GL_BLEND); }, [] { glPopAttrib(); }, GL_STACK_UNDERFLOW},
    {"PushClientAttribOverflow",
     [] {
       GLint max = 0;
       glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max);
       for (GLint i = 0; i < max; ++i) glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
     },
     [] { glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS); }, GL_STACK_OVERFLOW},
    {"PopClientAttribUnderflow", [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 1); }, [] { glPopClientAttrib(); }, GL_STACK_UNDERFLOW},
    // textures
    {"BindTextureBadTarget", nullptr, [] { glBindTexture(kBad, 1); }, GL_INVALID_ENUM},
    {"BindTextureOtherTarget", bind_texture_2x2, [] { glBindTexture(GL_TEXTURE_CUBE_MAP, g_name); }, GL_INVALID_OPERATION},
    {"GenTexturesNegative", nullptr, [] { glGenTextures(-1, nullptr); }, GL_INVALID_VALUE},
    {"DeleteTexturesNegative", bind_texture_2x2, [] { glDeleteTextures(-1, &g_name); }, GL_INVALID_VALUE},
    {"TexImageBadTarget", nullptr, [] { glTexImage2D(kBad, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_ENUM},
    {"TexImageNegativeLevel", nullptr, [] { glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_VALUE},
    {"TexImageLevelAboveLog2Max", nullptr,
     [] {
       GLint max = 0;
       glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
       GLint level = 0;
       while ((1 << level) < max) ++level;
       glTexImage2D(GL_TEXTURE_2D, level + 1, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes);
     },
     GL_INVALID_VALUE},
    {"TexImageNegativeWidth", nullptr, [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_VALUE},
    {"TexImageNegativeHeight", nullptr, [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, -2, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_VALUE},
    {"TexImageTooWide", nullptr,
     [] {
       GLint max = 0;
       glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
       glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2 * max, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
     },
     GL_INVALID_VALUE},
    {"TexImageBorder2", nullptr, [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_VALUE},
    {"TexImageInternalFormat5", nullptr, [] { glTexImage2D(GL_TEXTURE_2D, 0, 5, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_VALUE},
    {"TexImageInternalFormatBad", nullptr,
     [] { glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(kBad), 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"TexImageBadFormat", nullptr, [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, kBad, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_ENUM},
    {"TexImageBadType", nullptr, [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, kBad, g_bytes); }, GL_INVALID_ENUM},
    {"TexImageBitmapWithRgba", nullptr, [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_BITMAP, g_bytes); },
     GL_INVALID_ENUM},
    {"TexImagePacked565WithRgba", nullptr,
     [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, g_bytes); }, GL_INVALID_OPERATION},
    {"TexImagePacked4444WithRgb", nullptr,
     [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, g_bytes); }, GL_INVALID_OPERATION},
    {"TexImageCubeFaceNotSquare", nullptr,
     [] { glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"TexImageCubeMapTargetItself", nullptr,
     [] { glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_ENUM},
    {"TexSubImageNoImage", nullptr, [] { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_OPERATION},
    {"TexSubImageOutside", bind_texture_2x2,
     [] { glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"TexSubImageNegativeOffset", bind_texture_2x2,
     [] { glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"TexSubImageNegativeWidth", bind_texture_2x2,
     [] { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"TexSubImageNegativeLevel", bind_texture_2x2,
     [] { glTexSubImage2D(GL_TEXTURE_2D, -1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"TexSubImageBadFormat", bind_texture_2x2,
     [] { glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, kBad, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_ENUM},
    {"TexSubImageBadTarget", bind_texture_2x2,
     [] { glTexSubImage2D(kBad, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_ENUM},
    {"CopyTexImageNegativeWidth", nullptr, [] { glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, -1, 1, 0); }, GL_INVALID_VALUE},
    {"CopyTexImageNegativeLevel", nullptr, [] { glCopyTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 0, 0, 1, 1, 0); }, GL_INVALID_VALUE},
    {"CopyTexImageBadTarget", nullptr, [] { glCopyTexImage2D(kBad, 0, GL_RGBA, 0, 0, 1, 1, 0); }, GL_INVALID_ENUM},
    {"CopyTexSubImageOutside", bind_texture_2x2, [] { glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 2, 2); }, GL_INVALID_VALUE},
    {"CopyTexSubImageNoImage", nullptr, [] { glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 1, 1); }, GL_INVALID_OPERATION},
    {"TexParameterBadTarget", nullptr, [] { glTexParameteri(kBad, GL_TEXTURE_MIN_FILTER, GL_NEAREST); }, GL_INVALID_ENUM},
    {"TexParameterBadPname", nullptr, [] { glTexParameteri(GL_TEXTURE_2D, kBad, GL_NEAREST); }, GL_INVALID_ENUM},
    {"TexParameterMinFilterBad", nullptr, [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT); }, GL_INVALID_ENUM},
    {"TexParameterMagFilterMipmap", nullptr,
     [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR); }, GL_INVALID_ENUM},
    {"TexParameterWrapBad", nullptr, [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_NEAREST); }, GL_INVALID_ENUM},
    {"TexParameterCubeWrapTBad", nullptr, [] { glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_LINEAR); }, GL_INVALID_ENUM},
    {"GetTexParameterBadPname", nullptr,
     [] {
       GLint v[4];
       glGetTexParameteriv(GL_TEXTURE_2D, kBad, v);
     },
     GL_INVALID_ENUM},
    {"GetTexParameterBadTarget", nullptr,
     [] {
       GLint v[4];
       glGetTexParameteriv(kBad, GL_TEXTURE_MIN_FILTER, v);
     },
     GL_INVALID_ENUM},
    {"GetTexLevelParameterNegativeLevel", nullptr,
     [] {
       GLint v;
       glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, &v);
     },
     GL_INVALID_VALUE},
    {"GetTexLevelParameterBadPname", nullptr,
     [] {
       GLint v;
       glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, kBad, &v);
     },
     GL_INVALID_ENUM},
    {"GetTexImageNegativeLevel", bind_texture_2x2, [] { glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_VALUE},
    {"GetTexImageBadFormat", bind_texture_2x2, [] { glGetTexImage(GL_TEXTURE_2D, 0, kBad, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_ENUM},
    {"GetTexImageBadType", bind_texture_2x2, [] { glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, kBad, g_bytes); }, GL_INVALID_ENUM},
    {"GetTexImageBadTarget", bind_texture_2x2, [] { glGetTexImage(kBad, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_ENUM},
    {"TexEnvBadTarget", nullptr, [] { glTexEnvi(kBad, GL_TEXTURE_ENV_MODE, GL_MODULATE); }, GL_INVALID_ENUM},
    {"TexEnvBadPname", nullptr, [] { glTexEnvi(GL_TEXTURE_ENV, kBad, GL_MODULATE); }, GL_INVALID_ENUM},
    {"TexEnvModeBad", nullptr, [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_SUBTRACT); }, GL_INVALID_ENUM},
    {"TexEnvCombineRgbBad", nullptr, [] { glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DECAL); }, GL_INVALID_ENUM},
    {"TexEnvCombineAlphaDot3", nullptr, [] { glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB); }, GL_INVALID_ENUM},
    {"TexEnvSourceBad", nullptr, [] { glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_ZERO); }, GL_INVALID_ENUM},
    {"TexEnvOperandBad", nullptr, [] { glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ONE); }, GL_INVALID_ENUM},
    {"TexEnvAlphaOperandColor", nullptr, [] { glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR); }, GL_INVALID_ENUM},
    {"TexEnvRgbScale3", nullptr, [] { glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f); }, GL_INVALID_VALUE},
    {"TexEnvAlphaScaleHalf", nullptr, [] { glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.5f); }, GL_INVALID_VALUE},
    {"GetTexEnvBadPname", nullptr,
     [] {
       GLint v[4];
       glGetTexEnviv(GL_TEXTURE_ENV, kBad, v);
     },
     GL_INVALID_ENUM},
    {"ActiveTextureBeyondUnits", nullptr,
     [] {
       GLint units = 0;
       glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
       glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + units));
     },
     GL_INVALID_ENUM},
    {"ActiveTextureBad", nullptr, [] { glActiveTexture(kBad); }, GL_INVALID_ENUM},
    {"ClientActiveTextureBeyondUnits", nullptr,
     [] {
       GLint units = 0;
       glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
       glClientActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + units));
     },
     GL_INVALID_ENUM},
    {"MultiTexCoordBadUnit", nullptr, [] { glMultiTexCoord2f(GL_TEXTURE0 + 31, 0.5f, 0.5f); }, GL_INVALID_ENUM},
    // pixel store
    {"PixelStoreAlignment3", nullptr, [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 3); }, GL_INVALID_VALUE},
    {"PixelStorePackAlignment0", nullptr, [] { glPixelStorei(GL_PACK_ALIGNMENT, 0); }, GL_INVALID_VALUE},
    {"PixelStoreRowLengthNegative", nullptr, [] { glPixelStorei(GL_UNPACK_ROW_LENGTH, -1); }, GL_INVALID_VALUE},
    {"PixelStoreSkipRowsNegative", nullptr, [] { glPixelStorei(GL_PACK_SKIP_ROWS, -1); }, GL_INVALID_VALUE},
    {"PixelStoreSkipPixelsNegative", nullptr, [] { glPixelStoref(GL_UNPACK_SKIP_PIXELS, -3.0f); }, GL_INVALID_VALUE},
    {"PixelStoreBadPname", nullptr, [] { glPixelStorei(kBad, 1); }, GL_INVALID_ENUM},
    // queries
    {"GetIntegerBadPname", nullptr,
     [] {
       GLint v[16];
       glGetIntegerv(kBad, v);
     },
     GL_INVALID_ENUM},
    {"GetFloatBadPname", nullptr,
     [] {
       GLfloat v[16];
       glGetFloatv(kBad, v);
     },
     GL_INVALID_ENUM},
    {"GetBooleanBadPname", nullptr,
     [] {
       GLboolean v[16];
       glGetBooleanv(kBad, v);
     },
     GL_INVALID_ENUM},
    {"GetDoubleBadPname", nullptr,
     [] {
       GLdouble v[16];
       glGetDoublev(kBad, v);
     },
     GL_INVALID_ENUM},
    {"GetStringBadName", nullptr, [] { (void)glGetString(kBad); }, GL_INVALID_ENUM},
    {"GetPointerBadPname", nullptr,
     [] {
       void* p;
       glGetPointerv(kBad, &p);
     },
     GL_INVALID_ENUM},
    // glReadPixels
    {"ReadPixelsNegativeWidth", nullptr, [] { glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"ReadPixelsNegativeHeight", nullptr, [] { glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"ReadPixelsBadFormat", nullptr, [] { glReadPixels(0, 0, 1, 1, kBad, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_ENUM},
    {"ReadPixelsBadType", nullptr, [] { glReadPixels(0, 0, 1, 1, GL_RGBA, kBad, g_bytes); }, GL_INVALID_ENUM},
    {"ReadPixelsPacked332WithRgba", nullptr, [] { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE_3_3_2, g_bytes); },
     GL_INVALID_OPERATION},
    {"ReadPixelsPacked8888WithRgb", nullptr, [] { glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_INT_8_8_8_8, g_bytes); },
     GL_INVALID_OPERATION},
    // client arrays and draws
    {"VertexPointerSize1", nullptr, [] { glVertexPointer(1, GL_FLOAT, 0, g_bytes); }, GL_INVALID_VALUE},
    {"VertexPointerNegativeStride", nullptr, [] { glVertexPointer(3, GL_FLOAT, -4, g_bytes); }, GL_INVALID_VALUE},
    {"VertexPointerByte", nullptr, [] { glVertexPointer(3, GL_BYTE, 0, g_bytes); }, GL_INVALID_ENUM},
    {"ColorPointerSize2", nullptr, [] { glColorPointer(2, GL_FLOAT, 0, g_bytes); }, GL_INVALID_VALUE},
    {"ColorPointerBadType", nullptr, [] { glColorPointer(4, kBad, 0, g_bytes); }, GL_INVALID_ENUM},
    {"TexCoordPointerSize5", nullptr, [] { glTexCoordPointer(5, GL_FLOAT, 0, g_bytes); }, GL_INVALID_VALUE},
    {"TexCoordPointerUnsignedByte", nullptr, [] { glTexCoordPointer(2, GL_UNSIGNED_BYTE, 0, g_bytes); }, GL_INVALID_ENUM},
    {"NormalPointerUnsignedByte", nullptr, [] { glNormalPointer(GL_UNSIGNED_BYTE, 0, g_bytes); }, GL_INVALID_ENUM},
    {"SecondaryColorPointerSize4", nullptr, [] { glSecondaryColorPointer(4, GL_FLOAT, 0, g_bytes); }, GL_INVALID_VALUE},
    {"FogCoordPointerInt", nullptr, [] { glFogCoordPointer(GL_INT, 0, g_bytes); }, GL_INVALID_ENUM},
    {"EnableClientStateBad", nullptr, [] { glEnableClientState(GL_BLEND); }, GL_INVALID_ENUM},
    {"DisableClientStateBad", nullptr, [] { glDisableClientState(kBad); }, GL_INVALID_ENUM},
    {"InterleavedArraysBad", nullptr, [] { glInterleavedArrays(GL_RGBA, 0, g_bytes); }, GL_INVALID_ENUM},
    {"InterleavedArraysNegativeStride", nullptr, [] { glInterleavedArrays(GL_V3F, -1, g_bytes); }, GL_INVALID_VALUE},
    {"DrawArraysBadMode", nullptr, [] { glDrawArrays(kBad, 0, 3); }, GL_INVALID_ENUM},
    {"DrawArraysNegativeCount", nullptr, [] { glDrawArrays(GL_TRIANGLES, 0, -1); }, GL_INVALID_VALUE},
    {"DrawElementsBadMode", nullptr, [] { glDrawElements(kBad, 3, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_ENUM},
    {"DrawElementsNegativeCount", nullptr, [] { glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_BYTE, g_bytes); }, GL_INVALID_VALUE},
    {"DrawElementsFloatIndices", nullptr, [] { glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, g_bytes); }, GL_INVALID_ENUM},
    {"DrawRangeElementsEndBeforeStart", nullptr, [] { glDrawRangeElements(GL_TRIANGLES, 5, 4, 3, GL_UNSIGNED_BYTE, g_bytes); },
     GL_INVALID_VALUE},
    {"MultiDrawArraysNegativePrimcount", nullptr,
     [] {
       const GLint first[1] = {0};
       const GLsizei count[1] = {3};
       glMultiDrawArrays(GL_TRIANGLES, first, count, -1);
     },
     GL_INVALID_VALUE},
    {"DrawArraysWhileArrayBufferMapped",
     [] {
       bind_buffer_16();
       glVertexPointer(2, GL_FLOAT, 0, nullptr);
       glEnableClientState(GL_VERTEX_ARRAY);
       (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
     },
     [] { glDrawArrays(GL_TRIANGLES, 0, 3); }, GL_INVALID_OPERATION},
    {"DrawArraysBeyondBufferObject",
     [] {
       bind_buffer_16();
       glVertexPointer(2, GL_FLOAT, 0, nullptr);  // 16 bytes: elements 0 and 1
       glEnableClientState(GL_VERTEX_ARRAY);
     },
     [] { glDrawArrays(GL_TRIANGLES, 0, 3); }, GL_INVALID_OPERATION},
    {"BeginBadMode", nullptr, [] { glBegin(kBad); }, GL_INVALID_ENUM},
    {"EndWithoutBegin", nullptr, [] { glEnd(); }, GL_INVALID_OPERATION},
    {"BeginInsideBegin", nullptr,
     [] {
       glBegin(GL_TRIANGLES);
       glBegin(GL_QUADS);
       glEnd();
     },
     GL_INVALID_OPERATION},
    // buffer objects
    {"GenBuffersNegative", nullptr, [] { glGenBuffers(-1, nullptr); }, GL_INVALID_VALUE},
    {"DeleteBuffersNegative", bind_buffer_16, [] { glDeleteBuffers(-1, &g_name); }, GL_INVALID_VALUE},
    {"BindBufferBadTarget", nullptr, [] { glBindBuffer(kBad, 1); }, GL_INVALID_ENUM},
    {"BufferDataBadTarget", bind_buffer_16, [] { glBufferData(kBad, 4, g_bytes, GL_STATIC_DRAW); }, GL_INVALID_ENUM},
    {"BufferDataNegativeSize", bind_buffer_16, [] { glBufferData(GL_ARRAY_BUFFER, -1, g_bytes, GL_STATIC_DRAW); }, GL_INVALID_VALUE},
    {"BufferDataBadUsage", bind_buffer_16, [] { glBufferData(GL_ARRAY_BUFFER, 4, g_bytes, GL_READ_ONLY); }, GL_INVALID_ENUM},
    {"BufferDataBufferZero", nullptr, [] { glBufferData(GL_ARRAY_BUFFER, 4, g_bytes, GL_STATIC_DRAW); }, GL_INVALID_OPERATION},
    {"BufferSubDataOutside", bind_buffer_16, [] { glBufferSubData(GL_ARRAY_BUFFER, 8, 9, g_bytes); }, GL_INVALID_VALUE},
    {"BufferSubDataNegativeOffset", bind_buffer_16, [] { glBufferSubData(GL_ARRAY_BUFFER, -1, 1, g_bytes); }, GL_INVALID_VALUE},
    {"BufferSubDataMapped",
     [] {
       bind_buffer_16();
       (void)glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
     },
     [] { glBufferSubData(GL_ARRAY_BUFFER, 0, 4, g_bytes); }, GL_INVALID_OPERATION},
    {"GetBufferSubDataOutside", bind_buffer_16, [] { glGetBufferSubData(GL_ARRAY_BUFFER, 0, 17, g_bytes); }, GL_INVALID_VALUE},
    {"MapBufferBadAccess", bind_buffer_16, [] { (void)glMapBuffer(GL_ARRAY_BUFFER, GL_STATIC_DRAW); }, GL_INVALID_ENUM},
    {"MapBufferTwice",
     [] {
       bind_buffer_16();
       (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
     },
     [] { (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE); }, GL_INVALID_OPERATION},
    {"MapBufferZero", nullptr, [] { (void)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY); }, GL_INVALID_OPERATION},
    {"UnmapBufferNotMapped", bind_buffer_16, [] { (void)glUnmapBuffer(GL_ARRAY_BUFFER); }, GL_INVALID_OPERATION},
    {"GetBufferParameterBadPname", bind_buffer_16,
     [] {
       GLint v;
       glGetBufferParameteriv(GL_ARRAY_BUFFER, kBad, &v);
     },
     GL_INVALID_ENUM},
    {"GetBufferPointerBadPname", bind_buffer_16,
     [] {
       void* p;
       glGetBufferPointerv(GL_ARRAY_BUFFER, kBad, &p);
     },
     GL_INVALID_ENUM},
    // compressed textures: GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0, so every format is refused
    {"CompressedTexImageAnyFormat", nullptr,
     [] { glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, g_bytes); }, GL_INVALID_ENUM},
};

class GlError : public Gl, public ::testing::WithParamInterface<ErrorCase> {};

TEST_P(GlError, RaisesItAndChangesNoState) {
  const ErrorCase& c = GetParam();
  if (c.setup) c.setup();
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "the setup raised an error";
  const Snapshot before = snapshot();
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "the snapshot raised an error";
  c.call();
  EXPECT_EQ(hex(glGetError()), hex(c.error));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "glGetError must reset the flag";
  expect_same(before, snapshot());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Cases, GlError, ::testing::ValuesIn(kErrorCases),
                         [](const ::testing::TestParamInfo<ErrorCase>& i) { return std::string(i.param.name); });

// A negative or non-integral value is checked as a number before it is read as an enum or a
// level (an early version converted it to GLenum first: undefined, UBSan stopped here).
TEST_F(Gl, TexParameterNegativeLevelsAreInvalidValue) {
  const Snapshot before = snapshot();
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_VALUE));
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1.0f);
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_VALUE));
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -4.0f);  // valid
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000.0f);  // back to the default
  expect_same(before, snapshot());
}

// The snapshot sees what the cases' calls would change if they were accepted.
TEST_F(Gl, SnapshotSeesEveryKindOfChange) {
  const std::vector<std::pair<const char*, void (*)()>> changes = {
      {"enable", [] { glEnable(GL_BLEND); }},
      {"matrix", [] { glTranslatef(1, 0, 0); }},
      {"push", [] { glPushMatrix(); }},
      {"texture matrix of unit 3",
       [] {
         glActiveTexture(GL_TEXTURE3);
         glMatrixMode(GL_TEXTURE);
         glScalef(2, 2, 2);
         glMatrixMode(GL_MODELVIEW);
         glActiveTexture(GL_TEXTURE0);
       }},
      {"viewport", [] { glViewport(1, 2, 3, 4); }},
      {"texture image", bind_texture_2x2},
      {"texel", [] {
         bind_texture_2x2();
         const std::uint8_t px[4] = {99, 99, 99, 99};
         glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
       }},
      {"buffer", bind_buffer_16},
      {"pixel store", [] { glPixelStorei(GL_PACK_SKIP_ROWS, 2); }},
      {"tex env of unit 5",
       [] {
         glActiveTexture(GL_TEXTURE5);
         glTexEnvi(GL_TEXTURE_ENV, GL_RGB_SCALE, 2);
         glActiveTexture(GL_TEXTURE0);
       }},
      {"client attrib", [] { glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT); }},
      {"current texcoord of unit 7", [] { glMultiTexCoord2f(GL_TEXTURE7, 0.25f, 0.5f); }},
  };
  for (const auto& [name, change] : changes) {
    SCOPED_TRACE(name);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    const Snapshot before = snapshot();
    change();
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const Snapshot after = snapshot();
    bool differs = before.size() != after.size();
    for (std::size_t i = 0; !differs && i < before.size(); ++i) differs = before[i].v != after[i].v;
    EXPECT_TRUE(differs);
  }
}

// ---- between glBegin and glEnd ------------------------------------------------------------------

struct BeginEndCase {
  const char* name;
  void (*call)();
};
std::ostream& operator<<(std::ostream& o, const BeginEndCase& c) { return o << c.name; }

const BeginEndCase kOutsideOnly[] = {
    {"Enable", [] { glEnable(GL_BLEND); }},
    {"Light", [] { glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f); }},
    {"LightModel", [] { glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1); }},
    {"ColorMaterial", [] { glColorMaterial(GL_FRONT, GL_DIFFUSE); }},
    {"GetLight", [] { glGetLightfv(GL_LIGHT0, GL_AMBIENT, g_floats_out); }},
    {"GetMaterial", [] { glGetMaterialfv(GL_FRONT, GL_AMBIENT, g_floats_out); }},
    {"TexGen", [] { glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP); }},
    {"ProvokingVertex", [] { glProvokingVertexEXT(GL_FIRST_VERTEX_CONVENTION); }},
    {"PolygonOffset", [] { glPolygonOffset(1.0f, 2.0f); }},
    {"PointSize", [] { glPointSize(4.0f); }},
    {"PointParameter", [] { glPointParameterf(GL_POINT_SIZE_MAX, 4.0f); }},
    {"ClipPlane",
     [] {
       const GLdouble eq[4] = {1, 0, 0, 0};
       glClipPlane(GL_CLIP_PLANE2, eq);
     }},
    {"GetClipPlane",
     [] {
       GLdouble eq[4];
       glGetClipPlane(GL_CLIP_PLANE2, eq);
     }},
    {"GetTexGen", [] { glGetTexGenfv(GL_S, GL_EYE_PLANE, g_floats_out); }},
    {"Disable", [] { glDisable(GL_DITHER); }},
    {"IsEnabled", [] { (void)glIsEnabled(GL_BLEND); }},
    {"MatrixMode", [] { glMatrixMode(GL_PROJECTION); }},
    {"LoadIdentity", [] { glLoadIdentity(); }},
    {"Translate", [] { glTranslatef(1, 2, 3); }},
    {"Rotate", [] { glRotatef(30, 0, 0, 1); }},
    {"Scale", [] { glScaled(2, 2, 2); }},
    {"LoadMatrix",
     [] {
       const GLfloat m[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
       glLoadMatrixf(m);
     }},
    {"MultTransposeMatrix",
     [] {
       const GLdouble m[16] = {1, 0, 0, 5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
       glMultTransposeMatrixd(m);
     }},
    {"Ortho", [] { glOrtho(0, 8, 0, 8, -1, 1); }},
    {"Frustum", [] { glFrustum(-1, 1, -1, 1, 1, 10); }},
    {"PushMatrix", [] { glPushMatrix(); }},
    {"PopMatrix", [] { glPopMatrix(); }},
    {"PushAttrib", [] { glPushAttrib(GL_ALL_ATTRIB_BITS); }},
    {"PopAttrib", [] { glPopAttrib(); }},
    {"Viewport", [] { glViewport(1, 2, 3, 4); }},
    {"Scissor", [] { glScissor(1, 2, 3, 4); }},
    {"DepthRange", [] { glDepthRange(0.25, 0.75); }},
    {"BlendFunc", [] { glBlendFunc(GL_ONE, GL_ONE); }},
    {"BlendEquation", [] { glBlendEquation(GL_FUNC_SUBTRACT); }},
    {"BlendColor", [] { glBlendColor(1, 1, 1, 1); }},
    {"AlphaFunc", [] { glAlphaFunc(GL_GREATER, 0.5f); }},
    {"DepthFunc", [] { glDepthFunc(GL_ALWAYS); }},
    {"DepthMask", [] { glDepthMask(GL_FALSE); }},
    {"ColorMask", [] { glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE); }},
    {"ShadeModel", [] { glShadeModel(GL_FLAT); }},
    {"CullFace", [] { glCullFace(GL_FRONT); }},
    {"FrontFace", [] { glFrontFace(GL_CW); }},
    {"Fog", [] { glFogf(GL_FOG_DENSITY, 0.5f); }},
    {"Hint", [] { glHint(GL_FOG_HINT, GL_NICEST); }},
    {"ClearColor", [] { glClearColor(1, 0, 0, 1); }},
    {"ClearDepth", [] { glClearDepth(0.5); }},
    {"Clear", [] { glClear(GL_COLOR_BUFFER_BIT); }},
    {"DrawBuffer", [] { glDrawBuffer(GL_NONE); }},
    {"GenTextures",
     [] {
       GLuint t;
       glGenTextures(1, &t);
     }},
    {"BindTexture", [] { glBindTexture(GL_TEXTURE_2D, 3); }},
    {"TexImage2D", [] { glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }},
    {"TexParameter", [] { glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST); }},
    {"TexEnv", [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE); }},
    {"ActiveTexture", [] { glActiveTexture(GL_TEXTURE1); }},
    {"PixelStore", [] { glPixelStorei(GL_UNPACK_ALIGNMENT, 1); }},
    {"ReadPixels", [] { glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, g_bytes); }},
    {"GetIntegerv",
     [] {
       GLint v[16];
       glGetIntegerv(GL_VIEWPORT, v);
     }},
    {"GetString", [] { (void)glGetString(GL_VENDOR); }},
    {"GenBuffers",
     [] {
       GLuint b;
       glGenBuffers(1, &b);
     }},
    {"BindBuffer", [] { glBindBuffer(GL_ARRAY_BUFFER, 2); }},
    {"DrawArrays", [] { glDrawArrays(GL_TRIANGLES, 0, 3); }},
    {"DrawElements", [] { glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, g_bytes); }},
    {"Finish", [] { glFinish(); }},
    {"Flush", [] { glFlush(); }},
};

class GlBeginEnd : public Gl, public ::testing::WithParamInterface<BeginEndCase> {};

TEST_P(GlBeginEnd, IsInvalidOperationAndIgnored) {
  const Snapshot before = snapshot();
  glBegin(GL_TRIANGLES);
  GetParam().call();
  glEnd();
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_OPERATION));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  expect_same(before, snapshot());
}

INSTANTIATE_TEST_SUITE_P(Calls, GlBeginEnd, ::testing::ValuesIn(kOutsideOnly),
                         [](const ::testing::TestParamInfo<BeginEndCase>& i) { return std::string(i.param.name); });

// The calls GL 1.5 §2.6.3 allows between glBegin and glEnd raise nothing.
TEST_F(Gl, VertexAttributeCallsAreAllowedInsideBeginEnd) {
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0, 0, 1);
  glSecondaryColor3f(0, 1, 0);
  glTexCoord2f(0, 0);
  glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
  glNormal3f(0, 0, 1);
  glFogCoordf(0.5f);
  glEdgeFlag(GL_TRUE);
  glIndexi(1);
  glVertex3f(0, 0, 0);
  glArrayElement(0);
  glVertex2f(1, 0);
  glVertex4f(0, 1, 0, 1);
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glGetError between glBegin and glEnd is itself INVALID_OPERATION and returns 0.
TEST_F(Gl, GetErrorInsideBeginEndReturnsZero) {
  glBegin(GL_TRIANGLES);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glEnd();
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_OPERATION));
}

// glRect between glBegin and glEnd is GL_INVALID_OPERATION and leaves the open primitive alone.
TEST_F(Gl, RectInsideBeginEndIsIgnored) {
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, kW, 0, kH, -1, 1);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4f(1, 1, 1, 1);
  glBegin(GL_TRIANGLES);
  glRectf(4, 4, 8, 8);  // would cover the top-right quarter
  glVertex2f(0, 0);
  glVertex2f(2, 0);
  glVertex2f(0, 2);
  glEnd();
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_OPERATION));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "the user's glEnd must close the user's primitive";
  std::uint8_t px[4] = {};
  glReadPixels(6, 6, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 0) << "glRectf drew inside glBegin/glEnd";
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 255) << "the user's triangle was not drawn";
}

// A scissored depth clear whose box lies right or left of the buffer clears nothing (fuzz_gl
// found it filling from x0 to x1 < x0, a heap overflow, before glClear became Context::clear).
TEST_F(Gl, ScissoredDepthClearOutsideTheBufferClearsNothing) {
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(kW + 4, 0, 4, 4);
  glClearDepth(0.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glScissor(-10, 0, 4, 4);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  std::vector<float> d(kW * kH, -1.0f);
  glReadPixels(0, 0, kW, kH, GL_DEPTH_COMPONENT, GL_FLOAT, d.data());
  for (float v : d) EXPECT_EQ(v, 1.0f);
}

// glInterleavedArrays with NULL, GL's usual offset 0 into a buffer object: the arrays' offsets
// are integers added to it, not pointer arithmetic on NULL.
TEST_F(Gl, InterleavedArraysFromABufferObject) {
  const float data[] = {-1, -1, 0, 3, -1, 0, -1, 3, 0};  // V3F: one triangle over the buffer
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
  glInterleavedArrays(GL_V3F, 0, nullptr);
  glColor4ub(10, 20, 30, 40);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::uint8_t px[4] = {};
  glReadPixels(kW / 2, kH / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(std::vector<std::uint8_t>(px, px + 4), (std::vector<std::uint8_t>{10, 20, 30, 40}));
}

// glBufferData of size 0 with a data pointer copies nothing (memcpy into an empty vector's
// NULL data() would be undefined).
TEST_F(Gl, BufferDataOfSizeZeroWithData) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, 0, g_bytes, GL_STATIC_DRAW);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  GLint size = -1;
  glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
  EXPECT_EQ(size, 0);
}

// With no vertex array enabled nothing can be drawn, so no element list of `count` entries is
// built (INT_MAX once took 8 GiB and two minutes to draw nothing).
TEST_F(Gl, DrawArraysOfAHugeCountWithoutArraysIsCheap) {
  glDrawArrays(GL_TRIANGLES, 0, 0x7fffffff);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// ---- glGetError ---------------------------------------------------------------------------------

TEST_F(Gl, GetErrorReturnsTheFirstErrorAndResets) {
  glEnable(kBad);                 // INVALID_ENUM
  glViewport(0, 0, -1, -1);       // INVALID_VALUE: not recorded, one is pending
  glPopMatrix();                  // STACK_UNDERFLOW: the same
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_ENUM));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glPopMatrix();
  glEnable(kBad);
  EXPECT_EQ(hex(glGetError()), hex(GL_STACK_UNDERFLOW));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Gl, ErrorsAreKeptPerContext) {
  std::vector<std::uint8_t> other_buf(16, 0);
  OSMesaContext other = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_NE(other, nullptr);
  glEnable(kBad);
  ASSERT_TRUE(OSMesaMakeCurrent(other, other_buf.data(), GL_UNSIGNED_BYTE, 2, 2));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_ENUM));
  OSMesaDestroyContext(other);
}

// The ARB imaging subset, which GL 1.5 makes optional, is the one part of gl.h left out.
TEST_F(Gl, UnimplementedEntryPointRecordsInvalidOperation) {
  glResetHistogram(GL_HISTOGRAM);
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_OPERATION));
}

TEST(GlNoContext, CallsWithoutACurrentContextAreIgnored) {
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  glEnable(GL_BLEND);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(glGetString(GL_VENDOR), nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// ---- stacks restore what they saved ----------------------------------------------------------

// glLight's position and spot direction are stored in eye coordinates (GL 1.5 §2.14.2), and the
// integer forms map colours from [-2^31 + 1, 2^31 - 1] to [-1, 1].
TEST_F(Gl, LightStateInEyeCoordinatesAndIntegerForms) {
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1.0f, 2.0f, 3.0f);
  glScalef(2.0f, 2.0f, 2.0f);
  const GLfloat pos[4] = {1, 1, 1, 1}, dir[3] = {0, 0, -1};
  glLightfv(GL_LIGHT3, GL_POSITION, pos);
  glLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, dir);
  GLfloat v[4] = {};
  glGetLightfv(GL_LIGHT3, GL_POSITION, v);
  EXPECT_EQ(v[0], 3.0f);
  EXPECT_EQ(v[1], 4.0f);
  EXPECT_EQ(v[2], 5.0f);
  EXPECT_EQ(v[3], 1.0f);
  glGetLightfv(GL_LIGHT3, GL_SPOT_DIRECTION, v);
  EXPECT_EQ(v[2], -2.0f);  // the upper-left 3x3 scales it too
  const GLint half[4] = {1073741823, 0, -2147483647, 2147483647};
  glLightiv(GL_LIGHT3, GL_DIFFUSE, half);
  glGetLightfv(GL_LIGHT3, GL_DIFFUSE, v);
  EXPECT_NEAR(v[0], 0.5f, 1e-6f);
  EXPECT_EQ(v[2], -1.0f);
  EXPECT_EQ(v[3], 1.0f);
  GLint iv[4] = {};
  glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);  // light 0's default white
  EXPECT_EQ(iv[0], 2147483647);
  glGetLightiv(GL_LIGHT1, GL_DIFFUSE, iv);  // the others black
  EXPECT_EQ(iv[0], 0);
  glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
  EXPECT_EQ(v[0], 0.8f);
  GLint n = 0;
  glGetIntegerv(GL_MAX_LIGHTS, &n);
  EXPECT_EQ(n, 8);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// While COLOR_MATERIAL is enabled the tracked material colours follow the current colour, also
// when tracking starts and after it stops (GL 1.5 §2.14.3).
TEST_F(Gl, ColorMaterialTracksTheCurrentColour) {
  glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
  glColorMaterial(GL_BACK, GL_SPECULAR);
  glEnable(GL_COLOR_MATERIAL);
  GLfloat v[4] = {};
  glGetMaterialfv(GL_BACK, GL_SPECULAR, v);
  EXPECT_EQ(v[1], 0.5f);
  glGetMaterialfv(GL_FRONT, GL_SPECULAR, v);
  EXPECT_EQ(v[1], 0.0f);  // the front face is not tracked
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.125f);
  glEnd();
  glDisable(GL_COLOR_MATERIAL);
  glColor3f(0.0f, 1.0f, 0.0f);
  glGetMaterialfv(GL_BACK, GL_SPECULAR, v);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[2], 0.125f);
  GLint face = 0, mode = 0;
  glGetIntegerv(GL_COLOR_MATERIAL_FACE, &face);
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, &mode);
  EXPECT_EQ(face, GL_BACK);
  EXPECT_EQ(mode, GL_SPECULAR);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glClipPlane stores p·M⁻¹ (eye coordinates, double); an enabled plane cuts what a draw covers;
// GL_TRANSFORM_BIT restores planes and enables.
TEST_F(Gl, ClipPlanesInEyeCoordinatesCutTheDraw) {
  glMatrixMode(GL_MODELVIEW);
  glTranslated(0.25, 0.0, 0.0);
  const GLdouble eq[4] = {1, 0, 0, 0};  // x_object >= 0, i.e. x_eye >= 0.25
  glClipPlane(GL_CLIP_PLANE3, eq);
  GLdouble got[4] = {};
  glGetClipPlane(GL_CLIP_PLANE3, got);
  EXPECT_EQ(got[0], 1.0);
  EXPECT_EQ(got[3], -0.25);
  GLint n = 0;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &n);
  EXPECT_EQ(n, 6);
  glLoadIdentity();
  glEnable(GL_CLIP_PLANE3);
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor4ub(255, 255, 255, 255);
  glRectf(-1, -1, 1, 1);
  std::uint8_t px[kW * kH * 4];
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  for (int x = 0; x < kW; ++x) {
    const double xe = (x + 0.5) / kW * 2 - 1;  // identity matrices: eye x at the pixel centre
    EXPECT_EQ(px[x * 4], xe >= 0.25 ? 255 : 0) << x;
  }
  const Snapshot before = snapshot();
  glPushAttrib(GL_TRANSFORM_BIT);
  glClipPlane(GL_CLIP_PLANE0, eq);
  glDisable(GL_CLIP_PLANE3);
  glEnable(GL_CLIP_PLANE1);
  glPopAttrib();
  expect_same(before, snapshot());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_POINTS are drawn: squares of the point size with the vertex's colour; GL_POINT_BIT saves
// the size and parameters.
TEST_F(Gl, PointsAreDrawnAndThePointBitRestoresThem) {
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(3.0f);
  glBegin(GL_POINTS);
  glColor4ub(200, 100, 50, 255);
  glVertex2f(-0.5f + 0.01f, -0.5f + 0.01f);  // window (2.04, 2.04): pixels 1..3
  glEnd();
  std::uint8_t px[kW * kH * 4];
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  int covered = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* p = px + (y * kW + x) * 4;
      const bool in = x >= 1 && x <= 3 && y >= 1 && y <= 3;
      EXPECT_EQ(p[0], in ? 200 : 0) << x << "," << y;
      covered += p[0] != 0;
    }
  EXPECT_EQ(covered, 9);
  const Snapshot before = snapshot();
  glPushAttrib(GL_POINT_BIT);
  glPointSize(7.0f);
  const GLfloat att[3] = {1, 0.5f, 0.25f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
  glEnable(GL_POINT_SMOOTH);
  GLfloat range[2] = {};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, range);
  EXPECT_EQ(range[0], 1.0f);
  EXPECT_GE(range[1], 64.0f);
  glPopAttrib();
  expect_same(before, snapshot());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_POINT_SMOOTH, GL_LINE_SMOOTH and GL_POLYGON_SMOOTH take effect: with blending, the edge
// pixels of a smooth point, line and polygon get partial alpha (raster/smooth.h), the disabled
// ones stay aliased; the smooth ranges and granularities are raster's; the enable and polygon
// bits restore GL_POLYGON_SMOOTH.
TEST_F(Gl, SmoothPrimitivesAreAntialiased) {
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  std::uint8_t px[kW * kH * 4];
  const auto levels = [&](auto draw_it) {
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4ub(255, 255, 255, 255);
    draw_it();
    glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int full = 0, partial = 0;
    for (int i = 0; i < kW * kH; ++i) full += px[4 * i] == 255, partial += px[4 * i] > 0 && px[4 * i] < 255;
    return std::pair{full, partial};
  };
  const auto point = [] {
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    glVertex2f(0.01f, 0.02f);
    glEnd();
  };
  const auto line = [] {
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glVertex2f(-0.9f, -0.7f);
    glVertex2f(0.8f, 0.6f);
    glEnd();
  };
  const auto polygon = [] {
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.9f, -0.85f);
    glVertex2f(0.85f, -0.6f);
    glVertex2f(-0.3f, 0.9f);
    glEnd();
  };
  EXPECT_EQ(levels(point).second, 0);
  EXPECT_EQ(levels(line).second, 0);
  EXPECT_EQ(levels(polygon).second, 0);
  glEnable(GL_POINT_SMOOTH);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_POLYGON_SMOOTH);
  EXPECT_TRUE(glIsEnabled(GL_POLYGON_SMOOTH));
  for (const auto& [full, partial] : {levels(point), levels(line), levels(polygon)}) {
    EXPECT_GT(full, 0);
    EXPECT_GT(partial, 4);
  }
  GLfloat r[2] = {}, g = 0;
  glGetFloatv(GL_SMOOTH_POINT_SIZE_RANGE, r);
  EXPECT_EQ(r[0], 0.0625f);
  EXPECT_EQ(r[1], 256.0f);
  glGetFloatv(GL_SMOOTH_POINT_SIZE_GRANULARITY, &g);
  EXPECT_EQ(g, 0.0625f);
  glGetFloatv(GL_SMOOTH_LINE_WIDTH_RANGE, r);
  EXPECT_EQ(r[0], 0.0625f);
  EXPECT_EQ(r[1], 256.0f);
  glGetFloatv(GL_SMOOTH_LINE_WIDTH_GRANULARITY, &g);
  EXPECT_EQ(g, 0.0625f);
  for (const GLbitfield bit : {GL_ENABLE_BIT, GL_POLYGON_BIT}) {
    glPushAttrib(bit);
    glDisable(GL_POLYGON_SMOOTH);
    glPopAttrib();
    EXPECT_TRUE(glIsEnabled(GL_POLYGON_SMOOTH));
  }
  glDisable(GL_POINT_SMOOTH);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POLYGON_SMOOTH);
  glDisable(GL_BLEND);
  glPointSize(1.0f);
  glLineWidth(1.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP are drawn by the diamond-exit rule with width and
// stipple; glLineWidth rejects a width <= 0 and leaves the state; GL_LINE_BIT saves it all.
TEST_F(Gl, LinesAreDrawnAndTheLineBitRestoresThem) {
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  std::uint8_t px[kW * kH * 4];
  const auto ndc = [](double w, int size) { return static_cast<float>(2.0 * w / size - 1.0); };
  const auto covered_rows = [&](int x) {
    glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
    std::string r;
    for (int y = 0; y < kH; ++y) r += px[(y * kW + x) * 4] ? '#' : '.';
    return r;
  };
  // A horizontal segment through row 3's centres, from column 1's centre to column 6's: columns
  // 1..5 (half-open), width 3 rows 2..4.
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth(3.0f);
  glColor4ub(200, 100, 50, 255);
  glBegin(GL_LINES);
  glVertex2f(ndc(1.5, kW), ndc(3.5, kH));
  glVertex2f(ndc(6.5, kW), ndc(3.5, kH));
  glEnd();
  EXPECT_EQ(covered_rows(3).substr(0, 6), "..###.");
  EXPECT_EQ(covered_rows(6).substr(0, 6), "......");
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  int count = 0;
  for (int i = 0; i < kW * kH; ++i) count += px[i * 4] != 0;
  EXPECT_EQ(count, 15);
  EXPECT_EQ(px[(3 * kW + 1) * 4], 200);
  // A loop closes itself; every segment of a strip is drawn.
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth(1.0f);
  glBegin(GL_LINE_LOOP);
  glVertex2f(ndc(1.5, kW), ndc(1.5, kH));
  glVertex2f(ndc(6.5, kW), ndc(1.5, kH));
  glVertex2f(ndc(6.5, kW), ndc(6.5, kH));
  glVertex2f(ndc(1.5, kW), ndc(6.5, kH));
  glEnd();
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  count = 0;
  for (int i = 0; i < kW * kH; ++i) count += px[i * 4] != 0;
  EXPECT_EQ(count, 20);  // four sides of five fragments, no corner twice
  // Stipple: every other fragment of a strip along row 1.
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x5555);
  glBegin(GL_LINE_STRIP);
  glVertex2f(ndc(0.5, kW), ndc(1.5, kH));
  glVertex2f(ndc(3.5, kW), ndc(1.5, kH));
  glVertex2f(ndc(7.5, kW), ndc(1.5, kH));
  glEnd();
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  std::string row;
  for (int x = 0; x < kW; ++x) row += px[(1 * kW + x) * 4] ? '#' : '.';
  EXPECT_EQ(row.substr(0, 8), "#.#.#.#.");
  GLint v = 0;
  glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &v);
  EXPECT_EQ(v, 0x5555);
  glLineStipple(1000, 0x0F0F);
  glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v);
  EXPECT_EQ(v, 256);  // clamped
  glDisable(GL_LINE_STIPPLE);
  // Errors leave the state.
  glLineWidth(0.0f);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_VALUE));
  GLfloat f = 0;
  glGetFloatv(GL_LINE_WIDTH, &f);
  EXPECT_EQ(f, 1.0f);
  glBegin(GL_LINES);
  glLineWidth(2.0f);
  glEnd();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  GLfloat range[2] = {};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  EXPECT_EQ(range[0], 1.0f);
  EXPECT_GE(range[1], 64.0f);
  const Snapshot before = snapshot();
  glPushAttrib(GL_LINE_BIT);
  glLineWidth(5.5f);
  glLineStipple(3, 0x1234);
  glEnable(GL_LINE_STIPPLE);
  glEnable(GL_LINE_SMOOTH);
  glPopAttrib();
  expect_same(before, snapshot());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glPolygonMode: a quad in LINE mode is its outline (the bytes of GL_LINE_LOOP over its
// vertices), a vertex whose edge flag is false starts no edge, POINT draws the flagged vertices;
// GL_POLYGON_MODE reads both faces; GL_POLYGON_BIT restores them; bad enums change nothing.
TEST_F(Gl, PolygonModesDrawOutlinesWithEdgeFlags) {
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  constexpr int N = kW * kH * 4;
  std::uint8_t a[N], b[N];
  const GLfloat q[4][2] = {{-0.8f, -0.7f}, {0.7f, -0.8f}, {0.8f, 0.6f}, {-0.6f, 0.8f}};
  const auto shape = [&](GLenum mode, bool flag_third) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(mode);
    for (int k = 0; k < 4; ++k) {
      glEdgeFlag(k == 2 && !flag_third ? GL_FALSE : GL_TRUE);
      glColor4ub(static_cast<GLubyte>(60 * k + 30), 200, 100, 255);
      glVertex2fv(q[k]);
    }
    glEnd();
    glEdgeFlag(GL_TRUE);
  };
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  shape(GL_QUADS, true);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, a);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  shape(GL_LINE_LOOP, true);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, b);
  EXPECT_EQ(std::memcmp(a, b, N), 0);
  int outline = 0;
  for (int i = 0; i < kW * kH; ++i) outline += a[i * 4 + 3] != 0;
  EXPECT_GT(outline, 15);
  // Without the edge from vertex 2 to 3 (GL_POLYGON): fewer fragments, all of them the loop's.
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  shape(GL_POLYGON, false);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, a);
  int partial = 0;
  for (int i = 0; i < kW * kH; ++i) {
    partial += a[i * 4 + 3] != 0;
    if (a[i * 4 + 3]) {
      EXPECT_NE(b[i * 4 + 3], 0) << i;
    }
  }
  EXPECT_LT(partial, outline);
  // POINT: the three flagged vertices of the polygon.
  glPolygonMode(GL_FRONT, GL_POINT);
  glPointSize(1.0f);
  shape(GL_POLYGON, false);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, a);
  int points = 0;
  for (int i = 0; i < kW * kH; ++i) points += a[i * 4 + 3] != 0;
  EXPECT_EQ(points, 3);
  GLint modes[2] = {};
  glGetIntegerv(GL_POLYGON_MODE, modes);
  EXPECT_EQ(modes[0], GL_POINT);
  EXPECT_EQ(modes[1], GL_LINE);
  glPolygonMode(GL_FRONT, GL_LINE_LOOP);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glPolygonMode(GL_LEFT, GL_FILL);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetIntegerv(GL_POLYGON_MODE, modes);
  EXPECT_EQ(modes[0], GL_POINT);
  const Snapshot before = snapshot();
  glPushAttrib(GL_POLYGON_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPopAttrib();
  expect_same(before, snapshot());
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glPolygonStipple: a 32 x 32 bitmap (pixel-store modes applied) masks filled polygons by window
// position; glGetPolygonStipple packs it back; GL_POLYGON_STIPPLE_BIT saves it.
TEST_F(Gl, PolygonStippleMasksFilledPolygons) {
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte mask[128];
  for (int row = 0; row < 32; ++row)
    for (int b = 0; b < 4; ++b) mask[row * 4 + b] = row % 2 ? 0xAA : 0x55;  // MSB first: x even clear on odd rows
  glPolygonStipple(mask);
  glEnable(GL_POLYGON_STIPPLE);
  glColor4ub(255, 255, 255, 255);
  glRectf(-1, -1, 1, 1);
  std::uint8_t px[kW * kH * 4];
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      // 0x55 = 01010101: from the most significant bit, pixels 1, 3, 5, 7 set on even rows.
      const bool set = y % 2 ? x % 2 == 0 : x % 2 == 1;
      EXPECT_EQ(px[(y * kW + x) * 4], set ? 255 : 0) << x << "," << y;
    }
  GLubyte back[128] = {};
  glGetPolygonStipple(back);
  EXPECT_EQ(std::memcmp(back, mask, sizeof mask), 0);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  glGetPolygonStipple(back);
  EXPECT_EQ(back[0], 0xAA);  // the even row's bits reversed
  glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
  const Snapshot before = snapshot();
  glPushAttrib(GL_POLYGON_STIPPLE_BIT | GL_ENABLE_BIT);
  GLubyte ones[128];
  std::memset(ones, 0xFF, sizeof ones);
  glPolygonStipple(ones);
  glDisable(GL_POLYGON_STIPPLE);
  glPopAttrib();
  expect_same(before, snapshot());
  glGetPolygonStipple(back);
  EXPECT_EQ(std::memcmp(back, mask, sizeof mask), 0);
  glDisable(GL_POLYGON_STIPPLE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// The stencil test: a rectangle marks the stencil buffer (REPLACE where drawn), a full-screen
// quad then colours only the marked pixels (EQUAL) and increments them; glClear honours the
// stencil write mask; glReadPixels reads STENCIL_INDEX; bad enums change nothing;
// GL_STENCIL_BUFFER_BIT restores the state.
TEST_F(Gl, StencilTestMarksAndMasks) {
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 0);
  glClearStencil(0x0F);
  glStencilMask(0xFF);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0x42, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glRectf(-1, -1, 0, 0);  // the lower-left 4 x 4 pixels
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilFunc(GL_EQUAL, 0x42, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glColor4ub(10, 200, 30, 255);
  glRectf(-1, -1, 1, 1);
  std::uint8_t px[kW * kH * 4], st[kW * kH];
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glReadPixels(0, 0, kW, kH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool marked = x < kW / 2 && y < kH / 2;
      EXPECT_EQ(px[(y * kW + x) * 4 + 1], marked ? 200 : 0) << x << "," << y;
      EXPECT_EQ(st[y * kW + x], marked ? 0x43 : 0x0F) << x << "," << y;
    }
  // A masked clear changes only the mask's bits.
  glStencilMask(0xF0);
  glClearStencil(0xA5);
  glClear(GL_STENCIL_BUFFER_BIT);
  glReadPixels(0, 0, kW, kH, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  EXPECT_EQ(st[0], 0xA3);                   // 0x43 -> high nibble A
  EXPECT_EQ(st[kW * kH - 1], 0xAF);         // 0x0F -> high nibble A
  GLint v = 0;
  glGetIntegerv(GL_STENCIL_FUNC, &v);
  EXPECT_EQ(v, GL_EQUAL);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &v);
  EXPECT_EQ(v, GL_INCR);
  glGetIntegerv(GL_STENCIL_BITS, &v);
  EXPECT_EQ(v, 8);
  glStencilOp(GL_KEEP, GL_BLEND, GL_KEEP);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glStencilFunc(GL_REPLACE, 0, 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &v);
  EXPECT_EQ(v, GL_INCR);
  const Snapshot before = snapshot();
  glPushAttrib(GL_STENCIL_BUFFER_BIT);
  glStencilFunc(GL_NEVER, 3, 0x0F);
  glStencilOp(GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP);
  glStencilMask(0x01);
  glDisable(GL_STENCIL_TEST);
  glPopAttrib();
  expect_same(before, snapshot());
  glDisable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_COLOR_LOGIC_OP: XOR twice restores the pixels; the logic op replaces blending; glLogicOp
// rejects other tokens; GL_COLOR_BUFFER_BIT saves the mode.
TEST_F(Gl, LogicOpReplacesBlending) {
  glDisable(GL_DITHER);
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glClear(GL_COLOR_BUFFER_BIT);
  std::uint8_t before[kW * kH * 4], px[kW * kH * 4];
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, before);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_XOR);
  glColor4ub(0xF0, 0x0F, 0x55, 0xAA);
  glRectf(-1, -1, 1, 1);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], before[0] ^ 0xF0);
  EXPECT_EQ(px[1], before[1] ^ 0x0F);
  EXPECT_EQ(px[3], before[3] ^ 0xAA);
  glRectf(-1, -1, 1, 1);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(std::memcmp(px, before, sizeof px), 0);
  GLint v = 0;
  glGetIntegerv(GL_LOGIC_OP_MODE, &v);
  EXPECT_EQ(v, GL_XOR);
  glLogicOp(GL_ONE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  glGetIntegerv(GL_LOGIC_OP_MODE, &v);
  EXPECT_EQ(v, GL_XOR);
  const Snapshot snap = snapshot();
  glPushAttrib(GL_COLOR_BUFFER_BIT);
  glLogicOp(GL_NAND);
  glDisable(GL_COLOR_LOGIC_OP);
  glPopAttrib();
  expect_same(snap, snapshot());
  glDisable(GL_COLOR_LOGIC_OP);
  glDisable(GL_BLEND);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_POLYGON_BIT saves the polygon offset and its enables (ENABLE_BIT the enables).
TEST_F(Gl, PolygonOffsetStateAndAttribStack) {
  const Snapshot before = snapshot();
  glPushAttrib(GL_POLYGON_BIT);
  glPolygonOffset(-1.5f, 4.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_OFFSET_LINE);
  GLfloat f = 0;
  glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f);
  EXPECT_EQ(f, -1.5f);
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, &f);
  EXPECT_EQ(f, 4.0f);
  glPopAttrib();
  expect_same(before, snapshot());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_EXT_provoking_vertex: flat shading takes the colour of each primitive's provoking vertex,
// the last (GL's) or the first (FIRST_VERTEX_CONVENTION), for every primitive type.
TEST_F(Gl, ProvokingVertexConventions) {
  glShadeModel(GL_FLAT);
  glDisable(GL_DITHER);
  using Pos = std::vector<std::array<GLfloat, 2>>;
  // Each primitive's first triangle or quad covers the whole 8 x 8 viewport; vertex k has red
  // k·16 + 15, so the pixel names the vertex whose colour flat shading took.
  auto draw = [&](GLenum mode, const Pos& pos) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(mode);
    for (std::size_t k = 0; k < pos.size(); ++k) {
      glColor4ub(static_cast<GLubyte>(k * 16 + 15), 0, 0, 255);
      glVertex2f(pos[k][0], pos[k][1]);
    }
    glEnd();
    std::uint8_t px[4];
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    return (px[0] - 15) / 16;
  };
  const Pos tri = {{-1, -1}, {3, -1}, {-1, 3}}, quad = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, strip = {{-1, -1}, {-1, 1}, {1, -1}, {1, 1}};
  struct Case {
    GLenum mode;
    Pos pos;
    int last, first;  // the provoking vertex under each convention
  };
  const Case cases[] = {{GL_TRIANGLES, tri, 2, 0},    {GL_TRIANGLE_STRIP, tri, 2, 0}, {GL_TRIANGLE_FAN, tri, 2, 1},
                        {GL_POLYGON, tri, 0, 0},      {GL_QUADS, quad, 3, 0},         {GL_QUAD_STRIP, strip, 3, 0}};
  for (const Case& c : cases) {
    glProvokingVertexEXT(GL_LAST_VERTEX_CONVENTION);
    EXPECT_EQ(draw(c.mode, c.pos), c.last) << hex(c.mode);
    glProvokingVertexEXT(GL_FIRST_VERTEX_CONVENTION);
    EXPECT_EQ(draw(c.mode, c.pos), c.first) << hex(c.mode);
  }
  GLint v = 0;
  glGetIntegerv(GL_PROVOKING_VERTEX, &v);
  EXPECT_EQ(v, GL_FIRST_VERTEX_CONVENTION);
  GLboolean quads = GL_FALSE;
  glGetBooleanv(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, &quads);
  EXPECT_EQ(quads, GL_TRUE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// EYE_PLANE is stored times the inverse modelview; GL_TEXTURE_BIT saves every unit's texgen.
TEST_F(Gl, TexGenStateEyePlaneAndAttribStack) {
  GLint mode = 0;
  glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &mode);
  EXPECT_EQ(mode, GL_EYE_LINEAR);  // GL's default
  GLfloat p[4] = {};
  glGetTexGenfv(GL_T, GL_OBJECT_PLANE, p);
  EXPECT_EQ(p[1], 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0.0f, 0.0f, -5.0f);
  const GLfloat plane[4] = {0, 0, 1, 0};
  glTexGenfv(GL_S, GL_EYE_PLANE, plane);
  glGetTexGenfv(GL_S, GL_EYE_PLANE, p);
  EXPECT_EQ(p[2], 1.0f);
  EXPECT_EQ(p[3], 5.0f);
  glLoadIdentity();
  const Snapshot before = snapshot();
  glPushAttrib(GL_TEXTURE_BIT);
  glActiveTexture(GL_TEXTURE3);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGenfv(GL_Q, GL_OBJECT_PLANE, plane);
  glEnable(GL_TEXTURE_GEN_S);
  glPopAttrib();
  expect_same(before, snapshot());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// A binding saved by GL_TEXTURE_BIT comes back only to a texture that still exists with its target:
// one deleted since the push reverts to 0, one whose name now holds another target's object too.
TEST_F(Gl, PopAttribDoesNotRebindDeletedOrRetargetedTextures) {
  GLuint a = 0, b = 0;
  glGenTextures(1, &a);
  glGenTextures(1, &b);
  glBindTexture(GL_TEXTURE_1D, a);
  glBindTexture(GL_TEXTURE_2D, b);
  glPushAttrib(GL_TEXTURE_BIT);
  glDeleteTextures(1, &a);
  glDeleteTextures(1, &b);
  glBindTexture(GL_TEXTURE_CUBE_MAP, b);  // name b is now a cube map
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  glPopAttrib();
  GLint bound = -1;
  glGetIntegerv(GL_TEXTURE_BINDING_1D, &bound);
  EXPECT_EQ(bound, 0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, 0);
  GLint filter = 0;
  glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, &filter);  // the default texture's
  EXPECT_EQ(filter, GL_NEAREST_MIPMAP_LINEAR);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_TEXTURE_BIT saves the parameters of the objects bound at the push (table 6.20's texture
// group) and restores them into those objects, also when another object is bound at the pop.
TEST_F(Gl, PopAttribRestoresBoundTextureObjectParameters) {
  GLuint a = 0, b = 0;
  glGenTextures(1, &a);
  glGenTextures(1, &b);
  glBindTexture(GL_TEXTURE_2D, a);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glPushAttrib(GL_TEXTURE_BIT);
  const GLfloat border[4] = {0.25f, 0.5f, 0.75f, 1};
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.5f);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);  // the default 1D texture's
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);  // the default 3D texture's
  glBindTexture(GL_TEXTURE_2D, b);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);  // b's: not saved
  glPopAttrib();
  GLint v = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &v);
  EXPECT_EQ(v, static_cast<GLint>(a));
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
  EXPECT_EQ(v, GL_LINEAR);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, &v);
  EXPECT_EQ(v, GL_REPEAT);
  GLfloat f[4] = {1, 1, 1, 1};
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, f);
  EXPECT_EQ(f[0], 0.0f);
  EXPECT_EQ(f[3], 0.0f);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, f);
  EXPECT_EQ(f[0], 1.0f);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &v);
  EXPECT_EQ(v, 1000);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &v);
  EXPECT_EQ(v, GL_FALSE);
  glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, &v);
  EXPECT_EQ(v, GL_LINEAR);
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &v);
  EXPECT_EQ(v, GL_REPEAT);
  glBindTexture(GL_TEXTURE_2D, b);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &v);
  EXPECT_EQ(v, GL_LINEAR_MIPMAP_NEAREST);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// GL_LIGHTING_BIT saves lights, light model, materials and colour material; GL_ENABLE_BIT the
// light and colour material enables.
TEST_F(Gl, PushPopAttribRestoresLighting) {
  const Snapshot before = snapshot();
  glPushAttrib(GL_LIGHTING_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT5);
  glLightf(GL_LIGHT5, GL_SPOT_CUTOFF, 45.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
  glColorMaterial(GL_FRONT, GL_EMISSION);
  glPopAttrib();
  expect_same(before, snapshot());
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_LIGHT2);
  glPopAttrib();
  expect_same(before, snapshot());
  // Enabling colour material copies the current colour into the material (not restored by the
  // enable group); the enable itself is.
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_COLOR_MATERIAL);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_COLOR_MATERIAL));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Gl, PushPopAttribRestoresTheGroups) {
  glPushAttrib(GL_COLOR_BUFFER_BIT | GL_VIEWPORT_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glViewport(1, 2, 3, 4);
  glEnable(GL_CULL_FACE);  // GL_ENABLE_BIT and GL_POLYGON_BIT are not saved: stays
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_BLEND));
  GLint v[4];
  glGetIntegerv(GL_BLEND_SRC_RGB, v);
  EXPECT_EQ(v[0], GL_ONE);
  glGetIntegerv(GL_BLEND_DST_RGB, v);
  EXPECT_EQ(v[0], GL_ZERO);
  glGetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(std::vector<GLint>(v, v + 4), (std::vector<GLint>{0, 0, kW, kH}));
  EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
  glGetIntegerv(GL_ATTRIB_STACK_DEPTH, v);
  EXPECT_EQ(v[0], 0);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Gl, PushPopClientAttribRestoresPixelStore) {
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 7);
  glEnableClientState(GL_VERTEX_ARRAY);  // not in the group: stays
  glPopClientAttrib();
  GLint v = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &v);
  EXPECT_EQ(v, 4);
  glGetIntegerv(GL_PACK_ROW_LENGTH, &v);
  EXPECT_EQ(v, 0);
  EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Gl, MatrixStacksHaveTheAdvertisedDepths) {
  for (const auto& [mode, max_pname, depth_pname] : {std::tuple{GL_MODELVIEW, GL_MAX_MODELVIEW_STACK_DEPTH, GL_MODELVIEW_STACK_DEPTH},
                                                     std::tuple{GL_PROJECTION, GL_MAX_PROJECTION_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH},
                                                     std::tuple{GL_TEXTURE, GL_MAX_TEXTURE_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH}}) {
    glMatrixMode(static_cast<GLenum>(mode));
    GLint max = 0, depth = 0;
    glGetIntegerv(static_cast<GLenum>(max_pname), &max);
    EXPECT_GE(max, mode == GL_MODELVIEW ? 32 : 2);
    for (GLint i = 1; i < max; ++i) glPushMatrix();
    glGetIntegerv(static_cast<GLenum>(depth_pname), &depth);
    EXPECT_EQ(depth, max);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glPushMatrix();
    EXPECT_EQ(hex(glGetError()), hex(GL_STACK_OVERFLOW));
    for (GLint i = 1; i < max; ++i) glPopMatrix();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    glPopMatrix();
    EXPECT_EQ(hex(glGetError()), hex(GL_STACK_UNDERFLOW));
  }
  GLint max = 0;
  glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &max);
  EXPECT_GE(max, 16);
  glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &max);
  EXPECT_GE(max, 16);
}

// ---- the OSMesa API -----------------------------------------------------------------------------

TEST(OSMesa, CreateContextAttribsRefusesCoreProfileAndVersionsAboveOne) {
  const int core[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(core, nullptr), nullptr);
  const int v2[] = {OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(v2, nullptr), nullptr);
  const int v33core[] = {OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(v33core, nullptr), nullptr);
  const int rgb565[] = {OSMESA_FORMAT, OSMESA_RGB_565, 0};
  EXPECT_EQ(OSMesaCreateContextAttribs(rgb565, nullptr), nullptr);
  const int compat[] = {OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 16, OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE,
                        OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 1, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
  OSMesaContext c = OSMesaCreateContextAttribs(compat, nullptr);
  ASSERT_NE(c, nullptr);
  std::vector<std::uint8_t> b(16);
  ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 2, 2));
  GLint v = 0;
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  EXPECT_EQ(v, OSMESA_BGRA);
  glGetIntegerv(GL_STENCIL_BITS, &v);
  EXPECT_EQ(v, 0);
  glGetIntegerv(GL_DEPTH_BITS, &v);
  EXPECT_GE(v, 16);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
  OSMesaContext d = OSMesaCreateContextAttribs(nullptr, nullptr);  // every default
  EXPECT_NE(d, nullptr);
  OSMesaDestroyContext(d);
}

TEST(OSMesa, RefusedFormats) {
  EXPECT_EQ(OSMesaCreateContext(OSMESA_RGB_565, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContextExt(OSMESA_RGB_565, 16, 0, 0, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContext(OSMESA_COLOR_INDEX, nullptr), nullptr);
  EXPECT_EQ(OSMesaCreateContext(GL_LUMINANCE, nullptr), nullptr);
  for (GLenum f : {GLenum(OSMESA_RGBA), GLenum(OSMESA_BGRA), GLenum(OSMESA_ARGB), GLenum(OSMESA_RGB), GLenum(OSMESA_BGR)}) {
    OSMesaContext c = OSMesaCreateContext(f, nullptr);
    EXPECT_NE(c, nullptr) << hex(f);
    OSMesaDestroyContext(c);
  }
}

TEST(OSMesa, MakeCurrentRefusesWrongTypeAndSizes) {
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  ASSERT_NE(c, nullptr);
  std::vector<std::uint8_t> b(64 * 4);
  EXPECT_EQ(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_SHORT, 4, 4), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, b.data(), GL_FLOAT, 4, 4), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 0, 4), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 4, -1), GL_FALSE);
  EXPECT_EQ(OSMesaMakeCurrent(c, nullptr, GL_UNSIGNED_BYTE, 4, 4), GL_FALSE);
  GLint max = 0;
  ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 4, 4));
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max);
  EXPECT_GT(max, 0);
  EXPECT_EQ(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, max + 1, 1), GL_FALSE);
  EXPECT_EQ(OSMesaGetCurrentContext(), c) << "a refused MakeCurrent keeps the current context";
  EXPECT_TRUE(OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0));
  EXPECT_EQ(OSMesaGetCurrentContext(), nullptr);
  OSMesaDestroyContext(c);
}

TEST(OSMesa, ViewportAndScissorStartAsTheFirstBuffersSize) {
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  std::vector<std::uint8_t> b(16 * 16 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 5, 3));
  GLint v[4];
  glGetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(std::vector<GLint>(v, v + 4), (std::vector<GLint>{0, 0, 5, 3}));
  glGetIntegerv(GL_SCISSOR_BOX, v);
  EXPECT_EQ(std::vector<GLint>(v, v + 4), (std::vector<GLint>{0, 0, 5, 3}));
  ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 16, 16));  // not the first: kept
  glGetIntegerv(GL_VIEWPORT, v);
  EXPECT_EQ(std::vector<GLint>(v, v + 4), (std::vector<GLint>{0, 0, 5, 3}));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(OSMesa, GetIntegervAndGetColorBuffer) {
  OSMesaContext c = OSMesaCreateContext(OSMESA_BGR, nullptr);
  std::vector<std::uint8_t> b(6 * 4 * 3);
  ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 6, 4));
  EXPECT_EQ(OSMesaGetCurrentContext(), c);
  GLint v = -1;
  OSMesaGetIntegerv(OSMESA_WIDTH, &v);
  EXPECT_EQ(v, 6);
  OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
  EXPECT_EQ(v, 4);
  OSMesaGetIntegerv(OSMESA_FORMAT, &v);
  EXPECT_EQ(v, OSMESA_BGR);
  OSMesaGetIntegerv(OSMESA_TYPE, &v);
  EXPECT_EQ(v, GL_UNSIGNED_BYTE);
  OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
  EXPECT_EQ(v, 0);
  OSMesaGetIntegerv(OSMESA_Y_UP, &v);
  EXPECT_EQ(v, 1);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &v);
  EXPECT_GE(v, 4);
  glGetIntegerv(GL_ALPHA_BITS, &v);
  EXPECT_EQ(v, 0);
  glGetIntegerv(GL_RED_BITS, &v);
  EXPECT_EQ(v, 8);
  GLint w = 0, h = 0, f = 0;
  void* p = nullptr;
  EXPECT_TRUE(OSMesaGetColorBuffer(c, &w, &h, &f, &p));
  EXPECT_EQ(w, 6);
  EXPECT_EQ(h, 4);
  EXPECT_EQ(f, OSMESA_BGR);
  EXPECT_EQ(p, b.data());
  OSMesaContext never = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  EXPECT_FALSE(OSMesaGetColorBuffer(never, &w, &h, &f, &p)) << "a context that was never current has no buffer";
  EXPECT_EQ(p, nullptr);
  OSMesaDestroyContext(never);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

TEST(OSMesa, GetDepthBuffer) {
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  std::vector<std::uint8_t> b(4 * 3 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(c, b.data(), GL_UNSIGNED_BYTE, 4, 3));
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glScissor(1, 2, 1, 1);  // pixel (1, 2) only: the depth buffer's row order shows
  glEnable(GL_SCISSOR_TEST);
  glClearDepth(0.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  GLint w = 0, h = 0, bpv = 0;
  void* p = nullptr;
  ASSERT_TRUE(OSMesaGetDepthBuffer(c, &w, &h, &bpv, &p));
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 3);
  ASSERT_TRUE(bpv == 2 || bpv == 4);
  ASSERT_NE(p, nullptr);
  auto at = [&](int x, int y) -> std::uint64_t {
    const auto* bytes = static_cast<const std::uint8_t*>(p) + (static_cast<std::size_t>(y) * w + x) * bpv;
    if (bpv == 2) {
      std::uint16_t v;
      std::memcpy(&v, bytes, 2);
      return v;
    }
    std::uint32_t v;
    std::memcpy(&v, bytes, 4);
    return v;
  };
  const std::uint64_t max = bpv == 2 ? 0xffffu : 0xffffffffu;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) EXPECT_EQ(at(x, y), (x == 1 && y == 2) ? 0u : max) << x << "," << y;
  // glReadPixels of the depth agrees.
  float d[12];
  glDisable(GL_SCISSOR_TEST);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, 4, 3, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  EXPECT_EQ(d[2 * 4 + 1], 0.0f);
  EXPECT_EQ(d[0], 1.0f);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
  // No depth buffer: FALSE, and the outputs say so.
  OSMesaContext nd = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(nd, b.data(), GL_UNSIGNED_BYTE, 4, 3));
  EXPECT_FALSE(OSMesaGetDepthBuffer(nd, &w, &h, &bpv, &p));
  EXPECT_EQ(p, nullptr);
  GLint bits = -1;
  glGetIntegerv(GL_DEPTH_BITS, &bits);
  EXPECT_EQ(bits, 0);
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_OPERATION)) << "DEPTH_COMPONENT without a depth buffer";
  glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, d);
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_OPERATION)) << "STENCIL_INDEX without a stencil buffer";
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(nd);
}

// Pixel (x, y) of the buffer's scissored clear colour: a scissored clear of one pixel per colour.
void clear_pixel(int x, int y, const std::uint8_t rgba[4]) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, 1, 1);
  glClearColor(rgba[0] / 255.0f, rgba[1] / 255.0f, rgba[2] / 255.0f, rgba[3] / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

TEST(OSMesa, FormatsPlaceTheBytes) {
  const std::uint8_t c[4] = {0x11, 0x22, 0x33, 0x44};
  struct F {
    GLenum format;
    std::vector<std::uint8_t> bytes;
  };
  for (const F& f : {F{OSMESA_RGBA, {0x11, 0x22, 0x33, 0x44}}, F{OSMESA_BGRA, {0x33, 0x22, 0x11, 0x44}},
                     F{OSMESA_ARGB, {0x44, 0x11, 0x22, 0x33}}, F{OSMESA_RGB, {0x11, 0x22, 0x33}}, F{OSMESA_BGR, {0x33, 0x22, 0x11}}}) {
    SCOPED_TRACE(hex(f.format));
    const std::size_t bpp = f.bytes.size();
    std::vector<std::uint8_t> b(3 * 2 * bpp, 0xee);
    OSMesaContext ctx = OSMesaCreateContext(f.format, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, b.data(), GL_UNSIGNED_BYTE, 3, 2));
    clear_pixel(1, 1, c);
    glFinish();
    // Y_UP (the default): row 1 is the second row in memory.
    const std::size_t at = (1 * 3 + 1) * bpp;
    EXPECT_EQ(std::vector<std::uint8_t>(b.begin() + static_cast<std::ptrdiff_t>(at), b.begin() + static_cast<std::ptrdiff_t>(at + bpp)),
              f.bytes);
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (i < at || i >= at + bpp) { EXPECT_EQ(b[i], 0xee) << "byte " << i; }
    }
    // And the other way: bytes written into the buffer read back as RGBA.
    std::copy(f.bytes.begin(), f.bytes.end(), b.begin());  // pixel (0, 0)
    std::uint8_t px[4] = {};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    const std::uint8_t a = bpp == 3 ? 255 : 0x44;
    EXPECT_EQ(std::vector<std::uint8_t>(px, px + 4), (std::vector<std::uint8_t>{0x11, 0x22, 0x33, a}));
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
}

TEST(OSMesa, YUpAndRowLengthShapeTheBuffer) {
  constexpr int w = 3, h = 2, row = 5;
  const std::uint8_t c[4] = {10, 20, 30, 40};
  for (int y_up : {1, 0}) {
    SCOPED_TRACE(y_up);
    std::vector<std::uint8_t> b(row * h * 4, 0xee);
    OSMesaContext ctx = OSMesaCreateContext(OSMESA_RGBA, nullptr);
    ASSERT_TRUE(OSMesaMakeCurrent(ctx, b.data(), GL_UNSIGNED_BYTE, w, h));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, row);
    OSMesaPixelStore(OSMESA_Y_UP, y_up);
    GLint v = -1;
    OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &v);
    EXPECT_EQ(v, row);
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    EXPECT_EQ(v, y_up);
    clear_pixel(2, 0, c);  // the bottom row's last pixel
    glFinish();
    const int mem_row = y_up ? 0 : h - 1;
    const std::size_t at = (static_cast<std::size_t>(mem_row) * row + 2) * 4;
    for (std::size_t i = 0; i < b.size(); ++i) {
      // Every other byte keeps its 0xee: the pixels inside the rows were copied in and out
      // unchanged, the bytes beyond each row's 3 pixels were never touched.
      if (i >= at && i < at + 4) {
        EXPECT_EQ(b[i], c[i - at]) << "byte " << i;
      } else {
        EXPECT_EQ(b[i], 0xee) << "byte " << i;
      }
    }
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
}

TEST(OSMesa, GetProcAddress) {
  for (const char* name : {"glBegin", "glEnd", "glVertex3f", "glColor4f", "glTexCoord2f", "glTexImage2D", "glGetTexImage",
                           "glReadPixels", "glDrawElements", "glDrawRangeElements", "glBindBuffer", "glMapBuffer", "glBlendFuncSeparate",
                           "glBlendEquationSeparate", "glLoadTransposeMatrixf", "glMultiTexCoord2f", "glActiveTexture",
                           "glClientActiveTexture", "glFogCoordf", "glSecondaryColor3f", "glGetError", "glGetString",
                           "glPushAttrib", "glInterleavedArrays", "glCopyTexSubImage2D", "glLightfv", "glMaterialfv",
                           "glColorMaterial", "glGetLightiv", "glTexGenfv", "glGetTexGeniv", "glClipPlane", "glGetClipPlane", "glProvokingVertexEXT", "glPolygonOffset", "glPointSize", "glPointParameterfv", "glLineWidth", "glLineStipple", "glPolygonMode", "glPolygonStipple", "glGetPolygonStipple", "glStencilFunc", "glStencilOp", "glLogicOp", "glNewList", "glCallLists", "glGenQueries", "glGetQueryObjectuiv", "glAccum", "glBitmap", "glDrawPixels", "glMap1f", "glEvalMesh2", "glPixelMapfv", "glPixelTransferi", "glRenderMode", "glSelectBuffer", "glTexImage1D", "glFeedbackBuffer", "glPassThrough", "glVertexPointerEXT", "glTexImage3D", "glTexSubImage3D", "glCopyTexSubImage3D",
                           // aliases
                           "glActiveTextureARB", "glClientActiveTextureARB", "glMultiTexCoord2fARB", "glBindBufferARB",
                           "glGenBuffersARB", "glMapBufferARB", "glUnmapBufferARB", "glSecondaryColor3fEXT", "glFogCoordfEXT",
                           "glBlendFuncSeparateEXT", "glBlendEquationEXT", "glGenTexturesEXT", "glBindTextureEXT",
                           // the OSMesa API itself
                           "OSMesaMakeCurrent", "OSMesaGetProcAddress", "OSMesaCreateContextAttribs"})
    EXPECT_NE(OSMesaGetProcAddress(name), nullptr) << name;
  for (const char* name : {"glResetHistogram", "glUseProgram", "glNoSuchFunction", "", "OSMesa"})
    EXPECT_EQ(OSMesaGetProcAddress(name), nullptr) << name;
  EXPECT_EQ(OSMesaGetProcAddress(nullptr), nullptr);
  EXPECT_EQ(reinterpret_cast<void*>(OSMesaGetProcAddress("glClear")), reinterpret_cast<void*>(&glClear));
  // An alias does what its core name does.
  OSMesaContext c = OSMesaCreateContext(OSMESA_RGBA, nullptr);
  std::uint8_t b[16];
  ASSERT_TRUE(OSMesaMakeCurrent(c, b, GL_UNSIGNED_BYTE, 2, 2));
  auto active_arb = reinterpret_cast<void (*)(GLenum)>(OSMesaGetProcAddress("glActiveTextureARB"));
  active_arb(GL_TEXTURE2);
  GLint v = 0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &v);
  EXPECT_EQ(v, GL_TEXTURE2);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(c);
}

// The extensions' entry points whose prototypes differ from the core ones only in a typedef's
// name (GLsizeiptrARB, GLclampf/GLfloat, m[16]/ *m, GLvoid/void) forward to the core ones
// (gl/gen_entry_points.py compares parameter types, not their text).
TEST(OSMesa, GetProcAddressAliasesWithOtherTypedefs) {
  for (const char* name : {"glBufferDataARB", "glBufferSubDataARB", "glGetBufferSubDataARB", "glLoadTransposeMatrixfARB",
                           "glLoadTransposeMatrixdARB", "glMultTransposeMatrixfARB", "glMultTransposeMatrixdARB", "glBlendColorEXT",
                           "glDrawRangeElementsEXT", "glMultiDrawArraysEXT", "glMultiDrawElementsEXT", "glTexSubImage2DEXT",
                           "glCompressedTexImage2DARB", "glGetCompressedTexImageARB"})
    EXPECT_NE(OSMesaGetProcAddress(name), nullptr) << name;
}

// ---- glGetString ---------------------------------------------------------------------------------

TEST_F(Gl, GetStringValues) {
  const auto str = [](GLenum n) {
    const GLubyte* s = glGetString(n);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(null)");
  };
  EXPECT_EQ(str(GL_VENDOR), "ffraster");
  EXPECT_NE(str(GL_RENDERER).find("ffraster"), std::string::npos) << str(GL_RENDERER);
  // "<major>.<minor>[.<release>][ <vendor info>]" with major 1 (GL 1.5 §6.1.11).
  const std::string version = str(GL_VERSION);
  ASSERT_GE(version.size(), 3u);
  EXPECT_EQ(version.substr(0, 4), "1.5 ") << version;
  EXPECT_EQ(version.find("incomplete"), std::string::npos) << version;
  std::istringstream ext(str(GL_EXTENSIONS));
  std::set<std::string> names;
  for (std::string e; ext >> e;) {
    EXPECT_EQ(e.substr(0, 3), "GL_") << e;
    EXPECT_TRUE(names.insert(e).second) << e << " is listed twice";
  }
  for (const char* e : {"GL_ARB_multitexture", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_dot3", "GL_ARB_texture_env_crossbar",
                        "GL_ARB_texture_cube_map", "GL_EXT_bgra", "GL_EXT_packed_pixels", "GL_ARB_vertex_buffer_object"})
    EXPECT_TRUE(names.count(e)) << e;
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_EQ(glGetString(GL_SHADING_LANGUAGE_VERSION), nullptr) << "not a GL 1.5 name";
  EXPECT_EQ(hex(glGetError()), hex(GL_INVALID_ENUM));
}

// Each advertised extension with entry points has them (through OSMesaGetProcAddress).
TEST_F(Gl, AdvertisedExtensionsHaveTheirEntryPoints) {
  const std::string all = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  const std::vector<std::pair<const char*, std::vector<const char*>>> needs = {
      {"GL_ARB_multitexture", {"glActiveTextureARB", "glClientActiveTextureARB", "glMultiTexCoord4fARB"}},
      {"GL_ARB_vertex_buffer_object", {"glBindBufferARB", "glGenBuffersARB", "glDeleteBuffersARB", "glIsBufferARB", "glMapBufferARB",
                                       "glUnmapBufferARB", "glGetBufferParameterivARB", "glGetBufferPointervARB"}},
      {"GL_EXT_secondary_color", {"glSecondaryColor3fEXT", "glSecondaryColorPointerEXT"}},
      {"GL_EXT_fog_coord", {"glFogCoordfEXT", "glFogCoordPointerEXT"}},
      {"GL_EXT_texture_object", {"glGenTexturesEXT", "glBindTextureEXT", "glDeleteTexturesEXT", "glIsTextureEXT"}},
      {"GL_EXT_blend_minmax", {"glBlendEquationEXT"}},
      {"GL_EXT_blend_func_separate", {"glBlendFuncSeparateEXT"}},
      {"GL_EXT_copy_texture", {"glCopyTexImage2DEXT", "glCopyTexSubImage2DEXT", "glCopyTexSubImage3DEXT"}},
      {"GL_EXT_texture3D", {"glTexImage3DEXT", "glTexSubImage3DEXT"}},
      {"GL_EXT_provoking_vertex", {"glProvokingVertexEXT"}},
      {"GL_ARB_occlusion_query", {"glGenQueriesARB", "glDeleteQueriesARB", "glIsQueryARB", "glBeginQueryARB", "glEndQueryARB",
                                  "glGetQueryivARB", "glGetQueryObjectivARB", "glGetQueryObjectuivARB"}},
      {"GL_ARB_point_parameters", {"glPointParameterfARB", "glPointParameterfvARB"}},
      {"GL_EXT_point_parameters", {"glPointParameterfEXT", "glPointParameterfvEXT"}},
      {"GL_ARB_window_pos", {"glWindowPos2dARB", "glWindowPos2fvARB", "glWindowPos3iARB", "glWindowPos3svARB"}},
  };
  for (const auto& [ext, fns] : needs) {
    if ((" " + all + " ").find(std::string(" ") + ext + " ") == std::string::npos) continue;
    for (const char* f : fns) EXPECT_NE(OSMesaGetProcAddress(f), nullptr) << ext << ": " << f;
  }
}

// GL_EXT_abgr is advertised: GL_ABGR_EXT unpacks A, B, G, R.
TEST_F(Gl, AbgrFormatOfTheAdvertisedExtension) {
  glBindTexture(GL_TEXTURE_2D, 1);
  const std::uint8_t px[4] = {0x44, 0x33, 0x22, 0x11};  // A, B, G, R
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_ABGR_EXT, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::uint8_t out[4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(std::vector<std::uint8_t>(out, out + 4), (std::vector<std::uint8_t>{0x11, 0x22, 0x33, 0x44}));
}

// ---- the library exports gl* and OSMesa* only ----------------------------------------------------

std::vector<std::string> dynamic_symbols(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::vector<char> file((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<std::string> out;
  if (file.size() < sizeof(Elf64_Ehdr)) return out;
  Elf64_Ehdr eh;
  std::memcpy(&eh, file.data(), sizeof eh);
  if (std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0 || eh.e_ident[EI_CLASS] != ELFCLASS64) return out;
  auto shdr = [&](std::size_t i) {
    Elf64_Shdr s;
    std::memcpy(&s, file.data() + eh.e_shoff + i * eh.e_shentsize, sizeof s);
    return s;
  };
  for (std::size_t i = 0; i < eh.e_shnum; ++i) {
    const Elf64_Shdr s = shdr(i);
    if (s.sh_type != SHT_DYNSYM) continue;
    const Elf64_Shdr strtab = shdr(s.sh_link);
    for (std::size_t k = 1; k < s.sh_size / sizeof(Elf64_Sym); ++k) {
      Elf64_Sym sym;
      std::memcpy(&sym, file.data() + s.sh_offset + k * sizeof(Elf64_Sym), sizeof sym);
      if (sym.st_shndx == SHN_UNDEF) continue;  // imported, not exported
      out.emplace_back(file.data() + strtab.sh_offset + sym.st_name);
    }
  }
  return out;
}

TEST(GlLibrary, ExportsOnlyGlAndOSMesaSymbols) {
  const std::vector<std::string> syms = dynamic_symbols(FFRASTER_GL_LIBRARY);
  ASSERT_GT(syms.size(), 300u) << FFRASTER_GL_LIBRARY;
  std::size_t osmesa = 0;
  for (const std::string& s : syms) {
    const bool gl = s.size() > 2 && s.compare(0, 2, "gl") == 0;
    const bool os = s.compare(0, 6, "OSMesa") == 0;
    EXPECT_TRUE(gl || os) << s << " is exported";
    osmesa += os;
  }
  EXPECT_GE(osmesa, 12u);
  // Every entry point of <GL/osmesa.h> is there.
  for (const char* n : {"OSMesaCreateContext", "OSMesaCreateContextExt", "OSMesaCreateContextAttribs", "OSMesaDestroyContext",
                        "OSMesaMakeCurrent", "OSMesaGetCurrentContext", "OSMesaPixelStore", "OSMesaGetIntegerv",
                        "OSMesaGetDepthBuffer", "OSMesaGetColorBuffer", "OSMesaGetProcAddress", "OSMesaColorClamp"})
    EXPECT_NE(std::find(syms.begin(), syms.end(), n), syms.end()) << n;
}

// OSMesaGetProcAddress returns the exported function itself, for every exported name it knows.
TEST(GlLibrary, GetProcAddressAgreesWithTheSymbolTable) {
  const std::vector<std::string> syms = dynamic_symbols(FFRASTER_GL_LIBRARY);
  int implemented = 0;
  for (const std::string& s : syms) {
    const OSMESAproc p = OSMesaGetProcAddress(s.c_str());
    if (!p) continue;
    ++implemented;
    EXPECT_EQ(reinterpret_cast<void*>(p), dlsym(RTLD_DEFAULT, s.c_str())) << s;  // the test links the library
  }
  EXPECT_GT(implemented, 250);
}

// ---- expected values from the spec's formulas ----------------------------------------------------

// GL 1.5 §3.6.4 / table 2.9 (unpack, to k/255): unsigned u of b bits -> round(255·u / (2^b − 1));
// signed c -> (2c + 1) / (2^b − 1) clamped to [0, 1]; float clamped, round to nearest even.
std::uint8_t k_from_unsigned(std::uint64_t u, int bits) {
  const std::uint64_t d = (std::uint64_t{1} << bits) - 1;
  return static_cast<std::uint8_t>((2 * 255 * u + d) / (2 * d));  // 255·u/d is never a half
}
std::uint8_t k_from_signed(std::int64_t c, int bits) {
  if (c < 0) return 0;
  const std::uint64_t d = (std::uint64_t{1} << bits) - 1, n = 2 * static_cast<std::uint64_t>(c) + 1;
  if (n >= d) return 255;
  return static_cast<std::uint8_t>((2 * 255 * n + d) / (2 * d));
}
std::uint8_t k_from_float(float f) {
  if (!(f > 0)) return 0;
  if (f >= 1) return 255;
  return static_cast<std::uint8_t>(std::nearbyint(255.0 * f));
}
// §4.3.2 / table 4.7 (pack, from k/255): unsigned b bits round((2^b − 1)·k / 255); signed
// ((2^b − 1)·k/255 − 1) / 2 truncated (b = 8, 16, 32: (2^b − 1)/255 is an integer); float k/255.
std::uint64_t unsigned_from_k(std::uint8_t k, int bits) {
  const std::uint64_t d = (std::uint64_t{1} << bits) - 1;
  return (2 * d * k + 255) / 510;
}
std::int64_t signed_from_k(std::uint8_t k, int bits) {
  const std::int64_t scaled = static_cast<std::int64_t>(((std::uint64_t{1} << bits) - 1) / 255 * k);
  return scaled == 0 ? 0 : (scaled - 1) / 2;
}

struct TypeInfo {
  GLenum type;
  const char* name;
  int size;  // bytes of one element (a component, or a whole packed pixel)
  // packed: per component in the format's order, (shift, bits); empty for unpacked types
  std::vector<std::pair<int, int>> fields;
};
const TypeInfo kTypes[] = {
    {GL_UNSIGNED_BYTE, "UnsignedByte", 1, {}},
    {GL_BYTE, "Byte", 1, {}},
    {GL_UNSIGNED_SHORT, "UnsignedShort", 2, {}},
    {GL_SHORT, "Short", 2, {}},
    {GL_UNSIGNED_INT, "UnsignedInt", 4, {}},
    {GL_INT, "Int", 4, {}},
    {GL_FLOAT, "Float", 4, {}},
    {GL_UNSIGNED_BYTE_3_3_2, "UnsignedByte332", 1, {{5, 3}, {2, 3}, {0, 2}}},
    {GL_UNSIGNED_BYTE_2_3_3_REV, "UnsignedByte233Rev", 1, {{0, 3}, {3, 3}, {6, 2}}},
    {GL_UNSIGNED_SHORT_5_6_5, "UnsignedShort565", 2, {{11, 5}, {5, 6}, {0, 5}}},
    {GL_UNSIGNED_SHORT_5_6_5_REV, "UnsignedShort565Rev", 2, {{0, 5}, {5, 6}, {11, 5}}},
    {GL_UNSIGNED_SHORT_4_4_4_4, "UnsignedShort4444", 2, {{12, 4}, {8, 4}, {4, 4}, {0, 4}}},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, "UnsignedShort4444Rev", 2, {{0, 4}, {4, 4}, {8, 4}, {12, 4}}},
    {GL_UNSIGNED_SHORT_5_5_5_1, "UnsignedShort5551", 2, {{11, 5}, {6, 5}, {1, 5}, {0, 1}}},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, "UnsignedShort1555Rev", 2, {{0, 5}, {5, 5}, {10, 5}, {15, 1}}},
    {GL_UNSIGNED_INT_8_8_8_8, "UnsignedInt8888", 4, {{24, 8}, {16, 8}, {8, 8}, {0, 8}}},
    {GL_UNSIGNED_INT_8_8_8_8_REV, "UnsignedInt8888Rev", 4, {{0, 8}, {8, 8}, {16, 8}, {24, 8}}},
    {GL_UNSIGNED_INT_10_10_10_2, "UnsignedInt1010102", 4, {{22, 10}, {12, 10}, {2, 10}, {0, 2}}},
    {GL_UNSIGNED_INT_2_10_10_10_REV, "UnsignedInt2101010Rev", 4, {{0, 10}, {10, 10}, {20, 10}, {30, 2}}},
};

// A format's components in memory order, as RGBA channel indices (4 = luminance: R, G and B).
struct FormatInfo {
  GLenum format;
  const char* name;
  std::vector<int> channels;
};
const FormatInfo kFormats[] = {
    {GL_RGBA, "Rgba", {0, 1, 2, 3}}, {GL_BGRA, "Bgra", {2, 1, 0, 3}}, {GL_RGB, "Rgb", {0, 1, 2}},
    {GL_BGR, "Bgr", {2, 1, 0}},      {GL_RED, "Red", {0}},             {GL_GREEN, "Green", {1}},
    {GL_BLUE, "Blue", {2}},          {GL_ALPHA, "Alpha", {3}},         {GL_LUMINANCE, "Luminance", {4}},
    {GL_LUMINANCE_ALPHA, "LuminanceAlpha", {4, 3}},
};

struct PixelCase {
  const FormatInfo* format;
  const TypeInfo* type;
};
std::ostream& operator<<(std::ostream& o, const PixelCase& c) { return o << c.format->name << "_" << c.type->name; }

std::vector<PixelCase> pixel_cases() {
  std::vector<PixelCase> out;
  for (const FormatInfo& f : kFormats)
    for (const TypeInfo& t : kTypes) {
      if (!t.fields.empty()) {
        if (t.fields.size() == 3 && f.format != GL_RGB) continue;  // GL 1.5 §3.6.4: RGB only
        if (t.fields.size() == 4 && f.format != GL_RGBA && f.format != GL_BGRA) continue;
      }
      out.push_back({&f, &t});
    }
  return out;
}
std::string pixel_case_name(const ::testing::TestParamInfo<PixelCase>& i) {
  return std::string(i.param.format->name) + "_" + i.param.type->name;
}

std::uint64_t lcg(std::uint64_t& s) {
  s = s * 6364136223846793005ull + 1442695040888963407ull;
  return s >> 33;
}

template <class T>
void put(std::vector<std::uint8_t>& out, T v) {
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof v);
  out.insert(out.end(), b, b + sizeof v);
}

// One pixel's bytes of a (format, type) and the RGBA8 texel GL makes of it (internal format RGBA:
// missing R, G, B are 0, a missing A is 1, L goes to R, G and B).
struct Pixel {
  std::vector<std::uint8_t> bytes;
  std::array<std::uint8_t, 4> rgba;
};

Pixel random_pixel(const PixelCase& c, std::uint64_t& seed, int kind) {
  Pixel p;
  p.rgba = {0, 0, 0, 255};
  const auto& ch = c.format->channels;
  std::vector<std::uint8_t> ks(ch.size());
  if (!c.type->fields.empty()) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < ch.size(); ++i) {
      const auto [shift, bits] = c.type->fields[i];
      const std::uint64_t max = (std::uint64_t{1} << bits) - 1;
      const std::uint64_t u = kind == 0 ? max : kind == 1 ? 0 : lcg(seed) & max;
      v |= u << shift;
      ks[i] = k_from_unsigned(u, bits);
    }
    if (c.type->size == 1) put(p.bytes, static_cast<std::uint8_t>(v));
    else if (c.type->size == 2) put(p.bytes, static_cast<std::uint16_t>(v));
    else put(p.bytes, static_cast<std::uint32_t>(v));
  } else {
    for (std::size_t i = 0; i < ch.size(); ++i) {
      const std::uint64_t r = lcg(seed);
      switch (c.type->type) {
        case GL_UNSIGNED_BYTE: { const auto u = static_cast<std::uint8_t>(kind == 0 ? 255 : kind == 1 ? 0 : r); put(p.bytes, u); ks[i] = u; break; }
        case GL_BYTE: { const auto s = static_cast<std::int8_t>(kind == 0 ? 127 : kind == 1 ? -128 : static_cast<int>(r & 0xff) - 128); put(p.bytes, s); ks[i] = k_from_signed(s, 8); break; }
        case GL_UNSIGNED_SHORT: { const auto u = static_cast<std::uint16_t>(kind == 0 ? 65535 : kind == 1 ? 0 : r); put(p.bytes, u); ks[i] = k_from_unsigned(u, 16); break; }
        case GL_SHORT: { const auto s = static_cast<std::int16_t>(kind == 0 ? 32767 : kind == 1 ? -1 : static_cast<int>(r & 0xffff) - 32768); put(p.bytes, s); ks[i] = k_from_signed(s, 16); break; }
        case GL_UNSIGNED_INT: { const auto u = static_cast<std::uint32_t>(kind == 0 ? 0xffffffffu : kind == 1 ? 0 : (r << 1) ^ (r >> 7)); put(p.bytes, u); ks[i] = k_from_unsigned(u, 32); break; }
        case GL_INT: { const auto s = static_cast<std::int32_t>(kind == 0 ? 0x7fffffff : kind == 1 ? 0 : static_cast<std::int64_t>((r << 1) & 0xffffffffu) - 0x80000000ll); put(p.bytes, s); ks[i] = k_from_signed(s, 32); break; }
        default: {  // GL_FLOAT: out-of-range values, the 0.5 tie (127.5 -> 128) and random ones
          const float f = kind == 0 ? 1.5f : kind == 1 ? -0.25f : kind == 2 && i == 0 ? 0.5f : static_cast<float>(r % 1200) / 1000.0f - 0.1f;
          put(p.bytes, f);
          ks[i] = k_from_float(f);
        }
      }
    }
  }
  for (std::size_t i = 0; i < ch.size(); ++i) {
    if (ch[i] == 4) p.rgba[0] = p.rgba[1] = p.rgba[2] = ks[i];
    else p.rgba[static_cast<std::size_t>(ch[i])] = ks[i];
  }
  return p;
}

// ---- glTexImage2D with every external format and type --------------------------------------------

class GlTexImage : public Gl, public ::testing::WithParamInterface<PixelCase> {};

// Draws the bound 2D texture texel for pixel over (0, 0)-(w, h) with REPLACE and NEAREST.
void draw_texel_for_pixel(int w, int h) {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glEnable(GL_TEXTURE_2D);
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(0, 0);
  glTexCoord2f(1, 0);
  glVertex2f(static_cast<float>(w), 0);
  glTexCoord2f(1, 1);
  glVertex2f(static_cast<float>(w), static_cast<float>(h));
  glTexCoord2f(0, 1);
  glVertex2f(0, static_cast<float>(h));
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

TEST_P(GlTexImage, GivesTheSpecsTexelsReadBackAndDrawn) {
  constexpr int w = 4, h = 2;
  std::uint64_t seed = 0x9e3779b97f4a7c15ull ^ (static_cast<std::uint64_t>(GetParam().format->format) << 20) ^ GetParam().type->type;
  std::vector<std::uint8_t> data;
  std::vector<std::array<std::uint8_t, 4>> expect;
  for (int i = 0; i < w * h; ++i) {
    const Pixel p = random_pixel(GetParam(), seed, i < 3 ? i : 3);
    data.insert(data.end(), p.bytes.begin(), p.bytes.end());
    expect.push_back(p.rgba);
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, 7);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GetParam().format->format, GetParam().type->type, data.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  GLint v = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
  EXPECT_EQ(v, w);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
  EXPECT_EQ(v, GL_RGBA);
  std::vector<std::uint8_t> got(w * h * 4 + 4, 0xee);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
  for (int i = 0; i < w * h; ++i)
    EXPECT_EQ(std::vector<std::uint8_t>(got.begin() + 4 * i, got.begin() + 4 * i + 4), std::vector<std::uint8_t>(expect[i].begin(), expect[i].end()))
        << "glGetTexImage texel " << i;
  EXPECT_EQ(got[w * h * 4], 0xee) << "glGetTexImage wrote past the image";
  draw_texel_for_pixel(w, h);
  std::vector<std::uint8_t> px(w * h * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  for (int i = 0; i < w * h; ++i)
    EXPECT_EQ(std::vector<std::uint8_t>(px.begin() + 4 * i, px.begin() + 4 * i + 4), std::vector<std::uint8_t>(expect[i].begin(), expect[i].end()))
        << "drawn pixel " << i;
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(FormatsTypes, GlTexImage, ::testing::ValuesIn(pixel_cases()), pixel_case_name);

// The internal format decides which components are kept (GL 1.5 table 3.15) and glGetTexImage
// returns them as table 6.1 says (L and I in R).
TEST_F(Gl, InternalFormatsKeepTheirComponents) {
  const std::uint8_t src[4] = {200, 100, 50, 25};
  struct C {
    GLint internal;
    std::array<std::uint8_t, 4> got;    // glGetTexImage RGBA
    std::array<std::uint8_t, 4> drawn;  // REPLACE over a (9, 9, 9, 9) fragment colour
  };
  for (const C& c : {C{GL_RGBA, {200, 100, 50, 25}, {200, 100, 50, 25}}, C{GL_RGBA8, {200, 100, 50, 25}, {200, 100, 50, 25}},
                     C{4, {200, 100, 50, 25}, {200, 100, 50, 25}}, C{GL_RGB, {200, 100, 50, 255}, {200, 100, 50, 9}},
                     C{3, {200, 100, 50, 255}, {200, 100, 50, 9}}, C{GL_ALPHA, {0, 0, 0, 25}, {9, 9, 9, 25}},
                     C{GL_LUMINANCE, {200, 0, 0, 255}, {200, 200, 200, 9}}, C{1, {200, 0, 0, 255}, {200, 200, 200, 9}},
                     C{GL_LUMINANCE_ALPHA, {200, 0, 0, 25}, {200, 200, 200, 25}}, C{GL_INTENSITY, {200, 0, 0, 200}, {200, 200, 200, 200}}}) {
    SCOPED_TRACE(hex(static_cast<GLenum>(c.internal)));
    glBindTexture(GL_TEXTURE_2D, 3);
    glTexImage2D(GL_TEXTURE_2D, 0, c.internal, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, src);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    GLint v = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    EXPECT_EQ(v, c.internal);
    std::uint8_t out[4] = {};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(std::vector<std::uint8_t>(out, out + 4), std::vector<std::uint8_t>(c.got.begin(), c.got.end()));
    glColor4ub(9, 9, 9, 9);
    draw_texel_for_pixel(1, 1);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
    EXPECT_EQ(std::vector<std::uint8_t>(out, out + 4), std::vector<std::uint8_t>(c.drawn.begin(), c.drawn.end()));
  }
}

// ---- the unpack state ---------------------------------------------------------------------------

// Uploads a w × h GL_RGB/UNSIGNED_BYTE image from `data` and returns its texels as RGBA bytes.
std::vector<std::uint8_t> upload_rgb(int w, int h, const std::vector<std::uint8_t>& data) {
  glBindTexture(GL_TEXTURE_2D, 5);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, data.data());
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  return out;
}
// The texels of (i, j) when pixel (i, j) of the client image starts at byte offset(i, j): RGB =
// the three bytes there, A = 255.
std::vector<std::uint8_t> expect_rgb(int w, int h, const std::vector<std::uint8_t>& data, const std::function<std::size_t(int, int)>& offset) {
  std::vector<std::uint8_t> out;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const std::size_t o = offset(i, j);
      out.insert(out.end(), {data[o], data[o + 1], data[o + 2], 255});
    }
  return out;
}
std::vector<std::uint8_t> counting(std::size_t n) {
  std::vector<std::uint8_t> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = static_cast<std::uint8_t>(i * 7 + 1);
  return d;
}

TEST_F(Gl, UnpackAlignment) {
  const std::vector<std::uint8_t> d = counting(256);
  constexpr int w = 3, h = 3;  // rows of 9 bytes
  for (const auto& [align, stride] : {std::pair{1, 9}, std::pair{2, 10}, std::pair{4, 12}, std::pair{8, 16}}) {
    SCOPED_TRACE(align);
    glPixelStorei(GL_UNPACK_ALIGNMENT, align);
    EXPECT_EQ(upload_rgb(w, h, d), expect_rgb(w, h, d, [s = stride](int i, int j) { return static_cast<std::size_t>(j * s + 3 * i); }));
  }
}

TEST_F(Gl, UnpackRowLengthAndSkips) {
  const std::vector<std::uint8_t> d = counting(512);
  constexpr int w = 2, h = 3;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 5);   // 15 bytes, aligned to 16
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
  EXPECT_EQ(upload_rgb(w, h, d), expect_rgb(w, h, d, [](int i, int j) { return static_cast<std::size_t>((3 + j) * 16 + 3 * (2 + i)); }));
  // GL_TexSubImage2D obeys the same state.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 4);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 1, 2, GL_RGB, GL_UNSIGNED_BYTE, d.data());
  std::vector<std::uint8_t> out(w * h * 4);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  for (int j = 0; j < 2; ++j) {
    const std::size_t o = static_cast<std::size_t>((1 + j) * 12 + 3);
    const std::size_t t = static_cast<std::size_t>(((1 + j) * w + 1) * 4);
    EXPECT_EQ(std::vector<std::uint8_t>(out.begin() + static_cast<std::ptrdiff_t>(t), out.begin() + static_cast<std::ptrdiff_t>(t + 4)),
              (std::vector<std::uint8_t>{d[o], d[o + 1], d[o + 2], 255}))
        << "row " << j;
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Gl, UnpackSwapBytes) {
  const std::uint16_t src[4] = {0x00ff, 0xff00, 0x8000, 0x0080};  // swapped: ff00, 00ff, 0080, 8000
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glBindTexture(GL_TEXTURE_2D, 2);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT, src);
  std::uint8_t out[4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(std::vector<std::uint8_t>(out, out + 4),
            (std::vector<std::uint8_t>{k_from_unsigned(0xff00, 16), k_from_unsigned(0x00ff, 16), k_from_unsigned(0x0080, 16),
                                       k_from_unsigned(0x8000, 16)}));
  // A packed type swaps the whole element.
  const std::uint16_t p565 = 0x1f << 11;  // red = 31
  const std::uint16_t swapped = static_cast<std::uint16_t>((p565 >> 8) | (p565 << 8));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &swapped);
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  EXPECT_EQ(std::vector<std::uint8_t>(out, out + 4), (std::vector<std::uint8_t>{255, 0, 0, 255}));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// ---- glReadPixels with every format and type ------------------------------------------------------

// The bytes of (format, type) for one RGBA8 pixel, by the spec's packing (L = min(1, R + G + B)).
std::vector<std::uint8_t> packed_pixel(const PixelCase& c, const std::array<std::uint8_t, 4>& px) {
  std::vector<std::uint8_t> out;
  const auto& ch = c.format->channels;
  std::vector<std::uint8_t> ks;
  for (int k : ch) ks.push_back(k == 4 ? static_cast<std::uint8_t>(std::min(255, px[0] + px[1] + px[2])) : px[static_cast<std::size_t>(k)]);
  if (!c.type->fields.empty()) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < ks.size(); ++i) v |= unsigned_from_k(ks[i], c.type->fields[i].second) << c.type->fields[i].first;
    if (c.type->size == 1) put(out, static_cast<std::uint8_t>(v));
    else if (c.type->size == 2) put(out, static_cast<std::uint16_t>(v));
    else put(out, static_cast<std::uint32_t>(v));
    return out;
  }
  for (std::uint8_t k : ks) {
    switch (c.type->type) {
      case GL_UNSIGNED_BYTE: put(out, k); break;
      case GL_BYTE: put(out, static_cast<std::int8_t>(signed_from_k(k, 8))); break;
      case GL_UNSIGNED_SHORT: put(out, static_cast<std::uint16_t>(unsigned_from_k(k, 16))); break;
      case GL_SHORT: put(out, static_cast<std::int16_t>(signed_from_k(k, 16))); break;
      case GL_UNSIGNED_INT: put(out, static_cast<std::uint32_t>(unsigned_from_k(k, 32))); break;
      case GL_INT: put(out, static_cast<std::int32_t>(signed_from_k(k, 32))); break;
      default: put(out, static_cast<float>(k) / 255.0f);
    }
  }
  return out;
}

class GlReadPixels : public Gl, public ::testing::WithParamInterface<PixelCase> {};

// The framebuffer's pixel (x, y), written straight into the OSMesa buffer (Y_UP, RGBA).
std::array<std::uint8_t, 4> test_pixel(int x, int y) {
  const int i = y * kW + x;
  if (i == 0) return {255, 255, 255, 255};
  if (i == 1) return {0, 0, 0, 0};
  if (i == 2) return {1, 128, 127, 254};
  return {static_cast<std::uint8_t>(i * 37 + 11), static_cast<std::uint8_t>(i * 91 + 3), static_cast<std::uint8_t>(i * 53),
          static_cast<std::uint8_t>(255 - i * 29)};
}

TEST_P(GlReadPixels, PacksTheSpecsValues) {
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto p = test_pixel(x, y);
      std::copy(p.begin(), p.end(), buf.begin() + (y * kW + x) * 4);
    }
  constexpr int x0 = 1, y0 = 2, w = 5, h = 3;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> expect;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const auto b = packed_pixel(GetParam(), test_pixel(x0 + i, y0 + j));
      expect.insert(expect.end(), b.begin(), b.end());
    }
  std::vector<std::uint8_t> got(expect.size() + 8, 0xee);
  glReadPixels(x0, y0, w, h, GetParam().format->format, GetParam().type->type, got.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (std::size_t i = expect.size(); i < got.size(); ++i) EXPECT_EQ(got[i], 0xee) << "written past the image";
  got.resize(expect.size());
  if (got != expect) {
    for (std::size_t i = 0; i < got.size(); ++i)
      if (got[i] != expect[i]) {
        ADD_FAILURE() << "first difference at byte " << i << ": " << int(got[i]) << ", expected " << int(expect[i]);
        break;
      }
  }
}

INSTANTIATE_TEST_SUITE_P(FormatsTypes, GlReadPixels, ::testing::ValuesIn(pixel_cases()), pixel_case_name);

// Pack alignment, row length and skips place each row; bytes between rows are left alone.
TEST_F(Gl, ReadPixelsPackState) {
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const auto p = test_pixel(x, y);
      std::copy(p.begin(), p.end(), buf.begin() + (y * kW + x) * 4);
    }
  constexpr int w = 3, h = 2;
  glPixelStorei(GL_PACK_ALIGNMENT, 8);
  glPixelStorei(GL_PACK_ROW_LENGTH, 6);  // 18 bytes, aligned to 24
  glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
  glPixelStorei(GL_PACK_SKIP_ROWS, 2);
  std::vector<std::uint8_t> got(200, 0xee);
  glReadPixels(2, 3, w, h, GL_RGB, GL_UNSIGNED_BYTE, got.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  std::vector<std::uint8_t> expect(200, 0xee);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const auto p = test_pixel(2 + i, 3 + j);
      const std::size_t o = static_cast<std::size_t>((2 + j) * 24 + (1 + i) * 3);
      std::copy(p.begin(), p.begin() + 3, expect.begin() + static_cast<std::ptrdiff_t>(o));
    }
  EXPECT_EQ(got, expect);
  // Alignment alone: RGB rows of 3 pixels (9 bytes) padded to 2, 4 and 8.
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  for (const auto& [align, stride] : {std::pair{1, 9}, std::pair{2, 10}, std::pair{4, 12}, std::pair{8, 16}}) {
    SCOPED_TRACE(align);
    glPixelStorei(GL_PACK_ALIGNMENT, align);
    std::vector<std::uint8_t> g(64, 0xee), e(64, 0xee);
    glReadPixels(0, 0, 3, 2, GL_RGB, GL_UNSIGNED_BYTE, g.data());
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        const auto p = test_pixel(i, j);
        std::copy(p.begin(), p.begin() + 3, e.begin() + j * stride + 3 * i);
      }
    EXPECT_EQ(g, e);
  }
}

TEST_F(Gl, ReadPixelsSwapBytes) {
  const auto p = test_pixel(3, 0);
  std::copy(p.begin(), p.end(), buf.begin() + 3 * 4);
  glPixelStorei(GL_PACK_SWAP_BYTES, GL_TRUE);
  std::uint16_t got[4] = {};
  glReadPixels(3, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, got);
  for (int c = 0; c < 4; ++c) {
    const auto v = static_cast<std::uint16_t>(unsigned_from_k(p[static_cast<std::size_t>(c)], 16));
    EXPECT_EQ(got[c], static_cast<std::uint16_t>((v >> 8) | (v << 8))) << c;
  }
  std::uint32_t g32 = 0;
  glReadPixels(3, 0, 1, 1, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &g32);
  const std::uint32_t v = static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
                          static_cast<std::uint32_t>(p[2]) << 8 | p[3];
  EXPECT_EQ(g32, __builtin_bswap32(v));
}

// glReadPixels reads what was drawn (copied in at the call), and the rows bottom first.
TEST_F(Gl, ReadPixelsSeesDrawnPixelsBottomRowFirst) {
  const std::uint8_t red[4] = {255, 0, 0, 255}, blue[4] = {0, 0, 255, 255};
  clear_pixel(0, 0, red);
  clear_pixel(0, kH - 1, blue);
  std::vector<std::uint8_t> got(kW * kH * 4);
  glReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, got.data());
  EXPECT_EQ(std::vector<std::uint8_t>(got.begin(), got.begin() + 4), std::vector<std::uint8_t>(red, red + 4));
  const std::size_t top = (kH - 1) * kW * 4;
  EXPECT_EQ(std::vector<std::uint8_t>(got.begin() + top, got.begin() + top + 4), std::vector<std::uint8_t>(blue, blue + 4));
}

}  // namespace
