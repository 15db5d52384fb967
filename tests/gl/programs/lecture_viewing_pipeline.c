/* The lecture's "classical OpenGL code": gluPerspective(45, 640 / 480, 0.1, 100) -- an integer
 * aspect ratio of 1, as written -- and gluLookAt from (0.5, 0.5, 3), RGB axes as GL_LINES with
 * glColor3d/glVertex3d; at 160x120 instead of 640x480. */
#include <GL/glu.h>

#include "harness.h"

const struct program_config config = {.width = 160, .height = 120, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glViewport(0, 0, 160, 120);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0,         // field of view
                   640 / 480,    // aspect ratio
                   0.1, 100.0);  // depth range
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.5, 0.5, 3.0,   // view point
              0.0, 0.0, 0.0,   // focus point
              0.0, 1.0, 0.0);  // up vector
    glBegin(GL_LINES);
    glColor3d(1, 0, 0);
    glVertex3d(0, 0, 0);
    glVertex3d(1, 0, 0);
    glColor3d(0, 1, 0);
    glVertex3d(0, 0, 0);
    glVertex3d(0, 1, 0);
    glColor3d(0, 0, 1);
    glVertex3d(0, 0, 0);
    glVertex3d(0, 0, 1);
    glEnd();
}
