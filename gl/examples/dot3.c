/* gl/examples/dot3.c — the article's DOT3 bump-mapping listing (docs/article.md §4-5), made
 * complete: an OSMesa context instead of a window, the extension entry points through
 * OSMesaGetProcAddress instead of wglGetProcAddress, and the article's errata fixed:
 *   - the light is moved into object space with the *general* inverse of the modelview, as a
 *     point (its translation too), not with the 3x3 part of a rigid inverse;
 *   - the tangent-space light vector is ordered (L.T, L.B, L.N), blue along N, as normal maps are;
 *   - 0.5 + 0.5 c is the signed-to-unsigned encoding that DOT3_RGB undoes, not "diffuse plus
 *     ambient": the factor is not free to change;
 *   - the tangent frames come from the article's per-axis method with its sign and z/x errata
 *     fixed, keeping the mesh normal (common.h).
 * One pass: unit 0 the normal map, GL_COMBINE with DOT3_RGB(PRIMARY_COLOR, TEXTURE); unit 1 the
 * brick texture, MODULATE. Writes a PNG.
 *
 *   dot3 OUT.png [SIZE] [--scene-compatible] [--emit-scene SCENE.json]
 *
 * Builds unchanged against ffraster (`cc dot3.c -lffraster-gl -lpng -lm`) and Mesa
 * (`cc dot3.c -lOSMesa -lpng -lm`). */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include "common.h"

/* The article's two extension functions. gl.h already declares glActiveTextureARB and
 * glMultiTexCoord2fARB (and glActiveTexture, glMultiTexCoord2f) as functions, so the pointers
 * cannot take those names in C; they are loaded exactly as the article loads them. */
static PFNGLACTIVETEXTUREARBPROC ActiveTextureARB = NULL;
static PFNGLMULTITEXCOORD2FARBPROC MultiTexCoord2fARB = NULL;

/* The light, in eye space: upper left, in front of the sphere. */
static const float kLightEye[3] = {-2.5f, 2.5f, 0.0f};
static const float kClear[4] = {0.12f, 0.12f, 0.16f, 1.0f};
static const float kNormalStrength = 3.0f;

static GLuint upload(int size, GLenum format, const unsigned char* texels) {
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, (GLint)format, size, size, 0, format, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return name;
}

/* The frame as a scene file of ffraster's passes layer: the same mesh, colours and texture
 * coordinates as inline arrays, the matrices as glGetDoublev reads them, the textures as PNG
 * beside it, and the GL state of the pass below in the scene format's names. */
