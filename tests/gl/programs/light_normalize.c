/* GL_NORMALIZE vs GL_RESCALE_NORMAL under a scaled modelview: spheres scaled by 0.5
 * (uniformly) with neither (too dark), GL_RESCALE_NORMAL, GL_NORMALIZE, and a non-uniform
 * scale with GL_NORMALIZE. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 40, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {-1, 1, 1, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    for (int i = 0; i < 4; ++i) {
        glPushMatrix();
        glTranslatef(-3.3f + 2.2f * (float)i, 0, 0);
        if (i == 3)
            glScalef(0.6f, 1.0f, 0.3f);
        else
            glScalef(0.5f, 0.5f, 0.5f);
        if (i == 1) glEnable(GL_RESCALE_NORMAL);
        if (i >= 2) glEnable(GL_NORMALIZE);
        harness_sphere(2.0f, 16, 12);
        glDisable(GL_RESCALE_NORMAL);
        glDisable(GL_NORMALIZE);
        glPopMatrix();
    }
}
