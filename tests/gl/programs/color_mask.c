/* glColorMask: overlapping white quads written with different channel masks over a ramp;
 * glClear honours the mask too. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 48, .depth_bits = 0};

static void rect(float x0, float y0, float x1, float y1) {
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

void draw(void) {
    harness_clear(0.25f, 0.5f, 0.75f);
    harness_pixel_ortho();
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT); /* only red becomes 1 */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBegin(GL_QUADS); /* a ramp strip */
    glColor3f(0, 0, 0);
    glVertex2f(0, 0);
    glColor3f(1, 0, 0.5f);
    glVertex2f(64, 0);
    glColor3f(0, 1, 1);
    glVertex2f(64, 16);
    glColor3f(0.5f, 0.5f, 0);
    glVertex2f(0, 16);
    glEnd();
    static const GLboolean masks[6][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1},
                                          {1, 1, 0, 1}, {0, 1, 1, 0}, {0, 0, 0, 0}};
    for (int i = 0; i < 6; ++i) {
        glColorMask(masks[i][0], masks[i][1], masks[i][2], masks[i][3]);
        glColor4f(0.9f, 0.8f, 0.7f, 0.5f);
        rect(2.0f + 10.0f * (float)i, 4, 10.0f + 10.0f * (float)i, 40);
    }
}
