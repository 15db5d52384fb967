/* gluProject / gluUnProject: markers placed in window space at the projections of 3D points
 * of a perspective scene (gluPerspective + gluLookAt), and a point unprojected back. */
#include <GL/glu.h>

#include "harness.h"

const struct program_config config = {.width = 96, .height = 64, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, 96.0 / 64.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(2, 1.5, 4, 0, 0, 0, 0, 1, 0);
    static const GLdouble pts[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    glBegin(GL_LINES);
    for (int i = 1; i < 4; ++i) {
        glColor3f(i == 1, i == 2, i == 3);
        glVertex3dv(pts[0]);
        glVertex3dv(pts[i]);
    }
    glEnd();
    GLdouble mv[16], pr[16];
    GLint vp[4];
    glGetDoublev(GL_MODELVIEW_MATRIX, mv);
    glGetDoublev(GL_PROJECTION_MATRIX, pr);
    glGetIntegerv(GL_VIEWPORT, vp);
    GLdouble win[4][3];
    for (int i = 0; i < 4; ++i)
        gluProject(pts[i][0], pts[i][1], pts[i][2], mv, pr, vp, &win[i][0], &win[i][1], &win[i][2]);
    /* unproject the window centre at the depth of the origin */
    GLdouble back[3];
    const int ok =
        gluUnProject(win[0][0], win[0][1], win[0][2], mv, pr, vp, &back[0], &back[1], &back[2]);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 96, 0, 64);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    for (int i = 0; i < 4; ++i) { /* a box around each projected point */
        glColor3f(1, 1, 0.3f);
        glBegin(GL_QUADS);
        glVertex2d(win[i][0] - 3, win[i][1] - 3);
        glVertex2d(win[i][0] + 3, win[i][1] - 3);
        glVertex2d(win[i][0] + 3, win[i][1] + 3);
        glVertex2d(win[i][0] - 3, win[i][1] + 3);
        glEnd();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    /* a green square when the round trip returned the origin, red otherwise */
    const int good = ok && back[0] * back[0] + back[1] * back[1] + back[2] * back[2] < 1e-8;
    glColor3f(good ? 0.0f : 1.0f, good ? 1.0f : 0.0f, 0);
    glBegin(GL_QUADS);
    glVertex2f(2, 2);
    glVertex2f(8, 2);
    glVertex2f(8, 8);
    glVertex2f(2, 8);
    glEnd();
}
