/* GL_LIGHT_MODEL_TWO_SIDE with distinct front and back materials: an open cylinder (tube)
 * seen from above shows its inside lit with the back material and flipped normals; on the
 * right the same tube with one-sided lighting. */
#include <math.h>

#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 24};

static void tube(void) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 20; ++i) {
        const float a = 6.2831853f * (float)i / 20.0f;
        glNormal3f(cosf(a), 0, sinf(a));
        glVertex3f(cosf(a), 1, sinf(a));
        glVertex3f(cosf(a), -1, sinf(a));
    }
    glEnd();
}

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {0.5f, 1, 1, 0};
    const GLfloat front[4] = {0.9f, 0.5f, 0.1f, 1}, back[4] = {0.2f, 0.6f, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
    glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
    for (int i = 0; i < 2; ++i) {
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, i == 0);
        glPushMatrix();
        glTranslatef(i ? 1.7f : -1.7f, 0, 0);
        glRotatef(50, 1, 0, 0);
        tube();
        glPopMatrix();
    }
}
