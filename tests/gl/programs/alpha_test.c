/* glAlphaFunc: a quad whose alpha ramps 0..1 left to right, drawn under each of the eight
 * comparisons against 0.5 (one row each). */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 64, .depth_bits = 0};

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.3f);
    harness_pixel_ortho();
    glEnable(GL_ALPHA_TEST);
    static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    for (int r = 0; r < 8; ++r) {
        glAlphaFunc(funcs[r], 0.5f);
        glBegin(GL_QUADS);
        glColor4f(1, 0.5f, 0, 0);
        glVertex2f(0, 1.0f + 8.0f * (float)r);
        glColor4f(0, 1, 0.5f, 1);
        glVertex2f(64, 1.0f + 8.0f * (float)r);
        glVertex2f(64, 7.0f + 8.0f * (float)r);
        glColor4f(1, 0.5f, 0, 0);
        glVertex2f(0, 7.0f + 8.0f * (float)r);
        glEnd();
    }
}
