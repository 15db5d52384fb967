/* Flat shading: a GL_QUAD_STRIP quad takes its last vertex's colour, GL_POLYGON its first, a
 * GL_TRIANGLE_FAN triangle its last. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 4; ++i) {
        glColor3f((float)i / 4.0f, 0.5f, 1.0f - (float)i / 4.0f);
        glVertex2i(4 + 7 * i, 4);
        glColor3f(0.3f, (float)i / 4.0f, 0.2f);
        glVertex2i(4 + 7 * i, 20);
    }
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0);
    glVertex2f(44.5f, 6.25f);
    glColor3f(1, 0, 0);
    glVertex2f(60.0f, 12.0f);
    glColor3f(0, 1, 0);
    glVertex2f(58.0f, 30.0f);
    glColor3f(0, 0, 1);
    glVertex2f(46.0f, 40.0f);
    glColor3f(1, 0, 1);
    glVertex2f(38.0f, 24.0f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0, 1, 1);
    glVertex2f(18, 34);
    glColor3f(1, 0, 0);
    glVertex2f(30, 30);
    glColor3f(0, 1, 0);
    glVertex2f(28, 44);
    glColor3f(0, 0, 1);
    glVertex2f(10, 45);
    glEnd();
}
