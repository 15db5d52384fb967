/* The lecture's GLUT display-list program ("Kitty on your lap"), drawn through OSMesa: list 1
 * holds a GL_POLYGON and a glTranslatef(0.1, 0, 0); disp() calls it ten times with red rising
 * from 0 to 0.9, so each triangle lands 0.1 to the right of the last. 400x300 became 160x120. */
#include "harness.h"

const struct program_config config = {.width = 160, .height = 120, .depth_bits = 0};

static void setDispList(void) {
    glNewList(1, GL_COMPILE);
    glBegin(GL_POLYGON);
    glVertex2f(-1.2, -0.9);
    glVertex2f(0.6, -0.9);
    glVertex2f(-0.3, 0.9);
    glEnd();
    glTranslatef(0.1, 0, 0);
    glEndList();
}

static void disp(void) {
    float f;
    glClear(GL_COLOR_BUFFER_BIT);
    glPushMatrix();
    for (f = 0; f < 1; f += 0.1) {
        glColor3f(f, 0, 0);
        glCallList(1);
    }
    glPopMatrix();
    glFlush();
}

void draw(void) {
    /* GLUT's defaults: a window-sized viewport, identity matrices, clear colour black */
    glViewport(0, 0, 160, 120);
    setDispList();
    disp();
}
