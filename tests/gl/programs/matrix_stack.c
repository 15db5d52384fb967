/* Matrix stacks: glPushMatrix/glPopMatrix nesting, glLoadMatrixf and glLoadMatrixd,
 * glMultMatrixf/d (a shear), on a small flat-coloured arrow drawn repeatedly. */
#include "harness.h"

const struct program_config config = {.width = 80, .height = 60, .depth_bits = 0};

static void arrow(float r, float g, float b) {
    glColor3f(r, g, b);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(0, 2);
    glEnd();
}

void draw(void) {
    harness_clear(0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-10, 10, -7.5, 7.5, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPushMatrix();
    glTranslatef(-6, 3, 0);
    arrow(1, 0, 0);
    glPushMatrix();
    glRotatef(-90, 0, 0, 1);
    glTranslatef(0, 3, 0);
    arrow(0, 1, 0);
    glPushMatrix();
    glScalef(0.5f, 0.5f, 1);
    glTranslatef(0, 5, 0);
    arrow(0, 0, 1);
    glPopMatrix();
    arrow(1, 1, 0); /* on top of the green one: pop restored it */
    glPopMatrix();
    glTranslatef(0, -6, 0);
    arrow(0, 1, 1);
    glPopMatrix();
    /* column-major: translate (5, 3) and scale 1.5 */
    static const GLfloat mf[16] = {1.5f, 0, 0, 0, 0, 1.5f, 0, 0, 0, 0, 1, 0, 5, 3, 0, 1};
    glLoadMatrixf(mf);
    arrow(1, 0, 1);
    static const GLdouble md[16] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 5, -4, 0, 1};
    glLoadMatrixd(md); /* rotate 90 degrees about z, at (5, -4) */
    arrow(1, 0.5f, 0);
    glLoadIdentity();
    glTranslatef(-1, -3, 0);
    static const GLfloat shear[16] = {1, 0, 0, 0, 0.8f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    glMultMatrixf(shear);
    arrow(0.6f, 0.6f, 1);
    static const GLdouble half[16] = {0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1};
    glMultMatrixd(half);
    arrow(1, 1, 1);
}
