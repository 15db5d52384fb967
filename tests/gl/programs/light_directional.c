/* Lighting: one directional light (w = 0), diffuse only, on three spheres of different
 * diffuse materials; normals transformed by the modelview. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat zero[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
    const GLfloat dir[4] = {-1, 1, 1.5f, 0};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
    static const GLfloat diffuse[3][4] = {
        {1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.3f, 1}, {0.3f, 0.4f, 1, 1}};
    for (int i = 0; i < 3; ++i) {
        glPushMatrix();
        glTranslatef(-2.2f + 2.2f * (float)i, 0, 0);
        glRotatef(30.0f * (float)i, 0, 1, 0);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse[i]);
        glMaterialfv(GL_FRONT, GL_AMBIENT, zero);
        harness_sphere(1.0f, 16, 12);
        glPopMatrix();
    }
}
