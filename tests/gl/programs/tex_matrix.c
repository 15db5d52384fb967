/* The texture matrix: glMatrixMode(GL_TEXTURE) rotates, scales and translates texture
 * coordinates of the same quad (and glPushMatrix/glPopMatrix on the texture stack). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 32, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    GLubyte img[8 * 8 * 4];
    harness_pattern(img, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    harness_tex_quad(2.25f, 2.25f, 30.25f, 30.25f, 0, 0, 1, 1);
    glPushMatrix();
    glTranslatef(0.5f, 0.5f, 0);
    glRotatef(30, 0, 0, 1);
    glScalef(1.5f, 0.75f, 1);
    glTranslatef(-0.5f, -0.5f, 0);
    harness_tex_quad(34.25f, 2.25f, 62.25f, 30.25f, 0, 0, 1, 1);
    glPopMatrix();
    glTranslatef(0.25f, 0, 0);
    harness_tex_quad(66.25f, 2.25f, 94.25f, 30.25f, 0, 0, 1, 1);
    glMatrixMode(GL_MODELVIEW);
}
