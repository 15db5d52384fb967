/* GL_POINTS at sizes 1..5, per-vertex colours, at integer, half-integer and odd positions. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    for (int s = 1; s <= 5; ++s) {
        glPointSize((float)s);
        glBegin(GL_POINTS);
        for (int i = 0; i < 6; ++i) {
            glColor3f((float)s / 5.0f, (float)i / 5.0f, 1.0f - (float)i / 6.0f);
            glVertex2f(5.0f + 10.0f * (float)i + 0.25f * (float)s,
                       1.5f + 8.0f * (float)s - 0.3f * (float)i);
        }
        glEnd();
    }
}
