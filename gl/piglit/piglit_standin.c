/* gl/piglit/piglit_standin.c — the framework calls of piglit_standin.h over one OSMesa context.
 * In: the test's config and its piglit_init/piglit_display. Out: the test's result, reported as
 * piglit reports it. Works unchanged against libffraster-gl and Mesa's libOSMesa (the test is
 * linked with exactly one of them; gl/piglit/run.sh). */
#include "piglit_standin.h"

#include <GL/osmesa.h>
#include <math.h>
#include <stdarg.h>
#include <string.h>

int piglit_automatic = 0; /* 1 with -auto, as in piglit */
bool piglit_khr_no_error = false;
int piglit_width = 0, piglit_height = 0;
float piglit_tolerance[4] = {0.01f, 0.01f, 0.01f, 0.01f};

static OSMesaContext g_context;
static void* g_buffer;

/* The context is destroyed before exit(), not by an atexit handler: both libraries can crash
 * when OSMesaDestroyContext runs from one after drawing (repro/atexit_destroy.c). */
static void destroy(void) {
  if (g_context) OSMesaDestroyContext(g_context);
  g_context = NULL;
  free(g_buffer);
  g_buffer = NULL;
}

/* ---- results -------------------------------------------------------------------------------- */

static const char* result_name(enum piglit_result r) {
  switch (r) {
    case PIGLIT_PASS: return "pass";
    case PIGLIT_FAIL: return "fail";
    case PIGLIT_SKIP: return "skip";
    case PIGLIT_WARN: return "warn";
  }
  return "fail";
}

void piglit_report_result(enum piglit_result result) {
  fflush(stderr);
  destroy();
  printf("PIGLIT: {\"result\": \"%s\" }\n", result_name(result));
  fflush(stdout);
  exit(result == PIGLIT_FAIL ? 1 : 0);
}

/* ---- the driver ----------------------------------------------------------------------------- */

void piglit_standin_config_init(struct piglit_gl_test_config* config) {
  memset(config, 0, sizeof *config);
  config->window_width = 160; /* piglit's default window */
  config->window_height = 160;
  config->khr_no_error_support = PIGLIT_UNKNOWN_ERROR_STATUS;
}

void piglit_standin_run(int argc, char* argv[], const struct piglit_gl_test_config* config) {
  /* "-auto" is what piglit's runner passes. Without it piglit would show a window and redraw
   * until closed; here piglit_display() runs once either way, and the difference is only the
   * tests' own (a few probe only when not automatic). Other arguments go to piglit_init unchanged
   * (piglit strips -auto, -fbo and a few more; the stand-in refuses the rest of piglit's own,
   * which select things it does not have). */
  int n = 1;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "-auto") == 0) {
      piglit_automatic = 1;
      continue;
    }
    if (strcmp(argv[i], "-fbo") == 0 || strcmp(argv[i], "-khr_no_error") == 0 || strncmp(argv[i], "-samples=", 9) == 0) {
      printf("piglit stand-in: %s is not supported (one OSMesa buffer, no FBO, no KHR_no_error)\n", argv[i]);
      piglit_report_result(PIGLIT_SKIP);
    }
    argv[n++] = argv[i];
  }
  argv[n] = NULL;
  argc = n;

  if (!config->supports_gl_compat_version) {
    printf("piglit stand-in: the test needs a core or GLES context; only compatibility contexts are made\n");
    piglit_report_result(PIGLIT_SKIP);
  }
  piglit_width = config->window_width;
  piglit_height = config->window_height;

  /* Always OSMESA_RGBA, 8 bits a channel: an RGB visual gets alpha bits too, which GL allows
   * (a visual has at least the bits asked for). DOUBLE is ignored: OSMesa draws into one buffer,
   * which piglit's -auto runs read back anyway. Depth, stencil and accumulation buffers only
   * when asked for, as piglit asks waffle for 0 bits otherwise (16 accumulation bits a channel,
   * what both libraries offer). */
  const int depth = (config->window_visual & PIGLIT_GL_VISUAL_DEPTH) ? 24 : 0;
  const int stencil = (config->window_visual & PIGLIT_GL_VISUAL_STENCIL) ? 8 : 0;
  const int accum = (config->window_visual & PIGLIT_GL_VISUAL_ACCUM) ? 16 : 0;
  g_context = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, accum, NULL);
  if (!g_context) {
    printf("piglit stand-in: OSMesaCreateContextExt(OSMESA_RGBA, %d, %d, %d) failed\n", depth, stencil, accum);
    piglit_report_result(PIGLIT_FAIL);
  }
  g_buffer = calloc((size_t)piglit_width * (size_t)piglit_height, 4);
  if (!g_buffer || !OSMesaMakeCurrent(g_context, g_buffer, GL_UNSIGNED_BYTE, piglit_width, piglit_height)) {
    printf("piglit stand-in: OSMesaMakeCurrent(%dx%d) failed\n", piglit_width, piglit_height);
    piglit_report_result(PIGLIT_FAIL);
  }

  const int version = piglit_get_gl_version();
  if (version < config->supports_gl_compat_version) {
    printf("piglit stand-in: the test needs GL %d.%d, the context is %d.%d\n", config->supports_gl_compat_version / 10,
           config->supports_gl_compat_version % 10, version / 10, version % 10);
    piglit_report_result(PIGLIT_SKIP);
  }

  config->init(argc, argv);
  piglit_report_result(config->display());
}

