/* gl/examples/emboss.c — three-pass emboss bump mapping after NeHe lesson 22's single-unit path
 * and the article's §2 (docs/article.md, docs/gl-rules.md §8.1), on an OSMesa context:
 *   pass 1: the halved height map H/2, REPLACE, no blending;
 *   pass 2: the inverted halved map (1 - H)/2 at texture coordinates shifted toward the light,
 *           blend ONE, ONE: the framebuffer holds E = 1/2 + (H(uv) - H(uv + shift))/2;
 *   pass 3: the base texture, MODULATE with the vertex-lit colour, blend DST_COLOR, SRC_COLOR
 *           (= 2 src dst, which restores the brightness E = 1/2 would halve).
 * The halved maps are computed exactly as H >> 1 and (255 - H) >> 1, so they sum to 127 on flat
 * ground (NeHe halves them with pixel transfer, whose odd bytes are ties that implementations
 * round differently). The shift is 2 texels times (L.T, L.B), L the unit vector to the light in
 * object space, recomputed per vertex on the CPU; the light reaches object space through the
 * general inverse of the modelview (docs/article.md §4). Writes a PNG.
 *
 *   emboss OUT.png [SIZE] [--scene-compatible] [--emit-scene SCENE.json] */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include "common.h"

static const float kLightEye[3] = {-2.5f, 2.5f, 0.0f};
static const float kClear[4] = {0.12f, 0.12f, 0.16f, 1.0f};
static const float kAmbient = 0.15f;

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

/* The per-vertex data of the three passes. */
typedef struct {
  float (*shifted)[2]; /* pass 2's texture coordinates */
  float (*lit)[3];     /* pass 3's colour */
} Passes;

static void draw(const Mesh* m, const float (*uv)[2], const float (*color)[3]) {
  glBegin(GL_TRIANGLES);
  for (int t = 0; t < m->index_count; ++t) {
    const unsigned i = m->index[t];
    if (color) glColor3f(color[i][0], color[i][1], color[i][2]);
    glTexCoord2f(uv[i][0], uv[i][1]);
    glVertex3f(m->position[i].x, m->position[i].y, m->position[i].z);
  }
  glEnd();
}

static void json_mesh(FILE* f, const char* name, const Mesh* m, const float (*uv)[2], const float (*color)[3], int last) {
  fprintf(f, "    \"%s\": {\n      \"positions\": ", name);
  json_vec_array(f, &m->position[0].x, m->vertex_count, 3, 3);
  if (color) {
    fputs(",\n      \"colors\": ", f);
    json_vec_array(f, color[0], m->vertex_count, 3, 3);
  }
  fputs(",\n      \"texcoords\": [", f);
  json_vec_array(f, uv[0], m->vertex_count, 2, 2);
  fputs("],\n      \"indices\": ", f);
  json_indices(f, m->index, m->index_count);
  fputs(last ? "}\n" : "},\n", f);
}

