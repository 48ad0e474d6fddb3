// tests/gl_capture_test.cpp — a GL frame equals, byte for byte, the CLI's render of the same
// state written as a scene file. GL programs (written here with the system's GL headers, linked
// against libffraster-gl) draw multi-pass, multi-texture frames with FFRASTER_CAPTURE set; each
// frame's scene file is rendered by the `ffraster` program in a separate process and its PNG
// must equal the GL colour buffer. The frames cover immediate mode and arrays, every primitive
// type GL 1.5 draws as polygons, mipmaps (given and generated), cube maps, DOT3 and the
// three-pass emboss, texture matrices, fog, alpha test, colour sum, scissored clears and draws.
#include <gtest/gtest.h>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <functional>
#include <string>
#include <vector>

#include "scenes/image_io.h"

namespace {

namespace fs = std::filesystem;

constexpr int kW = 96, kH = 80;

std::vector<std::uint8_t> pattern(int w, int h, int seed, int channels) {
  std::vector<std::uint8_t> p(static_cast<std::size_t>(w) * h * channels);
  std::uint32_t x = 2463534242u + static_cast<std::uint32_t>(seed);
  for (auto& b : p) {
    x ^= x << 13, x ^= x >> 17, x ^= x << 5;
    b = static_cast<std::uint8_t>(x >> 24);
  }
  return p;
}

GLuint texture_2d(int w, int h, int seed, GLenum internal, GLenum format, int channels, bool mipmaps) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  if (mipmaps) glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  const auto px = pattern(w, h, seed, channels);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), w, h, 0, format, GL_UNSIGNED_BYTE, px.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return t;
}

void sphere(float r, int seg, int rings) {
  // Triangle strips of a UV sphere, colour from the normal, two texcoord sets.
  for (int i = 0; i < rings; ++i) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= seg; ++j)
      for (int k = 1; k >= 0; --k) {
        const float th = 3.14159265f * static_cast<float>(i + k) / rings, ph = 6.2831853f * static_cast<float>(j) / seg;
        const float x = std::sin(th) * std::cos(ph), y = std::cos(th), z = std::sin(th) * std::sin(ph);
        glColor4f(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.5f + 0.5f * z, 1.0f);
        glMultiTexCoord2f(GL_TEXTURE0, 2.0f * static_cast<float>(j) / seg, static_cast<float>(i + k) / rings);
        glMultiTexCoord2f(GL_TEXTURE1, 2.0f * static_cast<float>(j) / seg, static_cast<float>(i + k) / rings);
        glVertex3f(r * x, r * y, r * z);
      }
    glEnd();
  }
}

void perspective() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glRotatef(25.0f, 1.0f, 0.3f, 0.0f);
}

// The DOT3 pass of the article: DOT3_RGB(PRIMARY_COLOR, TEXTURE) on unit 0, MODULATE on unit 1.
void frame_dot3() {
  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  perspective();
  glActiveTextureARB(GL_TEXTURE0_ARB);
  glEnable(GL_TEXTURE_2D);
  texture_2d(64, 64, 1, GL_RGB, GL_RGB, 3, true);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE_ARB);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB_ARB, GL_DOT3_RGB_ARB);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB_ARB, GL_PRIMARY_COLOR_ARB);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB_ARB, GL_TEXTURE);
  glActiveTextureARB(GL_TEXTURE1_ARB);
  glEnable(GL_TEXTURE_2D);
  texture_2d(32, 32, 2, GL_RGBA, GL_RGBA, 4, true);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  sphere(1.0f, 24, 12);
  glDisable(GL_TEXTURE_2D);
  glActiveTextureARB(GL_TEXTURE0_ARB);
  glDisable(GL_TEXTURE_2D);
}

// The three-pass emboss with a texture-matrix shift, depth LEQUAL, ONE/ONE then DST_COLOR/SRC_COLOR.
void frame_emboss() {
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  perspective();
  glEnable(GL_TEXTURE_2D);
  const GLuint height = texture_2d(64, 64, 3, GL_LUMINANCE, GL_LUMINANCE, 1, false);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  sphere(1.0f, 20, 10);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.01f, -0.006f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  glBindTexture(GL_TEXTURE_2D, height);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  const GLfloat half[4] = {0.5f, 0.5f, 0.5f, 0.5f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, half);
  sphere(1.0f, 20, 10);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glBlendFunc(GL_DST_COLOR, GL_SRC_COLOR);
  texture_2d(32, 32, 4, GL_RGB5, GL_BGR, 3, true);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  sphere(1.0f, 20, 10);
  glDisable(GL_BLEND);
  glDisable(GL_TEXTURE_2D);
}

