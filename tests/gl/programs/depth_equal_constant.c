/* GL_EQUAL between primitives of the same constant depth: window z = 0.5, which at 24 bits is
 * exactly halfway between two depth values (0.5 (2^24 - 1) = 8388607.5), so the quantised
 * depth must come out the same for every pixel of every primitive at that z; a green
 * triangle (GL_EQUAL) over a grey quad, and over a fan of smaller triangles. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 32, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 32, 0, -1); /* window z = object z */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.4f, 0.4f, 0.4f);
    glBegin(GL_QUADS);
    glVertex3f(1.3f, 1.2f, 0.5f);
    glVertex3f(30.7f, 1.4f, 0.5f);
    glVertex3f(30.6f, 30.8f, 0.5f);
    glVertex3f(1.1f, 30.7f, 0.5f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(48.2f, 16.1f, 0.5f);
    for (int i = 0; i <= 8; ++i) {
        static const float ring[9][2] = {{62, 16}, {60, 29}, {48, 31}, {35, 29}, {33, 16},
                                         {35, 3},  {48, 1},  {60, 3},  {62, 16}};
        glVertex3f(ring[i][0] + 0.3f, ring[i][1] + 0.1f, 0.5f);
    }
    glEnd();
    glDepthFunc(GL_EQUAL);
    glColor3f(0.2f, 1, 0.3f);
    glBegin(GL_TRIANGLES);
    glVertex3f(3.4f, 3.3f, 0.5f);
    glVertex3f(60.6f, 5.2f, 0.5f);
    glVertex3f(20.1f, 28.9f, 0.5f);
    glEnd();
}
