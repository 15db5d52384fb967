/* Client arrays with normal and texture-coordinate arrays: a lit, textured, indexed sphere
 * from glNormalPointer / glTexCoordPointer / glVertexPointer and glDrawElements. */
#include <math.h>

#include "harness.h"

const struct program_config config = {.width = 64, .height = 64, .depth_bits = 24};

enum { SL = 16, ST = 10 };

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    static GLfloat pos[(SL + 1) * (ST + 1)][3], nrm[(SL + 1) * (ST + 1)][3];
    static GLfloat tc[(SL + 1) * (ST + 1)][2];
    static GLushort idx[SL * ST * 6];
    for (int j = 0; j <= ST; ++j)
        for (int i = 0; i <= SL; ++i) {
            const int k = j * (SL + 1) + i;
            const float a = 6.2831853f * (float)i / SL, b = 3.1415927f * ((float)j / ST - 0.5f);
            nrm[k][0] = cosf(b) * cosf(a), nrm[k][1] = sinf(b), nrm[k][2] = cosf(b) * sinf(a);
            for (int c = 0; c < 3; ++c) pos[k][c] = 1.6f * nrm[k][c];
            tc[k][0] = 2.0f * (float)i / SL, tc[k][1] = (float)j / ST;
        }
    int n = 0;
    for (int j = 0; j < ST; ++j)
        for (int i = 0; i < SL; ++i) {
            const GLushort a = (GLushort)(j * (SL + 1) + i), b = (GLushort)(a + SL + 1);
            idx[n++] = a, idx[n++] = b, idx[n++] = (GLushort)(a + 1);
            idx[n++] = (GLushort)(a + 1), idx[n++] = b, idx[n++] = (GLushort)(b + 1);
        }
    GLubyte img[8 * 8 * 4];
    harness_pattern(img, 8);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat lp[4] = {-1, 1, 2, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glRotatef(20, 1, 0, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glTexCoordPointer(2, GL_FLOAT, 0, tc);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_SHORT, idx);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}
