/* A cube of six flat-coloured GL_QUADS faces, perspective, depth-tested, cut by a white quad. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 24};

void draw(void) {
    glClearDepth(1.0);
    harness_clear(0.2f, 0.2f, 0.3f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.375, 0.375, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    glPushMatrix();
    glScalef(0.8f, 0.8f, 0.8f);
    static const GLfloat v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int faces[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6},
                                    {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
    static const GLubyte colors[6][3] = {{255, 0, 0},   {0, 255, 0},   {0, 0, 255},
                                         {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; ++f) {
        glColor3ubv(colors[f]);
        for (int k = 0; k < 4; ++k) glVertex3fv(v[faces[f][k]]);
    }
    glEnd();
    glPopMatrix();
    /* A second, interpenetrating quad: the depth test across draws. */
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glVertex3f(-1.5f, -0.2f, -1.5f);
    glVertex3f(1.5f, -0.2f, -1.5f);
    glVertex3f(1.5f, -0.2f, 1.5f);
    glVertex3f(-1.5f, -0.2f, 1.5f);
    glEnd();
}
