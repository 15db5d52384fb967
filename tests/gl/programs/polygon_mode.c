/* glPolygonMode: front faces as GL_LINE, back faces as GL_POINT, then GL_FILL front and
 * GL_LINE back, on quads and a polygon of both windings (only the outline is drawn). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 64, .depth_bits = 0};

/* Colours are an affine function of the position inside each shape, so that the way an
 * implementation splits a quad or polygon into triangles (which GL leaves open, and Mesa
 * changes with the polygon mode) does not change the filled image. */
static void vertex(float x0, float y0, float dx, float dy) {
    glColor3f(0.2f + 0.03f * dx, 0.2f + 0.03f * dy, 0.9f - 0.02f * dx - 0.015f * dy);
    glVertex2f(x0 + dx, y0 + dy);
}

static void quad(float x, float y, int ccw) {
    glBegin(GL_QUADS);
    vertex(x, y, 0, 0);
    if (ccw)
        vertex(x, y, 20, 2);
    else
        vertex(x, y, 2, 20);
    vertex(x, y, 22, 22);
    if (ccw)
        vertex(x, y, 2, 20);
    else
        vertex(x, y, 20, 2);
    glEnd();
}

static void pentagon(float x, float y, int ccw) {
    static const float p[5][2] = {{0, 0}, {18, 1}, {22, 14}, {10, 22}, {-2, 12}};
    glBegin(GL_POLYGON);
    for (int i = 0; i < 5; ++i) {
        const int k = ccw ? i : 4 - i;
        vertex(x, y, p[k][0] + 2, p[k][1]);
    }
    glEnd();
}

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glPointSize(3);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    quad(0.3f, 4.3f, 1);
    quad(24.3f, 4.3f, 0);
    pentagon(48.3f, 4.3f, 1);
    pentagon(71.3f, 4.3f, 0);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    quad(0.3f, 36.3f, 1);
    quad(24.3f, 36.3f, 0);
    pentagon(48.3f, 36.3f, 1);
    pentagon(71.3f, 36.3f, 0);
}
