/* glOrtho and glFrustum with asymmetric volumes: the same ring of coloured triangles viewed
 * through an off-centre frustum (left) and an off-centre ortho box (right), via glViewport. */
#include <math.h>

#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 0};

static void ring(void) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 12; ++i) {
        const float a = (float)i * 6.2831853f / 12.0f, b = a + 0.4f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)(i % 2));
        glVertex3f(cosf(a), sinf(a), -0.5f * cosf(a));
        glVertex3f(1.6f * cosf(a), 1.6f * sinf(a), 0.5f * sinf(a));
        glVertex3f(1.3f * cosf(b), 1.3f * sinf(b), 0);
    }
    glEnd();
}

void draw(void) {
    harness_clear(0, 0, 0);
    glViewport(0, 0, 48, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.3, 0.5, -0.35, 0.45, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glRotatef(35, 1, 0, 0);
    ring();
    glViewport(48, 4, 48, 40);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-2.5, 1.5, -1.5, 2.0, 2.0, 6.0);
    glMatrixMode(GL_MODELVIEW);
    ring();
}
