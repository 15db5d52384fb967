/* GL_POLYGON_OFFSET_POINT: a tilted quad's vertices drawn in GL_POINT mode on top of its fill,
 * pulled forward by glPolygonOffset(-2, -4) (left) or by units only, (0, -8) (right). */
#include "harness.h"

const struct program_config config = {.width = 80, .height = 48, .depth_bits = 24};

static void grid(void) {
    for (int j = 0; j < 3; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 4; ++i) {
            glVertex3f(-1.0f + 0.5f * (float)i, -0.75f + 0.5f * (float)j, 0);
            glVertex3f(-1.0f + 0.5f * (float)i, -0.25f + 0.5f * (float)j, 0);
        }
        glEnd();
    }
}

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glPointSize(3);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.25, 0.25, -0.15, 0.15, 0.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    for (int side = 0; side < 2; ++side) {
        glLoadIdentity();
        glTranslatef(side ? 0.85f : -0.85f, 0, -3.5f);
        glRotatef(-55, 1, 0, 0);
        glRotatef(side ? -15.0f : 15.0f, 0, 0, 1);
        glScalef(0.7f, 0.7f, 0.7f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glColor3f(0.2f, 0.5f, 0.3f);
        grid();
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        glColor3f(1, 1, 0.4f);
        glEnable(GL_POLYGON_OFFSET_POINT);
        if (!side)
            glPolygonOffset(-2.0f, -4.0f);
        else
            glPolygonOffset(0.0f, -8.0f);
        grid();
        glDisable(GL_POLYGON_OFFSET_POINT);
    }
}
