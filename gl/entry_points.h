/* gl/entry_points.h — the generated entry-point table (gl/gen_entry_points.py) as C and C++ see
 * it. In: nothing. Out: every exported GL name with its symbol and its weak stub, so that
 * OSMesaGetProcAddress() returns a function only for names ffraster implements. */
#ifndef FFRASTER_GL_ENTRY_POINTS_H
#define FFRASTER_GL_ENTRY_POINTS_H

#include <GL/osmesa.h>

#ifdef __cplusplus
extern "C" {
#endif

struct ffr_gl_entry {
  const char* name;
  OSMESAproc symbol; /* what the name resolves to in the library */
  OSMESAproc stub;   /* the generated weak definition; equal to symbol when not implemented */
  int base;          /* for an ARB/EXT alias that forwards: the index of its core name, else -1 */
};

extern const struct ffr_gl_entry ffr_gl_entries[];
extern const int ffr_gl_entry_count;

/* Called by an unimplemented entry point: records GL_INVALID_OPERATION in the current context
 * (with its name under FFRASTER_GL_DEBUG). Hidden: not part of the library's interface. */
void ffr_gl_unimplemented(const char* name) __attribute__((visibility("hidden")));

#ifdef __cplusplus
}
#endif

#endif
