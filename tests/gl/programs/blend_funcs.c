/* glBlendFunc: translucent quads over a colour ramp with several source/destination factor
 * pairs (one row each). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 64, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_QUADS); /* background: vertical bars of opaque colours */
    for (int i = 0; i < 4; ++i) {
        static const float c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
        glColor4f(c[i][0], c[i][1], c[i][2], 1.0f);
        glVertex2f(24.0f * (float)i, 0);
        glVertex2f(24.0f * (float)i + 16, 0);
        glVertex2f(24.0f * (float)i + 16, 64);
        glVertex2f(24.0f * (float)i, 64);
    }
    glEnd();
    glEnable(GL_BLEND);
    static const GLenum pairs[8][2] = {{GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
                                       {GL_ONE, GL_ONE},
                                       {GL_DST_COLOR, GL_ZERO},
                                       {GL_ONE_MINUS_DST_COLOR, GL_ONE},
                                       {GL_SRC_ALPHA, GL_ONE},
                                       {GL_ZERO, GL_SRC_COLOR},
                                       {GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA},
                                       {GL_SRC_ALPHA_SATURATE, GL_ONE}};
    for (int r = 0; r < 8; ++r) {
        glBlendFunc(pairs[r][0], pairs[r][1]);
        glBegin(GL_QUADS);
        glColor4f(0.8f, 0.4f, 0.2f, 0.25f);
        glVertex2f(2, 2.0f + 8.0f * (float)r);
        glColor4f(0.2f, 0.6f, 0.8f, 0.75f);
        glVertex2f(94, 2.0f + 8.0f * (float)r);
        glVertex2f(94, 7.0f + 8.0f * (float)r);
        glColor4f(0.8f, 0.4f, 0.2f, 0.25f);
        glVertex2f(2, 7.0f + 8.0f * (float)r);
        glEnd();
    }
}
