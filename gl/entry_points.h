/* gl/entry_points.h — the generated entry-point table (gl/gen_entry_points.py) as C and C++ see
 * it. In: nothing. Out: every exported GL name with its symbol and its weak stub, so that
 * OSMesaGetProcAddress() returns a function only for names ffraster implements. */
#ifndef FFRASTER_GL_ENTRY_POINTS_H
#define FFRASTER_GL_ENTRY_POINTS_H

#include <GL/osmesa.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

struct ffr_gl_entry {
  const char* name;
  OSMESAproc symbol; /* what the name resolves to in the library */
  OSMESAproc stub;   /* the generated weak definition; equal to symbol when not implemented */
  int base;          /* for an ARB/EXT alias that forwards: the index of its core name, else -1 */
  const char* params; /* one letter per parameter, how FFRASTER_GL_DEBUG prints it (gen_entry_points.py) */
};

extern const struct ffr_gl_entry ffr_gl_entries[];
extern const int ffr_gl_entry_count;

/* Every GLenum value gl.h and glext.h name, sorted by value, with the name messages print. */
struct ffr_gl_enum_name {
  unsigned value;
  const char* name;
};
extern const struct ffr_gl_enum_name ffr_gl_enum_names[];
extern const int ffr_gl_enum_name_count;

/* One argument of a GL call as FFRASTER_GL_DEBUG keeps it: kind 'i' (signed integer), 'u'
 * (unsigned), 'f' (a float, held as the double it widens to exactly), 'd' (double), 'p'
 * (pointer). */
struct ffr_gl_arg {
  char kind;
  union {
    long long i;
    unsigned long long u;
    double d;
    const void* p;
  } v;
};
#define FFR_GL_ARG_I(x) {'i', {.i = (long long)(x)}}
#define FFR_GL_ARG_U(x) {'u', {.u = (unsigned long long)(x)}}
#define FFR_GL_ARG_F(x) {'f', {.d = (double)(x)}}
#define FFR_GL_ARG_D(x) {'d', {.d = (double)(x)}}
#define FFR_GL_ARG_P(x) {'p', {.p = (const void*)(x)}}
#define FFR_GL_ARG_FP(x) {'p', {.p = (const void*)(uintptr_t)(x)}}

/* Called by an unimplemented entry point: records GL_INVALID_OPERATION in the current context
 * (with the call and its n arguments under FFRASTER_GL_DEBUG). Hidden: not part of the
 * library's interface. */
void ffr_gl_unimplemented(const char* name, int n, const struct ffr_gl_arg* args) __attribute__((visibility("hidden")));

#ifdef __cplusplus
}
#endif

#endif
