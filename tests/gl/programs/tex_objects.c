/* Texture objects: glGenTextures, glBindTexture switching between three textures with their
 * own parameters (filters, wrap), rebinding the default texture 0, and glDeleteTextures. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 32, .depth_bits = 0};

void draw(void) {
    harness_clear(0.2f, 0.2f, 0.2f);
    harness_pixel_ortho();
    GLubyte img[8 * 8 * 4];
    harness_pattern(img, 8);
    const GLubyte red[4] = {255, 0, 0, 255},
                  blue[2 * 2 * 4] = {0,   0,   255, 255, 255, 255, 255, 255,
                                     255, 255, 255, 255, 0,   0,   255, 255};
    /* texture 0 (the default object) gets a 1x1 red image */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    GLuint t[3];
    glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, t[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    harness_tex_quad(2.25f, 2.25f, 30.25f, 30.25f, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    harness_tex_quad(34.25f, 2.25f, 62.25f, 30.25f, -0.5f, 0, 1.5f, 1);
    glBindTexture(GL_TEXTURE_2D, t[2]);
    harness_tex_quad(66.25f, 2.25f, 94.25f, 30.25f, 0, 0, 2, 2);
    glBindTexture(GL_TEXTURE_2D, 0);
    harness_tex_quad(98, 2, 110, 30, 0, 0, 1, 1);
    /* a deleted bound object reverts the binding to 0 */
    glBindTexture(GL_TEXTURE_2D, t[2]);
    glDeleteTextures(1, &t[2]);
    harness_tex_quad(114, 2, 126, 30, 0, 0, 1, 1);
}
