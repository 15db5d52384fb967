/* A smooth-shaded RGB triangle under glOrtho. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-0.9f, -0.8f);
    glColor3f(0, 1, 0);
    glVertex2f(0.85f, -0.6f);
    glColor3f(0, 0, 1);
    glVertex2f(-0.1f, 0.9f);
    glEnd();
}
