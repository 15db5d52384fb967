/* SPDX-License-Identifier: MIT */
/* A small OSMesa program, built by tests/install against an installed softgl (CMake package
 * and pkg-config): renders a depth-tested, smooth-shaded scene into a 64x64 RGBA buffer and
 * writes it as a binary PPM to argv[1]. Written for Mesa's OSMesa; links with -lsoftgl. */
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 64, H = 64 };

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.ppm\n", argv[0]);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char* rgba = calloc(W * H, 4);
    if (!ctx || !rgba || !OSMesaMakeCurrent(ctx, rgba, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0); /* row 0 at the top, as PPM stores it */
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    gluPerspective(45.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0), glVertex3f(-1, -1, 0);
    glColor3f(0, 1, 0), glVertex3f(1, -1, 0);
    glColor3f(0, 0, 1), glVertex3f(0, 1, 0);
    glColor3f(1, 1, 0), glVertex3f(-1, 0.5f, -1);
    glColor3f(1, 1, 0), glVertex3f(1, 0.5f, 1);
    glColor3f(0, 1, 1), glVertex3f(0, -1.2f, 0);
    glEnd();
    glFinish();
    const GLenum err = glGetError();
    FILE* f = fopen(argv[1], "wb");
    if (!f) return 1;
    fprintf(f, "P6\n%d %d\n255\n", W, H);
    for (int i = 0; i < W * H; ++i) fwrite(rgba + 4 * i, 1, 3, f);
    const int ok = fclose(f) == 0 && err == GL_NO_ERROR;
    OSMesaDestroyContext(ctx);
    free(rgba);
    return ok ? 0 : 1;
}
