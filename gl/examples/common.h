/* gl/examples/common.h — what dot3.c and emboss.c share and that is not GL: the command line,
 * vector arithmetic, the sphere with the article's tangent frames (docs/article.md §3, errata
 * fixed), the procedural brick textures, PNG output with libpng, and the scene-file writer.
 * Plain C11, header only (every function static inline), so that each example is one translation unit.
 *
 * The GL side of each technique is in its own file: dot3.c (the article's listing, §5) and
 * emboss.c (NeHe lesson 22's three passes, §2). */
#ifndef FFRASTER_GL_EXAMPLES_COMMON_H
#define FFRASTER_GL_EXAMPLES_COMMON_H

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the command line ----------------------------------------------------------------------- */

typedef struct {
  const char* output;      /* the PNG to write */
  int width, height;       /* the framebuffer */
  int scene_compatible;    /* --scene-compatible: the small variant gl/examples/<name>_scene.json reproduces */
  const char* emit_scene;  /* --emit-scene FILE.json: also write the frame as a passes-layer scene file */
} Options;

static inline void usage(const char* program) {
  fprintf(stderr,
          "usage: %s OUT.png [SIZE] [--scene-compatible] [--emit-scene SCENE.json]\n"
          "  SIZE                 N or WxH (default 256, 128 with --scene-compatible)\n"
          "  --scene-compatible   a coarse sphere and 64x64 textures (the committed scene file's frame)\n"
          "  --emit-scene FILE    also write the frame as a scene file of ffraster's passes layer, its\n"
          "                       textures as PNG beside it (replay: ffraster render FILE -o OUT.png)\n",
          program);
}

static inline int parse_size(const char* s, int* w, int* h) {
  char* end = NULL;
  long a = strtol(s, &end, 10), b = a;
  if (end == s) return 0;
  if (*end == 'x') {
    const char* t = end + 1;
    b = strtol(t, &end, 10);
    if (end == t) return 0;
  }
  if (*end != '\0' || a < 1 || b < 1 || a > 4096 || b > 4096) return 0;
  *w = (int)a;
  *h = (int)b;
  return 1;
}

static inline int parse_options(int argc, char** argv, Options* o) {
  int have_size = 0;
  memset(o, 0, sizeof *o);
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--scene-compatible") == 0) {
      o->scene_compatible = 1;
    } else if (strcmp(argv[i], "--emit-scene") == 0 && i + 1 < argc) {
      o->emit_scene = argv[++i];
    } else if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
      usage(argv[0]);
      exit(0);
    } else if (argv[i][0] == '-') {
      fprintf(stderr, "%s: unknown option %s\n", argv[0], argv[i]);
      return 0;
    } else if (!o->output) {
      o->output = argv[i];
    } else if (!have_size && parse_size(argv[i], &o->width, &o->height)) {
      have_size = 1;
    } else {
      fprintf(stderr, "%s: unexpected argument %s (SIZE is N or WxH, 1 to 4096)\n", argv[0], argv[i]);
      return 0;
    }
  }
  if (!o->output) {
    usage(argv[0]);
    return 0;
  }
  if (!have_size) o->width = o->height = o->scene_compatible ? 128 : 256;
  return 1;
}

/* ---- vectors and matrices ------------------------------------------------------------------- */

typedef struct {
  float x, y, z;
} Vec3;

