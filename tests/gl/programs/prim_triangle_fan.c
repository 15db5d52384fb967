/* GL_TRIANGLE_FAN: a disc of 10 triangles around a white centre. */
#include <math.h>

#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1);
    glVertex2f(32.0f, 24.0f);
    for (int i = 0; i <= 10; ++i) {
        const float a = (float)i * 6.2831853f / 10.0f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), (float)(i % 2));
        glVertex2f(32.0f + 20.0f * cosf(a), 24.0f + 20.0f * sinf(a));
    }
    glEnd();
}
