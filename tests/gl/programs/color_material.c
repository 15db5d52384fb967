/* glColorMaterial for each mode (AMBIENT, DIFFUSE, SPECULAR, EMISSION, AMBIENT_AND_DIFFUSE):
 * the current colour, varying per vertex, feeds that material term of a lit sphere. */
#include <math.h>

#include "harness.h"

const struct program_config config = {.width = 160, .height = 40, .depth_bits = 24};

static void coloured_sphere(void) {
    for (int j = 0; j < 8; ++j) {
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 12; ++i) {
            const float a = 6.2831853f * (float)i / 12.0f;
            for (int k = 1; k >= 0; --k) {
                const float b = 3.1415927f * ((float)(j + k) / 8.0f - 0.5f);
                const float x = cosf(b) * cosf(a), y = cosf(b) * sinf(a), z = sinf(b);
                glColor3f(0.5f + 0.5f * x, 0.5f + 0.5f * y, 0.8f);
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {-1, 1, 2, 0}, amb[4] = {0.4f, 0.4f, 0.4f, 1};
    const GLfloat spec[4] = {0.2f, 0.2f, 0.2f, 1}, white[4] = {1, 1, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 10);
    static const GLenum modes[5] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION,
                                    GL_AMBIENT_AND_DIFFUSE};
    for (int i = 0; i < 5; ++i) {
        /* reset the material so that each sphere starts from the same state */
        const GLfloat mamb[4] = {0.2f, 0.2f, 0.2f, 1}, mdiff[4] = {0.8f, 0.8f, 0.8f, 1};
        const GLfloat memi[4] = {0, 0, 0, 1};
        glMaterialfv(GL_FRONT, GL_AMBIENT, mamb);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, mdiff);
        glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
        glMaterialfv(GL_FRONT, GL_EMISSION, memi);
        glColorMaterial(GL_FRONT, modes[i]);
        glEnable(GL_COLOR_MATERIAL);
        glPushMatrix();
        glTranslatef(-4.4f + 2.2f * (float)i, 0, 0);
        coloured_sphere();
        glPopMatrix();
        glDisable(GL_COLOR_MATERIAL);
    }
}