static inline Vec3 vec3(float x, float y, float z) {
  Vec3 v = {x, y, z};
  return v;
}
static inline Vec3 sub3(Vec3 a, Vec3 b) { return vec3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline Vec3 add3(Vec3 a, Vec3 b) { return vec3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline Vec3 scale3(Vec3 a, float s) { return vec3(a.x * s, a.y * s, a.z * s); }
static inline float dot3(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline Vec3 cross3(Vec3 a, Vec3 b) { return vec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static inline Vec3 normalize3(Vec3 a) {
  const float len = sqrtf(dot3(a, a));
  return len > 0.0f ? scale3(a, 1.0f / len) : a;
}
static inline float clamp01(float v) { return v < 0.0f ? 0.0f : v > 1.0f ? 1.0f : v; }

/* The general inverse of a 4x4 column-major matrix (GL's layout) by cofactors. The article
 * inverts the modelview as a rigid transform (transposed rotation, -R^T t); that is wrong as
 * soon as the matrix scales (erratum, docs/article.md §4). Returns 0 for a singular matrix. */
static inline int invert4(const float m[16], float out[16]) {
  float inv[16];
  inv[0] = m[5] * m[10] * m[15] - m[5] * m[11] * m[14] - m[9] * m[6] * m[15] + m[9] * m[7] * m[14] + m[13] * m[6] * m[11] - m[13] * m[7] * m[10];
  inv[4] = -m[4] * m[10] * m[15] + m[4] * m[11] * m[14] + m[8] * m[6] * m[15] - m[8] * m[7] * m[14] - m[12] * m[6] * m[11] + m[12] * m[7] * m[10];
  inv[8] = m[4] * m[9] * m[15] - m[4] * m[11] * m[13] - m[8] * m[5] * m[15] + m[8] * m[7] * m[13] + m[12] * m[5] * m[11] - m[12] * m[7] * m[9];
  inv[12] = -m[4] * m[9] * m[14] + m[4] * m[10] * m[13] + m[8] * m[5] * m[14] - m[8] * m[6] * m[13] - m[12] * m[5] * m[10] + m[12] * m[6] * m[9];
  inv[1] = -m[1] * m[10] * m[15] + m[1] * m[11] * m[14] + m[9] * m[2] * m[15] - m[9] * m[3] * m[14] - m[13] * m[2] * m[11] + m[13] * m[3] * m[10];
  inv[5] = m[0] * m[10] * m[15] - m[0] * m[11] * m[14] - m[8] * m[2] * m[15] + m[8] * m[3] * m[14] + m[12] * m[2] * m[11] - m[12] * m[3] * m[10];
  inv[9] = -m[0] * m[9] * m[15] + m[0] * m[11] * m[13] + m[8] * m[1] * m[15] - m[8] * m[3] * m[13] - m[12] * m[1] * m[11] + m[12] * m[3] * m[9];
  inv[13] = m[0] * m[9] * m[14] - m[0] * m[10] * m[13] - m[8] * m[1] * m[14] + m[8] * m[2] * m[13] + m[12] * m[1] * m[10] - m[12] * m[2] * m[9];
  inv[2] = m[1] * m[6] * m[15] - m[1] * m[7] * m[14] - m[5] * m[2] * m[15] + m[5] * m[3] * m[14] + m[13] * m[2] * m[7] - m[13] * m[3] * m[6];
  inv[6] = -m[0] * m[6] * m[15] + m[0] * m[7] * m[14] + m[4] * m[2] * m[15] - m[4] * m[3] * m[14] - m[12] * m[2] * m[7] + m[12] * m[3] * m[6];
  inv[10] = m[0] * m[5] * m[15] - m[0] * m[7] * m[13] - m[4] * m[1] * m[15] + m[4] * m[3] * m[13] + m[12] * m[1] * m[7] - m[12] * m[3] * m[5];
  inv[14] = -m[0] * m[5] * m[14] + m[0] * m[6] * m[13] + m[4] * m[1] * m[14] - m[4] * m[2] * m[13] - m[12] * m[1] * m[6] + m[12] * m[2] * m[5];
  inv[3] = -m[1] * m[6] * m[11] + m[1] * m[7] * m[10] + m[5] * m[2] * m[11] - m[5] * m[3] * m[10] - m[9] * m[2] * m[7] + m[9] * m[3] * m[6];
  inv[7] = m[0] * m[6] * m[11] - m[0] * m[7] * m[10] - m[4] * m[2] * m[11] + m[4] * m[3] * m[10] + m[8] * m[2] * m[7] - m[8] * m[3] * m[6];
  inv[11] = -m[0] * m[5] * m[11] + m[0] * m[7] * m[9] + m[4] * m[1] * m[11] - m[4] * m[3] * m[9] - m[8] * m[1] * m[7] + m[8] * m[3] * m[5];
  inv[15] = m[0] * m[5] * m[10] - m[0] * m[6] * m[9] - m[4] * m[1] * m[10] + m[4] * m[2] * m[9] + m[8] * m[1] * m[6] - m[8] * m[2] * m[5];
  const float det = m[0] * inv[0] + m[1] * inv[4] + m[2] * inv[8] + m[3] * inv[12];
  if (det == 0.0f) return 0;
  for (int i = 0; i < 16; ++i) out[i] = inv[i] / det;
  return 1;
}

/* A point through a column-major matrix, divided by w. */
static inline Vec3 transform_point(const float m[16], Vec3 p) {
  const float x = m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12];
  const float y = m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13];
  const float z = m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14];
  const float w = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
  return vec3(x / w, y / w, z / w);
}

/* ---- the mesh: a UV sphere with tangent frames ---------------------------------------------- */

typedef struct {
  int vertex_count, index_count;
  Vec3 *position, *normal, *tangent, *binormal;
  float (*uv)[2];
  unsigned* index; /* three per triangle, counter-clockwise seen from outside */
} Mesh;

static inline void* xcalloc(size_t n, size_t size) {
  void* p = calloc(n, size);
  if (!p) {
    fprintf(stderr, "out of memory\n");
    exit(1);
  }
  return p;
}

/* The article's per-axis tangent method (docs/article.md §3) with its errata fixed: for each
 * triangle and each axis a, the points (a, u, v) of its vertices span a plane with normal n;
 * da/du = -n.y/n.x and da/dv = -n.z/n.x (the printed code drops both minus signs, and adds y/x
 * instead of z/x to the third vertex's B). n.x is the triangle's signed area in uv, the same for
 * every axis: triangles with degenerate texture coordinates are skipped. Afterwards the mesh normal
 * is kept (N = T x B would be wrong on mirrored mappings), T is orthogonalised against it
 * (Gram-Schmidt) and B = w (N x T), with w the handedness of the accumulated frame. */
static inline void tangent_frames(Mesh* m) {
  for (int t = 0; t < m->index_count; t += 3) {
    const unsigned i1 = m->index[t], i2 = m->index[t + 1], i3 = m->index[t + 2];
    const float du2 = m->uv[i2][0] - m->uv[i1][0], dv2 = m->uv[i2][1] - m->uv[i1][1];
    const float du3 = m->uv[i3][0] - m->uv[i1][0], dv3 = m->uv[i3][1] - m->uv[i1][1];
    const float nx = du2 * dv3 - dv2 * du3;
    if (nx == 0.0f) continue;
    float dadu[3], dadv[3];
    for (int a = 0; a < 3; ++a) {
      const float* p1 = &m->position[i1].x;
      const float* p2 = &m->position[i2].x;
      const float* p3 = &m->position[i3].x;
      const float da2 = p2[a] - p1[a], da3 = p3[a] - p1[a];
      /* n = (da2, du2, dv2) x (da3, du3, dv3) */
      const float ny = dv2 * da3 - da2 * dv3;
      const float nz = da2 * du3 - du2 * da3;
      dadu[a] = -ny / nx;
      dadv[a] = -nz / nx;
    }
    const Vec3 tu = vec3(dadu[0], dadu[1], dadu[2]), bv = vec3(dadv[0], dadv[1], dadv[2]);
    const unsigned vs[3] = {i1, i2, i3};
    for (int k = 0; k < 3; ++k) {
      m->tangent[vs[k]] = add3(m->tangent[vs[k]], tu);
      m->binormal[vs[k]] = add3(m->binormal[vs[k]], bv);
    }
  }
  for (int i = 0; i < m->vertex_count; ++i) {
    const Vec3 n = m->normal[i];
    const Vec3 t = normalize3(sub3(m->tangent[i], scale3(n, dot3(n, m->tangent[i]))));
    const float w = dot3(cross3(n, t), m->binormal[i]) < 0.0f ? -1.0f : 1.0f;
    m->tangent[i] = t;
    m->binormal[i] = scale3(cross3(n, t), w);
  }
}

/* A unit sphere: `segments` around (u = 0 at the back, 0.5 facing +z), `rings` from the south pole
 * (v = 0) to the north pole (v = 1); the seam's column is duplicated, the pole triangles are single. */
static inline void free_mesh(Mesh* m) {
  free(m->position);
  free(m->normal);
  free(m->tangent);
  free(m->binormal);
  free(m->uv);
  free(m->index);
}

static inline Mesh make_sphere(int segments, int rings) {
  const float pi = 3.14159265358979323846f;
  Mesh m;
  m.vertex_count = (segments + 1) * (rings + 1);
  m.index_count = 0;
  m.position = xcalloc((size_t)m.vertex_count, sizeof(Vec3));
  m.normal = xcalloc((size_t)m.vertex_count, sizeof(Vec3));
  m.tangent = xcalloc((size_t)m.vertex_count, sizeof(Vec3));
  m.binormal = xcalloc((size_t)m.vertex_count, sizeof(Vec3));
  m.uv = xcalloc((size_t)m.vertex_count, sizeof *m.uv);
  m.index = xcalloc((size_t)(segments * rings * 6), sizeof(unsigned));
  for (int j = 0; j <= rings; ++j) {
    for (int i = 0; i <= segments; ++i) {
      const int k = j * (segments + 1) + i;
      const float u = (float)i / (float)segments, v = (float)j / (float)rings;
      const float phi = 2.0f * pi * u - pi, theta = pi * v;
      const Vec3 p = vec3(sinf(theta) * sinf(phi), -cosf(theta), sinf(theta) * cosf(phi));
      m.position[k] = p;
      m.normal[k] = p;
      m.uv[k][0] = u;
      m.uv[k][1] = v;
    }
  }
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < segments; ++i) {
      const unsigned a = (unsigned)(j * (segments + 1) + i), b = a + 1;
      const unsigned c = a + (unsigned)(segments + 1), d = c + 1;
      if (j > 0) { /* below: a, b share the south pole on the first ring */
        m.index[m.index_count++] = a;
        m.index[m.index_count++] = b;
        m.index[m.index_count++] = d;
      }
      if (j < rings - 1) { /* c, d share the north pole on the last ring */
        m.index[m.index_count++] = a;
        m.index[m.index_count++] = d;
        m.index[m.index_count++] = c;
      }
    }
  }
  tangent_frames(&m);
  return m;
}

