/* GL_QUAD_STRIP: a bent band of 5 quads with smooth colours; an odd last vertex ignored. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 5; ++i) {
        const float x = 4.0f + 11.0f * (float)i, bend = (float)(i * (5 - i)) * 1.2f;
        glColor3f(1.0f - (float)i / 5.0f, (float)i / 5.0f, 0.3f);
        glVertex2f(x, 6.0f + bend);
        glColor3f(0.2f, 0.3f, (float)i / 5.0f);
        glVertex2f(x + 2.0f, 24.0f + bend);
    }
    glVertex2f(62, 44); /* odd vertex: ignored */
    glEnd();
}
