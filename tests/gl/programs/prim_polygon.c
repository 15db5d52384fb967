/* GL_POLYGON: a convex heptagon with per-vertex colours (smooth). */
#include <math.h>

#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    harness_pixel_ortho();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 7; ++i) {
        const float a = 0.2f + (float)i * 6.2831853f / 7.0f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)(i % 3) / 2.0f);
        glVertex2f(32.0f + 26.0f * cosf(a), 24.0f + 20.0f * sinf(a));
    }
    glEnd();
}
