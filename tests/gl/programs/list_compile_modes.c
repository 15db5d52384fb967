/* Display lists: GL_COMPILE records without drawing, GL_COMPILE_AND_EXECUTE draws while
 * recording; both lists are then called again at other places; glIsList and glGenLists. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

static void triangle(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.3f, 0.1f);
    glVertex2f(0, 0);
    glColor3f(0.1f, 1, 0.3f);
    glVertex2f(18, 0);
    glColor3f(0.2f, 0.3f, 1);
    glVertex2f(9, 18);
    glEnd();
}

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    const GLuint base = glGenLists(2);
    glTranslatef(3, 3, 0);
    glNewList(base, GL_COMPILE); /* not drawn now */
    triangle();
    glEndList();
    glTranslatef(24, 0, 0);
    glNewList(base + 1, GL_COMPILE_AND_EXECUTE); /* drawn now at x = 27 */
    glScalef(0.5f, 1, 1);
    triangle();
    glEndList();
    glLoadIdentity();
    glTranslatef(51, 3, 0);
    glCallList(base); /* full-size at x = 51 */
    glLoadIdentity();
    glTranslatef(75, 3, 0);
    glCallList(base + 1); /* half width at x = 75 */
    /* a row of markers: one quad per list that exists */
    glLoadIdentity();
    int exists[4]; /* glIsList is not allowed between glBegin and glEnd */
    for (GLuint i = 0; i < 4; ++i) exists[i] = glIsList(base + i - 1) == GL_TRUE;
    glBegin(GL_QUADS);
    for (GLuint i = 0; i < 4; ++i) {
        glColor3f(exists[i] ? 1.0f : 0.3f, exists[i] ? 1.0f : 0.0f, 0);
        glVertex2f(4.0f + 10.0f * (float)i, 30);
        glVertex2f(12.0f + 10.0f * (float)i, 30);
        glVertex2f(12.0f + 10.0f * (float)i, 40);
        glVertex2f(4.0f + 10.0f * (float)i, 40);
    }
    glEnd();
}
