/* Buffer objects (GL 1.5): vertex and colour data in one GL_ARRAY_BUFFER (offsets as
 * pointers), indices in a GL_ELEMENT_ARRAY_BUFFER, glDrawElements and glDrawArrays from
 * them; unbinding returns to client memory. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    static const GLfloat data[] = {/* positions, 6 vertices */ 4,
                                   4,
                                   40,
                                   6,
                                   44,
                                   40,
                                   6,
                                   36,
                                   22,
                                   22,
                                   52,
                                   20,
                                   /* colours */ 1,
                                   0,
                                   0,
                                   0,
                                   1,
                                   0,
                                   0,
                                   0,
                                   1,
                                   1,
                                   1,
                                   0,
                                   1,
                                   1,
                                   1,
                                   0,
                                   1,
                                   1};
    static const GLubyte idx[] = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
    GLuint buf[2];
    glGenBuffers(2, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof data, data, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, (const void*)0);
    glColorPointer(3, GL_FLOAT, 0, (const void*)(12 * sizeof(GLfloat)));
    glDrawElements(GL_TRIANGLES, 12, GL_UNSIGNED_BYTE, (const void*)0);
    glTranslatef(40, 4, 0);
    glDrawElements(GL_LINE_LOOP, 4, GL_UNSIGNED_BYTE, (const void*)(3 * sizeof(GLubyte)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glTranslatef(10, -2, 0);
    glPointSize(3);
    glDrawArrays(GL_POINTS, 0, 6);
    glBindBuffer(GL_ARRAY_BUFFER, 0); /* back to client memory */
    static const GLfloat tri[] = {80, 40, 94, 44, 86, 47};
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(1, 0.5f, 0);
    glVertexPointer(2, GL_FLOAT, 0, tri);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDeleteBuffers(2, buf);
}
