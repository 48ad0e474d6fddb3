/* gl/piglit/include/minmax-test.h — in piglit, the helpers of its GL limit tests. piglit's
 * edgeflag tests include it and call none of it, so here it declares nothing: a test that does
 * call one fails to compile, as everything the stand-in leaves out does (piglit_standin.h). */
#ifndef FFRASTER_PIGLIT_MINMAX_TEST_H
#define FFRASTER_PIGLIT_MINMAX_TEST_H
#endif
