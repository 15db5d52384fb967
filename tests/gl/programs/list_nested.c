/* Nested display lists: a list calling another list (three levels), a list that calls a
 * list defined only after it was compiled (resolved at execution), and a transform inside
 * the inner list that accumulates. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    harness_pixel_ortho();
    glNewList(10, GL_COMPILE); /* level 3: a square, then step right */
    glBegin(GL_QUADS);
    glVertex2f(0, 0);
    glVertex2f(8, 0);
    glVertex2f(8, 8);
    glVertex2f(0, 8);
    glEnd();
    glTranslatef(10, 0, 0);
    glEndList();
    glNewList(11, GL_COMPILE); /* level 2: two squares in the current colour */
    glCallList(10);
    glCallList(10);
    glEndList();
    glNewList(12, GL_COMPILE); /* level 1: colours around level 2, and list 13 (undefined yet) */
    glColor3f(1, 0.5f, 0);
    glCallList(11);
    glColor3f(0, 0.7f, 1);
    glCallList(11);
    glCallList(13);
    glEndList();
    glNewList(13, GL_COMPILE);
    glColor3f(1, 1, 1);
    glCallList(10);
    glEndList();
    glTranslatef(3, 4, 0);
    glPushMatrix();
    glCallList(12);
    glPopMatrix();
    glTranslatef(0, 14, 0);
    glScalef(0.9f, 1.5f, 1);
    glCallList(12);
}