void piglit_present_results(void) {}

/* ---- versions and extensions ---------------------------------------------------------------- */

static bool in_list(const char* list, const char* name) {
  const size_t len = strlen(name);
  for (const char* p = list; p && *p;) {
    while (*p == ' ') ++p;
    const char* end = p;
    while (*end && *end != ' ') ++end;
    if ((size_t)(end - p) == len && strncmp(p, name, len) == 0) return true;
    p = end;
  }
  return false;
}

bool piglit_is_extension_supported(const char* name) {
  return in_list((const char*)glGetString(GL_EXTENSIONS), name);
}

/* The version rule (gl/piglit/README.md). A version's fixed-function additions: the entry
 * points it added (every one, from <GL/gl.h> and <GL/glext.h>, except those of `unchecked`) and
 * the extensions it promoted whose features have no entry points of their own. */
struct promotion {
  int version;
  const char* entry_points; /* space-separated (each_name) */
  const char* extensions;
  const char* unchecked; /* the version's features the selected tests do not use */
};

static const struct promotion kPromotions[] = {
    {12, "glDrawRangeElements glTexImage3D glTexSubImage3D glCopyTexSubImage3D",
     "GL_EXT_bgra GL_EXT_packed_pixels GL_EXT_rescale_normal GL_EXT_separate_specular_color "
     "GL_SGIS_texture_edge_clamp GL_SGIS_texture_lod",
     NULL},
    {13,
     "glActiveTexture glClientActiveTexture glMultiTexCoord* glLoadTransposeMatrixf "
     "glLoadTransposeMatrixd glMultTransposeMatrixf glMultTransposeMatrixd glSampleCoverage "
     "glCompressedTexImage1D glCompressedTexImage2D glCompressedTexImage3D glCompressedTexSubImage1D "
     "glCompressedTexSubImage2D glCompressedTexSubImage3D glGetCompressedTexImage",
     "GL_ARB_multitexture GL_ARB_texture_env_add GL_ARB_texture_env_combine GL_ARB_texture_env_dot3 "
     "GL_ARB_texture_cube_map GL_ARB_texture_border_clamp GL_ARB_texture_compression GL_ARB_transpose_matrix",
     NULL},
    {14,
     "glBlendFuncSeparate glBlendColor glBlendEquation glMultiDrawArrays glMultiDrawElements glFogCoordf "
     "glFogCoordfv glFogCoordd glFogCoorddv glFogCoordPointer glSecondaryColor3b glSecondaryColor3bv "
     "glSecondaryColor3d glSecondaryColor3dv glSecondaryColor3f glSecondaryColor3fv glSecondaryColor3i "
     "glSecondaryColor3iv glSecondaryColor3s glSecondaryColor3sv glSecondaryColor3ub glSecondaryColor3ubv "
     "glSecondaryColor3ui glSecondaryColor3uiv glSecondaryColor3us glSecondaryColor3usv glSecondaryColorPointer "
     "glPointParameterf glPointParameterfv glPointParameteri glPointParameteriv glWindowPos2d glWindowPos2dv "
     "glWindowPos2f glWindowPos2fv glWindowPos2i glWindowPos2iv glWindowPos2s glWindowPos2sv glWindowPos3d "
     "glWindowPos3dv glWindowPos3f glWindowPos3fv glWindowPos3i glWindowPos3iv glWindowPos3s glWindowPos3sv",
     "GL_ARB_texture_env_crossbar GL_ARB_texture_mirrored_repeat GL_EXT_blend_color GL_EXT_blend_minmax "
     "GL_EXT_blend_subtract GL_EXT_blend_func_separate GL_EXT_fog_coord GL_EXT_secondary_color "
     "GL_EXT_multi_draw_arrays GL_EXT_texture_lod_bias GL_NV_blend_square GL_SGIS_generate_mipmap GL_EXT_stencil_wrap "
     "GL_ARB_depth_texture GL_ARB_shadow",
     NULL},
};

