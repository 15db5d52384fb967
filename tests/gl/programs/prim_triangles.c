/* GL_TRIANGLES: several smooth triangles of both windings, sharing edges, one clipped. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(2.5f, 3.0f);
    glColor3f(0, 1, 0);
    glVertex2f(30.0f, 5.5f);
    glColor3f(0, 0, 1);
    glVertex2f(12.25f, 30.0f);
    /* shares the edge (30, 5.5)-(12.25, 30), clockwise */
    glColor3f(1, 1, 0);
    glVertex2f(30.0f, 5.5f);
    glColor3f(0, 1, 1);
    glVertex2f(12.25f, 30.0f);
    glColor3f(1, 0, 1);
    glVertex2f(36.0f, 28.0f);
    /* partly outside the viewport */
    glColor3f(1, 1, 1);
    glVertex2f(40.0f, 20.0f);
    glColor3f(1, 0.5f, 0);
    glVertex2f(80.0f, 30.0f);
    glColor3f(0.2f, 0.4f, 1);
    glVertex2f(50.0f, 60.0f);
    glEnd();
}