void lit_sphere(float r, int seg, int rings) {
  for (int i = 0; i < rings; ++i) {
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= seg; ++j)
      for (int k = 1; k >= 0; --k) {
        const float th = 3.14159265f * static_cast<float>(i + k) / rings, ph = 6.2831853f * static_cast<float>(j) / seg;
        const float x = std::sin(th) * std::cos(ph), y = std::cos(th), z = std::sin(th) * std::sin(ph);
        glColor3f(0.5f + 0.5f * x, 0.6f, 0.5f + 0.5f * z);
        glNormal3f(x, y, z);
        glVertex3f(r * x, r * y, r * z);
      }
    glEnd();
  }
}

// Lighting: a directional and a positional spot light, separate specular colour, colour
// material, a local viewer; then two-sided lighting on an open, scaled mesh drawn from arrays
// with SHORT normals and RESCALE_NORMAL, flat shaded.
void frame_lit() {
  glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat dir[4] = {0.4f, 0.7f, 1.0f, 0.0f}, spot_pos[4] = {1.5f, 1.0f, 0.0f, 1.0f}, spot_dir[3] = {-1.0f, -0.5f, -2.0f};
  const GLfloat white[4] = {1, 1, 1, 1}, warm[4] = {1.0f, 0.8f, 0.5f, 1.0f}, dim[4] = {0.1f, 0.1f, 0.1f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLightfv(GL_LIGHT1, GL_POSITION, spot_pos);
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot_dir);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40.0f);
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8.0f);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
  glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
  glLightfv(GL_LIGHT1, GL_AMBIENT, dim);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
  glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  perspective();
  glEnable(GL_NORMALIZE);
  lit_sphere(0.8f, 24, 12);
  glDisable(GL_NORMALIZE);
  glDisable(GL_COLOR_MATERIAL);
  // An open strip, seen from both sides: two-sided lighting, flat shading.
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat back[4] = {0.2f, 0.9f, 0.3f, 1.0f};
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glShadeModel(GL_FLAT);
  glEnable(GL_RESCALE_NORMAL);
  glTranslatef(0.0f, -0.9f, 0.5f);
  glScalef(1.5f, 1.5f, 1.5f);
  std::vector<GLfloat> pos;
  std::vector<GLshort> nrm;
  for (int j = 0; j <= 16; ++j) {
    const float a = -1.2f + 2.4f * static_cast<float>(j) / 16, y = 0.25f * std::sin(3.0f * a);
    for (int k = 0; k < 2; ++k) {
      pos.insert(pos.end(), {a, y + 0.3f * static_cast<float>(k), 0.4f * a * a - 0.3f});
      const float nx = -0.8f * a, nz = 1.0f, len = std::sqrt(nx * nx + nz * nz);
      nrm.insert(nrm.end(), {static_cast<GLshort>(32767.0f * nx / len), 0, static_cast<GLshort>(32767.0f * nz / len)});
    }
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos.data());
  glNormalPointer(GL_SHORT, 0, nrm.data());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, static_cast<GLsizei>(pos.size() / 3));
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_RESCALE_NORMAL);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_LIGHTING);
  // A decal on the sphere's front: coplanar again, pulled forward by polygon offset.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -2.0f);
  glLoadIdentity();
  perspective();
  glColor4f(1.0f, 0.9f, 0.1f, 1.0f);
  glBegin(GL_TRIANGLES);
  for (int k = 0; k < 3; ++k) {
    const float th = 1.2f + 0.25f * static_cast<float>(k), ph = 1.3f + 0.3f * static_cast<float>(k % 2);
    glVertex3f(0.8f * std::sin(th) * std::cos(ph), 0.8f * std::cos(th), 0.8f * std::sin(th) * std::sin(ph));
  }
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);
}

