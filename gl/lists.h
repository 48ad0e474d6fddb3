// gl/lists.h — display lists (GL 1.5 §5.4): which entry points a list compiles, and how a compiled
// command keeps what it was given. Included by api.h: FFR_ENTER consults these rules on every call
// made while a list is being compiled (Context::recording), so no entry point carries list code
// of its own.
// In: the call and its arguments. Out: a ListCommand that makes the same call again, its arrays
// copied, or "not compiled" (the call is executed at once, whatever the list's mode).
//
// The rule of an entry point is ListEntry<&glName>. By default a command is compiled with its
// arguments by value. An entry point with a pointer parameter says how many elements the pointer
// names (`elements`), or records itself (`record`, for images, array draws and list calls); one
// that has neither fails to compile, so a pointer is never kept past the call. The commands GL
// executes immediately are listed below, and every entry point that returns a value is one.
#pragma once

#include <algorithm>
#include <functional>
#include <new>
#include <optional>
#include <tuple>
#include <type_traits>
#include <vector>

#include "gl/context.h"

namespace ffr::gl {

struct Compiled {
  static constexpr bool compiled = true;
};
struct NotCompiled {
  static constexpr bool compiled = false;
};

template <auto F>
struct ListEntry : Compiled {};

// Each array a compiled command keeps has at least this many elements (zeros past the copied
// ones), so a replayed call with an invalid pname, which reads nothing, and one whose pname
// names fewer values than the largest, stay inside the copy.
inline constexpr std::size_t kListArrayPad = 16;

template <class T>
struct Kept {
  std::vector<T> values;
  bool null = false;
  const T* get() const { return null ? nullptr : values.data(); }
};

template <class A>
auto keep(const A& a, std::size_t n) {
  if constexpr (std::is_pointer_v<A>) {
    using T = std::remove_cv_t<std::remove_pointer_t<A>>;
    static_assert(!std::is_void_v<T> && !std::is_pointer_v<T>, "a void or pointer array needs the entry point's own record()");
    Kept<T> k{std::vector<T>(std::max(n, kListArrayPad), T{}), a == nullptr};
    if (a) std::copy(a, a + n, k.values.begin());
    return k;
  } else {
    return a;
  }
}

template <class K>
auto give(const K& k) {
  if constexpr (requires { k.get(); }) return k.get();
  else return k;
}

// The command `F(args...)` with every pointer argument's first n elements copied.
template <auto F, class... A>
ListCommand keep_call([[maybe_unused]] std::size_t n, const A&... args) {
  return [kept = std::make_tuple(keep(args, n)...)]() { std::apply([](const auto&... k) { F(give(k)...); }, kept); };
}

template <class R, class... P>
constexpr bool returns_value(R (*)(P...)) {
  return !std::is_void_v<R>;
}

// FFR_ENTER's step while a list is being compiled: appends the call to the list if GL compiles
// it; true when it is then not to be executed (GL_COMPILE).
template <auto F, class... A>
bool compile_call(Context* ctx, const A&... args) {
  using E = ListEntry<F>;
  if constexpr (returns_value(F) || !E::compiled) {
    return false;
  } else {
    try {
      std::optional<ListCommand> cmd;
      if constexpr (requires { E::record(ctx, args...); }) {
        cmd = E::record(ctx, args...);
      } else if constexpr ((std::is_pointer_v<A> || ...)) {
        static_assert(requires { E::elements(args...); }, "an entry point with a pointer parameter needs its ListEntry (gl/lists.h)");
        cmd = keep_call<F>(E::elements(args...), args...);
      } else {
        cmd = keep_call<F>(0, args...);
      }
      if (!cmd) return false;  // record() chose to execute the call now (a proxy texture)
      ctx->list_new->commands.push_back(std::move(*cmd));
    } catch (const std::bad_alloc&) {
      ctx->set_error(GL_OUT_OF_MEMORY, "out of memory compiling the display list");
      return true;
    }
    return ctx->list_mode == GL_COMPILE;
  }
}

// While a call made during compilation executes, the calls it makes in turn (an ARB name's core
// function, glMultiDrawArrays' glDrawArrays, a glCallList's commands) are not compiled again.
struct ListSuspend {
  Context* ctx = nullptr;
  void suspend(Context* c) {
    ctx = c;
    c->recording = false;
  }
  ~ListSuspend() {
    if (ctx) ctx->recording = ctx->list_new != nullptr;
  }
};

// ---- the rules -----------------------------------------------------------------------------------

#define FFR_LIST_NOT_COMPILED(fn) \
  template <>                     \
  struct ListEntry<&fn> : NotCompiled {}
#define FFR_LIST_ARRAY(fn, n)                   \
  template <>                                   \
  struct ListEntry<&fn> : Compiled {            \
    template <class... A>                       \
    static std::size_t elements(const A&...) {  \
      return n;                                 \
    }                                           \
  }
// An array whose length depends on the pname argument (0-based position `at`).
#define FFR_LIST_BY_PNAME(fn, at, count)             \
  template <>                                        \
  struct ListEntry<&fn> : Compiled {                 \
    template <class... A>                            \
    static std::size_t elements(const A&... a) {     \
      return count(static_cast<GLenum>(std::get<at>(std::tie(a...)))); \
    }                                                \
  }

// GL 1.5 §5.4: executed immediately, never compiled (besides the Gen*, Is*, Get* and others
// that return a value): client state, pixel store, the list calls themselves, buffer objects.
FFR_LIST_NOT_COMPILED(glNewList);
FFR_LIST_NOT_COMPILED(glEndList);
FFR_LIST_NOT_COMPILED(glDeleteLists);
FFR_LIST_NOT_COMPILED(glFeedbackBuffer);
FFR_LIST_NOT_COMPILED(glSelectBuffer);
FFR_LIST_NOT_COMPILED(glVertexPointer);
FFR_LIST_NOT_COMPILED(glNormalPointer);
FFR_LIST_NOT_COMPILED(glColorPointer);
FFR_LIST_NOT_COMPILED(glSecondaryColorPointer);
FFR_LIST_NOT_COMPILED(glIndexPointer);
FFR_LIST_NOT_COMPILED(glEdgeFlagPointer);
FFR_LIST_NOT_COMPILED(glFogCoordPointer);
FFR_LIST_NOT_COMPILED(glTexCoordPointer);
FFR_LIST_NOT_COMPILED(glVertexPointerEXT);
FFR_LIST_NOT_COMPILED(glNormalPointerEXT);
FFR_LIST_NOT_COMPILED(glColorPointerEXT);
FFR_LIST_NOT_COMPILED(glIndexPointerEXT);
FFR_LIST_NOT_COMPILED(glEdgeFlagPointerEXT);
FFR_LIST_NOT_COMPILED(glTexCoordPointerEXT);
FFR_LIST_NOT_COMPILED(glInterleavedArrays);
FFR_LIST_NOT_COMPILED(glEnableClientState);
FFR_LIST_NOT_COMPILED(glDisableClientState);
FFR_LIST_NOT_COMPILED(glClientActiveTexture);
FFR_LIST_NOT_COMPILED(glPushClientAttrib);
FFR_LIST_NOT_COMPILED(glPopClientAttrib);
FFR_LIST_NOT_COMPILED(glPixelStoref);
FFR_LIST_NOT_COMPILED(glPixelStorei);
FFR_LIST_NOT_COMPILED(glReadPixels);
FFR_LIST_NOT_COMPILED(glGenTextures);
FFR_LIST_NOT_COMPILED(glDeleteTextures);
FFR_LIST_NOT_COMPILED(glGenBuffers);
FFR_LIST_NOT_COMPILED(glDeleteBuffers);
FFR_LIST_NOT_COMPILED(glBindBuffer);
FFR_LIST_NOT_COMPILED(glBufferData);
FFR_LIST_NOT_COMPILED(glBufferSubData);
FFR_LIST_NOT_COMPILED(glGenQueries);
FFR_LIST_NOT_COMPILED(glDeleteQueries);
FFR_LIST_NOT_COMPILED(glFlush);
FFR_LIST_NOT_COMPILED(glFinish);
// queries that return through a pointer
FFR_LIST_NOT_COMPILED(glGetBooleanv);
FFR_LIST_NOT_COMPILED(glGetIntegerv);
FFR_LIST_NOT_COMPILED(glGetFloatv);
FFR_LIST_NOT_COMPILED(glGetDoublev);
FFR_LIST_NOT_COMPILED(glGetPointerv);
FFR_LIST_NOT_COMPILED(glGetClipPlane);
FFR_LIST_NOT_COMPILED(glGetLightfv);
FFR_LIST_NOT_COMPILED(glGetLightiv);
FFR_LIST_NOT_COMPILED(glGetMaterialfv);
FFR_LIST_NOT_COMPILED(glGetMaterialiv);
FFR_LIST_NOT_COMPILED(glGetTexEnvfv);
FFR_LIST_NOT_COMPILED(glGetTexEnviv);
FFR_LIST_NOT_COMPILED(glGetTexGendv);
FFR_LIST_NOT_COMPILED(glGetTexGenfv);
FFR_LIST_NOT_COMPILED(glGetTexGeniv);
FFR_LIST_NOT_COMPILED(glGetTexImage);
FFR_LIST_NOT_COMPILED(glGetTexLevelParameterfv);
FFR_LIST_NOT_COMPILED(glGetTexLevelParameteriv);
FFR_LIST_NOT_COMPILED(glGetTexParameterfv);
FFR_LIST_NOT_COMPILED(glGetTexParameteriv);
FFR_LIST_NOT_COMPILED(glGetPolygonStipple);
FFR_LIST_NOT_COMPILED(glGetCompressedTexImage);
FFR_LIST_NOT_COMPILED(glGetBufferParameteriv);
FFR_LIST_NOT_COMPILED(glGetBufferPointerv);
FFR_LIST_NOT_COMPILED(glGetBufferSubData);
FFR_LIST_NOT_COMPILED(glGetQueryiv);
FFR_LIST_NOT_COMPILED(glGetQueryObjectiv);
FFR_LIST_NOT_COMPILED(glGetQueryObjectuiv);

// Fixed-size arrays.
FFR_LIST_ARRAY(glClipPlane, 4);
FFR_LIST_ARRAY(glLoadMatrixf, 16);
FFR_LIST_ARRAY(glLoadMatrixd, 16);
FFR_LIST_ARRAY(glMultMatrixf, 16);
FFR_LIST_ARRAY(glMultMatrixd, 16);
FFR_LIST_ARRAY(glLoadTransposeMatrixf, 16);
FFR_LIST_ARRAY(glLoadTransposeMatrixd, 16);
FFR_LIST_ARRAY(glMultTransposeMatrixf, 16);
FFR_LIST_ARRAY(glMultTransposeMatrixd, 16);
FFR_LIST_ARRAY(glEdgeFlagv, 1);
FFR_LIST_ARRAY(glFogCoordfv, 1);
FFR_LIST_ARRAY(glFogCoorddv, 1);
FFR_LIST_ARRAY(glIndexsv, 1);
FFR_LIST_ARRAY(glIndexiv, 1);
FFR_LIST_ARRAY(glIndexfv, 1);
FFR_LIST_ARRAY(glIndexdv, 1);
FFR_LIST_ARRAY(glIndexubv, 1);
// The attribute forms' vectors (glVertex3fv, glColor4ubv, …): as many as the name says.
#define FFR_LIST_VECTORS(suffix)                                                                   \
  FFR_LIST_ARRAY(glVertex2##suffix##v, 2);                                                         \
  FFR_LIST_ARRAY(glVertex3##suffix##v, 3);                                                         \
  FFR_LIST_ARRAY(glVertex4##suffix##v, 4);                                                         \
  FFR_LIST_ARRAY(glTexCoord1##suffix##v, 1);                                                       \
  FFR_LIST_ARRAY(glTexCoord2##suffix##v, 2);                                                       \
  FFR_LIST_ARRAY(glTexCoord3##suffix##v, 3);                                                       \
  FFR_LIST_ARRAY(glTexCoord4##suffix##v, 4);                                                       \
  FFR_LIST_ARRAY(glMultiTexCoord1##suffix##v, 1);                                                  \
  FFR_LIST_ARRAY(glMultiTexCoord2##suffix##v, 2);                                                  \
  FFR_LIST_ARRAY(glMultiTexCoord3##suffix##v, 3);                                                  \
  FFR_LIST_ARRAY(glMultiTexCoord4##suffix##v, 4);                                                  \
  FFR_LIST_ARRAY(glRasterPos2##suffix##v, 2);                                                      \
  FFR_LIST_ARRAY(glRasterPos3##suffix##v, 3);                                                      \
  FFR_LIST_ARRAY(glRasterPos4##suffix##v, 4)
FFR_LIST_VECTORS(s);
FFR_LIST_VECTORS(i);
FFR_LIST_VECTORS(f);
FFR_LIST_VECTORS(d);
#undef FFR_LIST_VECTORS
#define FFR_LIST_COLOR_VECTORS(suffix)            \
  FFR_LIST_ARRAY(glColor3##suffix##v, 3);         \
  FFR_LIST_ARRAY(glColor4##suffix##v, 4);         \
  FFR_LIST_ARRAY(glSecondaryColor3##suffix##v, 3)
FFR_LIST_COLOR_VECTORS(b);
FFR_LIST_COLOR_VECTORS(ub);
FFR_LIST_COLOR_VECTORS(s);
FFR_LIST_COLOR_VECTORS(us);
FFR_LIST_COLOR_VECTORS(i);
FFR_LIST_COLOR_VECTORS(ui);
FFR_LIST_COLOR_VECTORS(f);
FFR_LIST_COLOR_VECTORS(d);
#undef FFR_LIST_COLOR_VECTORS
FFR_LIST_ARRAY(glNormal3bv, 3);
FFR_LIST_ARRAY(glNormal3sv, 3);
FFR_LIST_ARRAY(glNormal3iv, 3);
FFR_LIST_ARRAY(glNormal3fv, 3);
FFR_LIST_ARRAY(glNormal3dv, 3);
FFR_LIST_ARRAY(glWindowPos2sv, 2);
FFR_LIST_ARRAY(glWindowPos2iv, 2);
FFR_LIST_ARRAY(glWindowPos2fv, 2);
FFR_LIST_ARRAY(glWindowPos2dv, 2);
FFR_LIST_ARRAY(glWindowPos3sv, 3);
FFR_LIST_ARRAY(glWindowPos3iv, 3);
FFR_LIST_ARRAY(glWindowPos3fv, 3);
FFR_LIST_ARRAY(glWindowPos3dv, 3);

// Arrays whose length the pname decides (an unknown pname keeps none: the call fails anyway).
inline std::size_t light_values(GLenum p) {
  return p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_POSITION ? 4 : p == GL_SPOT_DIRECTION ? 3 : 1;
}
inline std::size_t light_model_values(GLenum p) { return p == GL_LIGHT_MODEL_AMBIENT ? 4 : 1; }
inline std::size_t material_values(GLenum p) {
  return p == GL_SHININESS ? 1 : p == GL_COLOR_INDEXES ? 3 : 4;
}
inline std::size_t fog_values(GLenum p) { return p == GL_FOG_COLOR ? 4 : 1; }
inline std::size_t tex_env_values(GLenum p) { return p == GL_TEXTURE_ENV_COLOR ? 4 : 1; }
inline std::size_t tex_parameter_values(GLenum p) { return p == GL_TEXTURE_BORDER_COLOR ? 4 : 1; }
inline std::size_t tex_gen_values(GLenum p) { return p == GL_OBJECT_PLANE || p == GL_EYE_PLANE ? 4 : 1; }
inline std::size_t point_parameter_values(GLenum p) { return p == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1; }
FFR_LIST_BY_PNAME(glLightfv, 1, light_values);
FFR_LIST_BY_PNAME(glLightiv, 1, light_values);
FFR_LIST_BY_PNAME(glLightModelfv, 0, light_model_values);
FFR_LIST_BY_PNAME(glLightModeliv, 0, light_model_values);
FFR_LIST_BY_PNAME(glMaterialfv, 1, material_values);
FFR_LIST_BY_PNAME(glMaterialiv, 1, material_values);
FFR_LIST_BY_PNAME(glFogfv, 0, fog_values);
FFR_LIST_BY_PNAME(glFogiv, 0, fog_values);
FFR_LIST_BY_PNAME(glTexEnvfv, 1, tex_env_values);
FFR_LIST_BY_PNAME(glTexEnviv, 1, tex_env_values);
FFR_LIST_BY_PNAME(glTexParameterfv, 1, tex_parameter_values);
FFR_LIST_BY_PNAME(glTexParameteriv, 1, tex_parameter_values);
FFR_LIST_BY_PNAME(glTexGendv, 1, tex_gen_values);
FFR_LIST_BY_PNAME(glTexGenfv, 1, tex_gen_values);
FFR_LIST_BY_PNAME(glTexGeniv, 1, tex_gen_values);
FFR_LIST_BY_PNAME(glPointParameterfv, 0, point_parameter_values);
FFR_LIST_BY_PNAME(glPointParameteriv, 0, point_parameter_values);

FFR_LIST_ARRAY(glEvalCoord1fv, 1);
FFR_LIST_ARRAY(glEvalCoord1dv, 1);
FFR_LIST_ARRAY(glEvalCoord2fv, 2);
FFR_LIST_ARRAY(glEvalCoord2dv, 2);
FFR_LIST_NOT_COMPILED(glGetPixelMapfv);
FFR_LIST_NOT_COMPILED(glGetPixelMapuiv);
FFR_LIST_NOT_COMPILED(glGetPixelMapusv);
inline std::size_t pixel_map_values(GLsizei size) { return size >= 1 && size <= pixels::kMaxPixelMapTable ? static_cast<std::size_t>(size) : 0; }
template <>
struct ListEntry<&glPixelMapfv> : Compiled {
  static std::size_t elements(GLenum, GLsizei size, const GLfloat*) { return pixel_map_values(size); }
};
template <>
struct ListEntry<&glPixelMapuiv> : Compiled {
  static std::size_t elements(GLenum, GLsizei size, const GLuint*) { return pixel_map_values(size); }
};
template <>
struct ListEntry<&glPixelMapusv> : Compiled {
  static std::size_t elements(GLenum, GLsizei size, const GLushort*) { return pixel_map_values(size); }
};
FFR_LIST_NOT_COMPILED(glGetMapdv);
FFR_LIST_NOT_COMPILED(glGetMapfv);
FFR_LIST_NOT_COMPILED(glGetMapiv);

// The evaluator maps' control points: as many values as glMap reads with its strides (none for
// a call that fails: a bad target or order reads nothing).
inline std::size_t map_values(GLenum target, GLint stride, GLint order) {
  const int m = target >= GL_MAP1_COLOR_4 && target <= GL_MAP1_VERTEX_4 ? static_cast<int>(target - GL_MAP1_COLOR_4)
                : target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4 ? static_cast<int>(target - GL_MAP2_COLOR_4)
                                                                          : -1;
  if (m < 0 || order < 1 || order > kMaxEvalOrder || stride < kMapComponents[m]) return 0;
  return static_cast<std::size_t>(stride) * static_cast<std::size_t>(order - 1) + static_cast<std::size_t>(kMapComponents[m]);
}
inline std::size_t map_values(GLenum target, GLint ustride, GLint uorder, GLint vstride, GLint vorder) {
  const std::size_t u = map_values(target, ustride, uorder), v = map_values(target, vstride, vorder);
  if (u == 0 || v == 0) return 0;
  return static_cast<std::size_t>(ustride) * static_cast<std::size_t>(uorder - 1) + static_cast<std::size_t>(vstride) * static_cast<std::size_t>(vorder - 1) +
         static_cast<std::size_t>(kMapComponents[target - GL_MAP2_COLOR_4]);
}
template <>
struct ListEntry<&glMap1f> : Compiled {
  static std::size_t elements(GLenum t, GLfloat, GLfloat, GLint stride, GLint order, const GLfloat*) { return map_values(t, stride, order); }
};
template <>
struct ListEntry<&glMap1d> : Compiled {
  static std::size_t elements(GLenum t, GLdouble, GLdouble, GLint stride, GLint order, const GLdouble*) { return map_values(t, stride, order); }
};
template <>
struct ListEntry<&glMap2f> : Compiled {
  static std::size_t elements(GLenum t, GLfloat, GLfloat, GLint us, GLint uo, GLfloat, GLfloat, GLint vs, GLint vo, const GLfloat*) {
    return map_values(t, us, uo, vs, vo);
  }
};
template <>
struct ListEntry<&glMap2d> : Compiled {
  static std::size_t elements(GLenum t, GLdouble, GLdouble, GLint us, GLint uo, GLdouble, GLdouble, GLint vs, GLint vo, const GLdouble*) {
    return map_values(t, us, uo, vs, vo);
  }
};

template <>
struct ListEntry<&glPrioritizeTextures> : Compiled {
  static std::size_t elements(GLsizei n, const GLuint*, const GLclampf*) { return n > 0 ? static_cast<std::size_t>(n) : 0; }
};

// Images are unpacked at compile time (§5.4: the client's pixel store then applies): the bytes
// the call would read are copied, and the replay reads them with the pixel store of the compile.
// Defined in api_texture.cpp.
std::optional<ListCommand> record_tex_image(Context* ctx, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h,
                                            GLint border, GLenum format, GLenum type, const void* data);
std::optional<ListCommand> record_tex_sub_image(Context* ctx, GLenum target, GLint level, GLint xo, GLint yo, GLsizei w, GLsizei h,
                                                GLenum format, GLenum type, const void* data);
template <>
struct ListEntry<&glTexImage2D> : Compiled {
  template <class... A>
  static std::optional<ListCommand> record(Context* ctx, const A&... a) {
    return record_tex_image(ctx, a...);
  }
};
std::optional<ListCommand> record_tex_image_1d(Context* ctx, GLenum target, GLint level, GLint internal_format, GLsizei w, GLint border,
                                               GLenum format, GLenum type, const void* data);
std::optional<ListCommand> record_tex_sub_image_1d(Context* ctx, GLenum target, GLint level, GLint xo, GLsizei w, GLenum format,
                                                   GLenum type, const void* data);
template <>
struct ListEntry<&glTexImage1D> : Compiled {
  template <class... A>
  static std::optional<ListCommand> record(Context* ctx, const A&... a) {
    return record_tex_image_1d(ctx, a...);
  }
};
template <>
struct ListEntry<&glTexSubImage1D> : Compiled {
  template <class... A>
  static std::optional<ListCommand> record(Context* ctx, const A&... a) {
    return record_tex_sub_image_1d(ctx, a...);
  }
};
std::optional<ListCommand> record_tex_image_3d(Context* ctx, GLenum target, GLint level, GLint internal_format, GLsizei w, GLsizei h,
                                               GLsizei d, GLint border, GLenum format, GLenum type, const void* data);
std::optional<ListCommand> record_tex_sub_image_3d(Context* ctx, GLenum target, GLint level, GLint xo, GLint yo, GLint zo, GLsizei w,
                                                   GLsizei h, GLsizei d, GLenum format, GLenum type, const void* data);
// An entry point whose calls `Record` compiles (given the context and the call's arguments).
template <auto Record>
struct RecordedBy : Compiled {
  template <class... A>
  static std::optional<ListCommand> record(Context* ctx, const A&... a) {
    return Record(ctx, a...);
  }
};
template <> struct ListEntry<&glTexImage3D> : RecordedBy<&record_tex_image_3d> {};
template <> struct ListEntry<&glTexSubImage3D> : RecordedBy<&record_tex_sub_image_3d> {};
template <>
struct ListEntry<&glTexSubImage2D> : Compiled {
  template <class... A>
  static std::optional<ListCommand> record(Context* ctx, const A&... a) {
    return record_tex_sub_image(ctx, a...);
  }
};
// ffraster has no compressed formats: the calls fail on execution whatever their data, so the
// data are not kept (the replay passes NULL).
template <class A>
A without_data(const A& a) {
  if constexpr (std::is_pointer_v<A>) return nullptr;
  else return a;
}
template <auto F>
struct WithoutData : Compiled {
  template <class T, class... A>
  static std::optional<ListCommand> record(Context*, const T& target, const A&... a) {
    // A proxy target is not compiled (§5.4): executed at once.
    if (target == GL_PROXY_TEXTURE_1D || target == GL_PROXY_TEXTURE_2D || target == GL_PROXY_TEXTURE_3D ||
        target == GL_PROXY_TEXTURE_CUBE_MAP)
      return std::nullopt;
    return [args = std::make_tuple(target, without_data(a)...)]() { std::apply([](auto... v) { F(v...); }, args); };
  }
};
template <> struct ListEntry<&glCompressedTexImage1D> : WithoutData<&glCompressedTexImage1D> {};
template <> struct ListEntry<&glCompressedTexImage2D> : WithoutData<&glCompressedTexImage2D> {};
template <> struct ListEntry<&glCompressedTexImage3D> : WithoutData<&glCompressedTexImage3D> {};
template <> struct ListEntry<&glCompressedTexSubImage1D> : WithoutData<&glCompressedTexSubImage1D> {};
template <> struct ListEntry<&glCompressedTexSubImage2D> : WithoutData<&glCompressedTexSubImage2D> {};
template <> struct ListEntry<&glCompressedTexSubImage3D> : WithoutData<&glCompressedTexSubImage3D> {};
std::optional<ListCommand> record_draw_pixels(Context* ctx, GLsizei w, GLsizei h, GLenum format, GLenum type, const void* data);
template <>
struct ListEntry<&glDrawPixels> : Compiled {
  template <class... A>
  static std::optional<ListCommand> record(Context* ctx, const A&... a) {
    return record_draw_pixels(ctx, a...);
  }
};
std::optional<ListCommand> record_bitmap(Context* ctx, GLsizei w, GLsizei h, GLfloat xo, GLfloat yo, GLfloat xm, GLfloat ym,
                                         const GLubyte* bits);
template <>
struct ListEntry<&glBitmap> : Compiled {
  template <class... A>
  static std::optional<ListCommand> record(Context* ctx, const A&... a) {
    return record_bitmap(ctx, a...);
  }
};
std::optional<ListCommand> record_polygon_stipple(Context* ctx, const GLubyte* mask);
template <>
struct ListEntry<&glPolygonStipple> : Compiled {
  static std::optional<ListCommand> record(Context* ctx, const GLubyte* mask) { return record_polygon_stipple(ctx, mask); }
};

// The array draws are compiled as the vertices they make (§5.4: the arrays are dereferenced at
// compile time): glBegin, each element's attributes and vertex, glEnd. Defined in api_vertex.cpp.
std::optional<ListCommand> record_array_element(Context* ctx, GLint i);
std::optional<ListCommand> record_draw_arrays(Context* ctx, GLenum mode, GLint first, GLsizei count);
std::optional<ListCommand> record_draw_elements(Context* ctx, GLenum mode, GLsizei count, GLenum type, const void* indices);
template <>
struct ListEntry<&glArrayElement> : Compiled {
  static std::optional<ListCommand> record(Context* ctx, GLint i) { return record_array_element(ctx, i); }
};
template <>
struct ListEntry<&glDrawArrays> : Compiled {
  static std::optional<ListCommand> record(Context* ctx, GLenum mode, GLint first, GLsizei count) {
    return record_draw_arrays(ctx, mode, first, count);
  }
};
template <>
struct ListEntry<&glDrawElements> : Compiled {
  static std::optional<ListCommand> record(Context* ctx, GLenum mode, GLsizei count, GLenum type, const void* indices) {
    return record_draw_elements(ctx, mode, count, type, indices);
  }
};
template <>
struct ListEntry<&glDrawRangeElements> : Compiled {
  static std::optional<ListCommand> record(Context* ctx, GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type,
                                           const void* indices) {
    if (end < start) return [=] { glDrawRangeElements(mode, start, end, count, type, nullptr); };  // fails again
    return record_draw_elements(ctx, mode, count, type, indices);
  }
};
std::optional<ListCommand> record_multi_draw_arrays(Context* ctx, GLenum mode, const GLint* first, const GLsizei* count, GLsizei n);
std::optional<ListCommand> record_multi_draw_elements(Context* ctx, GLenum mode, const GLsizei* count, GLenum type,
                                                      const void* const* indices, GLsizei n);
template <>
struct ListEntry<&glMultiDrawArrays> : Compiled {
  static std::optional<ListCommand> record(Context* ctx, GLenum mode, const GLint* first, const GLsizei* count, GLsizei n) {
    return record_multi_draw_arrays(ctx, mode, first, count, n);
  }
};
template <>
struct ListEntry<&glMultiDrawElements> : Compiled {
  static std::optional<ListCommand> record(Context* ctx, GLenum mode, const GLsizei* count, GLenum type, const void* const* indices,
                                           GLsizei n) {
    return record_multi_draw_elements(ctx, mode, count, type, indices, n);
  }
};

// glCallLists' names: n of `type` (GL 1.5 table 5.4). Defined in api_lists.cpp.
std::optional<ListCommand> record_call_lists(Context* ctx, GLsizei n, GLenum type, const void* lists);
template <>
struct ListEntry<&glCallLists> : Compiled {
  static std::optional<ListCommand> record(Context* ctx, GLsizei n, GLenum type, const void* lists) {
    return record_call_lists(ctx, n, type, lists);
  }
};

#undef FFR_LIST_ARRAY
#undef FFR_LIST_BY_PNAME
#undef FFR_LIST_NOT_COMPILED

}  // namespace ffr::gl
