/* gl/piglit/piglit_standin.h — ffraster's stand-in for the part of piglit's framework
 * (piglit-framework-gl, piglit-util-gl, piglit-util) that piglit's fixed-function tests call, so
 * that those tests build and run on an OSMesa context: piglit itself runs on waffle, which has no
 * OSMesa platform. It is ffraster's own code, written from the behaviour piglit documents; no
 * piglit source is copied here. gl/piglit/README.md says which tests use it and how.
 *
 * In: a piglit test source (it includes "piglit-util-gl.h", gl/piglit/include/, which includes
 * this file), linked with piglit_standin.c and one GL library: libffraster-gl or Mesa's libOSMesa.
 * Out: main() (from PIGLIT_GL_TEST_CONFIG_BEGIN/END) creates an OSMesa RGBA context of the
 * configured size, calls piglit_init() then piglit_display() once, and reports as piglit does
 * (a `PIGLIT: {"result": "pass" }` line; exit status 0 for pass, skip and warn, 1 for fail).
 *
 * Only what the selected tests use is declared. Anything else of piglit's API a test uses is an
 * undeclared identifier here, and gl/piglit/run.sh compiles with
 * -Werror=implicit-function-declaration, so a test that needs more fails to compile, loudly,
 * rather than running against a guess. */
#ifndef FFRASTER_PIGLIT_STANDIN_H
#define FFRASTER_PIGLIT_STANDIN_H

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <assert.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---- piglit-util.h ------------------------------------------------------------------------ */

enum piglit_result { PIGLIT_PASS, PIGLIT_FAIL, PIGLIT_SKIP, PIGLIT_WARN };

#define ARRAY_SIZE(x) (sizeof(x) / sizeof((x)[0]))
#define CLAMP(X, MIN, MAX) ((X) < (MIN) ? (MIN) : ((X) > (MAX) ? (MAX) : (X)))
#define MIN2(a, b) ((a) > (b) ? (b) : (a))
#define MAX2(a, b) ((a) > (b) ? (a) : (b))

/* Subtests: each runs its function on its data; the results merge with `previous` (a FAIL
 * anywhere fails, else a WARN warns, else PASS unless every one skipped). selected: the names
 * to run (n of them), or all when n is 0. Each result prints as piglit's subtest line. */
struct piglit_subtest {
  const char* name;
  const char* option;
  enum piglit_result (*subtest_func)(void* data);
  void* data;
};
enum piglit_result piglit_run_selected_subtests(const struct piglit_subtest* all, const char** selected, size_t n,
                                                enum piglit_result previous);
/* Prints one subtest's result line (its name formatted). */
void piglit_report_subtest_result(enum piglit_result result, const char* format, ...) __attribute__((format(printf, 2, 3)));

/* Announces the subtests a test will report (NULL-terminated), as piglit's "enumerate
 * subtests" line. */
void piglit_register_subtests(const char* names[]);

/* Prints the PIGLIT result line and exits (0 for pass, skip and warn; 1 for fail). */
void piglit_report_result(enum piglit_result result) __attribute__((noreturn));

/* ---- piglit-framework-gl.h ---------------------------------------------------------------- */

enum piglit_gl_visual {
  PIGLIT_GL_VISUAL_RGB = 1 << 0,
  PIGLIT_GL_VISUAL_RGBA = 1 << 1,
  PIGLIT_GL_VISUAL_DOUBLE = 1 << 2,
  PIGLIT_GL_VISUAL_ACCUM = 1 << 3,
  PIGLIT_GL_VISUAL_DEPTH = 1 << 4,
  PIGLIT_GL_VISUAL_STENCIL = 1 << 5
};

enum piglit_khr_no_error_support { PIGLIT_HAS_ERRORS, PIGLIT_NO_ERRORS, PIGLIT_UNKNOWN_ERROR_STATUS };

/* The configuration fields the selected tests set; a test setting any other field of piglit's
 * struct does not compile. */
struct piglit_gl_test_config {
  int supports_gl_compat_version; /* version x 10 the test needs of a compatibility context */
  int supports_gl_core_version;   /* non-zero only: the stand-in has no core profile (skip) */
  int supports_gl_es_version;     /* non-zero only: no GLES either (skip) */
  int window_width, window_height;
  int window_visual; /* enum piglit_gl_visual bits */
  enum piglit_khr_no_error_support khr_no_error_support;
  void (*init)(int argc, char* argv[]);
  enum piglit_result (*display)(void);
  bool requires_displayed_window; /* ignored: an OSMesa buffer is what such a test reads */
  /* The test's subtests, and those chosen on the command line: none, so all of them run. */
  const struct piglit_subtest* subtests;
  const char** selected_subtests;
  size_t num_selected_subtests;
};

