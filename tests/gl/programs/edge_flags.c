/* glEdgeFlag: a GL_POLYGON and GL_TRIANGLES in GL_LINE (and GL_POINT) mode draw only the
 * edges whose starting vertex had the edge flag set (a quad split into two triangles shows
 * no diagonal). A glNormal between a flag and its vertex leaves the flag as it is (softgl
 * stores the normal and the flag together). */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES); /* a quad as two triangles, the shared diagonal hidden */
    glColor3f(1, 0, 0);
    glEdgeFlag(GL_TRUE);
    glVertex2f(4.3f, 4.2f);
    glVertex2f(28.3f, 4.2f);
    glEdgeFlag(GL_FALSE);
    glNormal3f(0, 0, 1); /* lighting is off: only the flag matters */
    glVertex2f(28.3f, 28.2f);
    glColor3f(0, 1, 0);
    glEdgeFlag(GL_TRUE);
    glVertex2f(28.3f, 28.2f);
    glVertex2f(4.3f, 28.2f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(4.3f, 4.2f);
    glEnd();
    glBegin(GL_POLYGON); /* a pentagon missing two edges */
    glColor3f(0.3f, 0.6f, 1);
    glEdgeFlag(GL_TRUE);
    glVertex2f(36.3f, 6.2f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(58.3f, 8.2f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(60.3f, 30.2f);
    glVertex2f(48.3f, 43.1f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(34.3f, 28.2f);
    glEnd();
    glPointSize(3);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_TRIANGLES); /* points only at vertices with the flag set */
    glColor3f(1, 1, 0);
    glEdgeFlag(GL_TRUE);
    glVertex2f(8.3f, 38.2f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(26.3f, 36.2f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(16.3f, 45.2f);
    glEnd();
}