/* The frame as a scene file of ffraster's passes layer (see dot3.c's emit_scene). */
static int emit_scene(const char* path, const Options* o, const Mesh* m, const Passes* p, int tex_size,
                      const unsigned char* halved, const unsigned char* inverted, const unsigned char* base) {
  char dir[4096], file[4200];
  double modelview[16], projection[16];
  glGetDoublev(GL_MODELVIEW_MATRIX, modelview);
  glGetDoublev(GL_PROJECTION_MATRIX, projection);
  folder_of(path, dir, sizeof dir);
  snprintf(file, sizeof file, "%semboss_halved.png", dir);
  if (!write_png(file, halved, tex_size, tex_size, 1)) return 0;
  snprintf(file, sizeof file, "%semboss_inverted.png", dir);
  if (!write_png(file, inverted, tex_size, tex_size, 1)) return 0;
  snprintf(file, sizeof file, "%semboss_base.png", dir);
  if (!write_png(file, base, tex_size, tex_size, 3)) return 0;
  FILE* f = fopen(path, "w");
  if (!f) {
    perror(path);
    return 0;
  }
  fprintf(f, "{\n  \"description\": \"gl/examples/emboss.c%s as a passes-layer scene, written by its --emit-scene: "
             "ffraster render replays it to the program's bytes (tests/gl_examples_test.cpp)\",\n",
          o->scene_compatible ? " --scene-compatible" : "");
  fprintf(f, "  \"framebuffer\": {\"width\": %d, \"height\": %d, \"clear_color\": ", o->width, o->height);
  json_vec(f, kClear, 4);
  fputs(", \"clear_depth\": 1},\n", f);
  fputs("  \"textures\": {\n"
        "    \"halved\": {\"file\": \"emboss_halved.png\", \"format\": \"luminance\", \"min_filter\": \"linear\", \"mag_filter\": \"linear\", \"wrap\": \"repeat\"},\n"
        "    \"inverted\": {\"file\": \"emboss_inverted.png\", \"format\": \"luminance\", \"min_filter\": \"linear\", \"mag_filter\": \"linear\", \"wrap\": \"repeat\"},\n"
        "    \"base\": {\"file\": \"emboss_base.png\", \"format\": \"rgb\", \"min_filter\": \"linear\", \"mag_filter\": \"linear\", \"wrap\": \"repeat\"}\n"
        "  },\n  \"meshes\": {\n",
        f);
  json_mesh(f, "plain", m, (const float(*)[2])m->uv, NULL, 0);
  json_mesh(f, "shifted", m, (const float(*)[2])p->shifted, NULL, 0);
  json_mesh(f, "lit", m, (const float(*)[2])m->uv, (const float(*)[3])p->lit, 1);
  fputs("  },\n  \"passes\": [\n", f);
  static const char* const kPass[3][4] = {
      {"plain", "halved", "replace", NULL},
      {"shifted", "inverted", "replace", "\"blend\": {\"src\": \"one\", \"dst\": \"one\"}"},
      {"lit", "base", "modulate", "\"blend\": {\"src\": \"dst_color\", \"dst\": \"src_color\"}"},
  };
  for (int k = 0; k < 3; ++k) {
    fprintf(f, "    {\"name\": \"pass %d\", \"mesh\": \"%s\",%s\n     \"modelview\": ", k + 1, kPass[k][0],
            k < 2 ? " \"color\": [1, 1, 1, 1]," : "");
    json_matrix(f, modelview);
    fputs(",\n     \"projection\": ", f);
    json_matrix(f, projection);
    fprintf(f, ",\n     \"viewport\": [0, 0, %d, %d], \"cull_face\": \"back\", \"shade_model\": \"smooth\",\n", o->width, o->height);
    fputs("     \"depth\": {\"test\": true, \"func\": \"lequal\", \"mask\": true},\n", f);
    fprintf(f, "     \"units\": [{\"texture\": \"%s\", \"env\": {\"mode\": \"%s\"}}]", kPass[k][1], kPass[k][2]);
    if (kPass[k][3]) fprintf(f, ",\n     %s", kPass[k][3]);
    fputs(k < 2 ? "},\n" : "}\n", f);
  }
  fputs("  ]\n}\n", f);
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
  const float shift = 2.0f / (float)tex_size; /* NeHe's MAX_EMBOSS is 0.008: 2 texels of 256 */

  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  unsigned char* pixels = xcalloc((size_t)o.width * (size_t)o.height, 4);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, o.width, o.height)) {
    fprintf(stderr, "%s: no OSMesa context\n", argv[0]);
    return 1;
  }

  /* ---- the textures: bricks, their height H, H/2 and (1 - H)/2 exactly ---------------------- */
  const size_t texels = (size_t)tex_size * (size_t)tex_size;
  unsigned char* height = xcalloc(texels, 1);
  unsigned char* halved = xcalloc(texels, 1);
  unsigned char* inverted = xcalloc(texels, 1);
  unsigned char* base = xcalloc(texels, 3);
  make_bricks(tex_size, height, base);
  for (size_t i = 0; i < texels; ++i) {
    halved[i] = (unsigned char)(height[i] >> 1);
    inverted[i] = (unsigned char)((255 - height[i]) >> 1);
  }
  const GLuint halved_tex = upload(tex_size, GL_LUMINANCE, halved);
  const GLuint inverted_tex = upload(tex_size, GL_LUMINANCE, inverted);
  const GLuint base_tex = upload(tex_size, GL_RGB, base);

  /* ---- the frame's state -------------------------------------------------------------------- */
  glDisable(GL_DITHER);
  glViewport(0, 0, o.width, o.height);
  glClearColor(kClear[0], kClear[1], kClear[2], kClear[3]);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL); /* passes 2 and 3 redraw the same depths */
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_TEXTURE_2D);

  const double aspect = (double)o.width / (double)o.height, near_plane = 1.0, far_plane = 10.0;
  const double top = near_plane * 0.41421356237309503; /* tan(22.5 degrees) */
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-top * aspect, top * aspect, -top, top, near_plane, far_plane);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.2f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef(-25.0f, 0.0f, 1.0f, 0.0f);

  /* ---- per vertex, on the CPU: the shift toward the light and the vertex-lit colour ---------- */
  float modelview[16], inverse[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, modelview);
  if (!invert4(modelview, inverse)) return 1;
  const Vec3 light = transform_point(inverse, vec3(kLightEye[0], kLightEye[1], kLightEye[2]));
  Mesh m = make_sphere(segments, rings);
  Passes p;
  p.shifted = xcalloc((size_t)m.vertex_count, sizeof *p.shifted);
  p.lit = xcalloc((size_t)m.vertex_count, sizeof *p.lit);
  for (int i = 0; i < m.vertex_count; ++i) {
    const Vec3 lv = normalize3(sub3(light, m.position[i]));
    p.shifted[i][0] = m.uv[i][0] + shift * dot3(lv, m.tangent[i]);
    p.shifted[i][1] = m.uv[i][1] + shift * dot3(lv, m.binormal[i]);
    const float n_l = dot3(lv, m.normal[i]);
    const float k = clamp01(kAmbient + (n_l > 0.0f ? n_l : 0.0f));
    p.lit[i][0] = p.lit[i][1] = p.lit[i][2] = k;
  }

  /* Pass 1: H/2. */
  glDisable(GL_BLEND);
  glBindTexture(GL_TEXTURE_2D, halved_tex);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glColor3f(1.0f, 1.0f, 1.0f);
  draw(&m, (const float(*)[2])m.uv, NULL);

  /* Pass 2: + (1 - H)/2 toward the light. */
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glBindTexture(GL_TEXTURE_2D, inverted_tex);
  draw(&m, (const float(*)[2])p.shifted, NULL);

  /* Pass 3: x 2 base x vertex-lit colour. */
  glBlendFunc(GL_DST_COLOR, GL_SRC_COLOR);
  glBindTexture(GL_TEXTURE_2D, base_tex);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  draw(&m, (const float(*)[2])m.uv, (const float(*)[3])p.lit);
  glFinish();

  int ok = glGetError() == GL_NO_ERROR;
  if (!ok) fprintf(stderr, "%s: a GL error was raised\n", argv[0]);
  if (ok && o.emit_scene) ok = emit_scene(o.emit_scene, &o, &m, &p, tex_size, halved, inverted, base);
  if (ok) ok = write_png(o.output, pixels, o.width, o.height, 4);
  OSMesaDestroyContext(ctx);
  free(p.shifted);
  free(p.lit);
  free_mesh(&m);
  free(height);
  free(halved);
  free(inverted);
  free(base);
  free(pixels);
  return ok ? 0 : 1;
}
