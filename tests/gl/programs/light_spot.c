/* Lighting: a spot light shining down onto a finely tessellated floor, with cutoff 30 and
 * exponent 0 (left), cutoff 20 and exponent 10 (middle), cutoff 45 and exponent 40 (right). */
#include "harness.h"

const struct program_config config = {.width = 120, .height = 48, .depth_bits = 0};

static void floor_grid(float x0) {
    glNormal3f(0, 0, 1);
    for (int j = 0; j < 24; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 24; ++i) {
            glVertex3f(x0 + 0.1f * (float)i, -1.2f + 0.1f * (float)j, 0);
            glVertex3f(x0 + 0.1f * (float)i, -1.1f + 0.1f * (float)j, 0);
        }
        glEnd();
    }
}

void draw(void) {
    harness_clear(0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3.75, 3.75, -1.5, 1.5, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    static const float spot[3][2] = {{30, 0}, {20, 10}, {45, 40}};
    for (int i = 0; i < 3; ++i) {
        const float x = -2.5f + 2.5f * (float)i;
        const GLfloat pos[4] = {x, 0, 2, 1}, dir[3] = {0.2f, 0.1f, -1};
        glLightfv(GL_LIGHT0, GL_POSITION, pos);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, spot[i][0]);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, spot[i][1]);
        floor_grid(x - 1.2f);
    }
}