// Texture coordinate generation: a sphere-mapped sphere on unit 0, eye-linear s and object-linear
// t on unit 1 (the eye plane given under a translated modelview), a texture matrix after both.
void frame_texgen() {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  perspective();
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  texture_2d(64, 64, 7, GL_RGB, GL_RGB, 3, false);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_2D);
  texture_2d(32, 32, 8, GL_RGBA, GL_RGBA, 4, true);
  const GLfloat eye_s[4] = {0.5f, 0.1f, 0.2f, 0.5f}, obj_t[4] = {0.1f, 0.7f, 0.3f, 0.0f};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_S, GL_EYE_PLANE, eye_s);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, obj_t);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_TEXTURE);
  glScalef(2.0f, 2.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_NORMALIZE);
  const GLdouble cut[4] = {0.3, -1.0, 0.2, 0.35}, cut2[4] = {-1.0, 0.1, 0.0, 0.8};
  glClipPlane(GL_CLIP_PLANE0, cut);
  glClipPlane(GL_CLIP_PLANE4, cut2);
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_CLIP_PLANE4);
  lit_sphere(1.0f, 24, 12);
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_CLIP_PLANE4);
  glDisable(GL_NORMALIZE);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_2D);
  // Points: sizes attenuated with distance, clamped.
  glPointSize(6.0f);
  const GLfloat att[3] = {0.1f, 0.2f, 0.05f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
  glPointParameterf(GL_POINT_SIZE_MAX, 9.0f);
  glBegin(GL_POINTS);
  for (int k = 0; k < 12; ++k) {
    glColor3f(0.1f * static_cast<float>(k % 10), 1.0f - 0.07f * static_cast<float>(k), 0.5f);
    glVertex3f(-1.2f + 0.2f * static_cast<float>(k), 0.8f * std::sin(0.7f * static_cast<float>(k)), -0.5f * static_cast<float>(k % 4));
  }
  glEnd();
  glPointSize(1.0f);
}