/* Calls f for each name of the space-separated `list`, where "glMultiTexCoord*" stands for the 32
 * glMultiTexCoord{1,2,3,4}{d,f,i,s}{,v}; false at the first name f refuses. */
static bool each_name(const char* list, bool (*f)(const char*, char*, size_t), char* missing, size_t cap) {
  for (const char* p = list; *p;) {
    while (*p == ' ') ++p;
    const char* end = p;
    while (*end && *end != ' ') ++end;
    char name[64];
    const int len = (int)(end - p);
    snprintf(name, sizeof name, "%.*s", len, p);
    p = end;
    if (!name[0]) continue;
    if (strcmp(name, "glMultiTexCoord*") == 0) {
      for (int size = 1; size <= 4; ++size)
        for (const char* type = "dfis"; *type; ++type)
          for (int v = 0; v < 2; ++v) {
            snprintf(name, sizeof name, "glMultiTexCoord%d%c%s", size, *type, v ? "v" : "");
            if (!f(name, missing, cap)) return false;
          }
    } else if (!f(name, missing, cap)) {
      return false;
    }
  }
  return true;
}

static bool has_entry_point(const char* name, char* missing, size_t cap) {
  if (OSMesaGetProcAddress(name)) return true;
  snprintf(missing, cap, "%s", name);
  return false;
}

static bool has_extension(const char* name, char* missing, size_t cap) {
  /* GL_SGIS_texture_edge_clamp and GL_EXT_texture_edge_clamp are the same extension */
  if (piglit_is_extension_supported(name)) return true;
  if (strcmp(name, "GL_SGIS_texture_edge_clamp") == 0 && piglit_is_extension_supported("GL_EXT_texture_edge_clamp"))
    return true;
  snprintf(missing, cap, "%s", name);
  return false;
}

int piglit_get_gl_version(void) {
  static int cached = -1;
  if (cached >= 0) return cached;
  const char* s = (const char*)glGetString(GL_VERSION);
  int major = 0, minor = 0;
  if (!s || sscanf(s, "%d.%d", &major, &minor) != 2) {
    printf("piglit stand-in: GL_VERSION \"%s\" is not a version\n", s ? s : "(null)");
    piglit_report_result(PIGLIT_FAIL);
  }
  const int reported = major * 10 + minor;
  int version = reported;
  for (size_t i = 0; i < ARRAY_SIZE(kPromotions); ++i) {
    const struct promotion* p = &kPromotions[i];
    if (version >= p->version) continue;
    if (version < p->version - 1) break;
    char missing[128] = "";
    if (!each_name(p->entry_points, has_entry_point, missing, sizeof missing) ||
        !each_name(p->extensions, has_extension, missing, sizeof missing)) {
      printf("piglit stand-in: GL_VERSION \"%s\"; not GL %d.%d: %s is missing\n", s, p->version / 10,
             p->version % 10, missing);
      break;
    }
    version = p->version;
  }
  if (version != reported) {
    printf("piglit stand-in: GL_VERSION \"%s\" taken as GL %d.%d: every entry point and extension of", s,
           version / 10, version % 10);
    for (size_t i = 0; i < ARRAY_SIZE(kPromotions); ++i)
      if (kPromotions[i].version > reported && kPromotions[i].version <= version)
        printf(" %d.%d", kPromotions[i].version / 10, kPromotions[i].version % 10);
    printf(" is present except:");
    for (size_t i = 0; i < ARRAY_SIZE(kPromotions); ++i)
      if (kPromotions[i].version > reported && kPromotions[i].version <= version && kPromotions[i].unchecked)
        printf(" [%d.%d] %s;", kPromotions[i].version / 10, kPromotions[i].version % 10, kPromotions[i].unchecked);
    printf(" which the selected tests do not use\n");
  }
  cached = version;
  return version;
}

