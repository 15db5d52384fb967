/* All eight lights at once, each a different colour and direction (some positional), on one
 * large sphere. */
#include "harness.h"

const struct program_config config = {.width = 64, .height = 64, .depth_bits = 24};

void draw(void) {
    harness_clear(0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    harness_lit_view();
    glEnable(GL_LIGHTING);
    const GLfloat none[4] = {0, 0, 0, 1};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    for (int i = 0; i < 8; ++i) {
        const float a = 6.2831853f * (float)i / 8.0f;
        const GLfloat pos[4] = {2.0f * cosf(a), 2.0f * sinf(a), 1.5f, (float)(i % 2)};
        const GLfloat col[4] = {(float)(i & 1) * 0.6f + 0.1f, (float)((i >> 1) & 1) * 0.6f + 0.1f,
                                (float)((i >> 2) & 1) * 0.6f + 0.1f, 1};
        glLightfv(GL_LIGHT0 + i, GL_POSITION, pos);
        glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, col);
        glLightfv(GL_LIGHT0 + i, GL_SPECULAR, none);
        glEnable(GL_LIGHT0 + i);
    }
    harness_sphere(1.6f, 24, 16);
}