// Lines over a lit sphere: widths 1 to 7, stippled strips and loops (the counter through a strip,
// restarted per glBegin), flat shading under both provoking-vertex conventions, depth-tested
// and blended segments, a strip from client arrays; polygon modes per face with an edge flag
// and the line offset; a stippled polygon; two points (their mesh is not a multiple of three
// indices); smooth points, a smooth stippled strip, a smooth polygon and a smooth outline.
void frame_lines() {
  glClearColor(0.05f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lit_sphere(0.8f, 16, 8);
  glDisable(GL_LIGHTING);
  for (int w = 1; w <= 7; ++w) {
    glLineWidth(static_cast<float>(w) + 0.2f);
    glBegin(GL_LINES);
    glColor3f(1.0f, 0.1f * static_cast<float>(w), 0.2f);
    glVertex3f(-1.5f, -1.0f + 0.3f * static_cast<float>(w), 0.5f);
    glColor3f(0.1f, 0.9f, 1.0f - 0.1f * static_cast<float>(w));
    glVertex3f(1.4f, -0.8f + 0.25f * static_cast<float>(w), -0.6f);
    glEnd();
  }
  glLineWidth(2.0f);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x3F1D);
  glBegin(GL_LINE_STRIP);
  for (int k = 0; k < 9; ++k) {
    glColor3f(0.1f * static_cast<float>(k), 1.0f, 0.3f);
    glVertex3f(-1.3f + 0.3f * static_cast<float>(k), 0.9f * std::cos(0.8f * static_cast<float>(k)), 0.2f);
  }
  glEnd();
  glLineStipple(1, 0xF0F0);
  glShadeModel(GL_FLAT);
  glProvokingVertexEXT(GL_FIRST_VERTEX_CONVENTION);
  glBegin(GL_LINE_LOOP);
  glColor3f(1, 0, 0), glVertex3f(-0.9f, -0.9f, 0.9f);
  glColor3f(0, 1, 0), glVertex3f(0.9f, -0.7f, 0.9f);
  glColor3f(0, 0, 1), glVertex3f(0.6f, 0.8f, 0.9f);
  glEnd();
  glProvokingVertexEXT(GL_LAST_VERTEX_CONVENTION);
  glDisable(GL_LINE_STIPPLE);
  glBegin(GL_LINES);
  glColor3f(1, 1, 0), glVertex3f(-1.0f, 0.6f, 0.0f);
  glColor3f(0, 1, 1), glVertex3f(1.0f, 0.7f, 0.0f);
  glEnd();
  glShadeModel(GL_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLineWidth(4.0f);
  const GLfloat pos[] = {-1.2f, -0.2f, 1.0f, 0.0f, 0.3f, -1.0f, 1.2f, -0.1f, 0.5f, 0.4f, -0.9f, 0.0f};
  const GLfloat col[] = {1, 0, 0, 0.5f, 0, 1, 0, 0.25f, 0, 0, 1, 0.75f, 1, 1, 1, 0.5f};
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, pos);
  glColorPointer(4, GL_FLOAT, 0, col);
  glDrawArrays(GL_LINE_STRIP, 0, 4);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_BLEND);
  glLineWidth(1.0f);
  // Polygon modes: a filled quad with its outline offset toward the eye, a back face as points,
  // an edge flag cleared, and a stippled rectangle.
  glDepthFunc(GL_LEQUAL);
  glColor3f(0.3f, 0.3f, 0.8f);
  glRectf(0.2f, -0.9f, 1.1f, -0.3f);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -2.0f);
  glLineWidth(2.0f);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 1), glVertex2f(0.2f, -0.9f);
  glColor3f(1, 0, 1), glVertex2f(1.1f, -0.9f);
  glEdgeFlag(GL_FALSE);
  glColor3f(0, 1, 1), glVertex2f(1.1f, -0.3f);
  glEdgeFlag(GL_TRUE);
  glColor3f(1, 1, 0), glVertex2f(0.2f, -0.3f);
  glEnd();
  glPointSize(3.0f);
  glBegin(GL_TRIANGLES);  // clockwise: its back
  glColor3f(1, 0.5f, 0), glVertex2f(-1.1f, -0.9f);
  glVertex2f(-0.6f, -0.2f);
  glVertex2f(-0.3f, -0.9f);
  glEnd();
  glDisable(GL_POLYGON_OFFSET_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glLineWidth(1.0f);
  GLubyte mask[128];
  for (int k = 0; k < 128; ++k) mask[k] = static_cast<GLubyte>(k * 37 + 11);
  glPolygonStipple(mask);
  glEnable(GL_POLYGON_STIPPLE);
  glColor3f(0.9f, 0.8f, 0.2f);
  glRectf(-0.4f, 0.2f, 0.4f, 0.9f);
  glDisable(GL_POLYGON_STIPPLE);
  glPointSize(5.0f);
  glBegin(GL_POINTS);
  glColor3f(1, 0.5f, 0), glVertex3f(0.2f, -0.5f, 1.0f);
  glColor3f(0.5f, 0, 1), glVertex3f(-0.4f, 0.5f, 1.0f);
  glEnd();
  // Antialiased: smooth points, a stippled smooth strip, a smooth polygon with a smooth outline.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_POINT_SMOOTH);
  glPointSize(6.5f);
  glBegin(GL_POINTS);
  glColor3f(1, 1, 1), glVertex3f(-0.7f, -0.45f, 1.0f);
  glColor3f(0, 1, 0.5f), glVertex3f(0.75f, 0.35f, 1.0f);
  glEnd();
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(3, 0xE4E4);
  glLineWidth(2.75f);
  glBegin(GL_LINE_STRIP);
  glColor3f(1, 0.8f, 0.2f), glVertex3f(-1.2f, 0.1f, 0.8f);
  glColor3f(0.2f, 0.8f, 1), glVertex3f(0.1f, 0.45f, 0.8f);
  glVertex3f(1.1f, -0.05f, 0.8f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glEnable(GL_POLYGON_SMOOTH);
  glPolygonMode(GL_BACK, GL_LINE);
  glBegin(GL_TRIANGLES);
  glColor4f(0.9f, 0.3f, 0.6f, 0.8f), glVertex3f(-0.3f, -0.85f, 0.95f);
  glVertex3f(0.35f, -0.6f, 0.95f);
  glVertex3f(-0.05f, -0.05f, 0.95f);
  glColor3f(0.4f, 1, 0.4f), glVertex3f(0.5f, 0.1f, 0.95f);  // clockwise: its smooth outline
  glVertex3f(0.9f, 0.8f, 0.95f);
  glVertex3f(1.0f, 0.05f, 0.95f);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_POLYGON_SMOOTH);
  glDisable(GL_LINE_SMOOTH);
  glDisable(GL_POINT_SMOOTH);
  glDisable(GL_BLEND);
  glLineWidth(1.0f);
  glPointSize(1.0f);
}