extern int piglit_automatic;     /* 1 with -auto (piglit's runner passes it) */
extern bool piglit_khr_no_error; /* always false: contexts are ordinary ones */
extern int piglit_width, piglit_height;

void piglit_standin_config_init(struct piglit_gl_test_config* config);
void piglit_standin_run(int argc, char* argv[], const struct piglit_gl_test_config* config)
    __attribute__((noreturn));

/* As piglit's: the test defines piglit_init and piglit_display; main() is the framework's. */
#define PIGLIT_GL_TEST_CONFIG_BEGIN                            \
  void piglit_init(int argc, char* argv[]);                    \
  enum piglit_result piglit_display(void);                     \
  int main(int argc, char* argv[]) {                           \
    struct piglit_gl_test_config config;                       \
    piglit_standin_config_init(&config);                       \
    config.init = piglit_init;                                 \
    config.display = piglit_display;                           \
    {
#define PIGLIT_GL_TEST_CONFIG_END              \
    }                                          \
    piglit_standin_run(argc, argv, &config);   \
  }

/* With one single-buffered OSMesa buffer and no window, presenting does nothing (piglit's -auto
 * runs read the buffer they drew into, which is what the OSMesa buffer is). */
void piglit_present_results(void);

/* ---- piglit-util-gl.h: versions and extensions --------------------------------------------- */

/* The context's GL version x 10 (gl/piglit/README.md, "The version rule": a library reporting
 * less is raised to 1.2/1.3/1.4 when the fixed-function entry points and extensions those
 * versions added are all present, and the stand-in says so once on stdout). */
int piglit_get_gl_version(void);
bool piglit_is_extension_supported(const char* name);
void piglit_require_extension(const char* name);      /* skip when absent */
void piglit_require_gl_version(int version_times_10); /* skip when lower */

/* ---- errors and names ---------------------------------------------------------------------- */

GLboolean piglit_check_gl_error_(GLenum expected_error, const char* file, unsigned line);
#define piglit_check_gl_error(expected) piglit_check_gl_error_((expected), __FILE__, __LINE__)
const char* piglit_get_gl_error_name(GLenum error);
/* The GL_ name of a token the selected tests print, else "0x...." (in a static buffer). */
const char* piglit_get_gl_enum_name(GLenum value);
/* "GL_POINTS" ... "GL_POLYGON" for a primitive type, else "(unrecognized enum)". */
const char* piglit_get_prim_name(GLenum prim);
/* The token of one of those names; an unknown name fails the test. */
GLenum piglit_get_gl_enum_from_name(const char* name);

/* ---- shaders: a GL 1.x context has none ---------------------------------------------------- */

void piglit_require_GLSL_version(int version_times_100); /* skips */
GLuint piglit_compile_shader_text(GLenum target, const char* text); /* fails: reached only after a skip */
GLint piglit_link_simple_program(GLint vs, GLint fs);
/* ARB assembly programs: the stand-in offers none (false), whatever the library has, so a test
 * takes its fixed-function path; compiling one is then never reached and fails the test. */
bool piglit_use_fragment_program(void);
bool piglit_use_vertex_program(void);
GLuint piglit_compile_program(GLenum target, const char* text);

/* ---- interaction and colour ---------------------------------------------------------------- */

void piglit_set_keyboard_func(void (*func)(unsigned char key, int x, int y)); /* no keys under -auto */
void piglit_post_redisplay(void); /* nothing: piglit_display() runs once */
void piglit_escape_exit_key(unsigned char key, int x, int y);
float piglit_srgb_to_linear(float x);

/* ---- dispatch ------------------------------------------------------------------------------ */

/* piglit calls GL through piglit-dispatch, which resolves a core name newer than the context's
 * version to its ARB/EXT alias. A test linked directly with a GL 1.x library needs the same for
 * the post-1.5 core names the selected tests call (only this one); the function is looked up by
 * OSMesaGetProcAddress, core name first, and a test calling it where neither exists fails, as
 * with piglit-dispatch. */
void piglit_standin_glBlendEquationSeparate(GLenum mode_rgb, GLenum mode_alpha);
#define glBlendEquationSeparate piglit_standin_glBlendEquationSeparate