static int emit_scene(const char* path, const Options* o, const Mesh* m, const float (*color)[3], int tex_size,
                      const unsigned char* base, const unsigned char* normal) {
  char dir[4096], file[4200];
  double modelview[16], projection[16];
  glGetDoublev(GL_MODELVIEW_MATRIX, modelview);
  glGetDoublev(GL_PROJECTION_MATRIX, projection);
  folder_of(path, dir, sizeof dir);
  snprintf(file, sizeof file, "%sdot3_base.png", dir);
  if (!write_png(file, base, tex_size, tex_size, 3)) return 0;
  snprintf(file, sizeof file, "%sdot3_normal.png", dir);
  if (!write_png(file, normal, tex_size, tex_size, 3)) return 0;
  FILE* f = fopen(path, "w");
  if (!f) {
    perror(path);
    return 0;
  }
  fprintf(f, "{\n  \"description\": \"gl/examples/dot3.c%s as a passes-layer scene, written by its --emit-scene: "
             "ffraster render replays it to the program's bytes (tests/gl_examples_test.cpp)\",\n",
          o->scene_compatible ? " --scene-compatible" : "");
  fprintf(f, "  \"framebuffer\": {\"width\": %d, \"height\": %d, \"clear_color\": ", o->width, o->height);
  json_vec(f, kClear, 4);
  fputs(", \"clear_depth\": 1},\n", f);
  fputs("  \"textures\": {\n"
        "    \"normal\": {\"file\": \"dot3_normal.png\", \"format\": \"rgb\", \"min_filter\": \"linear\", \"mag_filter\": \"linear\", \"wrap\": \"repeat\"},\n"
        "    \"base\": {\"file\": \"dot3_base.png\", \"format\": \"rgb\", \"min_filter\": \"linear\", \"mag_filter\": \"linear\", \"wrap\": \"repeat\"}\n"
        "  },\n",
        f);
  fputs("  \"meshes\": {\"sphere\": {\n    \"positions\": ", f);
  json_vec_array(f, &m->position[0].x, m->vertex_count, 3, 3);
  fputs(",\n    \"colors\": ", f);
  json_vec_array(f, color[0], m->vertex_count, 3, 3);
  fputs(",\n    \"texcoords\": [", f);
  json_vec_array(f, m->uv[0], m->vertex_count, 2, 2);
  fputs(",\n    ", f);
  json_vec_array(f, m->uv[0], m->vertex_count, 2, 2);
  fputs("],\n    \"indices\": ", f);
  json_indices(f, m->index, m->index_count);
  fputs("}},\n  \"passes\": [{\n    \"mesh\": \"sphere\",\n    \"modelview\": ", f);
  json_matrix(f, modelview);
  fputs(",\n    \"projection\": ", f);
  json_matrix(f, projection);
  fprintf(f, ",\n    \"viewport\": [0, 0, %d, %d], \"cull_face\": \"back\", \"front_face\": \"ccw\", \"shade_model\": \"smooth\",\n",
          o->width, o->height);
  fputs("    \"depth\": {\"test\": true, \"func\": \"lequal\", \"mask\": true},\n"
        "    \"units\": [\n"
        "      {\"texture\": \"normal\", \"env\": {\"mode\": \"combine\", \"combine_rgb\": \"dot3_rgb_ext\",\n"
        "       \"source0_rgb\": \"primary_color\", \"operand0_rgb\": \"src_color\",\n"
        "       \"source1_rgb\": \"texture\", \"operand1_rgb\": \"src_color\"}},\n"
        "      {\"texture\": \"base\", \"env\": {\"mode\": \"modulate\"}}]\n"
        "  }]\n}\n",
        f);
  if (fclose(f) != 0) {
    perror(path);
    return 0;
  }
  return 1;
}

