/* Lighting: GL_LIGHT_MODEL_LOCAL_VIEWER changes the specular half vector: a shiny
 * tessellated plane seen with an infinite viewer (left) and a local viewer (right). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

static void plane(void) {
    glNormal3f(0, 0, 1);
    for (int j = 0; j < 16; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 16; ++i) {
            glVertex3f(-1.6f + 0.2f * (float)i, -1.6f + 0.2f * (float)j, 0);
            glVertex3f(-1.6f + 0.2f * (float)i, -1.4f + 0.2f * (float)j, 0);
        }
        glEnd();
    }
}

void draw(void) {
    harness_clear(0, 0, 0);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {0, 0, 1, 0}, spec[4] = {1, 1, 1, 1}, diff[4] = {0.1f, 0.2f, 0.4f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30);
    for (int i = 0; i < 2; ++i) {
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, i);
        glPushMatrix();
        glTranslatef(i ? 1.8f : -1.8f, 0, 0);
        glRotatef(i ? -20.0f : 20.0f, 0, 1, 0);
        glScalef(0.5f, 0.8f, 1);
        plane();
        glPopMatrix();
    }
}
