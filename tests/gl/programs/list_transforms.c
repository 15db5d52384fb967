/* Display lists recording transforms: glPushMatrix/glRotatef/glTranslatef/glPopMatrix and
 * glMultMatrixf inside a list, called in a loop to build a ring of cubes-like quads, and a
 * list that changes the projection matrix via glMatrixMode. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 64, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0.15f);
    glEnable(GL_DEPTH_TEST);
    glNewList(1, GL_COMPILE); /* one spoke: push, move out, draw, pop, then turn 30 degrees */
    glPushMatrix();
    glTranslatef(0.9f, 0, 0);
    glRotatef(45, 1, 0, 0);
    glBegin(GL_QUADS);
    glColor3f(1, 0.6f, 0.2f);
    glVertex3f(-0.22f, -0.22f, 0);
    glVertex3f(0.22f, -0.22f, 0);
    glColor3f(0.2f, 0.6f, 1);
    glVertex3f(0.22f, 0.22f, 0);
    glVertex3f(-0.22f, 0.22f, 0);
    glEnd();
    glPopMatrix();
    glRotatef(30, 0, 0, 1);
    glEndList();
    glNewList(2, GL_COMPILE); /* the projection, recorded */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.3, 0.3, -0.2, 0.2, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glEndList();
    static const GLfloat tilt[16] = {1, 0, 0, 0, 0, 0.8f, 0.6f, 0, 0, -0.6f, 0.8f, 0, 0, 0, -5, 1};
    glNewList(3, GL_COMPILE);
    glLoadIdentity();
    glMultMatrixf(tilt);
    glEndList();
    glCallList(2);
    glCallList(3);
    for (int i = 0; i < 12; ++i) glCallList(1);
    /* the list's push/pop kept the matrix: after 12 turns of 30 degrees we are back */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glVertex3f(-0.3f, -0.2f, 0);
    glVertex3f(0.3f, -0.2f, 0);
    glVertex3f(0, 0.4f, 0);
    glEnd();
}
