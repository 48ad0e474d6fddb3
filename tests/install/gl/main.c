/* tests/install/gl/main.c — a C program drawing through the installed libffraster-gl
 * (tests/install_test.sh): an OSMesa context, one red triangle over a blue clear, glReadPixels. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <string.h>

int main(void) {
  enum { W = 16, H = 16 };
  static unsigned char buffer[W * H * 4], pixel[4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
    printf("OSMesa: no context\n");
    return 1;
  }
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 0.0f, 0.0f);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(-1.0f, 1.0f);
  glEnd();
  glFinish();
  /* (3, 3) is inside the lower-left half, (12, 12) outside it. */
  glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  if (memcmp(pixel, "\xff\x00\x00\xff", 4) != 0) {
    printf("glReadPixels (3, 3): %d %d %d %d, expected 255 0 0 255\n", pixel[0], pixel[1], pixel[2], pixel[3]);
    return 1;
  }
  glReadPixels(12, 12, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  if (memcmp(pixel, "\x00\x00\xff\xff", 4) != 0) {
    printf("glReadPixels (12, 12): %d %d %d %d, expected 0 0 255 255\n", pixel[0], pixel[1], pixel[2], pixel[3]);
    return 1;
  }
  if (glGetError() != GL_NO_ERROR) {
    printf("glGetError: not GL_NO_ERROR\n");
    return 1;
  }
  printf("ffraster GL consumer: ok (GL_RENDERER %s)\n", (const char*)glGetString(GL_RENDERER));
  OSMesaDestroyContext(ctx);
  return 0;
}
