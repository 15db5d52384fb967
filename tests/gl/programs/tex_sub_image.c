/* glTexSubImage2D: a 16x16 texture updated in three sub-rectangles (one at an odd offset and
 * size), drawn with GL_NEAREST and REPLACE. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 64, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    static GLubyte img[16 * 16 * 4];
    harness_pattern(img, 16);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    GLubyte patch[5 * 3 * 4];
    for (int i = 0; i < 15; ++i) {
        patch[4 * i] = (GLubyte)(i * 17), patch[4 * i + 1] = 0, patch[4 * i + 2] = 255;
        patch[4 * i + 3] = 255;
    }
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 9, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 10, 2, 3, 5, GL_RGBA, GL_UNSIGNED_BYTE, patch);
    const GLubyte one[4] = {255, 255, 255, 255};
    glTexSubImage2D(GL_TEXTURE_2D, 0, 15, 15, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    harness_tex_quad(0, 0, 64, 64, 0, 0, 1, 1);
}
