/* GL_LINES at widths 1..4, smooth per-vertex colours, all octants. */
#include "harness.h"

const struct program_config config = {.width = 80, .height = 60, .depth_bits = 0};

void draw(void) {
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    for (int w = 1; w <= 4; ++w) {
        glLineWidth((float)w);
        const float cx = 20.0f + 40.0f * (float)((w - 1) % 2),
                    cy = 15.0f + 30.0f * (float)((w - 1) / 2);
        glBegin(GL_LINES);
        for (int k = 0; k < 8; ++k) {
            static const float dir[8][2] = {{1, 0.3f},   {0.4f, 1},    {-0.3f, 1}, {-1, 0.45f},
                                            {-1, -0.2f}, {-0.35f, -1}, {0.2f, -1}, {1, -0.6f}};
            glColor3f(1, (float)k / 7.0f, 0);
            glVertex2f(cx + 2.1f * dir[k][0], cy + 2.1f * dir[k][1]);
            glColor3f(0, (float)k / 7.0f, 1);
            glVertex2f(cx + 13.7f * dir[k][0], cy + 13.3f * dir[k][1]);
        }
        glEnd();
    }
}
