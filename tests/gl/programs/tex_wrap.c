/* Texture wrap modes: texture coordinates -1..2 with GL_REPEAT, GL_CLAMP (linear filter: the
 * border colour blends in at the edges), GL_CLAMP_TO_EDGE, and REPEAT in s with CLAMP_TO_EDGE
 * in t, under GL_NEAREST and GL_LINEAR. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 64, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    GLubyte img[8 * 8 * 4];
    harness_pattern(img, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    const GLfloat border[4] = {0.2f, 0.1f, 0.6f, 1};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    harness_pixel_ortho();
    static const GLenum wraps[4][2] = {{GL_REPEAT, GL_REPEAT},
                                       {GL_CLAMP, GL_CLAMP},
                                       {GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE},
                                       {GL_REPEAT, GL_CLAMP_TO_EDGE}};
    for (int row = 0; row < 2; ++row) {
        const GLint f = row ? GL_LINEAR : GL_NEAREST;
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, f);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, f);
        for (int i = 0; i < 4; ++i) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)wraps[i][0]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)wraps[i][1]);
            harness_tex_quad(2.25f + 32.0f * (float)i, 2.25f + 32.0f * (float)row,
                             30.25f + 32.0f * (float)i, 30.25f + 32.0f * (float)row, -1, -1, 2, 2);
        }
    }
}