void piglit_require_extension(const char* name) {
  if (!piglit_is_extension_supported(name)) {
    printf("Test requires %s\n", name);
    piglit_report_result(PIGLIT_SKIP);
  }
}

void piglit_require_gl_version(int version_times_10) {
  if (piglit_get_gl_version() < version_times_10) {
    printf("Test requires GL version %g\n", version_times_10 / 10.0);
    piglit_report_result(PIGLIT_SKIP);
  }
}

/* ---- errors and names ----------------------------------------------------------------------- */

const char* piglit_get_gl_error_name(GLenum error) {
  switch (error) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "(unrecognized error)";
  }
}

GLboolean piglit_check_gl_error_(GLenum expected_error, const char* file, unsigned line) {
  const GLenum actual = glGetError();
  if (actual == expected_error) return GL_TRUE;
  printf("Unexpected GL error: %s 0x%x\n", piglit_get_gl_error_name(actual), actual);
  printf("(Error at %s:%u)\n", file, line);
  if (expected_error != GL_NO_ERROR)
    printf("Expected GL error: %s 0x%x\n", piglit_get_gl_error_name(expected_error), expected_error);
  return GL_FALSE;
}

#define NAME(e) {e, #e}
static const struct {
  GLenum value;
  const char* name;
} kNames[] = {
    /* blend factors and equations */
    NAME(GL_ZERO), NAME(GL_ONE), NAME(GL_SRC_COLOR), NAME(GL_ONE_MINUS_SRC_COLOR), NAME(GL_SRC_ALPHA),
    NAME(GL_ONE_MINUS_SRC_ALPHA), NAME(GL_DST_ALPHA), NAME(GL_ONE_MINUS_DST_ALPHA), NAME(GL_DST_COLOR),
    NAME(GL_ONE_MINUS_DST_COLOR), NAME(GL_SRC_ALPHA_SATURATE), NAME(GL_CONSTANT_COLOR),
    NAME(GL_ONE_MINUS_CONSTANT_COLOR), NAME(GL_CONSTANT_ALPHA), NAME(GL_ONE_MINUS_CONSTANT_ALPHA),
    NAME(GL_FUNC_ADD), NAME(GL_FUNC_SUBTRACT), NAME(GL_FUNC_REVERSE_SUBTRACT), NAME(GL_MIN), NAME(GL_MAX),
    /* texture formats */
    NAME(GL_ALPHA), NAME(GL_LUMINANCE), NAME(GL_LUMINANCE_ALPHA), NAME(GL_INTENSITY), NAME(GL_RGB), NAME(GL_RGBA),
    /* texture environments */
    NAME(GL_REPLACE), NAME(GL_MODULATE), NAME(GL_DECAL), NAME(GL_BLEND), NAME(GL_ADD), NAME(GL_COMBINE),
    NAME(GL_COMBINE_RGB), NAME(GL_COMBINE_ALPHA), NAME(GL_ADD_SIGNED), NAME(GL_INTERPOLATE), NAME(GL_SUBTRACT),
    NAME(GL_DOT3_RGB), NAME(GL_DOT3_RGBA), NAME(GL_DOT3_RGB_EXT), NAME(GL_DOT3_RGBA_EXT),
    NAME(GL_MODULATE_ADD_ATI), NAME(GL_MODULATE_SIGNED_ADD_ATI), NAME(GL_MODULATE_SUBTRACT_ATI),
    NAME(GL_SOURCE0_RGB), NAME(GL_SOURCE1_RGB), NAME(GL_SOURCE2_RGB), NAME(GL_SOURCE0_ALPHA),
    NAME(GL_SOURCE1_ALPHA), NAME(GL_SOURCE2_ALPHA), NAME(GL_OPERAND0_RGB), NAME(GL_OPERAND1_RGB),
    NAME(GL_OPERAND2_RGB), NAME(GL_OPERAND0_ALPHA), NAME(GL_OPERAND1_ALPHA), NAME(GL_OPERAND2_ALPHA),
    NAME(GL_RGB_SCALE), NAME(GL_ALPHA_SCALE), NAME(GL_TEXTURE), NAME(GL_CONSTANT), NAME(GL_PRIMARY_COLOR),
    NAME(GL_PREVIOUS), NAME(GL_TEXTURE0), NAME(GL_TEXTURE1), NAME(GL_TEXTURE2), NAME(GL_TEXTURE3),
    NAME(GL_TEXTURE4), NAME(GL_TEXTURE5), NAME(GL_TEXTURE6), NAME(GL_TEXTURE7),
    /* sized formats, wrap modes and filters (texwrap) */
    NAME(GL_RGBA8), NAME(GL_REPEAT), NAME(GL_CLAMP), NAME(GL_CLAMP_TO_EDGE), NAME(GL_CLAMP_TO_BORDER),
    NAME(GL_MIRRORED_REPEAT), NAME(GL_NEAREST), NAME(GL_LINEAR),
};
#undef NAME

