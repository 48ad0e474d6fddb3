/* gl-1.0-no-op-paths: three of its nine "always fail" paths still draw.
 *   glLogicOp(GL_AND) + glEnable(GL_COLOR_LOGIC_OP): glLogicOp records GL_INVALID_OPERATION (not
 *     implemented), the enable is recorded with no effect; a white quad over black stays white
 *     (expected black: AND of white with black).
 *   glStencilFunc(GL_GREATER, 0, ~0) + glEnable(GL_STENCIL_TEST): likewise (stencil test, a later
 *     issue); expected nothing drawn (0 > 0 fails).
 *   glPolygonStipple(all zero) + glEnable(GL_POLYGON_STIPPLE): glPolygonStipple records
 *     GL_INVALID_OPERATION, glEnable(GL_POLYGON_STIPPLE) GL_INVALID_ENUM; expected nothing drawn.
 * Build: cc logicop_stipple.c -L BUILD/gl -lffraster-gl -Wl,-rpath,BUILD/gl (or -lOSMesa for Mesa) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

static void quad(void) {
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(1, 1); glVertex2f(-1, 1);
  glEnd();
}

static void probe(const char* what) {
  GLubyte p[4];
  glReadPixels(8, 8, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
  printf("%-16s pixel %3u %3u %3u (expected 0 0 0), first error 0x%x\n", what, p[0], p[1], p[2], glGetError());
  while (glGetError()) {}
}

int main(void) {
  static unsigned char buf[16 * 16 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16);
  glClearColor(0, 0, 0, 0);

  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glLogicOp(GL_AND);
  glEnable(GL_COLOR_LOGIC_OP);
  quad();
  probe("logic op AND");
  glDisable(GL_COLOR_LOGIC_OP);

  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glStencilFunc(GL_GREATER, 0, ~0u);
  glEnable(GL_STENCIL_TEST);
  quad();
  probe("stencil GREATER");
  glDisable(GL_STENCIL_TEST);

  glClear(GL_COLOR_BUFFER_BIT);
  GLubyte stipple[128];
  memset(stipple, 0, sizeof stipple);
  glPolygonStipple(stipple);
  glEnable(GL_POLYGON_STIPPLE);
  quad();
  probe("stipple all 0");

  OSMesaDestroyContext(ctx);
  return 0;
}