/* ---- procedural textures (integer arithmetic: the same bytes everywhere) --------------------- */

static inline unsigned hash2(unsigned x, unsigned y) {
  unsigned h = x * 0x8da6b343u ^ y * 0xd8163841u ^ 0x9e3779b9u;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  h *= 0x297a2d39u;
  h ^= h >> 15;
  return h;
}

/* Bricks on a size x size texture, rows of GL order (row 0 at t = 0), tileable: 4 bricks across,
 * 8 rows, odd rows offset by half a brick, mortar size/64 texels wide (at least 1).
 * height: one byte per texel, 255 on the bricks' faces, bevelled down to 0 in the mortar, with a
 * little roughness; color: three bytes per texel, a red tint per brick, grey mortar. */
static inline void make_bricks(int size, unsigned char* height, unsigned char* color) {
  const int bw = size / 4, bh = size / 8, mortar = size / 64 > 0 ? size / 64 : 1;
  const int bevel = mortar + 1;
  for (int y = 0; y < size; ++y) {
    const int row = y / bh, yy = y % bh;
    for (int x = 0; x < size; ++x) {
      const int xs = (x + (row & 1) * (bw / 2)) % size;
      const int col = xs / bw, xx = xs % bw;
      /* distance to the nearest mortar line, in texels (mortar on the low edges of each brick) */
      const int dx = xx < bw - xx ? xx : bw - xx, dy = yy < bh - yy ? yy : bh - yy;
      const int d = (dx < dy ? dx : dy) - mortar;
      const unsigned r = hash2((unsigned)x, (unsigned)y);
      const unsigned b = hash2((unsigned)(col + 17), (unsigned)(row + 101));
      unsigned char* c = color + 3 * (y * size + x);
      int h;
      if (d < 0) {
        h = 0;
        c[0] = (unsigned char)(150 + (r & 15));
        c[1] = (unsigned char)(146 + (r & 15));
        c[2] = (unsigned char)(138 + (r & 15));
      } else {
        h = d >= bevel ? 230 : 60 + d * 170 / bevel;
        h += (int)(r & 15) + (int)((r >> 8) & 7);
        const int tint = (int)(b & 31);
        c[0] = (unsigned char)(150 + tint + (int)((r >> 4) & 15));
        c[1] = (unsigned char)(58 + tint / 2 + (int)((r >> 12) & 7));
        c[2] = (unsigned char)(40 + tint / 3 + (int)((r >> 16) & 7));
      }
      height[y * size + x] = (unsigned char)(h > 255 ? 255 : h);
    }
  }
}