// The stencil buffer: a masked stencil clear, a sphere's front and back faces counted with
// wrapping operations (shadow-volume style), a pass coloured where the count is odd under a
// value mask, and a scissored stencil clear between them.
void frame_stencil() {
  glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
  glClearStencil(0x30);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -3.0f);
  glColor3f(0.5f, 0.4f, 0.3f);
  glRectf(-2.0f, -2.0f, 2.0f, 2.0f);  // the floor the volume is tested against
  glEnable(GL_STENCIL_TEST);
  glDepthMask(GL_FALSE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_CULL_FACE);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glCullFace(GL_BACK);
  glStencilOp(GL_KEEP, GL_INCR_WRAP, GL_KEEP);
  glPushMatrix();
  glTranslatef(0.2f, 0.1f, 0.3f);
  lit_sphere(0.7f, 16, 8);
  glCullFace(GL_FRONT);
  glStencilOp(GL_KEEP, GL_DECR_WRAP, GL_KEEP);
  lit_sphere(0.7f, 16, 8);
  glPopMatrix();
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(60, 0, 36, 20);
  glStencilMask(0x0F);
  glClearStencil(0x05);
  glClear(GL_STENCIL_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glStencilMask(0xFF);
  glStencilFunc(GL_NOTEQUAL, 0x30, 0xF1);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glDepthFunc(GL_LEQUAL);
  glColor3f(0.1f, 0.2f, 0.9f);
  glRectf(-2.0f, -2.0f, 2.0f, 2.0f);
  glDisable(GL_STENCIL_TEST);
}

// Arrays and buffer objects, fog, alpha test, colour sum, scissored clear and draw, a cube map,
// flat shading, quads, quad strips, fans and polygons, crossbar combine.
void frame_misc() {
  glClearColor(0.5f, 0.25f, 0.75f, 1.0f);
  glClearDepth(0.75);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(10, 5, 40, 30);
  glClearColor(1, 0, 0, 1);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glScissor(4, 4, 80, 60);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, kW, 0, kH, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 1.5f);
  const GLfloat fogc[4] = {0.2f, 0.9f, 0.4f, 1.0f};
  glFogfv(GL_FOG_COLOR, fogc);
  glEnable(GL_COLOR_SUM);
  glSecondaryColor3f(0.1f, 0.05f, 0.2f);
  glShadeModel(GL_FLAT);
  // quads and a quad strip from arrays in a buffer object
  const GLfloat verts[] = {5, 5, 0.2f, 40, 8, 0.2f, 38, 40, 0.2f, 6, 36, 0.2f, 45, 5, -0.5f, 90, 5, -0.5f, 45, 30, 0.1f, 90, 35, 0.1f,
                           45, 60, 0.5f, 90, 70, 0.5f};
  const GLubyte cols[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255, 10, 20, 30, 255,
                          200, 100, 50, 255, 90, 180, 45, 255, 7, 77, 177, 255, 255, 128, 0, 255, 33, 66, 99, 255};
  GLuint vbo = 0;
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof verts, verts, GL_STATIC_DRAW);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, cols);
  glDrawArrays(GL_QUADS, 0, 4);
  glShadeModel(GL_SMOOTH);
  glDrawArrays(GL_QUAD_STRIP, 4, 6);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_COLOR_SUM);
  glDisable(GL_FOG);
  // a cube map on unit 1 with a crossbar combine reading unit 0
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GEQUAL, 0.3f);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  texture_2d(16, 16, 5, GL_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA, 2, false);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE1);
  GLuint cube = 0;
  glGenTextures(1, &cube);
  glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
  for (int f = 0; f < 6; ++f) {
    const auto px = pattern(8, 8, 10 + f, 4);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f), 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE0);
  glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_PRIMARY_COLOR);
  glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
  glBegin(GL_TRIANGLE_FAN);
  for (int i = 0; i < 8; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / 8.0f;
    glColor4f(0.5f + 0.5f * std::cos(a), 0.6f, 0.5f + 0.5f * std::sin(a), 0.2f + 0.1f * static_cast<float>(i));
    glMultiTexCoord2f(GL_TEXTURE0, 0.5f + std::cos(a), 0.5f + std::sin(a));
    glMultiTexCoord3f(GL_TEXTURE1, std::cos(a), std::sin(a), 0.7f);
    glVertex3f(30.0f + 22.0f * std::cos(a), 50.0f + 22.0f * std::sin(a), -0.2f);
  }
  glEnd();
  glDisable(GL_TEXTURE_CUBE_MAP);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_ALPHA_TEST);
  glRectf(60, 40, 70, 75);
  glBegin(GL_POLYGON);
  glColor3ub(1, 2, 3);
  glVertex2f(72, 10);
  glColor3ub(250, 200, 100);
  glVertex2f(92, 12);
  glVertex2f(94, 30);
  glVertex2f(80, 34);
  glVertex2f(70, 20);
  glEnd();
  glDisable(GL_SCISSOR_TEST);
}

