/* GL_TRIANGLE_STRIP: a wavy ribbon with smooth colours (alternating windings). */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; ++i) {
        const float x = 3.0f + 8.3f * (float)i, dy = (i % 3) * 3.5f;
        glColor3f((float)i / 7.0f, 0.2f, 1.0f - (float)i / 7.0f);
        glVertex2f(x, 8.0f + dy);
        glColor3f(0.1f, (float)i / 7.0f, 0.6f);
        glVertex2f(x + 1.7f, 36.0f + dy);
    }
    glEnd();
}
