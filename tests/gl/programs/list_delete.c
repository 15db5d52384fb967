/* glDeleteLists: a range of lists deleted (calling a deleted list draws nothing), a list
 * redefined by a second glNewList with the same name, and glIsList before/after. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 32, .depth_bits = 0};

static void bar(float r, float g, float b) {
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex2f(0, 0);
    glVertex2f(8, 0);
    glVertex2f(8, 20);
    glVertex2f(0, 20);
    glEnd();
    glTranslatef(12, 0, 0);
}

void draw(void) {
    harness_clear(0.2f, 0.2f, 0.2f);
    harness_pixel_ortho();
    const GLuint base = glGenLists(4);
    for (GLuint i = 0; i < 4; ++i) {
        glNewList(base + i, GL_COMPILE);
        bar(0.25f * (float)(i + 1), 0.5f, 1.0f - 0.25f * (float)i);
        glEndList();
    }
    glNewList(base + 3, GL_COMPILE); /* redefined: now yellow */
    bar(1, 1, 0);
    glEndList();
    glDeleteLists(base + 1, 2);
    glTranslatef(2, 10, 0);
    for (GLuint i = 0; i < 4; ++i) glCallList(base + i); /* 1 and 2 draw nothing, no step */
    glLoadIdentity();
    GLboolean is[4]; /* glIsList is not allowed between glBegin and glEnd */
    for (GLuint i = 0; i < 4; ++i) is[i] = glIsList(base + i);
    glBegin(GL_QUADS); /* glIsList markers along the bottom */
    for (GLuint i = 0; i < 4; ++i) {
        glColor3f(is[i] ? 1.0f : 0.0f, 0.2f, is[i] ? 0.0f : 1.0f);
        glVertex2f(50.0f + 10.0f * (float)i, 2);
        glVertex2f(58.0f + 10.0f * (float)i, 2);
        glVertex2f(58.0f + 10.0f * (float)i, 8);
        glVertex2f(50.0f + 10.0f * (float)i, 8);
    }
    glEnd();
}