struct Result {
  std::vector<std::uint8_t> gl;  // RGBA, top row first
  std::string scene;
};

Result run_frame(const std::function<void()>& draw, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  setenv("FFRASTER_CAPTURE", dir.c_str(), 1);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  unsetenv("FFRASTER_CAPTURE");
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(kW) * kH * 4);
  EXPECT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, kW, kH));
  draw();
  glFinish();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  Result r;
  r.gl.resize(buf.size());
  for (int y = 0; y < kH; ++y)
    std::copy_n(buf.begin() + static_cast<std::ptrdiff_t>(kH - 1 - y) * kW * 4, kW * 4, r.gl.begin() + static_cast<std::ptrdiff_t>(y) * kW * 4);
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".json") r.scene = e.path().string();
  return r;
}

void expect_replay_equal(const std::function<void()>& draw, const char* name) {
  const fs::path dir = fs::path(FFRASTER_BINARY_DIR) / "gl_capture_test" / name;
  const Result r = run_frame(draw, dir);
  ASSERT_FALSE(r.scene.empty()) << "no scene file was captured in " << dir;
  const fs::path png = dir / "replay.png";
  const std::string cmd = std::string(FFRASTER_PROGRAM) + " render " + r.scene + " -o " + png.string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const ffr::Image img = ffr::read_image(png.string());
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  ASSERT_EQ(img.channels, 4);
  std::size_t differ = 0, first = SIZE_MAX;
  for (std::size_t i = 0; i < r.gl.size(); ++i)
    if (img.data[i] != r.gl[i]) {
      ++differ;
      if (first == SIZE_MAX) first = i;
    }
  std::size_t distinct = 0;
  for (std::size_t i = 4; i < r.gl.size(); i += 4) distinct += r.gl[i] != r.gl[i - 4];
  EXPECT_GT(distinct, 100u) << name << ": the frame is nearly flat";
  EXPECT_EQ(differ, 0u) << name << ": first differing byte " << first << " (pixel " << first / 4 % kW << "," << first / 4 / kW
                        << " from the top): GL " << int(r.gl[first == SIZE_MAX ? 0 : first]) << ", replay "
                        << int(img.data[first == SIZE_MAX ? 0 : first]);
}

TEST(GlCapture, Dot3FrameReplaysByteForByte) { expect_replay_equal(frame_dot3, "dot3"); }

// The sphere's twelve glBegin/glEnd strips of one state are one draw: each batch's current
// colour and texture coordinates (overridden by its every vertex) do not keep them apart.
TEST(GlCapture, BatchesOfOneStateAreOneDraw) {
  const fs::path dir = fs::path(FFRASTER_BINARY_DIR) / "gl_capture_test" / "batches";
  const Result r = run_frame(frame_dot3, dir);
  ASSERT_FALSE(r.scene.empty());
  std::ifstream in(r.scene);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t passes = 0;
  for (std::size_t at = text.find("\"GL call "); at != std::string::npos; at = text.find("\"GL call ", at + 1)) ++passes;
  EXPECT_EQ(passes, 1u);
}
TEST(GlCapture, EmbossFrameReplaysByteForByte) { expect_replay_equal(frame_emboss, "emboss"); }
TEST(GlCapture, ArraysFogScissorCubeFrameReplaysByteForByte) { expect_replay_equal(frame_misc, "misc"); }
TEST(GlCapture, LitFrameReplaysByteForByte) { expect_replay_equal(frame_lit, "lit"); }
TEST(GlCapture, TexGenFrameReplaysByteForByte) { expect_replay_equal(frame_texgen, "texgen"); }
TEST(GlCapture, LinesFrameReplaysByteForByte) { expect_replay_equal(frame_lines, "lines"); }
TEST(GlCapture, StencilFrameReplaysByteForByte) { expect_replay_equal(frame_stencil, "stencil"); }

