/* gluBuild2DMipmaps: a non-power-of-two 12x10 RGB image scaled and reduced by GLU, drawn
 * with GL_LINEAR_MIPMAP_LINEAR on a receding floor and a small quad. */
#include <GL/glu.h>

#include "harness.h"

const struct program_config config = {.width = 96, .height = 64, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    GLubyte img[10][12][3];
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 12; ++x) {
            const int on = (x / 3 + y / 2) % 2;
            img[y][x][0] = (GLubyte)(on ? 240 : 20 * x);
            img[y][x][1] = (GLubyte)(on ? 200 : 25 * y);
            img[y][x][2] = (GLubyte)(on ? 40 : 180);
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 12, 10, GL_RGB, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.075, 0.075, -0.05, 0.05, 0.1, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex3f(-2, -1, -1);
    glTexCoord2f(6, 0);
    glVertex3f(2, -1, -1);
    glTexCoord2f(6, 40);
    glVertex3f(2, -1, -40);
    glTexCoord2f(0, 40);
    glVertex3f(-2, -1, -40);
    glEnd();
    glTranslatef(0.6f, 0.35f, -2);
    harness_tex_quad(-0.2f, -0.15f, 0.2f, 0.15f, 0, 0, 1, 1);
}
