/* gluOrtho2D for a 2D scene, then the same scene through gluPickMatrix (a 10x8 pick region
 * around (40, 20) magnified into the right half's viewport). */
#include <GL/glu.h>

#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

static void scene(void) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; ++i) {
        const float x = 4.0f + 7.0f * (float)i, y = 6.0f + 5.0f * (float)(i % 3);
        glColor3f((float)i / 5.0f, 1.0f - (float)i / 5.0f, 0.5f);
        glVertex2f(x, y);
        glColor3f(1, 1, 1);
        glVertex2f(x + 9, y + 3);
        glColor3f(0.2f, 0.2f, 1);
        glVertex2f(x + 2, y + 14);
    }
    glEnd();
}

void draw(void) {
    harness_clear(0, 0, 0);
    glViewport(0, 0, 48, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 48, 0, 48);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    scene();
    glViewport(48, 0, 48, 48);
    GLint vp[4] = {0, 0, 48, 48};
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(20, 20, 16, 12, vp);
    gluOrtho2D(0, 48, 0, 48);
    glMatrixMode(GL_MODELVIEW);
    scene();
}
