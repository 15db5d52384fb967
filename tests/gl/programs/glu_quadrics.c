/* GLU quadrics, GLU_FILL with smooth normals under one light: gluSphere, gluCylinder (a
 * cone), gluDisk with a hole and gluPartialDisk. */
#include <GL/glu.h>

#include "harness.h"

const struct program_config config = {.width = 128, .height = 40, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0.1f);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat lp[4] = {-1, 1, 2, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    GLUquadric* q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);
    glPushMatrix();
    glTranslatef(-3.3f, 0, 0);
    gluSphere(q, 1.0, 16, 12);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.1f, -0.8f, 0);
    glRotatef(-70, 1, 0, 0);
    gluCylinder(q, 0.9, 0.3, 1.8, 16, 3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.1f, 0, 0);
    glRotatef(-30, 1, 0, 0);
    gluDisk(q, 0.4, 1.0, 20, 3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(3.3f, 0, 0);
    glRotatef(20, 0, 1, 0);
    gluPartialDisk(q, 0.2, 1.0, 16, 2, 30, 250);
    glPopMatrix();
    gluDeleteQuadric(q);
}
