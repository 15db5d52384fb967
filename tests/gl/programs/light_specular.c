/* Lighting: specular highlights with shininess 5, 20, 80 (and the default viewer at
 * infinity), white light over dark-red diffuse spheres. */
#include "harness.h"

const struct program_config config = {.width = 120, .height = 48, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {-2, 3, 4, 0}, white[4] = {1, 1, 1, 1};
    const GLfloat diff[4] = {0.5f, 0.1f, 0.1f, 1}, spec[4] = {0.9f, 0.9f, 0.7f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    static const float shininess[3] = {5, 20, 80};
    for (int i = 0; i < 3; ++i) {
        glMaterialf(GL_FRONT, GL_SHININESS, shininess[i]);
        glPushMatrix();
        glTranslatef(-2.4f + 2.4f * (float)i, 0, 0);
        harness_sphere(1.1f, 24, 16);
        glPopMatrix();
    }
}
