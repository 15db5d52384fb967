/* The lecture's depth-range demo with a 24-bit depth buffer: two planes that cross at a
 * shallow angle 60 to 90 units away, under gluPerspective(45, 640 / 480, zNear, zFar) with
 * zNear = 0.0001, zFar = 1000 (left: too little precision, z-fighting stripes) and zNear = 50,
 * zFar = 100 (right: a clean split where the planes cross). */
#include <GL/glu.h>

#include "harness.h"

const struct program_config config = {.width = 128, .height = 64, .depth_bits = 24};

static void planes(void) {
    glBegin(GL_QUADS);
    glColor3f(1, 0.3f, 0.2f); /* z = -75 + 0.75 x */
    glVertex3f(-20, -15, -90);
    glVertex3f(20, -15, -60);
    glVertex3f(20, 15, -60);
    glVertex3f(-20, 15, -90);
    glColor3f(0.2f, 0.5f, 1); /* 2 units behind red at the bottom, 2 in front at the top */
    glVertex3f(-20, -15, -92);
    glVertex3f(20, -15, -62);
    glVertex3f(20, 15, -58);
    glVertex3f(-20, 15, -88);
    glEnd();
}

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    for (int i = 0; i < 2; ++i) {
        glViewport(64 * i, 0, 64, 64);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (i == 0)
            gluPerspective(45.0, 640 / 480, 0.0001, 1000.0); /* zNear, zFar */
        else
            gluPerspective(45.0, 640 / 480, 50.0, 100.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        planes();
    }
}
