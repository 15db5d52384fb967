/* Fog: GL_FOG_MODE GL_LINEAR on a row of quads receding from the camera, and a long ground
 * strip (fog colour blue-grey; start 2, end 14, density 0.15). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 24};

void draw(void) {
    harness_clear(0.5f, 0.55f, 0.6f);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.2, 0.2, -0.1, 0.1, 0.5, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const GLfloat fog[4] = {0.5f, 0.55f, 0.6f, 1};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, fog);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 14.0f);
    glFogf(GL_FOG_DENSITY, 0.15f);
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.6f, 0.1f); /* ground */
    glVertex3f(-3, -1, -1);
    glVertex3f(3, -1, -1);
    glVertex3f(3, -1, -30);
    glVertex3f(-3, -1, -30);
    for (int i = 0; i < 6; ++i) {
        const float z = -2.0f - 3.0f * (float)i, x = -1.6f + 0.9f * (float)i;
        glColor3f(1, 0.3f * (float)(i % 2), 0.2f);
        glVertex3f(x - 0.35f, -1, z);
        glVertex3f(x + 0.35f, -1, z);
        glVertex3f(x + 0.35f, 0.5f, z);
        glVertex3f(x - 0.35f, 0.5f, z);
    }
    glEnd();
}
