/* Flat shading for all ten primitive types: each primitive takes its provoking vertex's colour
 * (the last vertex of each point/line/triangle/quad; POLYGON: the first). */
#include "harness.h"

const struct program_config config = {.width = 160, .height = 64, .depth_bits = 0};

static const float palette[8][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0},
                                    {0, 1, 1}, {1, 0, 1}, {1, 1, 1}, {1, 0.5f, 0}};

static void v(int i, float x, float y) {
    glColor3fv(palette[i % 8]);
    glVertex2f(x, y);
}

void draw(void) {
    harness_clear(0.15f, 0.15f, 0.15f);
    harness_pixel_ortho();
    glShadeModel(GL_FLAT);
    glPointSize(3);
    glBegin(GL_POINTS); /* cell (0,0) */
    for (int i = 0; i < 4; ++i) v(i, 4.5f + 7.0f * (float)i, 4.5f + 5.0f * (float)i);
    glEnd();
    glLineWidth(2);
    glBegin(GL_LINES); /* (1,0) */
    v(0, 34, 4), v(1, 60, 12), v(2, 34, 26), v(3, 58, 20);
    glEnd();
    glBegin(GL_LINE_STRIP); /* (2,0) */
    v(4, 66, 4), v(5, 76, 26), v(6, 84, 4), v(7, 94, 26);
    glEnd();
    glBegin(GL_LINE_LOOP); /* (3,0) */
    v(1, 100, 4), v(3, 124, 6), v(5, 120, 27), v(7, 102, 22);
    glEnd();
    glBegin(GL_TRIANGLES); /* (4,0) */
    v(0, 130, 2), v(1, 156, 2), v(2, 130, 28);
    v(3, 158, 5), v(4, 158, 30), v(5, 134, 30);
    glEnd();
    glBegin(GL_TRIANGLE_STRIP); /* (0,1) */
    v(0, 2, 34), v(1, 4, 62), v(2, 12, 36), v(3, 16, 60), v(4, 24, 34), v(5, 30, 62);
    glEnd();
    glBegin(GL_TRIANGLE_FAN); /* (1,1) */
    v(6, 46, 48), v(0, 60, 36), v(1, 60, 60), v(2, 34, 62), v(3, 34, 36);
    glEnd();
    glBegin(GL_QUADS); /* (2,1) */
    v(0, 66, 34), v(1, 78, 34), v(2, 78, 46), v(3, 66, 46);
    v(4, 80, 48), v(5, 94, 48), v(6, 94, 62), v(7, 80, 62);
    glEnd();
    glBegin(GL_QUAD_STRIP); /* (3,1) */
    v(0, 98, 34), v(1, 98, 62), v(2, 106, 36), v(3, 106, 60), v(4, 114, 34), v(5, 114, 62),
        v(6, 126, 36), v(7, 126, 60);
    glEnd();
    glBegin(GL_POLYGON); /* (4,1) */
    v(3, 132, 36), v(0, 156, 34), v(1, 158, 50), v(2, 146, 62), v(4, 130, 56);
    glEnd();
}
