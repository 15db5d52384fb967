/* GL_POLYGON_OFFSET_FILL: decals coplanar with a tilted quad under perspective, pulled forward
 * with glPolygonOffset(-1, -1) (left), or the base pushed back with (1, 1) (right). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 48, .depth_bits = 24};

static void tilted(float x0, float r, float g, float b, float s) {
    glColor3f(r, g, b);
    glBegin(GL_QUADS);
    glVertex3f(x0 - s, -s, 0);
    glVertex3f(x0 + s, -s, 0);
    glVertex3f(x0 + s, s, 0);
    glVertex3f(x0 - s, s, 0);
    glEnd();
}

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.2, 0.2, -0.1, 0.1, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glRotatef(-60, 1, 0, 0);
    glRotatef(20, 0, 0, 1);
    tilted(-0.8f, 0.3f, 0.3f, 0.8f, 0.7f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -1.0f);
    tilted(-0.8f, 1.0f, 0.8f, 0.1f, 0.4f);
    glPolygonOffset(1.0f, 1.0f);
    tilted(0.8f, 0.3f, 0.3f, 0.8f, 0.7f);
    glDisable(GL_POLYGON_OFFSET_FILL);
    tilted(0.8f, 1.0f, 0.8f, 0.1f, 0.4f);
}
