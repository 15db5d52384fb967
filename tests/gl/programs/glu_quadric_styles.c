/* GLU quadric draw styles, unlit: GLU_LINE, GLU_POINT and GLU_SILHOUETTE for a sphere, a
 * cylinder, a disk and a partial disk (one row each), and GLU_INSIDE orientation. */
#include <GL/glu.h>

#include "harness.h"

const struct program_config config = {.width = 128, .height = 96, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-4.4, 4.4, -3.3, 3.3, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    GLUquadric* q = gluNewQuadric();
    static const GLenum styles[3] = {GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
    for (int row = 0; row < 3; ++row) {
        gluQuadricDrawStyle(q, styles[row]);
        gluQuadricOrientation(q, row == 2 ? GLU_INSIDE : GLU_OUTSIDE);
        const float y = 2.2f - 2.2f * (float)row;
        glColor3f(1, 0.4f + 0.3f * (float)row, 0.2f);
        glLoadIdentity();
        glTranslatef(-3.3f, y, 0);
        glRotatef(60, 1, 0, 0);
        gluSphere(q, 0.9, 10, 6);
        glColor3f(0.2f, 1, 0.4f);
        glLoadIdentity();
        glTranslatef(-1.1f, y - 0.6f, 0);
        glRotatef(-60, 1, 0, 0);
        gluCylinder(q, 0.8, 0.4, 1.4, 10, 2);
        glColor3f(0.4f, 0.6f, 1);
        glLoadIdentity();
        glTranslatef(1.1f, y, 0);
        gluDisk(q, 0.3, 0.9, 12, 2);
        glColor3f(1, 1, 0.3f);
        glLoadIdentity();
        glTranslatef(3.3f, y, 0);
        gluPartialDisk(q, 0.3, 0.9, 10, 2, 45, 200);
    }
    gluDeleteQuadric(q);
}
