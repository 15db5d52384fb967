/* SPDX-License-Identifier: MIT */
/* gluScaleImage and gluBuild2DMipmaps results (read back with glGetTexImage) printed as
 * text; built against Mesa (libOSMesa + libGLU) and against libsoftgl, and the two outputs
 * must be identical (tests/texture/CMakeLists.txt). */
#include <GL/osmesa.h>
#include <GL/glu.h>
#include <stdio.h>
int main(void) {
  static unsigned char fb[16*16*4];
  OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  OSMesaMakeCurrent(c, fb, GL_UNSIGNED_BYTE, 16, 16);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glPixelStorei(GL_PACK_ALIGNMENT, 1);
  unsigned char ramp[2] = {0, 255}, up[4];
  gluScaleImage(GL_LUMINANCE, 2, 1, GL_UNSIGNED_BYTE, ramp, 4, 1, GL_UNSIGNED_BYTE, up);
  printf("up %d %d %d %d\n", up[0], up[1], up[2], up[3]);
  unsigned char four[4] = {10, 11, 20, 21}, one;
  gluScaleImage(GL_LUMINANCE, 2, 2, GL_UNSIGNED_BYTE, four, 1, 1, GL_UNSIGNED_BYTE, &one);
  printf("one %d\n", one);
  unsigned char src[5*3]; for (int i = 0; i < 15; i++) src[i] = (unsigned char)(i * 17);
  unsigned char dst[3*2];
  gluScaleImage(GL_LUMINANCE, 5, 3, GL_UNSIGNED_BYTE, src, 3, 2, GL_UNSIGNED_BYTE, dst);
  printf("down"); for (int i = 0; i < 6; i++) printf(" %d", dst[i]); printf("\n");
  /* mipmaps of a 6x5 gradient */
  unsigned char img[6*5]; for (int i = 0; i < 30; i++) img[i] = (unsigned char)(i * 8 + 3);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_LUMINANCE, 6, 5, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
  for (int l = 0; l < 4; l++) { GLint w, h; glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &w); glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &h);
    unsigned char out[64]; glGetTexImage(GL_TEXTURE_2D, l, GL_LUMINANCE, GL_UNSIGNED_BYTE, out);
    printf("L%d %dx%d:", l, w, h); for (int i = 0; i < w*h; i++) printf(" %d", out[i]); printf("\n"); }
  return 0;
}