/* The normal map of a height field (docs/article.md §5): n = normalize(-dH/du * s, -dH/dv * s, 1)
 * by central differences with wrapped edges, H = byte / 255, slopes per texel, u along +x and
 * v along increasing rows (GL order, t up); packed as round-half-up(255 (0.5 + 0.5 n)), so a flat
 * texel is (128, 128, 255). */
static inline void make_normal_map(int size, const unsigned char* height, float strength, unsigned char* rgb) {
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int xp = (x + 1) % size, xm = (x + size - 1) % size;
      const int yp = (y + 1) % size, ym = (y + size - 1) % size;
      const double dhdu = (height[y * size + xp] - height[y * size + xm]) / (2.0 * 255.0);
      const double dhdv = (height[yp * size + x] - height[ym * size + x]) / (2.0 * 255.0);
      const double nx = -dhdu * strength, ny = -dhdv * strength;
      const double len = sqrt(nx * nx + ny * ny + 1.0);
      const double n[3] = {nx / len, ny / len, 1.0 / len};
      for (int k = 0; k < 3; ++k) {
        const double b = floor(127.5 * n[k] + 128.0);
        rgb[3 * (y * size + x) + k] = (unsigned char)(b < 0.0 ? 0.0 : b > 255.0 ? 255.0 : b);
      }
    }
  }
}

