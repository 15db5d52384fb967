/* Hidden-line rendering: a filled cube pushed back with GL_POLYGON_OFFSET_FILL (1, 1), then
 * its edges in GL_LINE mode, which pass the depth test only where visible. */
#include "harness.h"

const struct program_config config = {.width = 80, .height = 60, .depth_bits = 24};

static void cube(void) {
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6},
                                    {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; ++f)
        for (int k = 0; k < 4; ++k) glVertex3fv(v[faces[f][k]]);
    glEnd();
}

void draw(void) {
    harness_clear(1, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.4, 0.4, -0.3, 0.3, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(30, 1, 0, 0);
    glRotatef(40, 0, 1, 0);
    glColor3f(0.7f, 0.8f, 1.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    cube();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColor3f(0, 0, 0.3f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    cube();
    /* a second copy offset with GL_POLYGON_OFFSET_LINE instead (lines pulled forward) */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glTranslatef(0, 0, 0); /* same place: redraw the fill without offset, then offset lines */
    glColor3f(0.7f, 0.8f, 1.0f);
    glLoadIdentity();
    glTranslatef(1.9f, 1.2f, -7);
    glRotatef(-25, 1, 1, 0);
    glScalef(0.5f, 0.5f, 0.5f);
    cube();
    glColor3f(0.6f, 0, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    cube();
}
