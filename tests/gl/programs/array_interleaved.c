/* glInterleavedArrays: GL_C3F_V3F (triangles), GL_C4UB_V2F (a strip) and GL_T2F_V3F
 * (a textured quad) drawn with glDrawArrays. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 40, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    static const GLfloat c3v3[] = {1, 0, 0, 2,  2,  0, 0, 1, 0, 28, 4,  0, 0, 0, 1, 14, 36, 0,
                                   1, 1, 1, 20, 38, 0, 1, 1, 0, 30, 20, 0, 0, 1, 1, 30, 38, 0};
    glInterleavedArrays(GL_C3F_V3F, 0, c3v3);
    glDrawArrays(GL_TRIANGLES, 0, 6);
    struct c4ub_v2f {
        GLubyte c[4];
        GLfloat x, y;
    };
    static const struct c4ub_v2f strip[6] = {
        {{255, 0, 0, 255}, 34, 4},    {{255, 255, 0, 255}, 36, 36}, {{0, 255, 0, 255}, 46, 6},
        {{0, 255, 255, 255}, 48, 34}, {{0, 0, 255, 255}, 60, 4},    {{255, 0, 255, 255}, 62, 36}};
    glInterleavedArrays(GL_C4UB_V2F, sizeof(struct c4ub_v2f), strip);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
    GLubyte img[8 * 8 * 4];
    harness_pattern(img, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    static const GLfloat t2v3[] = {0, 0, 66.25f, 4.25f,  0, 1, 0, 94.25f, 4.25f,  0,
                                   1, 1, 94.25f, 36.25f, 0, 0, 1, 66.25f, 36.25f, 0};
    glInterleavedArrays(GL_T2F_V3F, 0, t2v3); /* also disables the colour array */
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}
