/* Texture magnification: an 8x8 pattern stretched over quads with GL_NEAREST (left) and
 * GL_LINEAR (right) GL_TEXTURE_MAG_FILTER, under a perspective tilt. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 64, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    GLubyte img[8 * 8 * 4];
    harness_pattern(img, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.2, 0.2, -0.1, 0.1, 0.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    for (int i = 0; i < 2; ++i) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, i ? GL_LINEAR : GL_NEAREST);
        glLoadIdentity();
        glTranslatef(i ? 0.9f : -0.9f, 0, -2.5f);
        glRotatef(-30, 1, 0, 0);
        glRotatef(i ? -15.0f : 15.0f, 0, 1, 0);
        harness_tex_quad(-0.8f, -0.8f, 0.8f, 0.8f, 0, 0, 1, 1);
    }
}
