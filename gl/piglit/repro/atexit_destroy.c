/* ffraster: OSMesaDestroyContext called from an atexit handler, with a draw still pending,
 * crashes (use after free): exit() runs the thread_local destructors (__call_tls_dtors) before
 * the atexit handlers, so the flush in OSMesaDestroyContext -> Context::finish -> ffr::draw
 * reuses raster's thread-local GeometryChunk (raster/draw.cpp) after its destructor freed its
 * storage (valgrind: invalid write in emit(), block freed by ~GeometryChunk from
 * __call_tls_dtors). Found by crossbar -auto, which ends with a draw pending.
 * Mesa's libOSMesa crashes on this program too (inside its own teardown, llvmpipe), so GL from
 * an atexit handler is fragile everywhere; the stand-in destroys its context before exit().
 * Build: cc atexit_destroy.c -L BUILD/gl -lffraster-gl -Wl,-rpath,BUILD/gl */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
static OSMesaContext ctx;
static unsigned char buf[64 * 64 * 4];
static void destroy(void) { OSMesaDestroyContext(ctx); puts("destroyed"); }
static void triangle(void) {
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1); glVertex2f(1, -1); glVertex2f(0, 1);
  glEnd();
}
int main(void) {
  ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
  OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64);
  atexit(destroy);
  triangle();
  glFinish();   /* first draw executes: the thread_local scratch is constructed */
  triangle();   /* second draw stays pending */
  return 0;     /* exit: TLS destructors, then destroy() -> flush -> crash */
}