GLenum piglit_get_gl_enum_from_name(const char* name) {
  for (size_t i = 0; i < ARRAY_SIZE(kNames); ++i)
    if (strcmp(kNames[i].name, name) == 0) return kNames[i].value;
  printf("piglit stand-in: unknown enum name %s\n", name);
  piglit_report_result(PIGLIT_FAIL);
}

/* ---- what the selected tests reach only past a check that skips them --------------------- */

void piglit_require_GLSL_version(int version_times_100) {
  printf("piglit stand-in: GLSL %d.%02d is required; a GL 1.x context has no GLSL\n", version_times_100 / 100,
         version_times_100 % 100);
  piglit_report_result(PIGLIT_SKIP);
}
GLuint piglit_compile_shader_text(GLenum target, const char* text) {
  (void)target, (void)text;
  printf("piglit stand-in: no shaders in a GL 1.x context\n");
  piglit_report_result(PIGLIT_FAIL);
}
GLint piglit_link_simple_program(GLint vs, GLint fs) {
  (void)vs, (void)fs;
  printf("piglit stand-in: no shaders in a GL 1.x context\n");
  piglit_report_result(PIGLIT_FAIL);
}

bool piglit_use_fragment_program(void) { return false; }
bool piglit_use_vertex_program(void) { return false; }
GLuint piglit_compile_program(GLenum target, const char* text) {
  (void)target, (void)text;
  printf("piglit stand-in: no ARB assembly programs\n");
  piglit_report_result(PIGLIT_FAIL);
}

/* ---- interaction: the tests run with -auto, so keys never come ------------------------------ */

void piglit_set_keyboard_func(void (*func)(unsigned char key, int x, int y)) { (void)func; }
void piglit_post_redisplay(void) {}
void piglit_escape_exit_key(unsigned char key, int x, int y) { (void)key, (void)x, (void)y; }

/* The sRGB decoding of a normalized value (the sRGB specification's piecewise curve). */
float piglit_srgb_to_linear(float x) {
  if (x <= 0.0404482362771076f) return x / 12.92f;
  return powf((x + 0.055f) / 1.055f, 2.4f);
}

const char* piglit_get_gl_enum_name(GLenum value) {
  for (size_t i = 0; i < ARRAY_SIZE(kNames); ++i)
    if (kNames[i].value == value) return kNames[i].name;
  static char buffer[16];
  snprintf(buffer, sizeof buffer, "0x%x", value);
  return buffer;
}

const char* piglit_get_prim_name(GLenum prim) {
  switch (prim) {
    case GL_POINTS: return "GL_POINTS";
    case GL_LINES: return "GL_LINES";
    case GL_LINE_LOOP: return "GL_LINE_LOOP";
    case GL_LINE_STRIP: return "GL_LINE_STRIP";
    case GL_TRIANGLES: return "GL_TRIANGLES";
    case GL_TRIANGLE_STRIP: return "GL_TRIANGLE_STRIP";
    case GL_TRIANGLE_FAN: return "GL_TRIANGLE_FAN";
    case GL_QUADS: return "GL_QUADS";
    case GL_QUAD_STRIP: return "GL_QUAD_STRIP";
    case GL_POLYGON: return "GL_POLYGON";
    default: return "(unrecognized enum)";
  }
}

/* ---- dispatch ------------------------------------------------------------------------------ */

static OSMESAproc resolve(const char* core, const char* alias) {
  OSMESAproc f = OSMesaGetProcAddress(core);
  if (!f) f = OSMesaGetProcAddress(alias);
  if (!f) {
    printf("piglit stand-in: %s (or %s) is not supported by this implementation\n", core, alias);
    piglit_report_result(PIGLIT_FAIL);
  }
  return f;
}

