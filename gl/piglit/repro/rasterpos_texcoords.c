/* texunits: glRasterPos2i does not set the current raster texture coordinates, and
 * GL_CURRENT_RASTER_TEXTURE_COORDS cannot be queried (raster position not implemented yet).
 * Build: cc rasterpos_texcoords.c -L BUILD/gl -lffraster-gl -Wl,-rpath,BUILD/gl (or -lOSMesa for Mesa) */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
int main(void) {
  static unsigned char buf[16 * 16 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
  OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 16, 16);
  const GLfloat tc[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  glMultiTexCoord4fv(GL_TEXTURE0, tc);
  glRasterPos2i(0, 0);
  printf("glRasterPos2i: error 0x%x\n", glGetError());
  GLfloat v[4] = {-1, -1, -1, -1};
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, v);
  printf("GL_CURRENT_RASTER_TEXTURE_COORDS: error 0x%x, (%g %g %g %g); expected 0x0, (0.25 0.5 0.75 1)\n",
         glGetError(), v[0], v[1], v[2], v[3]);
  OSMesaDestroyContext(ctx);
  return 0;
}
