/* Client arrays: glVertexPointer + glColorPointer (float and unsigned byte colours, with a
 * stride) drawn with glDrawArrays as GL_TRIANGLES, GL_TRIANGLE_STRIP (from a first index)
 * and GL_LINE_LOOP. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    static const GLfloat pos[8][2] = {{4, 4},   {28, 6}, {14, 30}, {34, 4},
                                      {36, 30}, {52, 6}, {54, 32}, {66, 8}};
    static const GLfloat col[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                      {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDrawArrays(GL_TRIANGLE_STRIP, 3, 5);
    /* interleaved-by-hand: x, y, then RGBA bytes, stride 12 */
    struct vtx {
        GLfloat x, y;
        GLubyte rgba[4];
    };
    static const struct vtx loop[5] = {{70.3f, 20.2f, {255, 0, 0, 255}},
                                       {92.3f, 24.7f, {0, 255, 0, 255}},
                                       {88.2f, 44.3f, {0, 0, 255, 255}},
                                       {74.3f, 46.2f, {255, 255, 0, 255}},
                                       {64.2f, 34.3f, {0, 255, 255, 255}}};
    glVertexPointer(2, GL_FLOAT, sizeof(struct vtx), &loop[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(struct vtx), loop[0].rgba);
    glDrawArrays(GL_LINE_LOOP, 0, 5);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.5f, 0.5f, 0.5f); /* colour array disabled: the current colour */
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glPointSize(3);
    glDrawArrays(GL_POINTS, 0, 8);
    glDisableClientState(GL_VERTEX_ARRAY);
}
