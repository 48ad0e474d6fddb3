/* gl/piglit/include/piglit-util-gl.h — the header piglit's tests include, in ffraster's
 * stand-in: everything it provides is declared in gl/piglit/piglit_standin.h. */
#ifndef FFRASTER_PIGLIT_UTIL_GL_H
#define FFRASTER_PIGLIT_UTIL_GL_H
#include "../piglit_standin.h"
#endif
