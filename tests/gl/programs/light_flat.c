/* Flat-shaded lighting: glShadeModel(GL_FLAT) lights each facet with its provoking vertex's
 * normal, on a coarse sphere with a specular term. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 24};

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glShadeModel(GL_FLAT);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {-1, 1, 2, 0}, spec[4] = {0.6f, 0.6f, 0.6f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 8);
    glRotatef(-70, 1, 0, 0);
    harness_sphere(1.5f, 12, 8);
}
