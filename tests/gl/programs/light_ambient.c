/* Lighting: GL_LIGHT_MODEL_AMBIENT times the material ambient, plus a light's own ambient
 * term (left: model ambient only; middle: light ambient; right: both plus a dim diffuse). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0.1f);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    const GLfloat model[4] = {0.3f, 0.2f, 0.1f, 1}, none[4] = {0, 0, 0, 1};
    const GLfloat lamb[4] = {0.1f, 0.3f, 0.5f, 1}, ldiff[4] = {0.4f, 0.4f, 0.4f, 1};
    const GLfloat mamb[4] = {1, 0.8f, 0.6f, 1}, mdiff[4] = {0.5f, 0.9f, 0.5f, 1};
    const GLfloat pos[4] = {1, 2, 3, 0};
    glMaterialfv(GL_FRONT, GL_AMBIENT, mamb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mdiff);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    for (int i = 0; i < 3; ++i) {
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, i == 1 ? none : model);
        if (i > 0) glEnable(GL_LIGHT0);
        glLightfv(GL_LIGHT0, GL_AMBIENT, lamb);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, i == 2 ? ldiff : none);
        glLightfv(GL_LIGHT0, GL_SPECULAR, none);
        glPushMatrix();
        glTranslatef(-2.2f + 2.2f * (float)i, 0, 0);
        harness_sphere(1.0f, 16, 12);
        glPopMatrix();
    }
}