// FFRASTER_TRACE_PIXEL prints raster's trace of each fragment at the pixel with the GL call that
// drew it; FFRASTER_GL_DEBUG prints each error with the call and why.
TEST(GlTools, TracePixelNamesEachFragmentsCall) {
  setenv("FFRASTER_TRACE_PIXEL", "10,5", 1);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  unsetenv("FFRASTER_TRACE_PIXEL");
  std::vector<std::uint8_t> buf(32 * 16 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 32, 16));
  testing::internal::CaptureStdout();
  glClear(GL_COLOR_BUFFER_BIT);  // call 1
  glColor3ub(10, 20, 30);        // call 2
  glRectf(-1, -1, 1, 1);         // call 3 (its glBegin, glVertex and glEnd are not the program's)
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glColor3ub(1, 2, 3);
  glBegin(GL_TRIANGLES);         // call 7: a triangle that misses pixel 10,5 and one that covers it
  glVertex2f(-1, 0.9f);
  glVertex2f(-0.9f, 0.9f);
  glVertex2f(-1, 1);
  glVertex2f(-1, -1);
  glVertex2f(1, -1);
  glVertex2f(-1, 1);
  glEnd();
  glFinish();
  const std::string out = testing::internal::GetCapturedStdout();
  OSMesaDestroyContext(ctx);
  EXPECT_EQ(buf[(5 * 32 + 10) * 4], 11);
  EXPECT_NE(out.find("pixel 10,5: draw from call 3 (glBegin/glEnd)"), std::string::npos) << out;
  EXPECT_NE(out.find("pixel 10,5: draw from call 7 (glBegin/glEnd)"), std::string::npos) << out;
  EXPECT_NE(out.find("(10,20,30,255)"), std::string::npos) << out;
}

// FFRASTER_GL_DEBUG's line for an error: the call number, the call as written with its
// arguments (each printed by its parameter's type in the prototype), the error, why.
TEST(GlTools, DebugPrintsEachErrorWithTheCall) {
  setenv("FFRASTER_GL_DEBUG", "1", 1);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  unsetenv("FFRASTER_GL_DEBUG");
  std::vector<std::uint8_t> buf(4 * 4 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
  testing::internal::CaptureStderr();
  glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);
  glBegin(GL_TRIANGLES);
  glViewport(0, 0, 1, 1);
  glEnd();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));  // the first error is kept
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  OSMesaDestroyContext(ctx);
  // glTexEnvi's param is a GLint in its prototype: printed as a number (the reason names it).
  EXPECT_EQ(err,
            "ffraster-gl: call 1 glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, 34478): GL_INVALID_ENUM: GL_DOT3_RGB is not a "
            "COMBINE_ALPHA function (no DOT3 for alpha)\n"
            "ffraster-gl: call 3 glViewport(0, 0, 1, 1): GL_INVALID_OPERATION: not allowed between glBegin and glEnd\n");
}