/* ---- drawing ------------------------------------------------------------------------------- */

void piglit_gen_ortho_projection(double left, double right, double bottom, double top, double near_val,
                                 double far_val, GLboolean push);
void piglit_ortho_projection(int w, int h, GLboolean push); /* window coordinates */
/* PROJECTION: identity (pushed first when push), then glFrustum; MODELVIEW: identity (also
 * pushed first when push). */
void piglit_frustum_projection(GLboolean push, double l, double r, double b, double t, double n, double f);
/* An axis-aligned rectangle as a 4-vertex GL_TRIANGLE_STRIP from client vertex arrays (x, y, z,
 * 1): (x,y), (x+w,y), (x,y+h), (x+w,y+h); _tex adds texture coordinates for the client-active
 * unit in the same order. */
void piglit_draw_rect(float x, float y, float w, float h);
void piglit_draw_rect_z(float z, float x, float y, float w, float h);
void piglit_draw_rect_tex(float x, float y, float w, float h, float tx, float ty, float tw, float th);

/* ---- textures ------------------------------------------------------------------------------ */

/* A width x height RGBA image of square x square cells alternating `black` (the bottom-left one)
 * and `white`, uploaded as GL_FLOAT to `level` of `tex` (bound to GL_TEXTURE_2D). tex 0: a new
 * texture, NEAREST, CLAMP_TO_BORDER with border colour (1, 0, 0, 1). Returns the texture. */
GLuint piglit_checkerboard_texture(GLuint tex, unsigned level, unsigned width, unsigned height,
                                   unsigned horiz_square_size, unsigned vert_square_size, const float* black,
                                   const float* white);
/* A new GL_TEXTURE_2D of quadrants red (bottom left), green (bottom right), blue (top left) and
 * white, CLAMP_TO_EDGE; alpha 0, 0.25, 0.5, 1 when `alpha`, else 1. mip: every level down to
 * 1x1, LINEAR / LINEAR_MIPMAP_NEAREST; else level 0, NEAREST. basetype GL_UNSIGNED_NORMALIZED
 * (uploaded as GL_FLOAT) or GL_UNSIGNED_BYTE only: the stand-in fails the test for the others. */
GLuint piglit_rgbw_texture(GLenum internal_format, int w, int h, GLboolean mip, GLboolean alpha, GLenum basetype);

/* ---- probing ------------------------------------------------------------------------------- */

/* Per-channel absolute tolerance of the probes. It starts at piglit's default, 0.01 (2.55 steps
 * of an 8-bit channel, so a probe accepts +-2/255); piglit_set_tolerance_for_bits(b) sets 3/2^b
 * (8 bits: 3/256, still +-2/255), 3/256 for 0 bits and 1.0 for 1 bit, as piglit does. */
extern float piglit_tolerance[4];
void piglit_set_tolerance_for_bits(int rbits, int gbits, int bbits, int abits);

/* Components per pixel of a pixel format (GL_RGBA 4 ... GL_LUMINANCE 1); another fails the test. */
int piglit_num_components(GLenum format);
/* glReadPixels(..., format, GL_FLOAT); mallocs when pixels is NULL. */
GLfloat* piglit_read_pixels_float(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLfloat* pixels);
bool piglit_compare_pixels_float(const float* color1, const float* color2, const float* tolerance, int components);
int piglit_probe_pixel_rgb(int x, int y, const float* expected);
/* The same without printing; the pixel read into probed (3 floats). */
int piglit_probe_pixel_rgb_silent(int x, int y, const float* expected, float* probed);
int piglit_probe_pixel_rgba(int x, int y, const float* expected);
int piglit_probe_rect_rgb(int x, int y, int w, int h, const float* expected);
int piglit_probe_rect_rgba(int x, int y, int w, int h, const float* expected);
int piglit_probe_image_rgb(int x, int y, int w, int h, const float* image);
int piglit_probe_image_rgba(int x, int y, int w, int h, const float* image);
/* Every pixel's RGB within tolerance of expected1 or of expected2; the first that is neither is
 * printed. */
int piglit_probe_rect_two_rgb(int x, int y, int w, int h, const float* expected1, const float* expected2);
/* The left w/2 columns equal the right ones exactly, pixel for pixel, as 8-bit RGBA. */
int piglit_probe_rect_halves_equal_rgba(int x, int y, int w, int h);

#ifdef __cplusplus
}
#endif

#endif
