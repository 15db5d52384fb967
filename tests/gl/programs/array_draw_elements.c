/* glDrawElements with GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT and GL_UNSIGNED_INT indices (a
 * grid of shared vertices as triangles, a quad strip and lines), and glDrawRangeElements. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 40, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    GLfloat pos[12][2], col[12][3];
    for (int i = 0; i < 12; ++i) {
        pos[i][0] = 2.0f + 9.0f * (float)(i % 4);
        pos[i][1] = 3.0f + 15.0f * (float)(i / 4) + (float)(i % 2);
        col[i][0] = (float)(i % 4) / 3.0f, col[i][1] = (float)(i / 4) / 2.0f;
        col[i][2] = 1.0f - (float)(i % 3) / 2.0f;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    static const GLubyte tris[] = {0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 5, 6, 10, 5, 10, 9, 2, 3, 7};
    glDrawElements(GL_TRIANGLES, sizeof tris, GL_UNSIGNED_BYTE, tris);
    glTranslatef(32, 0, 0);
    static const GLushort strip[] = {8, 4, 9, 5, 10, 6, 11, 7};
    glDrawElements(GL_QUAD_STRIP, 8, GL_UNSIGNED_SHORT, strip);
    glTranslatef(32, 0, 0);
    static const GLuint lines[] = {0, 11, 3, 8, 1, 9, 2, 10, 4, 7};
    glDrawElements(GL_LINES, 10, GL_UNSIGNED_INT, lines);
    glTranslatef(32, 0, 0);
    static const GLushort fan[] = {5, 0, 1, 2, 6, 10, 9, 8, 4, 0};
    glDrawRangeElements(GL_TRIANGLE_FAN, 0, 10, 10, GL_UNSIGNED_SHORT, fan);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}
