/* The eight glDepthFunc comparisons, glDepthMask and glClearDepth: in each column a ramp quad
 * (depth varying along y) is tested against a constant-depth quad drawn first. */
#include "harness.h"

const struct program_config config = {.width = 128, .height = 48, .depth_bits = 24};

void draw(void) {
    glClearDepth(0.625); /* 0.625 (2^24 - 1) is not a rounding tie; 0.5 (2^24 - 1) is */
    harness_clear(0, 0, 0);
    harness_pixel_ortho();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 48, 0, -1); /* window z = object z */
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                    GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    for (int i = 0; i < 8; ++i) {
        const float x = 16.0f * (float)i;
        glDepthFunc(GL_ALWAYS);
        glBegin(GL_QUADS); /* reference at z = 0.375, lower half; upper half keeps 0.625 */
        glColor3f(0.3f, 0.3f, 0.3f);
        glVertex3f(x + 1, 2, 0.375f);
        glVertex3f(x + 15, 2, 0.375f);
        glVertex3f(x + 15, 24, 0.375f);
        glVertex3f(x + 1, 24, 0.375f);
        glEnd();
        glDepthFunc(funcs[i]);
        glBegin(GL_QUADS); /* ramp from z = 0.25 (bottom) to 1.0 (top) */
        glColor3f(1, 0.5f, 0);
        glVertex3f(x + 3, 2, 0.25f);
        glVertex3f(x + 13, 2, 0.25f);
        glColor3f(0, 0.5f, 1);
        glVertex3f(x + 13, 46, 1.0f);
        glVertex3f(x + 3, 46, 1.0f);
        glEnd();
        glBegin(GL_TRIANGLES); /* exactly 0.375 and 0.625: EQUAL-type funcs pass */
        glColor3f(1, 1, 1);
        glVertex3f(x + 5, 10, 0.375f);
        glVertex3f(x + 11, 10, 0.375f);
        glVertex3f(x + 8, 16, 0.375f);
        glVertex3f(x + 5, 34, 0.625f);
        glVertex3f(x + 11, 34, 0.625f);
        glVertex3f(x + 8, 40, 0.625f);
        glEnd();
    }
    /* glDepthMask(GL_FALSE): a near bar is drawn but does not occlude the next one */
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glBegin(GL_QUADS);
    glColor3f(0, 1, 0);
    glVertex3f(0, 20, 0.1f);
    glVertex3f(128, 20, 0.1f);
    glVertex3f(128, 22, 0.1f);
    glVertex3f(0, 22, 0.1f);
    glEnd();
    glDepthMask(GL_TRUE);
    glBegin(GL_QUADS);
    glColor3f(1, 0, 1);
    glVertex3f(60, 18, 0.2f);
    glVertex3f(68, 18, 0.2f);
    glVertex3f(68, 24, 0.2f);
    glVertex3f(60, 24, 0.2f);
    glEnd();
}
