/* glBlendEquation: GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX on
 * a smooth quad over vertical colour bars (one row each, blend func ONE, ONE). */
#include "harness.h"

const struct program_config config = {.width = 96, .height = 52, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; ++i) {
        const float c = (float)(i + 1) / 6.0f;
        glColor4f(c, 1.0f - c, 0.5f, c);
        glVertex2f(16.0f * (float)i, 0);
        glVertex2f(16.0f * (float)i + 16, 0);
        glVertex2f(16.0f * (float)i + 16, 52);
        glVertex2f(16.0f * (float)i, 52);
    }
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    static const GLenum eqs[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN,
                                  GL_MAX};
    for (int r = 0; r < 5; ++r) {
        glBlendEquation(eqs[r]);
        glBegin(GL_QUADS);
        glColor4f(0.0f, 0.25f, 0.75f, 0.5f);
        glVertex2f(2, 2.0f + 10.0f * (float)r);
        glColor4f(1.0f, 0.5f, 0.25f, 1.0f);
        glVertex2f(94, 2.0f + 10.0f * (float)r);
        glVertex2f(94, 9.0f + 10.0f * (float)r);
        glColor4f(0.0f, 0.25f, 0.75f, 0.5f);
        glVertex2f(2, 9.0f + 10.0f * (float)r);
        glEnd();
    }
}
