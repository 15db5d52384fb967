/* GL_LINE_LOOP: a closed hexagon and a closed triangle; the closing segment goes last->first. */
#include <math.h>

#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0.2f);
    harness_pixel_ortho();
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 6; ++i) {
        const float a = 0.3f + (float)i * 6.2831853f / 6.0f;
        glColor3f(i % 2 ? 1.0f : 0.2f, (float)i / 5.0f, 0.5f);
        glVertex2f(22.0f + 17.0f * cosf(a), 24.0f + 19.0f * sinf(a));
    }
    glEnd();
    glLineWidth(2.0f);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 0);
    glVertex2f(44.3f, 6.2f);
    glColor3f(0, 1, 1);
    glVertex2f(60.2f, 20.1f);
    glColor3f(1, 0, 1);
    glVertex2f(47.3f, 41.7f);
    glEnd();
}
