/* Display lists recording state: colour, shade model, lighting enable, light and material
 * parameters, line width and point size inside lists; the state persists after the call. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glNewList(1, GL_COMPILE); /* lighting setup */
    const GLfloat pos[4] = {-1, 1, 2, 0}, diff[4] = {0.9f, 0.7f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_FLAT);
    glEndList();
    glNewList(2, GL_COMPILE); /* back to unlit smooth, a colour, wide lines, big points */
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glColor3f(0.2f, 1, 0.6f);
    glLineWidth(3);
    glPointSize(4);
    glEndList();
    glPushMatrix();
    glTranslatef(-2, 0, 0);
    glCallList(1);
    harness_sphere(1.2f, 10, 8); /* lit, flat, from the list's state */
    glPopMatrix();
    glCallList(2);
    glBegin(GL_LINES); /* colour, width from list 2 */
    glVertex3f(0.5f, -1, 0);
    glVertex3f(3, 1, 0);
    glEnd();
    glBegin(GL_POINTS);
    glVertex3f(1, 1, 0);
    glColor3f(1, 0, 0);
    glVertex3f(3, -1, 0);
    glEnd();
}
