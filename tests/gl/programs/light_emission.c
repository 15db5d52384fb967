/* Lighting: GL_EMISSION adds a constant colour: an emissive sphere with no lights enabled,
 * one with emission plus a diffuse light, and one with emission saturating to white. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 40, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    const GLfloat pos[4] = {1, 1, 1, 0}, none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    static const GLfloat emi[3][4] = {
        {0.1f, 0.3f, 0.6f, 1}, {0.3f, 0.1f, 0.1f, 1}, {0.8f, 0.7f, 0.6f, 1}};
    for (int i = 0; i < 3; ++i) {
        if (i) glEnable(GL_LIGHT0);
        glMaterialfv(GL_FRONT, GL_EMISSION, emi[i]);
        glPushMatrix();
        glTranslatef(-2.4f + 2.4f * (float)i, 0, 0);
        harness_sphere(1.1f, 16, 12);
        glPopMatrix();
    }
}