// Every kind of argument, line for line: enums by name (an unknown one in hex), GLboolean,
// masks by their bits, signed and unsigned integers, floats and doubles that read back exactly,
// pointers and NULL; a call forwarded from its ARB name; an entry point ffraster does not
// implement yet; and a context without FFRASTER_GL_DEBUG, which prints nothing.
TEST(GlTools, DebugPrintsTheArgumentsByTheirTypes) {
  setenv("FFRASTER_GL_DEBUG", "1", 1);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  unsetenv("FFRASTER_GL_DEBUG");
  std::vector<std::uint8_t> buf(4 * 4 * 4);
  ASSERT_TRUE(OSMesaMakeCurrent(ctx, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
  static const GLfloat vertices[] = {0, 0, 0};
  char pointer[32];
  std::snprintf(pointer, sizeof pointer, "%p", static_cast<const void*>(vertices));
  testing::internal::CaptureStderr();
  glEnable(0x1234);                                                         // 1: an enum no header names
  glTexEnvf(GL_TEXTURE_ENV, GL_COMBINE_RGB, 0.1f);                          // 2: a float
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | 0x8);                 // 3: a mask, one bit unnamed
  glVertexPointer(5, GL_FLOAT, 0, vertices);                                // 4: a pointer
  glVertexPointer(3, GL_FLOAT, -1, nullptr);                                // 5: NULL
  glOrtho(0, 0, -1, 1, 0.1, 100);                                           // 6: doubles
  glActiveTextureARB(GL_TEXTURE9);                                          // 7: the alias forwards
  glBindBuffer(0x1234, 4000000000u);                                        // 8: an unsigned integer
  glResetHistogram(GL_HISTOGRAM);                                           // 9: not implemented (imaging)
  for (int i = 0; i < 17; ++i) glPushAttrib(GL_ALL_ATTRIB_BITS);            // 10-26: the 17th overflows
  glBegin(GL_TRIANGLES);                                                    // 27
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);                        // 28: GLboolean
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT | GL_CLIENT_VERTEX_ARRAY_BIT);  // 29
  glEnd();                                                                  // 30
  glEnd();                                                                  // 31: no arguments
  const std::string err = testing::internal::GetCapturedStderr();
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(ctx);
  const std::string want = std::string() +
      "ffraster-gl: call 1 glEnable(0x1234): GL_INVALID_ENUM: 0x1234 is not a capability ffraster implements\n"
      "ffraster-gl: call 2 glTexEnvf(GL_TEXTURE_ENV, GL_COMBINE_RGB, 0.100000001): GL_INVALID_ENUM: GL_NONE is not a COMBINE_RGB function\n"
      "ffraster-gl: call 3 glClear(GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT|0x8): GL_INVALID_VALUE: glClear mask has bits other than the four "
      "buffer bits\n"
      "ffraster-gl: call 4 glVertexPointer(5, GL_FLOAT, 0, " + pointer + "): GL_INVALID_VALUE: array size not allowed\n"
      "ffraster-gl: call 5 glVertexPointer(3, GL_FLOAT, -1, NULL): GL_INVALID_VALUE: negative stride\n"
      "ffraster-gl: call 6 glOrtho(0, 0, -1, 1, 0.10000000000000001, 100): GL_INVALID_VALUE: glOrtho with l = r, b = t or n = f\n"
      "ffraster-gl: call 7 glActiveTexture(GL_TEXTURE9): GL_INVALID_ENUM: GL_TEXTURE9 is not GL_TEXTUREi for i < 8\n"
      "ffraster-gl: call 8 glBindBuffer(0x1234, 4000000000): GL_INVALID_ENUM: 0x1234 is not a buffer target\n"
      "ffraster-gl: call 9 glResetHistogram(GL_HISTOGRAM): GL_INVALID_OPERATION: glResetHistogram is not implemented by ffraster yet\n"
      "ffraster-gl: call 26 glPushAttrib(GL_ALL_ATTRIB_BITS): GL_STACK_OVERFLOW: the attribute stack is full\n"
      "ffraster-gl: call 28 glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE): GL_INVALID_OPERATION: not allowed between glBegin and glEnd\n"
      "ffraster-gl: call 29 glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT|GL_CLIENT_VERTEX_ARRAY_BIT): GL_INVALID_OPERATION: not allowed "
      "between glBegin and glEnd\n"
      "ffraster-gl: call 31 glEnd(): GL_INVALID_OPERATION: glEnd without glBegin\n";
  EXPECT_EQ(err, want);

  // Without the variable: the same calls print nothing.
  OSMesaContext quiet = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  ASSERT_TRUE(OSMesaMakeCurrent(quiet, buf.data(), GL_UNSIGNED_BYTE, 4, 4));
  testing::internal::CaptureStderr();
  glEnable(0x1234);
  glResetHistogram(GL_HISTOGRAM);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(quiet);
}

}  // namespace
