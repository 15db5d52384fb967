/* glPixelStorei unpacking: GL_UNPACK_ALIGNMENT 1 with 3-byte RGB rows of odd width, and
 * GL_UNPACK_ROW_LENGTH / GL_UNPACK_SKIP_ROWS / GL_UNPACK_SKIP_PIXELS picking a sub-rectangle
 * out of a bigger client image (three quads). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 32, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    /* 5x3 RGB, tightly packed (15 bytes a row) */
    GLubyte rgb[3][5][3];
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x)
            rgb[y][x][0] = (GLubyte)(50 * x), rgb[y][x][1] = (GLubyte)(120 * y),
            rgb[y][x][2] = (GLubyte)(x == y ? 255 : 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 5, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    harness_tex_quad(2, 2, 30, 30, 0, 0, 1, 1);
    /* the same data with the default alignment 4 would read rows at 16-byte strides: give it
     * rows padded to 16 bytes */
    GLubyte padded[3][16];
    for (int y = 0; y < 3; ++y)
        for (int b = 0; b < 16; ++b) padded[y][b] = b < 15 ? ((GLubyte*)rgb[y])[b] : 0x77;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 5, 3, 0, GL_RGB, GL_UNSIGNED_BYTE, padded);
    harness_tex_quad(34, 2, 62, 30, 0, 0, 1, 1);
    /* a 4x4 window at (3, 2) of a 10x8 RGBA image */
    static GLubyte big[8][10][4];
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 10; ++x)
            big[y][x][0] = (GLubyte)(25 * x), big[y][x][1] = (GLubyte)(30 * y),
            big[y][x][2] = (GLubyte)((x + y) % 2 ? 200 : 40), big[y][x][3] = 255;
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 10);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, big);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    harness_tex_quad(66, 2, 94, 30, 0, 0, 1, 1);
}