/* ---- PNG output ----------------------------------------------------------------------------- */

/* Writes `channels` (1 grey, 3 RGB, 4 RGBA) bytes per pixel, rows given bottom first (GL's order:
 * row 0 is window y = 0 or texture t = 0), so the file's top row is the image's top. */
static inline int write_png(const char* path, const unsigned char* pixels, int width, int height, int channels) {
  png_image image;
  memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = (png_uint_32)width;
  image.height = (png_uint_32)height;
  image.format = channels == 1 ? PNG_FORMAT_GRAY : channels == 3 ? PNG_FORMAT_RGB : PNG_FORMAT_RGBA;
  const png_int_32 stride = (png_int_32)(width * channels);
  /* A negative row stride makes libpng start from the last row: the flip GL's bottom-up rows need. */
  if (!png_image_write_to_file(&image, path, 0, pixels, -stride, NULL)) {
    fprintf(stderr, "%s: %s\n", path, image.message);
    return 0;
  }
  return 1;
}

/* ---- the scene-file writer (ffraster's passes layer, scenes/README.md) ---------------------- */

/* Floats as %.9g: the shortest form that reads back to the same float through a double. */
static inline void json_vec(FILE* f, const float* v, int n) {
  fputc('[', f);
  for (int i = 0; i < n; ++i) fprintf(f, i ? ", %.9g" : "%.9g", (double)v[i]);
  fputc(']', f);
}

static inline void json_vec_array(FILE* f, const float* v, int count, int n, int stride) {
  fputc('[', f);
  for (int i = 0; i < count; ++i) {
    if (i) fputs(i % 4 ? ", " : ",\n    ", f);
    json_vec(f, v + (size_t)i * (size_t)stride, n);
  }
  fputc(']', f);
}

/* A matrix as glGetDoublev returns it: 16 numbers, column-major, %.17g (exact). */
static inline void json_matrix(FILE* f, const double m[16]) {
  fputc('[', f);
  for (int i = 0; i < 16; ++i) fprintf(f, i ? ", %.17g" : "%.17g", m[i]);
  fputc(']', f);
}

static inline void json_indices(FILE* f, const unsigned* index, int count) {
  fputc('[', f);
  for (int i = 0; i < count; ++i) fprintf(f, i == 0 ? "%u" : i % 24 ? ", %u" : ",\n    %u", index[i]);
  fputc(']', f);
}

/* The folder of `path` with a trailing '/', or "" (for texture files beside a scene file). */
static inline void folder_of(const char* path, char* out, size_t size) {
  const char* slash = strrchr(path, '/');
  const size_t n = slash ? (size_t)(slash - path + 1) : 0;
  snprintf(out, size, "%.*s", (int)n, path);
}

#endif
