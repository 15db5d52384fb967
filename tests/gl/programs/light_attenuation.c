/* Lighting: a positional light (w = 1) between a row of spheres with constant, linear and
 * quadratic attenuation (one row each). */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 72, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    static const float atten[3][3] = {{0.5f, 0, 0}, {0.2f, 0.4f, 0}, {0.3f, 0, 0.15f}};
    for (int row = 0; row < 3; ++row) {
        const GLfloat pos[4] = {-3.5f, 1.2f - 1.2f * (float)row, 1.0f, 1};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, atten[row][0]);
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, atten[row][1]);
        glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, atten[row][2]);
        for (int i = 0; i < 5; ++i) {
            glPushMatrix();
            glTranslatef(-3.0f + 1.5f * (float)i, 1.2f - 1.2f * (float)row, 0);
            harness_sphere(0.5f, 12, 8);
            glPopMatrix();
        }
    }
}