int main(int argc, char** argv) {
  Options o;
  if (!parse_options(argc, argv, &o)) return 2;
  const int segments = o.scene_compatible ? 16 : 48, rings = o.scene_compatible ? 8 : 24;
  const int tex_size = o.scene_compatible ? 64 : 256;

  /* ---- the context: RGBA, 24-bit depth, no stencil, no accumulation buffer -------------------- */
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  unsigned char* pixels = xcalloc((size_t)o.width * (size_t)o.height, 4);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, o.width, o.height)) {
    fprintf(stderr, "%s: no OSMesa context\n", argv[0]);
    return 1;
  }
  ActiveTextureARB = (PFNGLACTIVETEXTUREARBPROC)OSMesaGetProcAddress("glActiveTextureARB");
  MultiTexCoord2fARB = (PFNGLMULTITEXCOORD2FARBPROC)OSMesaGetProcAddress("glMultiTexCoord2fARB");
  if (!ActiveTextureARB || !MultiTexCoord2fARB) {
    fprintf(stderr, "%s: GL_ARB_multitexture is missing\n", argv[0]);
    return 1;
  }

  /* ---- the textures: bricks and the normal map of their height field ------------------------- */
  unsigned char* height = xcalloc((size_t)tex_size * (size_t)tex_size, 1);
  unsigned char* base = xcalloc((size_t)tex_size * (size_t)tex_size, 3);
  unsigned char* normal = xcalloc((size_t)tex_size * (size_t)tex_size, 3);
  make_bricks(tex_size, height, base);
  make_normal_map(tex_size, height, kNormalStrength, normal);
  const GLuint bumpmap = upload(tex_size, GL_RGB, normal);
  const GLuint texture = upload(tex_size, GL_RGB, base);

  /* ---- the frame ---------------------------------------------------------------------------- */
  glDisable(GL_DITHER);
  glViewport(0, 0, o.width, o.height);
  glClearColor(kClear[0], kClear[1], kClear[2], kClear[3]);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glShadeModel(GL_SMOOTH);

  const double aspect = (double)o.width / (double)o.height, near_plane = 1.0, far_plane = 10.0;
  const double top = near_plane * 0.41421356237309503; /* tan(22.5 degrees): a 45-degree field of view */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-top * aspect, top * aspect, -top, top, near_plane, far_plane);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.2f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);

  /* The article: read the modelview, invert it, move the light into object space. The inverse
   * is the general one, and the light a point (w = 1), so its translation is applied: the
   * article's code uses the 3x3 part only, right for a directional light alone (errata). */
  float our_matrix[16], inverse[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, our_matrix);
  if (!invert4(our_matrix, inverse)) return 1;
  const Vec3 new_l = transform_point(inverse, vec3(kLightEye[0], kLightEye[1], kLightEye[2]));

  /* The texture combiners, as the article sets them (its letters a-e in the comments). */
  ActiveTextureARB(GL_TEXTURE0_ARB);                                    /* e */
  glBindTexture(GL_TEXTURE_2D, bumpmap);                                /* e: the bump (normal) map */
  glEnable(GL_TEXTURE_2D);                                              /* e */
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE_EXT);       /* a */
  glTexEnvf(GL_TEXTURE_ENV, GL_SOURCE0_RGB_EXT, GL_PRIMARY_COLOR_EXT);  /* b: the encoded light vector */
  glTexEnvf(GL_TEXTURE_ENV, GL_COMBINE_RGB_EXT, GL_DOT3_RGB_EXT);       /* c */
  glTexEnvf(GL_TEXTURE_ENV, GL_OPERAND0_RGB_EXT, GL_SRC_COLOR);         /* a */
  glTexEnvf(GL_TEXTURE_ENV, GL_SOURCE1_RGB_EXT, GL_TEXTURE);            /* d */
  glTexEnvf(GL_TEXTURE_ENV, GL_OPERAND1_RGB_EXT, GL_SRC_COLOR);         /* d */
  ActiveTextureARB(GL_TEXTURE1_ARB);                                    /* e */
  glBindTexture(GL_TEXTURE_2D, texture);                                /* e: the base texture */
  glEnable(GL_TEXTURE_2D);                                              /* e */
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);          /* (GL's default) */

  /* Per vertex: the unit vector towards the light in tangent space, (L.T, L.B, L.N), encoded as
   * 0.5 + 0.5 c in the primary colour. */
  Mesh m = make_sphere(segments, rings);
  float(*color)[3] = xcalloc((size_t)m.vertex_count, sizeof *color);
  for (int i = 0; i < m.vertex_count; ++i) {
    const Vec3 lv = normalize3(sub3(new_l, m.position[i]));
    const float tc[3] = {dot3(lv, m.tangent[i]), dot3(lv, m.binormal[i]), dot3(lv, m.normal[i])};
    for (int k = 0; k < 3; ++k) color[i][k] = clamp01(tc[k] * 0.5f + 0.5f);
  }
  glBegin(GL_TRIANGLES);
  for (int t = 0; t < m.index_count; ++t) {
    const unsigned i = m.index[t];
    MultiTexCoord2fARB(GL_TEXTURE0_ARB, m.uv[i][0], m.uv[i][1]); /* the bump map */
    MultiTexCoord2fARB(GL_TEXTURE1_ARB, m.uv[i][0], m.uv[i][1]); /* the base texture */
    glColor3f(color[i][0], color[i][1], color[i][2]);
    glVertex3f(m.position[i].x, m.position[i].y, m.position[i].z);
  }
  glEnd();
  glFinish();

  int ok = glGetError() == GL_NO_ERROR;
  if (!ok) fprintf(stderr, "%s: a GL error was raised\n", argv[0]);
  if (ok && o.emit_scene) ok = emit_scene(o.emit_scene, &o, &m, (const float(*)[3])color, tex_size, base, normal);
  if (ok) ok = write_png(o.output, pixels, o.width, o.height, 4);
  OSMesaDestroyContext(ctx);
  free(color);
  free_mesh(&m);
  free(height);
  free(base);
  free(normal);
  free(pixels);
  return ok ? 0 : 1;
}
