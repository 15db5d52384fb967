/* glRotatef/glRotated about arbitrary (unnormalised) axes, with glTranslated and glScaled: a
 * wireframe-free solid cube of coloured faces rotated four ways, depth-tested. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 40, .depth_bits = 16};

static void cube(void) {
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6},
                                    {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
    static const GLfloat colors[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                         {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; ++f) {
        glColor3fv(colors[f]);
        for (int k = 0; k < 4; ++k) glVertex3fv(v[faces[f][k]]);
    }
    glEnd();
}

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-8, 8, -2.5, 2.5, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(-6, 0, 0);
    glRotatef(37, 1, 1, 1);
    cube();
    glLoadIdentity();
    glTranslated(-2, 0, 0);
    glRotated(-52.5, 2, -1, 0.5);
    glScaled(1.2, 0.8, 1);
    cube();
    glLoadIdentity();
    glTranslatef(2, 0, 0);
    glRotatef(120, 0, 0, -3);
    glRotatef(30, 3, 0, 0);
    cube();
    glLoadIdentity();
    glTranslatef(6, 0, 0);
    glRotated(200, -1, 0.3, 2);
    glScalef(0.9f, 0.9f, 0.9f);
    cube();
}