#undef glBlendEquationSeparate
void piglit_standin_glBlendEquationSeparate(GLenum mode_rgb, GLenum mode_alpha) {
  static void(GLAPIENTRY * f)(GLenum, GLenum);
  if (!f) f = (void(GLAPIENTRY*)(GLenum, GLenum))resolve("glBlendEquationSeparate", "glBlendEquationSeparateEXT");
  f(mode_rgb, mode_alpha);
}

/* ---- drawing -------------------------------------------------------------------------------- */

void piglit_gen_ortho_projection(double left, double right, double bottom, double top, double near_val,
                                 double far_val, GLboolean push) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (push) glPushMatrix();
  glOrtho(left, right, bottom, top, near_val, far_val);
  glMatrixMode(GL_MODELVIEW);
  if (push) glPushMatrix();
  glLoadIdentity();
}

void piglit_ortho_projection(int w, int h, GLboolean push) { piglit_gen_ortho_projection(0, w, 0, h, -1, 1, push); }

void piglit_frustum_projection(GLboolean push, double l, double r, double b, double t, double n, double f) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  if (push) glPushMatrix();
  glFrustum(l, r, b, t, n, f);
  glMatrixMode(GL_MODELVIEW);
  if (push) glPushMatrix();
  glLoadIdentity();
}

static void draw_strip(const float verts[4][4], const float tex[4][2]) {
  glVertexPointer(4, GL_FLOAT, 0, verts);
  glEnableClientState(GL_VERTEX_ARRAY);
  if (tex) {
    glTexCoordPointer(2, GL_FLOAT, 0, tex);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  }
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  if (tex) glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

static void rect_vertices(float z, float x, float y, float w, float h, float v[4][4]) {
  const float xs[4] = {x, x + w, x, x + w}, ys[4] = {y, y, y + h, y + h};
  for (int i = 0; i < 4; ++i) {
    v[i][0] = xs[i];
    v[i][1] = ys[i];
    v[i][2] = z;
    v[i][3] = 1.0f;
  }
}

void piglit_draw_rect(float x, float y, float w, float h) { piglit_draw_rect_z(0.0f, x, y, w, h); }

void piglit_draw_rect_z(float z, float x, float y, float w, float h) {
  float v[4][4];
  rect_vertices(z, x, y, w, h, v);
  draw_strip((const float(*)[4])v, NULL);
}

void piglit_draw_rect_tex(float x, float y, float w, float h, float tx, float ty, float tw, float th) {
  float v[4][4];
  rect_vertices(0.0f, x, y, w, h, v);
  const float t[4][2] = {{tx, ty}, {tx + tw, ty}, {tx, ty + th}, {tx + tw, ty + th}};
  draw_strip((const float(*)[4])v, t);
}

/* ---- textures ------------------------------------------------------------------------------ */

GLuint piglit_checkerboard_texture(GLuint tex, unsigned level, unsigned width, unsigned height,
                                   unsigned horiz_square_size, unsigned vert_square_size, const float* black,
                                   const float* white) {
  float* data = malloc((size_t)width * height * 4 * sizeof(float));
  for (unsigned y = 0; y < height; ++y)
    for (unsigned x = 0; x < width; ++x) {
      const bool odd = ((y / vert_square_size) ^ (x / horiz_square_size)) & 1;
      memcpy(data + ((size_t)y * width + x) * 4, odd ? white : black, 4 * sizeof(float));
    }
  if (tex == 0) {
    static const GLfloat border[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  } else {
    glBindTexture(GL_TEXTURE_2D, tex);
  }
  glTexImage2D(GL_TEXTURE_2D, (GLint)level, GL_RGBA, (GLsizei)width, (GLsizei)height, 0, GL_RGBA, GL_FLOAT, data);
  free(data);
  return tex;
}

GLuint piglit_rgbw_texture(GLenum internal_format, int w, int h, GLboolean mip, GLboolean alpha, GLenum basetype) {
  if (basetype != GL_UNSIGNED_NORMALIZED && basetype != GL_UNSIGNED_BYTE) {
    printf("piglit stand-in: piglit_rgbw_texture basetype %s is not supported\n", piglit_get_gl_enum_name(basetype));
    piglit_report_result(PIGLIT_FAIL);
  }
  const float colors[4][4] = {{1, 0, 0, alpha ? 0.0f : 1.0f},     /* red, bottom left */
                              {0, 1, 0, alpha ? 0.25f : 1.0f},    /* green, bottom right */
                              {0, 0, 1, alpha ? 0.5f : 1.0f},     /* blue, top left */
                              {1, 1, 1, 1}};                      /* white, top right */
  const GLubyte bytes[4][4] = {{255, 0, 0, alpha ? 0 : 255}, {0, 255, 0, alpha ? 64 : 255},
                               {0, 0, 255, alpha ? 128 : 255}, {255, 255, 255, 255}};
  const bool ubyte = basetype == GL_UNSIGNED_BYTE;
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mip ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mip ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST);
  /* piglit keeps halving w and h (not below 1) once per halving of the larger size */
  for (int level = 0, size = w > h ? w : h; size > 0; ++level, size >>= 1) {
    const size_t texel = ubyte ? 4 : 4 * sizeof(float);
    unsigned char* data = malloc((size_t)w * (size_t)h * texel);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int q = (y < h / 2 ? 0 : 2) + (x < w / 2 ? 0 : 1);
        memcpy(data + ((size_t)y * w + x) * texel, ubyte ? (const void*)bytes[q] : (const void*)colors[q], texel);
      }
    glTexImage2D(GL_TEXTURE_2D, level, (GLint)internal_format, w, h, 0, GL_RGBA, ubyte ? GL_UNSIGNED_BYTE : GL_FLOAT,
                 data);
    free(data);
    if (!mip) break;
    if (w > 1) w >>= 1;
    if (h > 1) h >>= 1;
  }
  return tex;
}

