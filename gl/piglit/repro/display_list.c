/* crossbar (probed): a quad compiled into a display list must not be drawn at glNewList time but
 * at glCallList. Before display lists ffraster drew it at once and nothing at glCallList; both
 * libraries now print no error and the expected pixel.
 * Build: cc display_list.c -L BUILD/gl -lffraster-gl -Wl,-rpath,BUILD/gl (or -lOSMesa for Mesa) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
int main(void) {
  static unsigned char buf[16 * 16 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
  OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16);
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glNewList(1, GL_COMPILE);
  glBegin(GL_QUADS);
  glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
  glEnd();
  glEndList();
  printf("after glEndList: error 0x%x\n", glGetError());
  glColor3f(0.5f, 0.5f, 0.5f);
  glCallList(1);
  printf("after glCallList: error 0x%x\n", glGetError());
  GLubyte p[4];
  glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  printf("pixel (8,8) = %u %u %u %u; expected 128 128 128 255 (or 127)\n", p[0], p[1], p[2], p[3]);
  OSMesaDestroyContext(ctx);
  return 0;
}
