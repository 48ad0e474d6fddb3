// tests/gl_state_test.cpp — GL 1.5's state tables (§6.2, tables 6.5–6.33) as a fresh context
// reports them: every state variable's initial value, written here from the specification, read
// with the Get command the table names; for implementation-dependent values (tables 6.28–6.32) the
// minimum GL 1.5 requires. Each query must write exactly as many values as the table's type says
// (a sentinel after them stays) and record no error. gl/README.md's state checklist names every
// variable read here (gl_checklist_test keeps the two together).
//
// The same source is built twice: against libffraster-gl (gl_state_test) and, unchanged, against
// Mesa's libOSMesa (gl_state_test_mesa, when Mesa is installed), so that the table itself is
// checked against an independent implementation. The two are separate executables: they export
// the same symbols. Where Mesa reports what a later GL version says, FFRASTER_TEST_ON_MESA selects
// that value for the Mesa build and the comment names the version.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <tuple>
#include <vector>

namespace {

constexpr int kW = 24, kH = 16;
constexpr double kSentinel = -12345.0;

class State : public ::testing::Test {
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

// One state variable: how to read it (into doubles) and its initial value.
struct Var {
  std::string name;
  std::function<void(double*)> get;
  std::vector<double> initial;
};

using D = std::vector<double>;
const D kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// glGetDoublev of a pname, or glIsEnabled for an enable (the tables list both Get commands).
Var get(const char* name, GLenum pname, D initial) {
  return {name, [pname](double* out) { glGetDoublev(pname, out); }, std::move(initial)};
}
Var enabled(const char* name, GLenum cap, bool initial) {
  return {std::string("IsEnabled(") + name + ")", [cap](double* out) { out[0] = glIsEnabled(cap) ? 1 : 0; }, {initial ? 1.0 : 0.0}};
}
// Reads every variable and reports each mismatch, wrong count or error by name.
void check_all(const std::vector<Var>& vars) {
  for (const Var& v : vars) {
    double out[20];
    for (double& x : out) x = kSentinel;
    v.get(out);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << v.name;
    for (std::size_t i = 0; i < v.initial.size(); ++i)
      EXPECT_EQ(out[i], v.initial[i]) << v.name << "[" << i << "]";
    EXPECT_EQ(out[v.initial.size()], kSentinel) << v.name << ": more values than the table's type";
  }
}

// ---- tables 6.5–6.8: current values, vertex arrays, buffer objects -------------------------

TEST_F(State, CurrentValues) {  // table 6.5
  std::vector<Var> v = {
      get("CURRENT_COLOR", GL_CURRENT_COLOR, {1, 1, 1, 1}),
      get("CURRENT_SECONDARY_COLOR", GL_CURRENT_SECONDARY_COLOR, {0, 0, 0, 1}),
      get("CURRENT_INDEX", GL_CURRENT_INDEX, {1}),
      get("CURRENT_NORMAL", GL_CURRENT_NORMAL, {0, 0, 1}),
      get("CURRENT_FOG_COORD", GL_CURRENT_FOG_COORD, {0}),
      get("CURRENT_RASTER_POSITION", GL_CURRENT_RASTER_POSITION, {0, 0, 0, 1}),
      get("CURRENT_RASTER_DISTANCE", GL_CURRENT_RASTER_DISTANCE, {0}),
      get("CURRENT_RASTER_COLOR", GL_CURRENT_RASTER_COLOR, {1, 1, 1, 1}),
      get("CURRENT_RASTER_INDEX", GL_CURRENT_RASTER_INDEX, {1}),
      get("CURRENT_RASTER_POSITION_VALID", GL_CURRENT_RASTER_POSITION_VALID, {1}),
      get("EDGE_FLAG", GL_EDGE_FLAG, {1}),
  };
  // Per texture unit: the current and the raster position's texture coordinates.
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  for (GLint u = 0; u < units; ++u) {
    const GLenum unit = static_cast<GLenum>(GL_TEXTURE0 + u);
    v.push_back({"CURRENT_TEXTURE_COORDS unit " + std::to_string(u), [unit](double* out) {
                   glActiveTexture(unit);
                   glGetDoublev(GL_CURRENT_TEXTURE_COORDS, out);
                   glActiveTexture(GL_TEXTURE0);
                 }, {0, 0, 0, 1}});
    v.push_back({"CURRENT_RASTER_TEXTURE_COORDS unit " + std::to_string(u), [unit](double* out) {
                   glActiveTexture(unit);
                   glGetDoublev(GL_CURRENT_RASTER_TEXTURE_COORDS, out);
                   glActiveTexture(GL_TEXTURE0);
                 }, {0, 0, 0, 1}});
  }
  check_all(v);
}

TEST_F(State, VertexArrays) {  // tables 6.6–6.7
  std::vector<Var> v = {
      get("CLIENT_ACTIVE_TEXTURE", GL_CLIENT_ACTIVE_TEXTURE, {GL_TEXTURE0}),
      enabled("VERTEX_ARRAY", GL_VERTEX_ARRAY, false),
      get("VERTEX_ARRAY_SIZE", GL_VERTEX_ARRAY_SIZE, {4}),
      get("VERTEX_ARRAY_TYPE", GL_VERTEX_ARRAY_TYPE, {GL_FLOAT}),
      get("VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE, {0}),
      enabled("NORMAL_ARRAY", GL_NORMAL_ARRAY, false),
      get("NORMAL_ARRAY_TYPE", GL_NORMAL_ARRAY_TYPE, {GL_FLOAT}),
      get("NORMAL_ARRAY_STRIDE", GL_NORMAL_ARRAY_STRIDE, {0}),
      enabled("FOG_COORD_ARRAY", GL_FOG_COORD_ARRAY, false),
      get("FOG_COORD_ARRAY_TYPE", GL_FOG_COORD_ARRAY_TYPE, {GL_FLOAT}),
      get("FOG_COORD_ARRAY_STRIDE", GL_FOG_COORD_ARRAY_STRIDE, {0}),
      enabled("COLOR_ARRAY", GL_COLOR_ARRAY, false),
      get("COLOR_ARRAY_SIZE", GL_COLOR_ARRAY_SIZE, {4}),
      get("COLOR_ARRAY_TYPE", GL_COLOR_ARRAY_TYPE, {GL_FLOAT}),
      get("COLOR_ARRAY_STRIDE", GL_COLOR_ARRAY_STRIDE, {0}),
      enabled("SECONDARY_COLOR_ARRAY", GL_SECONDARY_COLOR_ARRAY, false),
      get("SECONDARY_COLOR_ARRAY_SIZE", GL_SECONDARY_COLOR_ARRAY_SIZE, {3}),
      get("SECONDARY_COLOR_ARRAY_TYPE", GL_SECONDARY_COLOR_ARRAY_TYPE, {GL_FLOAT}),
      get("SECONDARY_COLOR_ARRAY_STRIDE", GL_SECONDARY_COLOR_ARRAY_STRIDE, {0}),
      enabled("INDEX_ARRAY", GL_INDEX_ARRAY, false),
      get("INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE, {GL_FLOAT}),
      get("INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE, {0}),
      enabled("EDGE_FLAG_ARRAY", GL_EDGE_FLAG_ARRAY, false),
      get("EDGE_FLAG_ARRAY_STRIDE", GL_EDGE_FLAG_ARRAY_STRIDE, {0}),
      get("ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING, {0}),
      get("VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING, {0}),
      get("NORMAL_ARRAY_BUFFER_BINDING", GL_NORMAL_ARRAY_BUFFER_BINDING, {0}),
      get("COLOR_ARRAY_BUFFER_BINDING", GL_COLOR_ARRAY_BUFFER_BINDING, {0}),
      get("INDEX_ARRAY_BUFFER_BINDING", GL_INDEX_ARRAY_BUFFER_BINDING, {0}),
      get("EDGE_FLAG_ARRAY_BUFFER_BINDING", GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, {0}),
      get("SECONDARY_COLOR_ARRAY_BUFFER_BINDING", GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, {0}),
      get("FOG_COORD_ARRAY_BUFFER_BINDING", GL_FOG_COORD_ARRAY_BUFFER_BINDING, {0}),
      get("ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING, {0}),
  };
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  for (GLint u = 0; u < units; ++u) {
    const GLenum unit = static_cast<GLenum>(GL_TEXTURE0 + u);
    const std::string n = " unit " + std::to_string(u);
    auto on_unit = [unit](GLenum pname) {
      return [unit, pname](double* out) {
        glClientActiveTexture(unit);
        if (pname == GL_TEXTURE_COORD_ARRAY) out[0] = glIsEnabled(pname) ? 1 : 0;
        else glGetDoublev(pname, out);
        glClientActiveTexture(GL_TEXTURE0);
      };
    };
    v.push_back({"TEXTURE_COORD_ARRAY" + n, on_unit(GL_TEXTURE_COORD_ARRAY), {0}});
    v.push_back({"TEXTURE_COORD_ARRAY_SIZE" + n, on_unit(GL_TEXTURE_COORD_ARRAY_SIZE), {4}});
    v.push_back({"TEXTURE_COORD_ARRAY_TYPE" + n, on_unit(GL_TEXTURE_COORD_ARRAY_TYPE), {GL_FLOAT}});
    v.push_back({"TEXTURE_COORD_ARRAY_STRIDE" + n, on_unit(GL_TEXTURE_COORD_ARRAY_STRIDE), {0}});
    v.push_back({"TEXTURE_COORD_ARRAY_BUFFER_BINDING" + n, on_unit(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING), {0}});
  }
  check_all(v);
  // The pointers (glGetPointerv) start NULL.
  for (GLenum p : {GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_FOG_COORD_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER,
                   GL_SECONDARY_COLOR_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER,
                   GL_EDGE_FLAG_ARRAY_POINTER, GL_SELECTION_BUFFER_POINTER, GL_FEEDBACK_BUFFER_POINTER}) {
    GLvoid* ptr = &ptr;
    glGetPointerv(p, &ptr);
    EXPECT_EQ(ptr, nullptr) << std::hex << p;
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(State, BufferObject) {  // table 6.8: a buffer object's state when it is first bound
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  auto param = [](GLenum pname) {
    return [pname](double* out) {
      GLint v = -777;
      glGetBufferParameteriv(GL_ARRAY_BUFFER, pname, &v);
      out[0] = v;
    };
  };
  check_all({
      {"BUFFER_SIZE", param(GL_BUFFER_SIZE), {0}},
      {"BUFFER_USAGE", param(GL_BUFFER_USAGE), {GL_STATIC_DRAW}},
      {"BUFFER_ACCESS", param(GL_BUFFER_ACCESS), {GL_READ_WRITE}},
      {"BUFFER_MAPPED", param(GL_BUFFER_MAPPED), {GL_FALSE}},
      {"ARRAY_BUFFER_BINDING", [](double* out) { glGetDoublev(GL_ARRAY_BUFFER_BINDING, out); }, {static_cast<double>(b)}},
  });
  GLvoid* ptr = &ptr;
  glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &ptr);
  EXPECT_EQ(ptr, nullptr);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDeleteBuffers(1, &b);
}

// ---- tables 6.9–6.12: transformation, colouring, lighting ------------------------------------

TEST_F(State, Transformation) {  // table 6.9
  std::vector<Var> v = {
      get("MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, kIdentity),
      get("PROJECTION_MATRIX", GL_PROJECTION_MATRIX, kIdentity),
      get("TEXTURE_MATRIX", GL_TEXTURE_MATRIX, kIdentity),
      get("TRANSPOSE_MODELVIEW_MATRIX", GL_TRANSPOSE_MODELVIEW_MATRIX, kIdentity),
      get("TRANSPOSE_PROJECTION_MATRIX", GL_TRANSPOSE_PROJECTION_MATRIX, kIdentity),
      get("TRANSPOSE_TEXTURE_MATRIX", GL_TRANSPOSE_TEXTURE_MATRIX, kIdentity),
      get("VIEWPORT", GL_VIEWPORT, {0, 0, kW, kH}),
      get("DEPTH_RANGE", GL_DEPTH_RANGE, {0, 1}),
      get("MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, {1}),
      get("PROJECTION_STACK_DEPTH", GL_PROJECTION_STACK_DEPTH, {1}),
      get("TEXTURE_STACK_DEPTH", GL_TEXTURE_STACK_DEPTH, {1}),
      get("MATRIX_MODE", GL_MATRIX_MODE, {GL_MODELVIEW}),
      enabled("NORMALIZE", GL_NORMALIZE, false),
      enabled("RESCALE_NORMAL", GL_RESCALE_NORMAL, false),
  };
  GLint planes = 0;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &planes);
  for (GLint i = 0; i < planes; ++i) {
    const GLenum p = static_cast<GLenum>(GL_CLIP_PLANE0 + i);
    v.push_back({"CLIP_PLANE" + std::to_string(i), [p](double* out) { glGetClipPlane(p, out); }, {0, 0, 0, 0}});
    v.push_back(enabled(("CLIP_PLANE" + std::to_string(i)).c_str(), p, false));
  }
  check_all(v);
}

TEST_F(State, Coloring) {  // table 6.10
  check_all({
      get("FOG_COLOR", GL_FOG_COLOR, {0, 0, 0, 0}),
      get("FOG_INDEX", GL_FOG_INDEX, {0}),
      get("FOG_DENSITY", GL_FOG_DENSITY, {1}),
      get("FOG_START", GL_FOG_START, {0}),
      get("FOG_END", GL_FOG_END, {1}),
      get("FOG_MODE", GL_FOG_MODE, {GL_EXP}),
      enabled("FOG", GL_FOG, false),
      get("FOG_COORD_SRC", GL_FOG_COORD_SRC, {GL_FRAGMENT_DEPTH}),
      enabled("COLOR_SUM", GL_COLOR_SUM, false),
      get("SHADE_MODEL", GL_SHADE_MODEL, {GL_SMOOTH}),
  });
}

TEST_F(State, Lighting) {  // tables 6.11–6.12
  std::vector<Var> v = {
      enabled("LIGHTING", GL_LIGHTING, false),
      enabled("COLOR_MATERIAL", GL_COLOR_MATERIAL, false),
      get("COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER, {GL_AMBIENT_AND_DIFFUSE}),
      get("COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE, {GL_FRONT_AND_BACK}),
      get("LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, {0.2f, 0.2f, 0.2f, 1}),
      get("LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER, {0}),
      get("LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE, {0}),
      get("LIGHT_MODEL_COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL, {GL_SINGLE_COLOR}),
  };
  for (GLenum face : {GL_FRONT, GL_BACK}) {
    const std::string f = face == GL_FRONT ? " front" : " back";
    auto mat = [face](GLenum pname) {
      return [face, pname](double* out) {
        GLfloat m[8];
        for (GLfloat& x : m) x = static_cast<GLfloat>(kSentinel);
        glGetMaterialfv(face, pname, m);
        for (int i = 0; i < 8; ++i) out[i] = m[i];
      };
    };
    v.push_back({"AMBIENT" + f, mat(GL_AMBIENT), {0.2f, 0.2f, 0.2f, 1}});
    v.push_back({"DIFFUSE" + f, mat(GL_DIFFUSE), {0.8f, 0.8f, 0.8f, 1}});
    v.push_back({"SPECULAR" + f, mat(GL_SPECULAR), {0, 0, 0, 1}});
    v.push_back({"EMISSION" + f, mat(GL_EMISSION), {0, 0, 0, 1}});
    v.push_back({"SHININESS" + f, mat(GL_SHININESS), {0}});
    v.push_back({"COLOR_INDEXES" + f, mat(GL_COLOR_INDEXES), {0, 1, 1}});
  }
  GLint lights = 0;
  glGetIntegerv(GL_MAX_LIGHTS, &lights);
  for (GLint i = 0; i < lights; ++i) {
    const GLenum l = static_cast<GLenum>(GL_LIGHT0 + i);
    const std::string n = " LIGHT" + std::to_string(i);
    auto light = [l](GLenum pname) {
      return [l, pname](double* out) {
        GLfloat m[8];
        for (GLfloat& x : m) x = static_cast<GLfloat>(kSentinel);
        glGetLightfv(l, pname, m);
        for (int k = 0; k < 8; ++k) out[k] = m[k];
      };
    };
    const double on = i == 0 ? 1.0 : 0.0;
    v.push_back({"AMBIENT" + n, light(GL_AMBIENT), {0, 0, 0, 1}});
    v.push_back({"DIFFUSE" + n, light(GL_DIFFUSE), {on, on, on, 1}});
    v.push_back({"SPECULAR" + n, light(GL_SPECULAR), {on, on, on, 1}});
    v.push_back({"POSITION" + n, light(GL_POSITION), {0, 0, 1, 0}});
    v.push_back({"CONSTANT_ATTENUATION" + n, light(GL_CONSTANT_ATTENUATION), {1}});
    v.push_back({"LINEAR_ATTENUATION" + n, light(GL_LINEAR_ATTENUATION), {0}});
    v.push_back({"QUADRATIC_ATTENUATION" + n, light(GL_QUADRATIC_ATTENUATION), {0}});
    v.push_back({"SPOT_DIRECTION" + n, light(GL_SPOT_DIRECTION), {0, 0, -1}});
    v.push_back({"SPOT_EXPONENT" + n, light(GL_SPOT_EXPONENT), {0}});
    v.push_back({"SPOT_CUTOFF" + n, light(GL_SPOT_CUTOFF), {180}});
    v.push_back(enabled(("LIGHT" + std::to_string(i)).c_str(), l, false));
  }
  check_all(v);
}

// ---- tables 6.13–6.14: rasterization, multisampling ------------------------------------------

TEST_F(State, Rasterization) {  // table 6.13
  check_all({
      get("POINT_SIZE", GL_POINT_SIZE, {1}),
      enabled("POINT_SMOOTH", GL_POINT_SMOOTH, false),
      get("POINT_SIZE_MIN", GL_POINT_SIZE_MIN, {0}),
      get("POINT_FADE_THRESHOLD_SIZE", GL_POINT_FADE_THRESHOLD_SIZE, {1}),
      get("POINT_DISTANCE_ATTENUATION", GL_POINT_DISTANCE_ATTENUATION, {1, 0, 0}),
      get("LINE_WIDTH", GL_LINE_WIDTH, {1}),
      enabled("LINE_SMOOTH", GL_LINE_SMOOTH, false),
      get("LINE_STIPPLE_PATTERN", GL_LINE_STIPPLE_PATTERN, {0xffff}),
      get("LINE_STIPPLE_REPEAT", GL_LINE_STIPPLE_REPEAT, {1}),
      enabled("LINE_STIPPLE", GL_LINE_STIPPLE, false),
      enabled("CULL_FACE", GL_CULL_FACE, false),
      get("CULL_FACE_MODE", GL_CULL_FACE_MODE, {GL_BACK}),
      get("FRONT_FACE", GL_FRONT_FACE, {GL_CCW}),
      enabled("POLYGON_SMOOTH", GL_POLYGON_SMOOTH, false),
      get("POLYGON_MODE", GL_POLYGON_MODE, {GL_FILL, GL_FILL}),
      get("POLYGON_OFFSET_FACTOR", GL_POLYGON_OFFSET_FACTOR, {0}),
      get("POLYGON_OFFSET_UNITS", GL_POLYGON_OFFSET_UNITS, {0}),
      enabled("POLYGON_OFFSET_POINT", GL_POLYGON_OFFSET_POINT, false),
      enabled("POLYGON_OFFSET_LINE", GL_POLYGON_OFFSET_LINE, false),
      enabled("POLYGON_OFFSET_FILL", GL_POLYGON_OFFSET_FILL, false),
      enabled("POLYGON_STIPPLE", GL_POLYGON_STIPPLE, false),
  });
  // POINT_SIZE_MAX starts at the largest size the implementation supports (ARB_point_parameters).
  GLfloat range[2] = {0, 0}, aa[2] = {0, 0}, max_size = 0;
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, range);
  glGetFloatv(GL_SMOOTH_POINT_SIZE_RANGE, aa);
  glGetFloatv(GL_POINT_SIZE_MAX, &max_size);
  EXPECT_EQ(max_size, std::fmax(range[1], aa[1]));
  // The polygon stipple starts all ones (glGetPolygonStipple packs it under the pack state).
  GLubyte stipple[128 + 4];
  for (GLubyte& b : stipple) b = 0x5a;
  glGetPolygonStipple(stipple);
  for (int i = 0; i < 128; ++i) EXPECT_EQ(stipple[i], 0xff) << i;
  EXPECT_EQ(stipple[128], 0x5a);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(State, Multisampling) {  // table 6.14
  check_all({
      enabled("MULTISAMPLE", GL_MULTISAMPLE, true),
      enabled("SAMPLE_ALPHA_TO_COVERAGE", GL_SAMPLE_ALPHA_TO_COVERAGE, false),
      enabled("SAMPLE_ALPHA_TO_ONE", GL_SAMPLE_ALPHA_TO_ONE, false),
      enabled("SAMPLE_COVERAGE", GL_SAMPLE_COVERAGE, false),
      get("SAMPLE_COVERAGE_VALUE", GL_SAMPLE_COVERAGE_VALUE, {1}),
      get("SAMPLE_COVERAGE_INVERT", GL_SAMPLE_COVERAGE_INVERT, {0}),
  });
}

// ---- tables 6.15–6.19: textures and texture environments -------------------------------------

constexpr GLenum kTargets[] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP};
const char* target_name(GLenum t) {
  return t == GL_TEXTURE_1D ? "1D" : t == GL_TEXTURE_2D ? "2D" : t == GL_TEXTURE_3D ? "3D" : "CUBE_MAP";
}

TEST_F(State, TextureUnitBindingsAndEnables) {  // table 6.15
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  std::vector<Var> v;
  for (GLint u = 0; u < units; ++u) {
    const GLenum unit = static_cast<GLenum>(GL_TEXTURE0 + u);
    for (GLenum t : kTargets) {
      const GLenum binding = t == GL_TEXTURE_1D   ? GL_TEXTURE_BINDING_1D
                             : t == GL_TEXTURE_2D ? GL_TEXTURE_BINDING_2D
                             : t == GL_TEXTURE_3D ? GL_TEXTURE_BINDING_3D
                                                  : GL_TEXTURE_BINDING_CUBE_MAP;
      const std::string n = std::string(target_name(t)) + " unit " + std::to_string(u);
      v.push_back({"IsEnabled(TEXTURE_" + n + ")", [unit, t](double* out) {
                     glActiveTexture(unit);
                     out[0] = glIsEnabled(t) ? 1 : 0;
                     glActiveTexture(GL_TEXTURE0);
                   }, {0}});
      v.push_back({"TEXTURE_BINDING_" + n, [unit, binding](double* out) {
                     glActiveTexture(unit);
                     glGetDoublev(binding, out);
                     glActiveTexture(GL_TEXTURE0);
                   }, {0}});
    }
  }
  check_all(v);
}

TEST_F(State, TextureObjectParameters) {  // table 6.16, for the default and a new object of each target
  GLuint names[4] = {};
  glGenTextures(4, names);
  std::vector<Var> v;
  for (int which = 0; which < 2; ++which)
    for (int k = 0; k < 4; ++k) {
      const GLenum t = kTargets[k];
      const GLuint name = which == 0 ? 0 : names[k];
      const std::string n = std::string(" ") + target_name(t) + (which == 0 ? " default" : " new");
      auto p = [t, name](GLenum pname) {
        return [t, name, pname](double* out) {
          glBindTexture(t, name);
          GLfloat f[8];
          for (GLfloat& x : f) x = static_cast<GLfloat>(kSentinel);
          glGetTexParameterfv(t, pname, f);
          for (int i = 0; i < 8; ++i) out[i] = f[i];
          glBindTexture(t, 0);
        };
      };
      v.push_back({"TEXTURE_BORDER_COLOR" + n, p(GL_TEXTURE_BORDER_COLOR), {0, 0, 0, 0}});
      v.push_back({"TEXTURE_MIN_FILTER" + n, p(GL_TEXTURE_MIN_FILTER), {GL_NEAREST_MIPMAP_LINEAR}});
      v.push_back({"TEXTURE_MAG_FILTER" + n, p(GL_TEXTURE_MAG_FILTER), {GL_LINEAR}});
      v.push_back({"TEXTURE_WRAP_S" + n, p(GL_TEXTURE_WRAP_S), {GL_REPEAT}});
      v.push_back({"TEXTURE_WRAP_T" + n, p(GL_TEXTURE_WRAP_T), {GL_REPEAT}});
      v.push_back({"TEXTURE_WRAP_R" + n, p(GL_TEXTURE_WRAP_R), {GL_REPEAT}});
      v.push_back({"TEXTURE_PRIORITY" + n, p(GL_TEXTURE_PRIORITY), {1}});
      v.push_back({"TEXTURE_MIN_LOD" + n, p(GL_TEXTURE_MIN_LOD), {-1000}});
      v.push_back({"TEXTURE_MAX_LOD" + n, p(GL_TEXTURE_MAX_LOD), {1000}});
      v.push_back({"TEXTURE_BASE_LEVEL" + n, p(GL_TEXTURE_BASE_LEVEL), {0}});
      v.push_back({"TEXTURE_MAX_LEVEL" + n, p(GL_TEXTURE_MAX_LEVEL), {1000}});
      v.push_back({"TEXTURE_LOD_BIAS" + n, p(GL_TEXTURE_LOD_BIAS), {0}});
      v.push_back({"GENERATE_MIPMAP" + n, p(GL_GENERATE_MIPMAP), {0}});
    }
  check_all(v);
  glDeleteTextures(4, names);
}

TEST_F(State, TextureLevelParametersOfAnAbsentLevel) {  // table 6.17
  std::vector<Var> v;
  for (GLenum t : {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP_POSITIVE_X}) {
    const std::string n = std::string(" ") + (t == GL_TEXTURE_CUBE_MAP_POSITIVE_X ? "CUBE_MAP_POSITIVE_X" : target_name(t));
    auto p = [t](GLenum pname) {
      return [t, pname](double* out) {
        GLint i = -777;
        glGetTexLevelParameteriv(t, 0, pname, &i);
        out[0] = i;
      };
    };
    v.push_back({"TEXTURE_WIDTH" + n, p(GL_TEXTURE_WIDTH), {0}});
    v.push_back({"TEXTURE_HEIGHT" + n, p(GL_TEXTURE_HEIGHT), {0}});
    v.push_back({"TEXTURE_DEPTH" + n, p(GL_TEXTURE_DEPTH), {0}});
    v.push_back({"TEXTURE_BORDER" + n, p(GL_TEXTURE_BORDER), {0}});
#ifdef FFRASTER_TEST_ON_MESA
    v.push_back({"TEXTURE_INTERNAL_FORMAT" + n, p(GL_TEXTURE_INTERNAL_FORMAT), {GL_RGBA}});  // GL 3.0's initial value
#else
    v.push_back({"TEXTURE_INTERNAL_FORMAT" + n, p(GL_TEXTURE_INTERNAL_FORMAT), {1}});  // GL 1.5's
#endif
    for (GLenum size : {GL_TEXTURE_RED_SIZE, GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE, GL_TEXTURE_ALPHA_SIZE,
                        GL_TEXTURE_LUMINANCE_SIZE, GL_TEXTURE_INTENSITY_SIZE})
      v.push_back({"TEXTURE_*_SIZE" + n + " " + std::to_string(size), p(size), {0}});
    v.push_back({"TEXTURE_COMPRESSED" + n, p(GL_TEXTURE_COMPRESSED), {0}});
  }
  check_all(v);
}

TEST_F(State, TextureEnvironmentAndGeneration) {  // tables 6.18–6.19
  std::vector<Var> v = {get("ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE, {GL_TEXTURE0})};
  GLint units = 0;
  glGetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
  for (GLint u = 0; u < units; ++u) {
    const GLenum unit = static_cast<GLenum>(GL_TEXTURE0 + u);
    const std::string n = " unit " + std::to_string(u);
    auto env = [unit](GLenum target, GLenum pname) {
      return [unit, target, pname](double* out) {
        glActiveTexture(unit);
        GLfloat f[8];
        for (GLfloat& x : f) x = static_cast<GLfloat>(kSentinel);
        glGetTexEnvfv(target, pname, f);
        for (int i = 0; i < 8; ++i) out[i] = f[i];
        glActiveTexture(GL_TEXTURE0);
      };
    };
    auto e = [&](const char* name, GLenum pname, D init) { v.push_back({name + n, env(GL_TEXTURE_ENV, pname), std::move(init)}); };
    e("TEXTURE_ENV_MODE", GL_TEXTURE_ENV_MODE, {GL_MODULATE});
    e("TEXTURE_ENV_COLOR", GL_TEXTURE_ENV_COLOR, {0, 0, 0, 0});
    e("COMBINE_RGB", GL_COMBINE_RGB, {GL_MODULATE});
    e("COMBINE_ALPHA", GL_COMBINE_ALPHA, {GL_MODULATE});
    e("SRC0_RGB", GL_SRC0_RGB, {GL_TEXTURE});
    e("SRC1_RGB", GL_SRC1_RGB, {GL_PREVIOUS});
    e("SRC2_RGB", GL_SRC2_RGB, {GL_CONSTANT});
    e("SRC0_ALPHA", GL_SRC0_ALPHA, {GL_TEXTURE});
    e("SRC1_ALPHA", GL_SRC1_ALPHA, {GL_PREVIOUS});
    e("SRC2_ALPHA", GL_SRC2_ALPHA, {GL_CONSTANT});
    e("OPERAND0_RGB", GL_OPERAND0_RGB, {GL_SRC_COLOR});
    e("OPERAND1_RGB", GL_OPERAND1_RGB, {GL_SRC_COLOR});
    e("OPERAND2_RGB", GL_OPERAND2_RGB, {GL_SRC_ALPHA});
    e("OPERAND0_ALPHA", GL_OPERAND0_ALPHA, {GL_SRC_ALPHA});
    e("OPERAND1_ALPHA", GL_OPERAND1_ALPHA, {GL_SRC_ALPHA});
    e("OPERAND2_ALPHA", GL_OPERAND2_ALPHA, {GL_SRC_ALPHA});
    e("RGB_SCALE", GL_RGB_SCALE, {1});
    e("ALPHA_SCALE", GL_ALPHA_SCALE, {1});
    v.push_back({"TEXTURE_LOD_BIAS (filter control)" + n, env(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS), {0}});
    const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
    const GLenum gens[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
    for (int c = 0; c < 4; ++c) {
      const std::string cn = std::string(" ") + "STRQ"[c] + n;
      D plane = {0, 0, 0, 0};
      if (c < 2) plane[static_cast<std::size_t>(c)] = 1;  // s: (1, 0, 0, 0), t: (0, 1, 0, 0), r and q: 0
      auto gen = [unit, coord = coords[c]](GLenum pname) {
        return [unit, coord, pname](double* out) {
          glActiveTexture(unit);
          glGetTexGendv(coord, pname, out);
          glActiveTexture(GL_TEXTURE0);
        };
      };
      v.push_back({"EYE_PLANE" + cn, gen(GL_EYE_PLANE), plane});
      v.push_back({"OBJECT_PLANE" + cn, gen(GL_OBJECT_PLANE), plane});
      v.push_back({"TEXTURE_GEN_MODE" + cn, gen(GL_TEXTURE_GEN_MODE), {GL_EYE_LINEAR}});
      v.push_back({"IsEnabled(TEXTURE_GEN)" + cn, [unit, g = gens[c]](double* out) {
                     glActiveTexture(unit);
                     out[0] = glIsEnabled(g) ? 1 : 0;
                     glActiveTexture(GL_TEXTURE0);
                   }, {0}});
    }
  }
  check_all(v);
}

// ---- tables 6.20–6.26: per-fragment operations, framebuffer control, pixels --------------------

TEST_F(State, PixelOperations) {  // table 6.20
  check_all({
      enabled("SCISSOR_TEST", GL_SCISSOR_TEST, false),
      get("SCISSOR_BOX", GL_SCISSOR_BOX, {0, 0, kW, kH}),
      enabled("ALPHA_TEST", GL_ALPHA_TEST, false),
      get("ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC, {GL_ALWAYS}),
      get("ALPHA_TEST_REF", GL_ALPHA_TEST_REF, {0}),
      enabled("STENCIL_TEST", GL_STENCIL_TEST, false),
      get("STENCIL_FUNC", GL_STENCIL_FUNC, {GL_ALWAYS}),
      get("STENCIL_REF", GL_STENCIL_REF, {0}),
      get("STENCIL_FAIL", GL_STENCIL_FAIL, {GL_KEEP}),
      get("STENCIL_PASS_DEPTH_FAIL", GL_STENCIL_PASS_DEPTH_FAIL, {GL_KEEP}),
      get("STENCIL_PASS_DEPTH_PASS", GL_STENCIL_PASS_DEPTH_PASS, {GL_KEEP}),
      enabled("DEPTH_TEST", GL_DEPTH_TEST, false),
      get("DEPTH_FUNC", GL_DEPTH_FUNC, {GL_LESS}),
      enabled("BLEND", GL_BLEND, false),
      get("BLEND_SRC_RGB", GL_BLEND_SRC_RGB, {GL_ONE}),
      get("BLEND_SRC_ALPHA", GL_BLEND_SRC_ALPHA, {GL_ONE}),
      get("BLEND_DST_RGB", GL_BLEND_DST_RGB, {GL_ZERO}),
      get("BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA, {GL_ZERO}),
      get("BLEND_EQUATION_RGB", GL_BLEND_EQUATION_RGB, {GL_FUNC_ADD}),
      get("BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA, {GL_FUNC_ADD}),
      get("BLEND_COLOR", GL_BLEND_COLOR, {0, 0, 0, 0}),
      enabled("DITHER", GL_DITHER, true),
      enabled("INDEX_LOGIC_OP", GL_INDEX_LOGIC_OP, false),
      enabled("COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP, false),
      get("LOGIC_OP_MODE", GL_LOGIC_OP_MODE, {GL_COPY}),
  });
  // The stencil value mask starts all ones: at least the buffer's 8 bits.
  GLint mask = 0;
  glGetIntegerv(GL_STENCIL_VALUE_MASK, &mask);
  EXPECT_EQ(mask & 0xff, 0xff);
}

TEST_F(State, FramebufferControl) {  // table 6.21 (a single-buffered context: FRONT)
  check_all({
      get("DRAW_BUFFER", GL_DRAW_BUFFER, {GL_FRONT}),
      get("COLOR_WRITEMASK", GL_COLOR_WRITEMASK, {1, 1, 1, 1}),
      get("DEPTH_WRITEMASK", GL_DEPTH_WRITEMASK, {1}),
      get("COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, {0, 0, 0, 0}),
      get("INDEX_CLEAR_VALUE", GL_INDEX_CLEAR_VALUE, {0}),
      get("DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE, {1}),
      get("STENCIL_CLEAR_VALUE", GL_STENCIL_CLEAR_VALUE, {0}),
      get("ACCUM_CLEAR_VALUE", GL_ACCUM_CLEAR_VALUE, {0, 0, 0, 0}),
  });
  GLint mask = 0;
  glGetIntegerv(GL_STENCIL_WRITEMASK, &mask);
  EXPECT_EQ(mask & 0xff, 0xff);
  glGetIntegerv(GL_INDEX_WRITEMASK, &mask);
  EXPECT_NE(mask, 0);
}

TEST_F(State, PixelStoreTransferAndMaps) {  // tables 6.22–6.25
  std::vector<Var> v = {get("READ_BUFFER", GL_READ_BUFFER, {GL_FRONT})};
  for (const bool pack : {false, true}) {
    const auto n = [pack](const char* s) { return std::string(pack ? "PACK_" : "UNPACK_") + s; };
    v.push_back(get(n("SWAP_BYTES").c_str(), pack ? GL_PACK_SWAP_BYTES : GL_UNPACK_SWAP_BYTES, {0}));
    v.push_back(get(n("LSB_FIRST").c_str(), pack ? GL_PACK_LSB_FIRST : GL_UNPACK_LSB_FIRST, {0}));
    v.push_back(get(n("IMAGE_HEIGHT").c_str(), pack ? GL_PACK_IMAGE_HEIGHT : GL_UNPACK_IMAGE_HEIGHT, {0}));
    v.push_back(get(n("SKIP_IMAGES").c_str(), pack ? GL_PACK_SKIP_IMAGES : GL_UNPACK_SKIP_IMAGES, {0}));
    v.push_back(get(n("ROW_LENGTH").c_str(), pack ? GL_PACK_ROW_LENGTH : GL_UNPACK_ROW_LENGTH, {0}));
    v.push_back(get(n("SKIP_ROWS").c_str(), pack ? GL_PACK_SKIP_ROWS : GL_UNPACK_SKIP_ROWS, {0}));
    v.push_back(get(n("SKIP_PIXELS").c_str(), pack ? GL_PACK_SKIP_PIXELS : GL_UNPACK_SKIP_PIXELS, {0}));
    v.push_back(get(n("ALIGNMENT").c_str(), pack ? GL_PACK_ALIGNMENT : GL_UNPACK_ALIGNMENT, {4}));
  }
  for (const auto& [name, pname, init] : std::vector<std::tuple<const char*, GLenum, double>>{
           {"MAP_COLOR", GL_MAP_COLOR, 0},       {"MAP_STENCIL", GL_MAP_STENCIL, 0}, {"INDEX_SHIFT", GL_INDEX_SHIFT, 0},
           {"INDEX_OFFSET", GL_INDEX_OFFSET, 0}, {"RED_SCALE", GL_RED_SCALE, 1},     {"GREEN_SCALE", GL_GREEN_SCALE, 1},
           {"BLUE_SCALE", GL_BLUE_SCALE, 1},     {"ALPHA_SCALE", GL_ALPHA_SCALE, 1}, {"DEPTH_SCALE", GL_DEPTH_SCALE, 1},
           {"RED_BIAS", GL_RED_BIAS, 0},         {"GREEN_BIAS", GL_GREEN_BIAS, 0},   {"BLUE_BIAS", GL_BLUE_BIAS, 0},
           {"ALPHA_BIAS", GL_ALPHA_BIAS, 0},     {"DEPTH_BIAS", GL_DEPTH_BIAS, 0},   {"ZOOM_X", GL_ZOOM_X, 1},
           {"ZOOM_Y", GL_ZOOM_Y, 1}})
    v.push_back(get(name, pname, {init}));
  // Every pixel map starts as one entry of 0 (table 6.25).
  const GLenum maps[10] = {GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S, GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G,
                           GL_PIXEL_MAP_I_TO_B, GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G,
                           GL_PIXEL_MAP_B_TO_B, GL_PIXEL_MAP_A_TO_A};
  const GLenum sizes[10] = {GL_PIXEL_MAP_I_TO_I_SIZE, GL_PIXEL_MAP_S_TO_S_SIZE, GL_PIXEL_MAP_I_TO_R_SIZE,
                            GL_PIXEL_MAP_I_TO_G_SIZE, GL_PIXEL_MAP_I_TO_B_SIZE, GL_PIXEL_MAP_I_TO_A_SIZE,
                            GL_PIXEL_MAP_R_TO_R_SIZE, GL_PIXEL_MAP_G_TO_G_SIZE, GL_PIXEL_MAP_B_TO_B_SIZE,
                            GL_PIXEL_MAP_A_TO_A_SIZE};
  for (int i = 0; i < 10; ++i) {
    v.push_back(get(("PIXEL_MAP size " + std::to_string(i)).c_str(), sizes[i], {1}));
    v.push_back({"PIXEL_MAP " + std::to_string(i), [m = maps[i]](double* out) {
                   GLfloat f[4] = {-1, static_cast<GLfloat>(kSentinel), static_cast<GLfloat>(kSentinel), static_cast<GLfloat>(kSentinel)};
                   glGetPixelMapfv(m, f);
                   for (int k = 0; k < 4; ++k) out[k] = f[k];
                 }, {0}});
  }
  check_all(v);
}

// ---- tables 6.26–6.27: evaluators and hints ----------------------------------------------------

TEST_F(State, EvaluatorsAndHints) {
  std::vector<Var> v = {
      get("MAP1_GRID_DOMAIN", GL_MAP1_GRID_DOMAIN, {0, 1}),
      get("MAP2_GRID_DOMAIN", GL_MAP2_GRID_DOMAIN, {0, 1, 0, 1}),
      get("MAP1_GRID_SEGMENTS", GL_MAP1_GRID_SEGMENTS, {1}),
      get("MAP2_GRID_SEGMENTS", GL_MAP2_GRID_SEGMENTS, {1, 1}),
      enabled("AUTO_NORMAL", GL_AUTO_NORMAL, false),
      get("PERSPECTIVE_CORRECTION_HINT", GL_PERSPECTIVE_CORRECTION_HINT, {GL_DONT_CARE}),
      get("POINT_SMOOTH_HINT", GL_POINT_SMOOTH_HINT, {GL_DONT_CARE}),
      get("LINE_SMOOTH_HINT", GL_LINE_SMOOTH_HINT, {GL_DONT_CARE}),
      get("POLYGON_SMOOTH_HINT", GL_POLYGON_SMOOTH_HINT, {GL_DONT_CARE}),
      get("FOG_HINT", GL_FOG_HINT, {GL_DONT_CARE}),
      get("GENERATE_MIPMAP_HINT", GL_GENERATE_MIPMAP_HINT, {GL_DONT_CARE}),
      get("TEXTURE_COMPRESSION_HINT", GL_TEXTURE_COMPRESSION_HINT, {GL_DONT_CARE}),
  };
  // Each map: disabled, order 1, domain [0, 1] (and [0, 1]²), the default coefficients.
  struct Map {
    GLenum target[2];  // the MAP1 and the MAP2 map of one kind
    D point;
  };
  const Map maps[] = {{{GL_MAP1_VERTEX_3, GL_MAP2_VERTEX_3}, {0, 0, 0}},
                      {{GL_MAP1_VERTEX_4, GL_MAP2_VERTEX_4}, {0, 0, 0, 1}},
                      {{GL_MAP1_INDEX, GL_MAP2_INDEX}, {1}},
                      {{GL_MAP1_COLOR_4, GL_MAP2_COLOR_4}, {1, 1, 1, 1}},
                      {{GL_MAP1_NORMAL, GL_MAP2_NORMAL}, {0, 0, 1}},
                      {{GL_MAP1_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_1}, {0}},
                      {{GL_MAP1_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_2}, {0, 0}},
                      {{GL_MAP1_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_3}, {0, 0, 0}},
                      {{GL_MAP1_TEXTURE_COORD_4, GL_MAP2_TEXTURE_COORD_4}, {0, 0, 0, 1}}};
  for (int dim = 1; dim <= 2; ++dim)
    for (const Map& m1 : maps) {
      const GLenum t = m1.target[dim - 1];
      const std::string n = "MAP" + std::to_string(dim) + " " + std::to_string(t);
      v.push_back(enabled(n.c_str(), t, false));
      v.push_back({n + " ORDER", [t](double* out) { glGetMapdv(t, GL_ORDER, out); }, dim == 1 ? D{1} : D{1, 1}});
      v.push_back({n + " DOMAIN", [t](double* out) { glGetMapdv(t, GL_DOMAIN, out); }, dim == 1 ? D{0, 1} : D{0, 1, 0, 1}});
      v.push_back({n + " COEFF", [t](double* out) { glGetMapdv(t, GL_COEFF, out); }, m1.point});
    }
  check_all(v);
}

// ---- tables 6.28–6.32: implementation-dependent values, at least GL 1.5's minimums ----------

TEST_F(State, ImplementationDependentMinimums) {
  struct Min {
    const char* name;
    GLenum pname;
    double at_least;
  };
  const Min mins[] = {
      {"MAX_LIGHTS", GL_MAX_LIGHTS, 8},
      {"MAX_CLIP_PLANES", GL_MAX_CLIP_PLANES, 6},
      {"MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, 32},
      {"MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, 2},
      {"MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, 2},
      {"SUBPIXEL_BITS", GL_SUBPIXEL_BITS, 4},
      {"MAX_3D_TEXTURE_SIZE", GL_MAX_3D_TEXTURE_SIZE, 16},
      {"MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE, 64},
      {"MAX_TEXTURE_LOD_BIAS", GL_MAX_TEXTURE_LOD_BIAS, 2},
      {"MAX_CUBE_MAP_TEXTURE_SIZE", GL_MAX_CUBE_MAP_TEXTURE_SIZE, 16},
      {"MAX_PIXEL_MAP_TABLE", GL_MAX_PIXEL_MAP_TABLE, 32},
      {"MAX_NAME_STACK_DEPTH", GL_MAX_NAME_STACK_DEPTH, 64},
      {"MAX_LIST_NESTING", GL_MAX_LIST_NESTING, 64},
      {"MAX_EVAL_ORDER", GL_MAX_EVAL_ORDER, 8},
      {"MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH, 16},
      {"MAX_CLIENT_ATTRIB_STACK_DEPTH", GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 16},
      {"AUX_BUFFERS", GL_AUX_BUFFERS, 0},
      {"MAX_ELEMENTS_INDICES", GL_MAX_ELEMENTS_INDICES, 1},
      {"MAX_ELEMENTS_VERTICES", GL_MAX_ELEMENTS_VERTICES, 1},
      {"MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS, 2},
      {"SAMPLE_BUFFERS", GL_SAMPLE_BUFFERS, 0},
      {"SAMPLES", GL_SAMPLES, 0},
      {"NUM_COMPRESSED_TEXTURE_FORMATS", GL_NUM_COMPRESSED_TEXTURE_FORMATS, 0},
      {"RED_BITS", GL_RED_BITS, 8},
      {"GREEN_BITS", GL_GREEN_BITS, 8},
      {"BLUE_BITS", GL_BLUE_BITS, 8},
      {"ALPHA_BITS", GL_ALPHA_BITS, 8},
      {"DEPTH_BITS", GL_DEPTH_BITS, 24},  // the context asked for 24
      {"STENCIL_BITS", GL_STENCIL_BITS, 8},
      {"INDEX_BITS", GL_INDEX_BITS, 0},
      {"ACCUM_RED_BITS", GL_ACCUM_RED_BITS, 0},
      {"ACCUM_GREEN_BITS", GL_ACCUM_GREEN_BITS, 0},
      {"ACCUM_BLUE_BITS", GL_ACCUM_BLUE_BITS, 0},
      {"ACCUM_ALPHA_BITS", GL_ACCUM_ALPHA_BITS, 0},
  };
  for (const Min& m : mins) {
    double v[4] = {kSentinel, kSentinel, kSentinel, kSentinel};
    glGetDoublev(m.pname, v);
    EXPECT_GE(v[0], m.at_least) << m.name;
    EXPECT_EQ(v[1], kSentinel) << m.name;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << m.name;
  }
  // The list of compressed formats has NUM_COMPRESSED_TEXTURE_FORMATS entries (ffraster: none).
  GLint num_formats = 0;
  glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &num_formats);
  std::vector<double> formats(static_cast<std::size_t>(std::max(num_formats, 0)) + 1, kSentinel);
  glGetDoublev(GL_COMPRESSED_TEXTURE_FORMATS, formats.data());
  EXPECT_EQ(formats.back(), kSentinel);
  for (std::size_t i = 0; i + 1 < formats.size(); ++i) EXPECT_NE(formats[i], kSentinel) << i;
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  double dims[3] = {0, 0, kSentinel};
  glGetDoublev(GL_MAX_VIEWPORT_DIMS, dims);
  EXPECT_GE(dims[0], kW);
  EXPECT_GE(dims[1], kH);
  EXPECT_EQ(dims[2], kSentinel);
  // Ranges: [lo, hi] with lo <= 1 <= hi (size and width 1 must be supported), granularity > 0.
  for (GLenum r : {GL_ALIASED_POINT_SIZE_RANGE, GL_SMOOTH_POINT_SIZE_RANGE, GL_ALIASED_LINE_WIDTH_RANGE, GL_SMOOTH_LINE_WIDTH_RANGE}) {
    double range[3] = {kSentinel, kSentinel, kSentinel};
    glGetDoublev(r, range);
    EXPECT_LE(range[0], 1) << std::hex << r;
    EXPECT_GE(range[1], 1) << std::hex << r;
    EXPECT_EQ(range[2], kSentinel) << std::hex << r;
  }
  for (GLenum g : {GL_SMOOTH_POINT_SIZE_GRANULARITY, GL_SMOOTH_LINE_WIDTH_GRANULARITY}) {
    double v = 0;
    glGetDoublev(g, &v);
    EXPECT_GT(v, 0) << std::hex << g;
  }
  // The configuration of this context: RGBA, single-buffered, mono.
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_RGBA_MODE, &b);
  EXPECT_EQ(b, GL_TRUE);
  glGetBooleanv(GL_INDEX_MODE, &b);
  EXPECT_EQ(b, GL_FALSE);
  glGetBooleanv(GL_DOUBLEBUFFER, &b);
  EXPECT_EQ(b, GL_FALSE);
  glGetBooleanv(GL_STEREO, &b);
  EXPECT_EQ(b, GL_FALSE);
  // Occlusion queries: no query active, a counter of at least 32 bits.
  GLint q = -1;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &q);
  EXPECT_EQ(q, 0);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &q);
  EXPECT_GE(q, 32);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// ---- table 6.33: miscellaneous -----------------------------------------------------------------

TEST_F(State, Miscellaneous) {
  check_all({
      get("LIST_BASE", GL_LIST_BASE, {0}),
      get("LIST_INDEX", GL_LIST_INDEX, {0}),
      get("LIST_MODE", GL_LIST_MODE, {0}),
      get("ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH, {0}),
      get("CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH, {0}),
      get("NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, {0}),
      get("RENDER_MODE", GL_RENDER_MODE, {GL_RENDER}),
      get("SELECTION_BUFFER_SIZE", GL_SELECTION_BUFFER_SIZE, {0}),
      get("FEEDBACK_BUFFER_SIZE", GL_FEEDBACK_BUFFER_SIZE, {0}),
      get("FEEDBACK_BUFFER_TYPE", GL_FEEDBACK_BUFFER_TYPE, {GL_2D}),
  });
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));  // the error flags start NO_ERROR
  // A query object's state: the result of a query around no drawing is 0 and, once read, available.
  GLuint query = 0;
  glGenQueries(1, &query);
  glBeginQuery(GL_SAMPLES_PASSED, query);
  glEndQuery(GL_SAMPLES_PASSED);
  GLuint result = 12345, available = 12345;
  glGetQueryObjectuiv(query, GL_QUERY_RESULT, &result);
  glGetQueryObjectuiv(query, GL_QUERY_RESULT_AVAILABLE, &available);
  EXPECT_EQ(result, 0u);
  EXPECT_EQ(available, static_cast<GLuint>(GL_TRUE));
  glDeleteQueries(1, &query);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

}  // namespace