/* ---- probing -------------------------------------------------------------------------------- */

void piglit_set_tolerance_for_bits(int rbits, int gbits, int bbits, int abits) {
  const int bits[4] = {rbits, gbits, bbits, abits};
  for (int i = 0; i < 4; ++i)
    piglit_tolerance[i] = bits[i] == 0 ? 3.0f / 256.0f : bits[i] == 1 ? 1.0f : 3.0f / (float)(1 << bits[i]);
}

int piglit_num_components(GLenum format) {
  switch (format) {
    case GL_RGBA: return 4;
    case GL_RGB: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT: return 1;
    default:
      printf("piglit stand-in: read of format 0x%x is not supported\n", format);
      piglit_report_result(PIGLIT_FAIL);
  }
}

GLfloat* piglit_read_pixels_float(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLfloat* pixels) {
  if (!pixels) pixels = malloc((size_t)width * (size_t)height * (size_t)piglit_num_components(format) * sizeof(GLfloat));
  glReadPixels(x, y, width, height, format, GL_FLOAT, pixels);
  return pixels;
}

bool piglit_compare_pixels_float(const float* color1, const float* color2, const float* tolerance, int n) {
  for (int i = 0; i < n; ++i)
    if (fabsf(color1[i] - color2[i]) > tolerance[i]) return false;
  return true;
}

static void print_bad(const char* what, int x, int y, int n, const float* expected, const float* observed) {
  printf("%s at (%i,%i)\n  Expected:", what, x, y);
  for (int i = 0; i < n; ++i) printf(" %f", expected[i]);
  printf("\n  Observed:");
  for (int i = 0; i < n; ++i) printf(" %f", observed[i]);
  printf("\n");
}

static int probe_pixel(int x, int y, const float* expected, GLenum format, int n) {
  float probe[4];
  piglit_read_pixels_float(x, y, 1, 1, format, probe);
  if (piglit_compare_pixels_float(probe, expected, piglit_tolerance, n)) return 1;
  print_bad("Probe color", x, y, n, expected, probe);
  return 0;
}

int piglit_probe_pixel_rgb(int x, int y, const float* expected) { return probe_pixel(x, y, expected, GL_RGB, 3); }
int piglit_probe_pixel_rgb_silent(int x, int y, const float* expected, float* probed) {
  float probe[3];
  piglit_read_pixels_float(x, y, 1, 1, GL_RGB, probe);
  if (probed)
    for (int i = 0; i < 3; ++i) probed[i] = probe[i];
  return piglit_compare_pixels_float(probe, expected, piglit_tolerance, 3);
}
int piglit_probe_pixel_rgba(int x, int y, const float* expected) { return probe_pixel(x, y, expected, GL_RGBA, 4); }

/* One colour (rect) or one colour per pixel (image) over a w x h block; the first differing
 * pixel is printed. */
