/* Vertex arrays compiled into a display list: glDrawArrays and glDrawElements inside
 * glNewList copy the array contents at compile time, so changing the client array afterwards
 * does not change what the list draws. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 40, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    /* a parallelogram with colours affine in the position: the image does not depend on how
     * the quad is split into triangles (Mesa splits GL_QUADS in display lists differently
     * from immediate draws; GL leaves it open) */
    GLfloat pos[4][2] = {{2.3f, 2.2f}, {26.3f, 4.2f}, {28.3f, 30.2f}, {4.3f, 28.2f}};
    GLfloat col[4][3] = {{1, 0, 0.2f}, {0.2f, 0.9f, 0.2f}, {0.1f, 1, 1}, {0.9f, 0.1f, 1}};
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(3, GL_FLOAT, 0, col);
    glNewList(1, GL_COMPILE);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    static const GLubyte idx[3] = {0, 1, 2};
    glNewList(2, GL_COMPILE);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
    glEndList();
    /* now change the arrays: the lists must not see it */
    for (int i = 0; i < 4; ++i) pos[i][1] += 6, col[i][0] = col[i][1] = col[i][2] = 0.4f;
    glCallList(1);
    glTranslatef(32, 0, 0);
    glCallList(2);
    glTranslatef(32, 0, 0);
    glDrawArrays(GL_QUADS, 0, 4); /* the changed arrays, drawn directly */
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}
