/* glDepthRange: the same two interpenetrating quads with the default range, a narrowed range,
 * and a reversed range (far in front) under GL_LESS. */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 40, .depth_bits = 24};

static void scene(float x) {
    glBegin(GL_QUADS);
    glColor3f(1, 0.2f, 0.2f); /* z from -0.8 (left) to 0.8 (right) */
    glVertex3f(x + 2, 4, -0.8f);
    glVertex3f(x + 30, 4, 0.8f);
    glVertex3f(x + 30, 36, 0.8f);
    glVertex3f(x + 2, 36, -0.8f);
    glColor3f(0.2f, 0.5f, 1); /* z from 0.8 to -0.8 */
    glVertex3f(x + 2, 12, 0.8f);
    glVertex3f(x + 30, 12, -0.8f);
    glVertex3f(x + 30, 28, -0.8f);
    glVertex3f(x + 2, 28, 0.8f);
    glEnd();
}

void draw(void) {
    harness_clear(0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 96, 0, 40, 1, -1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    scene(0);
    glDepthRange(0.4, 0.6);
    scene(32);
    glDepthRange(1.0, 0.0);
    scene(64);
    /* a full-width bar at the depth cleared minus a little: passes only where nothing drawn
     * nearer, i.e. the reversed column's quads at window z near 1 hide it */
    glDepthRange(0.0, 1.0);
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0);
    glVertex3f(0, 18, 0.9f);
    glVertex3f(96, 18, 0.9f);
    glVertex3f(96, 21, 0.9f);
    glVertex3f(0, 21, 0.9f);
    glEnd();
}
