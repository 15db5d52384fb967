/* GL_LINE_STRIP: a zig-zag with smooth colours, width 1 and 2. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0.1f, 0.1f, 0.1f);
    harness_pixel_ortho();
    for (int row = 0; row < 2; ++row) {
        glLineWidth((float)(row + 1));
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i < 7; ++i) {
            glColor3f((float)i / 6.0f, 1.0f - (float)i / 6.0f, (float)row);
            glVertex2f(4.3f + 9.1f * (float)i, 5.2f + 22.0f * (float)row + (i % 2 ? 14.6f : 0.0f));
        }
        glEnd();
    }
}
