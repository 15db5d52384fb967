/* SPDX-License-Identifier: MIT */
/* main() of every GL diff-suite program: `prog OUT.rgba` makes an OSMesa context of the
 * program's size and depth bits current on a malloc'd RGBA8 buffer (row 0 at the bottom,
 * OSMesa's default), runs draw(), glFinish(), checks glGetError() and writes the raw bytes. */
#include "harness.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

void harness_clear(float r, float g, float b) {
    glViewport(0, 0, config.width, config.height);
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | (config.depth_bits ? GL_DEPTH_BUFFER_BIT : 0));
}

void harness_pixel_ortho(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, config.width, 0.0, config.height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.rgba\n", argv[0]);
        return 2;
    }
    if (config.width < 1 || config.width > 256 || config.height < 1 || config.height > 256) {
        fprintf(stderr, "bad program size %dx%d\n", config.width, config.height);
        return 2;
    }
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, config.depth_bits, 0, 0, NULL);
    if (!ctx) {
        fprintf(stderr, "OSMesaCreateContextExt(depth %d) failed\n", config.depth_bits);
        return 1;
    }
    const size_t size = (size_t)config.width * (size_t)config.height * 4;
    unsigned char* pixels = calloc(size, 1);
    if (!pixels) return 1;
    if (!OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, config.width, config.height)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    draw();
    glFinish();
    const GLenum err = glGetError();
    OSMesaDestroyContext(ctx);
    if (err != GL_NO_ERROR && !config.expect_errors) {
        fprintf(stderr, "GL error 0x%x\n", err);
        free(pixels);
        return 1;
    }
    FILE* f = fopen(argv[1], "wb");
    if (!f) {
        perror(argv[1]);
        free(pixels);
        return 1;
    }
    const int ok = fwrite(pixels, 1, size, f) == size;
    free(pixels);
    return fclose(f) == 0 && ok ? 0 : 1;
}