static int probe_block(int x, int y, int w, int h, const float* expected, bool per_pixel, GLenum format, int n) {
  float* pixels = piglit_read_pixels_float(x, y, w, h, format, NULL);
  int ok = 1;
  for (int j = 0; j < h && ok; ++j)
    for (int i = 0; i < w; ++i) {
      const float* e = per_pixel ? expected + ((size_t)j * w + i) * n : expected;
      const float* p = pixels + ((size_t)j * w + i) * n;
      if (!piglit_compare_pixels_float(p, e, piglit_tolerance, n)) {
        print_bad(per_pixel ? "Probe" : "Probe color", x + i, y + j, n, e, p);
        ok = 0;
        break;
      }
    }
  free(pixels);
  return ok;
}

int piglit_probe_rect_rgb(int x, int y, int w, int h, const float* expected) {
  return probe_block(x, y, w, h, expected, false, GL_RGB, 3);
}
int piglit_probe_rect_rgba(int x, int y, int w, int h, const float* expected) {
  return probe_block(x, y, w, h, expected, false, GL_RGBA, 4);
}
int piglit_probe_image_rgb(int x, int y, int w, int h, const float* image) {
  return probe_block(x, y, w, h, image, true, GL_RGB, 3);
}
int piglit_probe_image_rgba(int x, int y, int w, int h, const float* image) {
  return probe_block(x, y, w, h, image, true, GL_RGBA, 4);
}

int piglit_probe_rect_two_rgb(int x, int y, int w, int h, const float* expected1, const float* expected2) {
  float* pixels = piglit_read_pixels_float(x, y, w, h, GL_RGB, NULL);
  int ok = 1;
  for (int j = 0; j < h && ok; ++j)
    for (int i = 0; i < w; ++i) {
      const float* p = pixels + ((size_t)j * w + i) * 3;
      if (piglit_compare_pixels_float(p, expected1, piglit_tolerance, 3) ||
          piglit_compare_pixels_float(p, expected2, piglit_tolerance, 3))
        continue;
      printf("Probe color at (%i,%i)\n  Expected: %f %f %f or %f %f %f\n  Observed: %f %f %f\n", x + i, y + j,
             expected1[0], expected1[1], expected1[2], expected2[0], expected2[1], expected2[2], p[0], p[1], p[2]);
      ok = 0;
      break;
    }
  free(pixels);
  return ok;
}

int piglit_probe_rect_halves_equal_rgba(int x, int y, int w, int h) {
  GLubyte* pixels = malloc((size_t)w * (size_t)h * 4);
  glReadPixels(x, y, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  int ok = 1;
  for (int j = 0; j < h && ok; ++j)
    for (int i = 0; i < w / 2; ++i) {
      const GLubyte* a = pixels + ((size_t)j * w + i) * 4;
      const GLubyte* b = pixels + ((size_t)j * w + w / 2 + i) * 4;
      if (memcmp(a, b, 4) == 0) continue;
      printf("Probe at (%i,%i) differs from (%i,%i)\n  Left: %u %u %u %u\n  Right: %u %u %u %u\n", x + i, y + j,
             x + w / 2 + i, y + j, a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]);
      ok = 0;
      break;
    }
  free(pixels);
  return ok;
}

void piglit_register_subtests(const char* names[]) {
  printf("PIGLIT: {\"enumerate subtests\": [");
  for (int i = 0; names[i]; ++i) printf("%s\"%s\"", i ? ", " : "", names[i]);
  printf("]}\n");
  fflush(stdout);
}

void piglit_report_subtest_result(enum piglit_result result, const char* format, ...) {
  char name[512];
  va_list ap;
  va_start(ap, format);
  vsnprintf(name, sizeof name, format, ap);
  va_end(ap);
  printf("PIGLIT: {\"subtest\": {\"%s\" : \"%s\"}}\n", name, result_name(result));
  fflush(stdout);
}

enum piglit_result piglit_run_selected_subtests(const struct piglit_subtest* all, const char** selected, size_t n,
                                                enum piglit_result previous) {
  enum piglit_result merged = previous;
  for (const struct piglit_subtest* t = all; t->name; ++t) {
    bool run = n == 0;
    for (size_t i = 0; i < n && !run; ++i) run = strcmp(selected[i], t->name) == 0;
    if (!run) continue;
    const enum piglit_result r = t->subtest_func(t->data);
    piglit_report_subtest_result(r, "%s", t->name);
    if (r == PIGLIT_FAIL || merged == PIGLIT_FAIL) merged = PIGLIT_FAIL;
    else if (r == PIGLIT_WARN || merged == PIGLIT_WARN) merged = PIGLIT_WARN;
  }
  return merged;
}
