/* glCullFace BACK, FRONT and FRONT_AND_BACK with glFrontFace CCW and CW, on pairs of
 * triangles of both windings (one column per setting). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

static void pair(float x) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.2f, 0.2f); /* counter-clockwise */
    glVertex2f(x + 2, 4);
    glVertex2f(x + 20, 4);
    glVertex2f(x + 11, 20);
    glColor3f(0.2f, 0.4f, 1); /* clockwise */
    glVertex2f(x + 2, 26);
    glVertex2f(x + 11, 44);
    glVertex2f(x + 20, 26);
    glEnd();
}

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    harness_pixel_ortho();
    pair(0); /* culling disabled: both */
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    pair(24); /* CCW front, back culled: red only */
    glFrontFace(GL_CW);
    pair(48); /* CW front, back culled: blue only */
    glCullFace(GL_FRONT);
    pair(72); /* CW front culled: red only */
    glCullFace(GL_FRONT_AND_BACK);
    glFrontFace(GL_CCW);
    glBegin(GL_TRIANGLES); /* nothing at all */
    glColor3f(1, 1, 1);
    glVertex2f(30, 20);
    glVertex2f(70, 22);
    glVertex2f(50, 30);
    glEnd();
    /* points and lines are never culled */
    glBegin(GL_LINES);
    glColor3f(0, 1, 0);
    glVertex2f(1.3f, 45.7f);
    glVertex2f(94.7f, 45.7f);
    glEnd();
}
