/* GL_QUADS: three smooth quads (one non-planar in colour), a trailing vertex ignored. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);
    glVertex2f(2, 2);
    glColor3f(0, 1, 0);
    glVertex2f(22, 4);
    glColor3f(0, 0, 1);
    glVertex2f(20, 22);
    glColor3f(1, 1, 1);
    glVertex2f(4, 20);

    glColor3f(1, 1, 0);
    glVertex2f(30.5f, 3.5f);
    glColor3f(1, 1, 0);
    glVertex2f(60.5f, 10.5f);
    glColor3f(0, 0, 0);
    glVertex2f(55.5f, 28.5f);
    glColor3f(0, 1, 1);
    glVertex2f(34.5f, 20.5f);

    glColor3f(0.5f, 0, 1);
    glVertex2f(10, 26);
    glColor3f(1, 0.5f, 0);
    glVertex2f(40, 30);
    glColor3f(0, 0.5f, 0.5f);
    glVertex2f(44, 46);
    glColor3f(1, 0, 0.5f);
    glVertex2f(6, 44);

    glVertex2f(50, 40); /* incomplete quad: ignored */
    glVertex2f(60, 40);
    glEnd();
}
